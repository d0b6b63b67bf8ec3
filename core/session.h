// A teaching session: the track, the learner's settings, all 2N datasets with their tuned
// bandwidths, and the history of demonstrations and practice runs with their feedback.
// Stored as versioned JSON (docs/session-format.md); saved atomically.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/json_util.h"
#include "core/learner.h"
#include "core/trace.h"

namespace scaffold::core {

constexpr int kSessionVersion = 1;

struct FeedbackRecord {
  FeedbackItem item;
  RouteCounts added;  // points added per dataset index
  bool operator==(const FeedbackRecord&) const = default;
};

struct RunRecord {
  int id = 0;
  std::string kind = "practice";  // "practice" (policy execution) or "demo" (teleoperation)
  int phase = 1;
  std::string policy;             // dataset name, or "scaffold"
  std::string region;             // region name; empty for the full track
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::Aborted;
  double completion = 0;          // percent of the course driven
  double duration = 0;            // seconds
  double speed_mean = 0;          // m/s
  std::vector<FeedbackRecord> feedback;
  std::vector<TraceStep> trace;
  bool full_trace = true;         // false: z and a were dropped to save space (older runs)
  bool operator==(const RunRecord& o) const;
};

struct SessionLimits {
  std::size_t max_points = 2'000'000;   // per dataset
  std::size_t max_steps = 1'000'000;    // per trace
  std::size_t max_runs = 100'000;
  std::size_t max_primitives = 16;
};

struct Session {
  nlohmann::json track;        // the track's JSON, embedded so the session is self-contained
  std::string track_file;      // where it was loaded from (informational)
  LearnerConfig config;
  int keep_full_traces = 5;    // runs whose full trace (z, a) is kept; older keep the path
  std::vector<std::string> primitives = {"left", "straight", "right"};
  std::vector<Dataset> datasets;           // 2N
  std::vector<BandwidthState> bandwidths;  // 2N
  BandwidthState selection;
  std::vector<RunRecord> history;
  int phase = 1;
  int next_id = 1;

  // Appends a run and drops z/a from runs beyond keep_full_traces.
  void addRun(RunRecord r);
  RunRecord* findRun(int id);
  bool operator==(const Session& o) const;
};

// Copies the learner's datasets and bandwidths into the session / builds a learner from it
// (re-deriving the policies without re-tuning bandwidths that are already tuned).
void storeLearner(const Learner& l, Session& s);
Learner makeLearner(const Session& s);

json sessionToJson(const Session& s);
Session sessionFromJson(const json& j, const SessionLimits& lim = {});  // throws LoadError
std::string sessionToText(const Session& s);

// Throws std::runtime_error "FILE: /pointer: problem".
Session loadSession(const std::string& path, const SessionLimits& lim = {});
void saveSession(const std::string& path, const Session& s);

}  // namespace scaffold::core
