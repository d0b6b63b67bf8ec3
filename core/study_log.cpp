#include "core/study_log.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"
#include "core/input_file.h"

namespace scaffold::core {

namespace {
// The first line of a study log is short (its log_opened line); one longer than this is not.
constexpr std::size_t kMaxFirstLine = 64 * 1024;

// What is wrong with an existing log's first line for appending to it, or "".
std::string firstLineProblem(int fd, off_t size) {
  std::string head(static_cast<std::size_t>(std::min<off_t>(size, kMaxFirstLine)), '\0');
  const ssize_t n = ::pread(fd, head.data(), head.size(), 0);
  if (n < 0) return std::string("cannot read it: ") + std::strerror(errno);
  head.resize(static_cast<std::size_t>(n));
  const std::size_t end = head.find('\n');
  const nlohmann::json first = nlohmann::json::parse(head.substr(0, end), nullptr, false);
  const bool ours = first.is_object() && first.value("event", nlohmann::json()) == "log_opened" &&
                    first.value("format", nlohmann::json()) == kStudyLogFormat;
  if (!ours)
    return "is not a Scaffold study log (its first line is not a study log's log_opened line); nothing was written "
           "to it. Give a new file, or a study log this workstation wrote";
  const nlohmann::json v = first.value("version", nlohmann::json());
  if (!v.is_number_integer() || v.get<long long>() < 1)
    return "is a study log with no valid version in its first line; nothing was written to it";
  if (v.get<long long>() > kStudyLogVersion)
    return "is a study log of version " + v.dump() + ", written by a newer Scaffold (this one writes version " +
           std::to_string(kStudyLogVersion) + "); nothing was written to it";
  return "";
}

// The file the descriptor is open on, by its name now (links followed); "" if unknown.
std::string openFileName(int fd) {
  std::string buf(4096, '\0');
  const ssize_t n = ::readlink(("/proc/self/fd/" + std::to_string(fd)).c_str(), buf.data(), buf.size());
  return n > 0 ? buf.substr(0, static_cast<std::size_t>(n)) : std::string();
}

// Whether the path no longer names the open file: gone, or another file there. A stat that
// fails otherwise (EACCES, EIO) says nothing of the kind.
bool movedAway(int fd, const std::string& path) {
  struct stat a {}, b {};
  if (::fstat(fd, &a) != 0) return false;
  if (::stat(path.c_str(), &b) != 0) return errno == ENOENT;
  return a.st_dev != b.st_dev || a.st_ino != b.st_ino;
}

constexpr const char* kWhat = "the study log this window is writing";
}  // namespace

StudyLog::StudyLog(const std::string& path, Clocks clocks, const Fields& opened)
    : path_(path), clocks_(std::move(clocks)) {
  if (path.empty()) throw WriteError("the study log's path is empty");
  for (const char* own : {"event", "at", "t", "format", "version"})
    if (opened.contains(own)) throw std::logic_error(std::string("study log field \"") + own + "\" is the opening's own");
  struct stat st {};
  const bool there = ::stat(path.c_str(), &st) == 0;
  const auto notRegular = [&path](unsigned mode) {
    return WriteError(path + ": is " + describeFileType(mode) + ", not a regular file; a study log is only appended "
                      "to a regular file");
  };
  if (there && !S_ISREG(st.st_mode)) throw notRegular(st.st_mode);
  // Non-blocking: a FIFO swapped in after the check must not hold the open (it is refused below).
  // Made by this opening (O_EXCL) or there already: only a file it made is removed on failure.
  constexpr int kFlags = O_RDWR | O_APPEND | O_NONBLOCK | O_CLOEXEC | O_NOCTTY;
  fd_ = ::open(path.c_str(), kFlags | O_CREAT | O_EXCL, 0644);
  const bool made = fd_ >= 0;
  if (!made && errno == EEXIST) fd_ = ::open(path.c_str(), kFlags);
  if (fd_ < 0) throw WriteError(path + ": cannot open the study log: " + std::strerror(errno));
  const auto refuse = [this](const WriteError& e) {
    ::close(fd_);
    fd_ = -1;
    throw e;
  };
  if (::fstat(fd_, &st) != 0) refuse(WriteError(path + ": cannot check the study log: " + std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) refuse(notRegular(st.st_mode));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
    refuse(WriteError(path + (errno == EWOULDBLOCK ? std::string(": is open in another Scaffold window; a study log is "
                                                                 "written by one window at a time")
                                                   : ": cannot lock the study log: " + std::string(std::strerror(errno)))));
  std::string line_break;  // ends a line a power cut left unfinished
  char byte = 0;
  // A file that says it is empty but is not (/proc's files) is no log either.
  if (st.st_size == 0 && ::pread(fd_, &byte, 1, 0) == 1)
    refuse(WriteError(path + ": is not a Scaffold study log (it reads as more than its size, 0 bytes: a system "
                      "file); nothing was written to it"));
  if (st.st_size > 0) {
    if (const std::string p = firstLineProblem(fd_, st.st_size); !p.empty()) refuse(WriteError(path + ": " + p));
    char last = '\n';
    if (::pread(fd_, &last, 1, st.st_size - 1) == 1 && last != '\n') line_break = "\n";
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
  start_ = clocks_.seconds ? clocks_.seconds() : 0.0;
  Fields fields = {{"format", kStudyLogFormat}, {"version", kStudyLogVersion}};
  for (const auto& [k, v] : opened.items()) fields[k] = v;
  if (!line_break.empty() && !append(line_break)) refuse(WriteError(problem_));
  if (!write("log_opened", fields, 0.0)) {
    // The file this opening made, empty again: by its own name (the path may be a link to it).
    if (made) ::unlink(openFileName(fd_).c_str());
    refuse(WriteError(problem_));
  }
  protectOpenFile(fd_, kWhat);
}

StudyLog::~StudyLog() {
  if (fd_ < 0) return;
  unprotectOpenFile(fd_);
  ::fdatasync(fd_);
  ::close(fd_);
}

// The log's path no longer names the file being written (removed, or another file put in its
// place): what the log holds is copied to a new file, at the path if it is free, else beside
// it as PATH.N (the first free N from 1), and the log goes on there; notice() says so.
bool StudyLog::relocate() {
  const std::string before = path_;
  // Moved rather than removed: its earlier lines stay there too, which the notice says.
  std::string moved_to = openFileName(fd_);
  if (moved_to.size() >= 10 && moved_to.compare(moved_to.size() - 10, 10, " (deleted)") == 0) moved_to.clear();
  std::string to = path_;
  int fd = -1;
  for (int n = 0; fd < 0 && n < 100; ++n) {
    to = n == 0 ? path_ : path_ + "." + std::to_string(n);
    fd = ::open(to.c_str(), O_RDWR | O_APPEND | O_CREAT | O_EXCL | O_CLOEXEC | O_NOCTTY, 0644);
    if (fd < 0 && errno != EEXIST) break;
  }
  const auto fail = [&](int err) {
    if (fd >= 0) ::close(fd), ::unlink(to.c_str());
    problem_ = before + ": the study log was removed or replaced while the window ran, and what it held cannot be "
               "kept in a new file: " + std::strerror(err) + " (it stopped; the lines are in the removed file until "
               "the window closes)";
    return false;
  };
  if (fd < 0) return fail(errno);
  // Locked before anything is in it: another window finds it taken, not empty.
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) return fail(errno);
  std::vector<char> buf(1 << 16);
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd_, buf.data(), buf.size(), at);
    if (n < 0) return fail(errno);
    if (n == 0) break;
    for (ssize_t done = 0; done < n;) {
      const ssize_t w = ::write(fd, buf.data() + done, static_cast<std::size_t>(n - done));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) return fail(w < 0 ? errno : ENOSPC);
      done += w;
    }
    at += n;
  }
  if (::fdatasync(fd) != 0) return fail(errno);
  unprotectOpenFile(fd_);
  ::close(fd_);
  fd_ = fd;
  protectOpenFile(fd_, kWhat);
  path_ = to;
  notice_ = before + " was removed or replaced while the window ran: what the study log held is in " + to +
            ", and it goes on there" +
            (moved_to.empty() ? std::string() : " (" + moved_to + " still holds its lines up to now: a copy, not the log)");
  return true;
}

bool StudyLog::append(const std::string& line) {
  const off_t before = ::lseek(fd_, 0, SEEK_END);
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      // Back to the last whole line; should even that fail, the next opening ends the part.
      if (before >= 0) (void)!::ftruncate(fd_, before);
      problem_ = path_ + ": the study log stopped before its event " + std::to_string(events_ + 1) +
                 ": cannot write: " + std::strerror(err) + " (the lines before it are kept)";
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

bool StudyLog::record(const std::string& event, const Fields& fields) {
  if (stopped() || fd_ < 0) return false;
  if (movedAway(fd_, path_) && !relocate()) return false;
  return write(event, fields, clocks_.seconds ? clocks_.seconds() - start_ : 0.0);
}

bool StudyLog::write(const std::string& event, const Fields& fields, double t) {
  Fields line = Fields::object();
  line["event"] = event;
  line["at"] = clocks_.utc ? clocks_.utc() : std::string();
  line["t"] = std::round(t * 1000.0) / 1000.0;  // ms: finer than any person acts
  for (const auto& [k, v] : fields.items()) {
    if (line.contains(k)) throw std::logic_error("study log field \"" + k + "\" is one of the line's own");
    line[k] = v;
  }
  // Text the log did not make (file names) may not be UTF-8: replaced, never a failed line.
  if (!append(line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n")) return false;
  ++events_;
  return true;
}

bool StudyLog::sync() {
  if (fd_ < 0 || stopped()) return false;
  if (::fdatasync(fd_) == 0) return true;
  problem_ = path_ + ": the study log could not be flushed to disk: " + std::strerror(errno) +
             " (it stopped; what it holds may not all be on the disk)";
  return false;
}

}  // namespace scaffold::core
