#include "core/study_log.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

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
}  // namespace

StudyLog::StudyLog(const std::string& path, Clocks clocks, const Fields& opened)
    : path_(path), clocks_(std::move(clocks)) {
  if (path.empty()) throw WriteError("the study log's path is empty");
  struct stat st {};
  const bool existed = ::stat(path.c_str(), &st) == 0;
  const auto notRegular = [&path](unsigned mode) {
    return WriteError(path + ": is " + describeFileType(mode) + ", not a regular file; a study log is only appended "
                      "to a regular file");
  };
  if (existed && !S_ISREG(st.st_mode)) throw notRegular(st.st_mode);
  // Non-blocking: a FIFO swapped in after the check must not hold the open (it is refused below).
  fd_ = ::open(path.c_str(), O_RDWR | O_APPEND | O_CREAT | O_NONBLOCK | O_CLOEXEC | O_NOCTTY, 0644);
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
    if (!existed) ::unlink(path.c_str());  // the file this opening made, empty again
    refuse(WriteError(problem_));
  }
}

StudyLog::~StudyLog() {
  if (fd_ < 0) return;
  ::fdatasync(fd_);
  ::close(fd_);
}

bool StudyLog::append(const std::string& line) {
  const off_t before = ::lseek(fd_, 0, SEEK_END);
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      if (before >= 0 && ::ftruncate(fd_, before) != 0) {
        // The part written stays; the next opening ends it with a line break.
      }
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

void StudyLog::sync() {
  if (fd_ >= 0) ::fdatasync(fd_);
}

}  // namespace scaffold::core
