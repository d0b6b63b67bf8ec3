// A study log: what a person did in the workstation, in order, one event per line (JSON
// Lines), for studies of teaching. A session file keeps what was taught; the log keeps how:
// the steps undone and redone, the demonstrations discarded, the suggestions looked at, the
// driving keys pressed, with the time of each.
//
// Each line is one JSON object whose first members are "event" (a name), "at" (UTC wall time,
// core::utcTimeProblem's form) and "t" (seconds since this opening of the log, from a
// monotonic clock: differences are right even when the wall clock is set); the event's own
// members follow. Every opening appends a line {"event":"log_opened", ..., "format":
// "scaffold-study-log", "version": 1, ...}; a new file starts with one, so a file is known as
// a study log by its first line.
//
// Nothing is lost or destroyed:
// - The log is only ever appended to. A path that is not a regular file (a FIFO, a device, a
//   folder) is refused before and after opening, without blocking; an existing file that is
//   not a study log (a session, say) is refused without a byte written.
// - One line is one write(2), so a killed process leaves whole lines. A write that fails
//   (a full disk) is cut back to the last whole line, and the log stops there, keeping what
//   it holds; problem() says why. A line left unfinished by a power cut is ended with a line
//   break at the next opening, so it stands alone: readers skip a line that does not parse.
// - One window at a time: the log is locked (flock) while open; a second opening is refused.
//   No save of the process replaces it meanwhile (core::protectOpenFile): a Save As onto the
//   log is refused. A log removed or replaced from outside while open is copied to a new file
//   at its path (or beside it, PATH.1) at the next event, and goes on there.
// - sync() flushes to disk (fdatasync); the window calls it after each save and at the end.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace scaffold::core {

inline constexpr const char* kStudyLogFormat = "scaffold-study-log";
inline constexpr int kStudyLogVersion = 1;

class StudyLog;
// What a part of the window calls to note an event (its members, in order); empty: no log.
using StudyNote = std::function<void(const std::string& event, const nlohmann::ordered_json& fields)>;

class StudyLog {
 public:
  using Fields = nlohmann::ordered_json;  // an object: the event's own members, in order
  struct Clocks {
    std::function<std::string()> utc;  // wall time as UTC text
    std::function<double()> seconds;   // monotonic seconds, any origin
  };
  // Opens (or creates) `path` for appending and writes the log_opened line with `opened`'s
  // members after the format and version. Throws WriteError "PATH: problem" (nothing written).
  StudyLog(const std::string& path, Clocks clocks, const Fields& opened = Fields::object());
  ~StudyLog();
  StudyLog(const StudyLog&) = delete;
  StudyLog& operator=(const StudyLog&) = delete;

  // Appends one event. false (and nothing written) once the log has stopped; the first failure
  // stops it, and problem() then says why.
  bool record(const std::string& event, const Fields& fields = Fields::object());
  bool stopped() const { return !problem_.empty(); }
  const std::string& problem() const { return problem_; }
  const std::string& path() const { return path_; }
  long long events() const { return events_; }  // lines written by this opening, log_opened included
  // fdatasync; a failure stops the log (problem() says so). false when stopped.
  bool sync();
  // Said once, when the path stopped naming the log (removed or replaced while open): where
  // the log went on. Empty otherwise; reading it empties it.
  std::string takeNotice() { return std::exchange(notice_, {}); }

 private:
  bool relocate();
  bool write(const std::string& event, const Fields& fields, double t);  // t: seconds since the opening
  bool append(const std::string& line);
  std::string path_;
  Clocks clocks_;
  double start_ = 0;
  int fd_ = -1;
  long long events_ = 0;
  std::string problem_, notice_;
};

}  // namespace scaffold::core
