#include "core/atomic_folder.h"

#include <fcntl.h>
#include <stdio.h>  // renameat2
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/input_file.h"
#include "core/json_util.h"

namespace scaffold::core {

namespace fs = std::filesystem;

namespace {
// The folder a path names, as a path whose last part is that folder's own name: "out/rep/"
// and "out/rep/." are "out/rep"; ".", ".." and "x/.." are made absolute as the kernel resolves
// them (through links). The staging folder is made beside the target, in its parent, so it
// must not be made inside it. Nothing else is simplified as text: "lnk/../rep" is the "rep"
// beside the folder lnk points to, as for every other program.
std::string namedFolder(const std::string& path) {
  if (path.empty()) throw WriteError("the output folder's path is empty");
  std::string s = path;
  for (bool again = true; again;) {
    while (s.size() > 1 && s.back() == '/') s.pop_back();
    again = s.size() > 2 && s.compare(s.size() - 2, 2, "/.") == 0;
    if (again) s.resize(s.size() - 2);
  }
  if (s == "/.") s = "/";
  const fs::path name = fs::path(s).filename();
  if (name == "." || name == "..") {
    std::error_code ec;
    s = fs::canonical(fs::absolute(s), ec).string();
    if (ec) throw WriteError(path + ": cannot find the folder: " + ec.message());
  }
  if (s == "/") throw WriteError(path + ": is the root folder; refusing to replace it");
  return s;
}

// The folder a link chain ends at; the path itself when it is a folder or absent.
std::string resolveFolder(const std::string& path) {
  std::string p = namedFolder(path);
  for (int hops = 0; hops <= 40; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return p;
      throw WriteError(path + ": cannot check the folder: " + std::strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) return p;
    if (!S_ISLNK(st.st_mode))
      throw WriteError(path + ": is " + (S_ISREG(st.st_mode) ? std::string("a file") : describeFileType(st.st_mode)) +
                       ", not a folder; refusing to replace it");
    char buf[4096];
    const ssize_t n = ::readlink(p.c_str(), buf, sizeof buf - 1);
    if (n < 0) throw WriteError(path + ": cannot read the symbolic link: " + std::strerror(errno));
    const std::string link(buf, static_cast<std::size_t>(n));
    p = namedFolder(link.front() == '/' ? link : (fs::path(parentFolderOf(p)) / link).string());
  }
  throw WriteError(path + ": too many levels of symbolic links");
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) out.push_back(it->path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void syncDir(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}
}  // namespace

void refuseInputsInside(const std::string& folder, const std::vector<std::string>& inputs) {
  if (folder.empty()) return;  // no folder: the folder's own check says so
  std::error_code ec;
  fs::path dir = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) return;  // the folder's own check says what is wrong with it
  if (!dir.has_filename()) dir = dir.parent_path();  // "out/" is "out"
  for (const std::string& in : inputs) {
    const fs::path file = fs::weakly_canonical(fs::absolute(in, ec), ec);
    if (ec) continue;
    // Inside: the folder's components are a proper prefix of the file's.
    const auto [d, f] = std::mismatch(dir.begin(), dir.end(), file.begin(), file.end());
    if (d == dir.end() && f != file.end())
      throw WriteError(folder + ": holds the input " + in + ", and the output folder is replaced whole, which would " +
                       "delete it; move the input elsewhere or choose another output folder; nothing was written");
  }
}

StagedFolder::StagedFolder(const std::string& target, std::vector<std::string> replaceable)
    : path_(target), replaceable_(std::move(replaceable)) {
  target_ = resolveFolder(target);
  // A mount point cannot be renamed over: said now, not after the whole run.
  struct stat here {}, parent {};
  if (::stat(target_.c_str(), &here) == 0 && ::stat(parentFolderOf(target_).c_str(), &parent) == 0 &&
      here.st_dev != parent.st_dev)
    throw WriteError(target + ": is a mount point, and the output folder is put in place by a rename, which cannot "
                     "replace one; give a folder inside it");
  std::error_code ec;
  fs::create_directories(parentFolderOf(target_), ec);
  if (ec) throw WriteError(target + ": cannot create the folder " + parentFolderOf(target_) + ": " + ec.message());
  if (!replaceable_.empty()) checkReplaceable({});
  // A killed run's staging folder (or the output it set aside) holds outputs and the
  // temporaries of outputs being written, nothing else: a folder that only looks like one by
  // its name is a person's, and stays.
  const auto onlyOutputs = [this](const std::string& dir) {
    if (replaceable_.empty()) return true;
    for (const std::string& e : entries(dir))
      if (std::find(replaceable_.begin(), replaceable_.end(), e) == replaceable_.end() &&
          !(e.front() == '.' && e.find(kTemporaryTag) != std::string::npos))
        return false;
    return true;
  };
  removeStaleTemporaries(target_, kTemporaryTag, "", true, onlyOutputs);
  removeStaleTemporaries(target_, kAsideTag, "", true, onlyOutputs);
  // As for a file's temporary: once locked, the new staging folder must still be at its name
  // (another run for the same target may have removed it between mkdtemp and flock).
  for (int attempt = 0;; ++attempt) {
    staging_ = temporaryTemplate(target_, kTemporaryTag, "");
    if (!::mkdtemp(staging_.data())) {
      const int err = errno;
      staging_.clear();
      throw WriteError(target + ": cannot create a staging folder in " + parentFolderOf(target_) + ": " + std::strerror(err));
    }
    fd_ = ::open(staging_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);  // alive (see removeStaleTemporaries)
    if ((fd_ >= 0 && stillAt(fd_, staging_)) || attempt == 100) break;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
}

StagedFolder::~StagedFolder() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !keep_ && !staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

std::string StagedFolder::file(const std::string& name) const { return (fs::path(staging_) / name).string(); }

void StagedFolder::writeInto(const std::function<void()>& write, const std::string& shown) const {
  try {
    write();
  } catch (const WriteError& e) {
    std::string m = e.what();
    if (m.rfind(staging_ + "/", 0) != 0) throw;
    throw WriteError((shown.empty() ? target_ : shown) + m.substr(staging_.size()));
  }
}

void StagedFolder::checkReplaceable(const std::vector<std::string>& also) const {
  struct stat st {};
  if (::stat(target_.c_str(), &st) != 0) return;  // absent: nothing to replace
  for (const std::string& e : entries(target_)) {
    const bool named = std::find(replaceable_.begin(), replaceable_.end(), e) != replaceable_.end() ||
                       std::binary_search(also.begin(), also.end(), e);
    if (named) {
      // The outputs are files: what is replaced under an output's name must be a file (or a
      // link, replaced as an entry; what it points to stays). A folder of that name is a
      // person's, and replacing the folder would delete everything in it.
      struct stat es {};
      const std::string p = target_ + "/" + e;
      if (::lstat(p.c_str(), &es) != 0 || S_ISREG(es.st_mode) || S_ISLNK(es.st_mode)) continue;
      throw WriteError(path_ + ": the folder holds " + describeFileType(es.st_mode) + " " + quoteForMessage(e) +
                       " where this output writes a file; move it away or choose another folder" +
                       (also.empty() ? std::string() : keptNote()));
    }
    throw WriteError(path_ + ": the folder holds " + quoteForMessage(e) +
                     ", which this output does not write; move it away or choose another folder" +
                     (also.empty() ? std::string() : keptNote()));
  }
}

std::string StagedFolder::keptNote() const {
  return " (this run's output is kept in " + staging_ + " until the next run to " + path_ + ")";
}

void StagedFolder::commit() {
  const std::vector<std::string> staged = entries(staging_);
  // From here a failure keeps the staging folder, which holds the whole run's output: the
  // message names it, and the next StagedFolder for this target removes it.
  keep_ = true;
  checkReplaceable(staged);
  struct stat old {};
  const bool replacing = ::stat(target_.c_str(), &old) == 0;
  mode_t mode = 0777;
  if (replacing) {
    mode = old.st_mode & 07777;
    // A file that replaces one of the same name keeps that file's mode, as a single save does
    // (a results.json made private stays private).
    for (const std::string& name : staged) {
      struct stat before {}, now {};
      const std::string was = target_ + "/" + name, is = staging_ + "/" + name;
      if (::lstat(was.c_str(), &before) == 0 && S_ISREG(before.st_mode) && ::lstat(is.c_str(), &now) == 0 &&
          S_ISREG(now.st_mode))
        ::chmod(is.c_str(), before.st_mode & 07777);
    }
  } else {
    mode &= ~static_cast<mode_t>(processUmask());
  }
  ::chmod(staging_.c_str(), mode);
  if (fd_ >= 0 && ::fsync(fd_) != 0) throw WriteError(path_ + ": cannot write (fsync): " + std::strerror(errno) + keptNote());
  auto fail = [&](const char* what) {
    throw WriteError(path_ + ": " + what + ": " + std::strerror(errno) + keptNote());
  };
  bool placed = false;
  if (!replacing) {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) == 0)
      placed = true;
    else if (errno == EEXIST)
      checkReplaceable(staged);  // another run put its output there since: replace that one
    else if (errno == EINVAL && ::rename(staging_.c_str(), target_.c_str()) == 0)
      placed = true;
    else
      fail("cannot put the folder in place");
  }
  if (placed) {
    // in place, nothing was replaced
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    // The old folder now sits at the staging name.
    std::error_code ec;
    fs::remove_all(staging_, ec);
  } else {
    if (errno != EINVAL) fail("cannot put the folder in place");
    // No atomic exchange on this file system: move the old folder aside, then the new in.
    std::string aside = temporaryTemplate(target_, kAsideTag, "");
    if (!::mkdtemp(aside.data())) fail("cannot make room for the new folder");
    if (::rename(target_.c_str(), aside.c_str()) != 0) fail("cannot move the old folder aside");
    if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      ::rename(aside.c_str(), target_.c_str());
      fail("cannot put the folder in place");
    }
    std::error_code ec;
    fs::remove_all(aside, ec);
  }
  committed_ = true;
  syncDir(parentFolderOf(target_));
}

}  // namespace scaffold::core
