#include "sim/resources.h"

#include <filesystem>
#include <system_error>

namespace scaffold::sim {

namespace {
// The running binary's folder; the working directory says nothing about where it was built.
std::filesystem::path binaryDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path{} : exe.parent_path();
}
}  // namespace

std::string findResource(const std::string& rel) {
  namespace fs = std::filesystem;
  const fs::path exe = binaryDir();
  std::error_code ec;
  for (const fs::path& base : {exe / "..", exe, fs::path(SCAFFOLD_SOURCE_DIR)})
    if (!base.empty() && base.is_absolute() && fs::is_regular_file(base / rel, ec))
      return (base / rel).lexically_normal().string();
  return {};
}

std::string resourcePath(const std::string& rel) {
  const std::string found = findResource(rel);
  return found.empty() ? rel : found;
}

std::string defaultTrackPath() { return resourcePath(kDefaultTrackFile); }

}  // namespace scaffold::sim
