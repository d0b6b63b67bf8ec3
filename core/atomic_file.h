// Saving a file so that nothing is lost. The content goes to a hidden temporary file beside
// the target, is checked as it is written (a full disk is an error), flushed to disk (fsync)
// and renamed over the target, so a save interrupted at any moment leaves either the old
// file or the new one, never a mix, and a failed save leaves the old file as it was.
//
// What a save never replaces: rename(2) would put a regular file in place of whatever the
// target is, even a device node or a FIFO when run as root. So the target is looked at
// first (lstat): a symbolic link is followed to its final target, which is saved atomically
// in its own folder (the link stays a link); a folder, FIFO, device or socket is refused.
// The replaced file's permission bits (and, when allowed, owner) are kept.
//
// Temporary files are named ".NAME.scaffold-tmp-XXXXXX" (cut so the name fits in 255 bytes),
// unique (mkstemp) and locked (flock) while their save runs. A save killed with SIGKILL leaves
// its temporary behind; the next save of the same target removes every such file that no live
// save holds locked, that the saving user owns and whose name is exactly a temporary's (the
// tag, six characters, the save's suffix): a person's ".NAME.scaffold-tmp-backup.txt" is kept.
#pragma once
#include <stdexcept>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace scaffold::core {

// An output that cannot be written: "PATH: problem". The command line exits 2 for it.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The folder `path` is in, as written ("." for a bare name).
std::string parentFolderOf(const std::string& path);

// Where a save to `path` goes: `path` itself when it is a regular file or does not exist,
// the final target of a chain of symbolic links (at most 40) otherwise. Throws WriteError
// when that is a folder, FIFO, device or socket.
std::string resolveSaveTarget(const std::string& path);

// The tags of a save's temporary and of a replaced folder moved aside: names nobody gives a
// file of their own by chance.
inline constexpr const char* kTemporaryTag = ".scaffold-tmp-";
inline constexpr const char* kAsideTag = ".scaffold-old-";

// The name of a hidden temporary beside `target` for mkstemps: "." + NAME + tag + "XXXXXX" +
// suffix, NAME shortened (at a UTF-8 character boundary) so the whole fits in 255 bytes.
std::string temporaryTemplate(const std::string& target, const std::string& prefix_tag, const std::string& suffix);

// Checks before any work that a save to `path` can be made: resolves it as a save does and
// creates (and removes) a temporary beside the target. Throws WriteError naming the problem
// (a device, FIFO or folder; a missing or read-only folder; no space for a file).
// `inputs`: the files the command reads; an output that is one of them (the same file, by any
// name or link) is refused, so a slip such as `export s.json --out s.json` never replaces the
// session it reads.
std::string checkSaveTarget(const std::string& path, const std::vector<std::string>& inputs = {});

// Removes the temporaries (files, or folders when `folders`) of earlier saves of `target`
// with this tag and suffix that no live save holds locked and the saving user owns, and, when
// `removable` is given, for which it says yes (given the temporary's path).
void removeStaleTemporaries(const std::string& target, const std::string& prefix_tag, const std::string& suffix,
                            bool folders, const std::function<bool(const std::string&)>& removable = {});

// Whether `path` is still the file or folder open as `fd` (not removed or replaced).
bool stillAt(int fd, const std::string& path);

// A file this process keeps open and appends to (the window's study log) that no save of the
// process may replace, by any name or link, while it is open: registered by its device and
// inode; AtomicFile refuses it as a target ("PATH: is WHAT; it is not replaced").
void protectOpenFile(int fd, const std::string& what);
void unprotectOpenFile(int fd);

// The process's umask, read without changing it (umask(2) can only set it, which would race
// with other threads creating files): Linux reports it in /proc/self/status.
unsigned processUmask();

// One save. Writers that need a file name (a video encoder) write to tempPath() themselves;
// the others call write(). commit() replaces the target; destroying an uncommitted
// AtomicFile removes the temporary.
class AtomicFile {
 public:
  // `suffix` ends the temporary's name (".mp4": encoders pick the container by extension).
  explicit AtomicFile(const std::string& path, const std::string& suffix = "");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }      // as asked
  const std::string& target() const { return target_; }  // after following links
  const std::string& tempPath() const { return tmp_; }
  void write(std::string_view data);
  void commit();

 private:
  [[noreturn]] void fail(const std::string& what, int err);
  std::string path_, target_, tmp_;
  int fd_ = -1;
  bool committed_ = false;
};

// The whole content at once. Throws WriteError naming the path; the target is then untouched.
void writeFileAtomic(const std::string& path, std::string_view content);

}  // namespace scaffold::core
