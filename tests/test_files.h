// Files and commands for the tests that run the binary or read what it wrote: a whole file's
// bytes, a fresh scratch folder per test process, and `BINARY ARGS` with its exit code, stdout
// and stderr.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <functional>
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

// body() run in a child process as an unprivileged user, so that file permissions hold: as
// the user nobody (65534) when the tests run as root (dir and all in it are given to nobody
// first), as the present user otherwise. Returns body's message ("" for success), or why the
// child could not run it.
inline std::string asUnprivileged(const std::filesystem::path& dir, const std::function<std::string()>& body) {
  int fds[2];
  if (::pipe(fds) != 0) return "cannot make a pipe";
  const pid_t pid = ::fork();
  if (pid < 0) return "cannot fork";
  if (pid == 0) {
    ::close(fds[0]);
    std::string msg;
    if (::geteuid() == 0) {
      bool given = ::chown(dir.c_str(), 65534, 65534) == 0;
      std::error_code ec;
      for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec))
        given = given && ::lchown(e.path().c_str(), 65534, 65534) == 0;
      if (!given || ::setgid(65534) != 0 || ::setuid(65534) != 0) msg = "cannot become the user nobody";
    }
    if (msg.empty()) {
      try {
        msg = body();
      } catch (const std::exception& e) {
        msg = std::string("threw: ") + e.what();
      }
    }
    if (!msg.empty() && ::write(fds[1], msg.data(), msg.size()) < 0) msg.clear();
    ::_exit(msg.empty() ? 0 : 1);
  }
  ::close(fds[1]);
  std::string msg;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) msg.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return "the child did not exit";
  return WEXITSTATUS(status) == 0 ? std::string() : msg.empty() ? "failed without a message" : msg;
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
