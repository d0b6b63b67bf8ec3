// Files and commands for the tests that run the binary or read what it wrote: a whole file's
// bytes, a fresh scratch folder per test process, and `BINARY ARGS` with its exit code, stdout
// and stderr.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace testfiles {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// TMP/NAME_PID, emptied: one folder per process (ctest runs a file's cases in parallel processes).
// The scratch folders a test process made, removed when it exits (ctest runs every test in a
// process of its own: without this, each run would leave a folder per test in /tmp).
struct ScratchFolders {
  std::vector<std::filesystem::path> made;
  ~ScratchFolders() {
    for (const auto& p : made) {
      std::error_code ec;
      std::filesystem::remove_all(p, ec);
    }
  }
};
inline ScratchFolders& scratchFolders() {
  static ScratchFolders f;
  return f;
}

inline std::filesystem::path freshDir(const std::string& name) {
  ScratchFolders& folders = scratchFolders();
  const std::filesystem::path p = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  folders.made.push_back(p);
  return p;
}

struct Result {
  int code;  // exit status; -1 if it did not exit normally
  std::string out, err;
};

// `binary args` with stdin_text on its standard input; its streams go through files in dir.
inline Result run(const std::string& binary, const std::filesystem::path& dir, const std::string& args,
                  const std::string& stdin_text = "") {
  const std::filesystem::path in = dir / "stdin.txt", out = dir / "stdout.txt", err = dir / "stderr.txt";
  std::ofstream(in) << stdin_text;
  const std::string cmd = binary + " " + args + " <" + in.string() + " >" + out.string() + " 2>" + err.string();
  const int st = std::system(cmd.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(out), slurp(err)};
}

}  // namespace testfiles
