#include "core/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "core/input_file.h"

namespace scaffold::core {

namespace fs = std::filesystem;

std::string parentFolderOf(const std::string& p) {
  const fs::path f(p);
  return f.has_parent_path() ? f.parent_path().string() : std::string(".");
}

namespace {
std::string baseOf(const std::string& p) { return fs::path(p).filename().string(); }

}  // namespace

unsigned processUmask() {
  if (FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    unsigned m = 0;
    bool found = false;
    while (!found && std::fgets(line, sizeof line, f)) found = std::sscanf(line, "Umask: %o", &m) == 1;
    std::fclose(f);
    if (found) return m;
  }
  return 022;
}

bool stillAt(int fd, const std::string& path) {
  struct stat a {}, b {};
  return ::fstat(fd, &a) == 0 && ::lstat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

namespace {
bool isTempChar(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

// The kernel's links to a process's open files: /dev/stdout, /dev/fd/N, /proc/self/fd/N, ...
bool namesDescriptor(const std::string& p) {
  for (const char* d : {"/dev/stdin", "/dev/stdout", "/dev/stderr"})
    if (p == d) return true;
  for (const char* d : {"/dev/fd/", "/proc/self/fd/", "/proc/thread-self/fd/"})
    if (p.rfind(d, 0) == 0) return true;
  if (p.rfind("/proc/", 0) != 0) return false;
  std::size_t i = 6;
  while (i < p.size() && p[i] >= '0' && p[i] <= '9') ++i;
  return i > 6 && p.compare(i, 4, "/fd/") == 0;
}
}  // namespace

std::string resolveSaveTarget(const std::string& path) {
  if (path.empty()) throw WriteError("the output's path is empty");
  std::string p = path, chain;
  for (int hops = 0;; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return p;  // a new file (or the missing target of a link)
      const int err = errno;  // the stat calls below overwrite errno
      if (err == ENOTDIR) {
        // Which folder of the path is a file: "out.json/x.csv" with out.json a session.
        for (std::size_t cut = p.find('/', 1); cut != std::string::npos; cut = p.find('/', cut + 1)) {
          struct stat up {};
          if (::stat(p.substr(0, cut).c_str(), &up) == 0 && !S_ISDIR(up.st_mode))
            throw WriteError(path + ": " + p.substr(0, cut) + " is " +
                             (S_ISREG(up.st_mode) ? std::string("a file") : describeFileType(up.st_mode)) +
                             ", not a folder, so nothing can be written inside it");
        }
      }
      throw WriteError(path + ": cannot check the file: " + std::strerror(err));
    }
    if (S_ISREG(st.st_mode)) return p;
    if (!S_ISLNK(st.st_mode)) {
      const std::string what = describeFileType(st.st_mode);
      throw WriteError(path + ": " + (chain.empty() ? "is " : "is a symbolic link to " + p + ", which is ") + what +
                       ", not a regular file; refusing to replace it");
    }
    if (hops == 40) throw WriteError(path + ": too many levels of symbolic links");
    if (namesDescriptor(p))
      throw WriteError(path + ": names an open stream (" + p +
                       "), not a file of its own: a save puts a new file in place by a rename, which would drop "
                       "what the stream's file holds; give the file's own path, or leave the option out where "
                       "the command writes to standard output");
    std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 2);
    const ssize_t n = ::readlink(p.c_str(), buf.data(), buf.size() - 1);
    if (n < 0) throw WriteError(path + ": cannot read the symbolic link: " + std::strerror(errno));
    const std::string link(buf.data(), static_cast<std::size_t>(n));
    p = link.front() == '/' ? link : (fs::path(parentFolderOf(p)) / link).string();
    chain = p;
  }
}

std::string temporaryTemplate(const std::string& target, const std::string& tag, const std::string& suffix) {
  std::string base = baseOf(target);
  // "." + base + tag + "XXXXXX" + suffix must fit in NAME_MAX (255) bytes.
  const std::size_t room = 255 - 1 - tag.size() - 6 - suffix.size();
  if (base.size() > room) {
    std::size_t cut = room;
    while (cut > 0 && (static_cast<unsigned char>(base[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    base.resize(cut);
  }
  return (fs::path(parentFolderOf(target)) / ("." + base + tag + "XXXXXX" + suffix)).string();
}

void removeStaleTemporaries(const std::string& target, const std::string& tag, const std::string& suffix, bool folders,
                            const std::function<bool(const std::string&)>& removable) {
  const std::string tmpl = baseOf(temporaryTemplate(target, tag, suffix));
  const std::string prefix = tmpl.substr(0, tmpl.size() - 6 - suffix.size());
  const std::string dir = parentFolderOf(target);
  DIR* d = ::opendir(dir.c_str());
  if (!d) return;
  std::vector<std::string> stale;
  while (const dirent* e = ::readdir(d)) {
    // Exactly a temporary's name for this target and this kind of save: the prefix, the six
    // characters mkstemps puts in, the suffix. Anything else is not ours.
    const std::string name = e->d_name;
    if (name.size() != prefix.size() + 6 + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(prefix.size() + 6, suffix.size(), suffix) != 0)
      continue;
    bool random = true;
    for (std::size_t i = prefix.size(); i < prefix.size() + 6; ++i) random = random && isTempChar(name[i]);
    if (random) stale.push_back(name);
  }
  ::closedir(d);
  for (const std::string& name : stale) {
    const std::string p = (fs::path(dir) / name).string();
    const int flags = O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | (folders ? O_DIRECTORY : 0);
    int fd = ::open(p.c_str(), O_RDONLY | flags);
    // A killed save's temporary can already have its target's mode: a write-only one (0200)
    // is opened for writing, which changes nothing without O_TRUNC. One its owner can neither
    // read nor write (0000) cannot be locked, so it stays: it may be a live save's.
    if (fd < 0 && errno == EACCES && !folders) fd = ::open(p.c_str(), O_WRONLY | flags);
    if (fd < 0) continue;
    struct stat st {};
    // A save's temporary is owned by the user who saved. (Its mode tells nothing: a save
    // killed between setting the final mode and the rename leaves one with the final mode.)
    const bool kind_ok = ::fstat(fd, &st) == 0 && (folders ? S_ISDIR(st.st_mode) : S_ISREG(st.st_mode)) &&
                         st.st_uid == ::geteuid();
    // A live save holds its temporary locked; a killed one's lock went with its process.
    if (kind_ok && ::flock(fd, LOCK_EX | LOCK_NB) == 0 && (!removable || removable(p))) {
      std::error_code ec;
      if (folders) fs::remove_all(p, ec);
      else ::unlink(p.c_str());
    }
    ::close(fd);
  }
}

namespace {
struct Protected {
  std::mutex m;
  std::map<std::pair<dev_t, ino_t>, std::string> files;  // what each is, for the message
};
Protected& protectedFiles() {
  static Protected p;
  return p;
}
// What `target` is if a save must not replace it; "" otherwise (or if it does not exist). A
// file another process holds locked (flock: a study log another window is writing) is not
// replaced either: the rename would leave its writer appending to a removed file.
std::string protectedAs(const std::string& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) return "";
  {
    Protected& p = protectedFiles();
    const std::lock_guard<std::mutex> lock(p.m);
    const auto it = p.files.find({st.st_dev, st.st_ino});
    if (it != p.files.end()) return it->second;
  }
  if (!S_ISREG(st.st_mode)) return "";
  const int fd = ::open(target.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return "";
  // Another save's temporary, just renamed into place, is locked until that save closes it
  // (microseconds); a study log stays locked while its window runs.
  bool held = true;
  for (int i = 0; held && i < 20; ++i) {
    held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    if (held) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::close(fd);
  return held ? "locked by another process (a study log another Scaffold window is writing, or another program's "
                "file)"
              : "";
}
}  // namespace

void protectOpenFile(int fd, const std::string& what) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return;
  Protected& p = protectedFiles();
  const std::lock_guard<std::mutex> lock(p.m);
  p.files[{st.st_dev, st.st_ino}] = what;
}

void unprotectOpenFile(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return;
  Protected& p = protectedFiles();
  const std::lock_guard<std::mutex> lock(p.m);
  p.files.erase({st.st_dev, st.st_ino});
}

AtomicFile::AtomicFile(const std::string& path, const std::string& suffix) : path_(path) {
  target_ = resolveSaveTarget(path);
  if (const std::string what = protectedAs(target_); !what.empty())
    throw WriteError(path + ": is " + what + "; it is not replaced");
  removeStaleTemporaries(target_, kTemporaryTag, suffix, false);
  // Between mkstemps and flock another save of the same target may take the new temporary for
  // a killed save's and remove it: once locked, it must still be the file at its name.
  for (int attempt = 0;; ++attempt) {
    tmp_ = temporaryTemplate(target_, kTemporaryTag, suffix);
    fd_ = ::mkstemps(tmp_.data(), static_cast<int>(suffix.size()));
    if (fd_ < 0) {
      const int err = errno;
      throw WriteError(path + ": cannot create a temporary file in " + parentFolderOf(target_) + ": " + std::strerror(err));
    }
    ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
    ::flock(fd_, LOCK_EX);  // this save is alive (see removeStaleTemporaries)
    if (stillAt(fd_, tmp_) || attempt == 100) break;
    ::close(fd_);
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFile::fail(const std::string& what, int err) {
  throw WriteError(path_ + ": " + what + ": " + std::strerror(err) + " (nothing was replaced)");
}

void AtomicFile::write(std::string_view data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd_, data.data() + done, data.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", errno);
    }
    done += static_cast<std::size_t>(w);
  }
}

void AtomicFile::commit() {
  // The replaced file's mode and owner, or what creating the file would give.
  struct stat old {};
  const bool replacing = ::stat(target_.c_str(), &old) == 0 && S_ISREG(old.st_mode);
  const mode_t mode = replacing ? (old.st_mode & 07777) : (0666 & ~static_cast<mode_t>(processUmask()));
  if (::fsync(fd_) != 0) fail("cannot write (fsync)", errno);
  if (::fchmod(fd_, mode) != 0) fail("cannot set the permissions", errno);
  if (replacing && (old.st_uid != ::geteuid() || old.st_gid != ::getegid()))
    (void)!::fchown(fd_, old.st_uid, old.st_gid);  // allowed for root; otherwise the saver owns it
  // Checked again just before the rename: the target may have become a FIFO or link meanwhile.
  if (resolveSaveTarget(target_) != target_) throw WriteError(path_ + ": the file became a symbolic link during the save");
  if (const std::string what = protectedAs(target_); !what.empty())
    throw WriteError(path_ + ": is " + what + "; it is not replaced");
  if (::rename(tmp_.c_str(), target_.c_str()) != 0) fail("cannot replace the file", errno);
  committed_ = true;
  ::close(fd_);
  fd_ = -1;
  // Make the rename itself durable.
  const int dfd = ::open(parentFolderOf(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

std::string checkSaveTarget(const std::string& path, const std::vector<std::string>& inputs) {
  const AtomicFile probe(path);  // its destructor removes the empty temporary
  struct stat out {};
  if (::stat(probe.target().c_str(), &out) == 0)
    for (const std::string& in : inputs) {
      struct stat st {};
      if (::stat(in.c_str(), &st) == 0 && st.st_dev == out.st_dev && st.st_ino == out.st_ino)
        throw WriteError(path + ": is the input " + in + "; refusing to replace a file this command reads");
    }
  return probe.target();
}

void writeFileAtomic(const std::string& path, std::string_view content) {
  AtomicFile f(path);
  f.write(content);
  f.commit();
}

}  // namespace scaffold::core
