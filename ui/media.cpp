#include "ui/media.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

namespace scaffold::ui::media {

namespace {
constexpr const char* kModuleFile = "scaffold_media.so";

// The places the module is looked for, in order (see media.h).
std::vector<std::string> candidates() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("SCAFFOLD_MEDIA_MODULE"); env && *env) return {env};
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back((exe.parent_path() / kModuleFile).string());
#ifdef SCAFFOLD_MEDIA_MODULE_PATH
  out.emplace_back(SCAFFOLD_MEDIA_MODULE_PATH);
#endif
  return out;
}

const Api* load(std::string& error) {
  std::string tried;
  for (const std::string& file : candidates()) {
    if (!tried.empty()) tried += "; ";
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
      tried += file + ": no such file";
      continue;
    }
    void* h = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      tried += e ? e : file + ": cannot be loaded";
      continue;
    }
    using Entry = const Api* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(h, kEntryPoint));
    const Api* a = entry ? entry() : nullptr;
    if (a && a->version == kApiVersion) return a;
    tried += file + (a ? ": a module of another version" : ": not a Scaffold media module");
  }
  error = "cannot load the media module that writes PNG images and videos (" + tried +
          "): the installation is incomplete; put scaffold_media.so beside the scaffold binary, or set "
          "SCAFFOLD_MEDIA_MODULE to its path";
  return nullptr;
}
}  // namespace

const Api& api() {
  static std::string error;
  static const Api* const a = load(error);
  if (!a) throw ModuleMissing(error);
  return *a;
}

std::vector<unsigned char> encodePng(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> out;
  if (!api().encode_png(image, out)) throw std::runtime_error(path + ": PNG encoding failed");
  return out;
}

std::unique_ptr<VideoSink> openVideo(const std::string& path, const std::string& ext, double fps, int width, int height) {
  return std::unique_ptr<VideoSink>(api().open_video(path, ext, fps, width, height));
}

}  // namespace scaffold::ui::media
