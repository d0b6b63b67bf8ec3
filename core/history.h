// The record of a teaching session apart from the learner: every demonstration and practice
// run in the order it happened, with its feedback, and the ids that tie dataset points to
// the run they came from (Origin::run). Stored in the session file (docs/session-format.md);
// the names the file uses for run kinds and courses are read and written here only.
#pragma once
#include <compare>
#include <cstdint>
#include <string>
#include <vector>

#include "core/trace.h"

namespace scaffold::core {

// A run is the learner's policy driving (practice) or a person's teleoperation (demo).
enum class RunKind { Practice, Demo };
std::string runKindName(RunKind k);                  // "practice", "demo"
bool parseRunKind(const std::string& s, RunKind& k);  // false for anything else

// Where a run drives: the full track, or one named region of it (a primitive's region).
class CourseId {
 public:
  static CourseId full() { return CourseId(); }
  // Throws std::invalid_argument for "" and "full", which name the full track.
  static CourseId region(std::string name);
  // "" or "full": the full track; anything else a region. Session files write "" for the full
  // track, results and the command line "full".
  static CourseId parse(const std::string& s);
  bool isFull() const { return region_.empty(); }
  const std::string& region() const { return region_; }  // empty for the full track
  std::string name() const { return isFull() ? "full" : region_; }
  auto operator<=>(const CourseId&) const = default;  // the full track first, then regions by name

 private:
  CourseId() = default;
  std::string region_;
};

struct FeedbackRecord {
  FeedbackItem item;
  RouteCounts added;  // points added per dataset index
  // For studies of teaching: the item was a suggestion of the scripted teacher's, applied as
  // suggested; and when it was given (UTC, ISO 8601, e.g. "2026-12-24T16:40:05.123Z"; empty
  // when not recorded: the protocol's teacher gives its items at no wall-clock time).
  bool suggested = false;
  std::string given_at;
  bool operator==(const FeedbackRecord&) const = default;
};

// "" when `text` is a UTC time as the window records it (YYYY-MM-DDTHH:MM:SS, optional
// fraction of a second, then Z), else what is wrong.
std::string utcTimeProblem(const std::string& text);

struct RunRecord {
  int id = 0;
  RunKind kind = RunKind::Practice;
  int phase = 1;
  std::string policy;  // the acting policy's name: a dataset's, or "scaffold"
  CourseId course = CourseId::full();
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::Aborted;
  double completion = 0;  // percent of the course driven
  double duration = 0;    // seconds
  double speed_mean = 0;  // m/s
  std::vector<FeedbackRecord> feedback;
  std::vector<TraceStep> trace;
  bool full_trace = true;  // false: z and a were dropped to save space (older runs)
  // A demonstration of a stretch of another run (a take-over): that run's id and the step it
  // took over at; -1 for a demonstration of a whole course and for practice runs. The run may
  // since have been deleted from the history.
  int stretch_run = -1, stretch_step = -1;
  std::string recorded_at;  // when it was added to the history (UTC, as given_at); empty: not recorded
  bool operator==(const RunRecord& o) const;
};

// Drops z and a from every run but the newest `keep` that still have them (their paths stay).
void keepFullTraces(std::vector<RunRecord>& runs, int keep);

struct History {
  std::vector<RunRecord> runs;
  int next_id = 1;           // id of the next run (and of a demonstration's points)
  int phase = 1;             // 2 once the full track has been practised
  int keep_full_traces = 5;  // runs whose full trace (z, a) is kept; older keep the path

  // Appends a run (its id already taken with takeId) and trims older traces.
  RunRecord& add(RunRecord r);
  int takeId() { return next_id++; }
  RunRecord* find(int id);
  const RunRecord* find(int id) const;
  // The latest practice run that keeps its full trace: the one feedback goes on.
  RunRecord* latestPractice();
  const RunRecord* latestPractice() const;
  bool remove(int id);
  bool operator==(const History&) const = default;
};

}  // namespace scaffold::core
