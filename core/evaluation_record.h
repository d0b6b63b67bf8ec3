// An evaluation as a session keeps it: what was evaluated (a policy on a course, perhaps on
// another track), when in the teaching (after which run), how many executions from which
// seed, and the paper's metrics over them. The window's Evaluate table is a list of these;
// they are saved with the session so a teacher's measurements survive a reopen.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "core/json_util.h"

namespace scaffold::core {

// The paper's metrics over N executions (sim::summarize makes it).
struct EvalSummary {
  int runs = 0, complete = 0;
  double completion_mean = 0, completion_std = 0;  // % of the course
  double speed_mean = 0, speed_mean_std = 0;       // per-run mean translational speed, m/s
  double speed_max = 0, speed_max_std = 0;         // per-run max translational speed, m/s
  double rot_max = 0, rot_max_std = 0;             // per-run max |omega|, rad/s
  // Time of complete runs, s: the mean when at least one completed, the sd when two did.
  std::optional<double> efficiency_mean, efficiency_std;
  long long steps = 0;     // control steps of all executions
  double sim_seconds = 0;  // simulated time of all executions, s
  bool operator==(const EvalSummary&) const = default;
};

struct EvaluationRecord {
  std::string label;       // as the Evaluate table names the row
  std::string policy;      // a dataset's name, or "scaffold"
  std::string region;      // the course: a track region, or empty for the full track
  std::string track_file;  // non-empty: evaluated on this track instead of the session's
  int after_run = 0;       // the id of the history's latest run when it was taken; 0 when none
  std::uint64_t seed = 0;  // the executions' seed (run i uses streamSeed(seed, 1000 + i))
  EvalSummary summary;
  bool operator==(const EvaluationRecord&) const = default;
};

// At most this many evaluations in a session (a class's session holds tens), and this many
// bytes in each text (label, policy, region, track file).
constexpr std::size_t kMaxEvaluations = 5'000;
constexpr std::size_t kMaxEvaluationText = 4096;

// The paper's metrics as `scaffold evaluate --json` and a session's evaluations write them
// (efficiency null where no run, its sd null where one run, completed).
json evalSummaryJson(const EvalSummary& s);
json evaluationJson(const EvaluationRecord& e);
// Validates as it reads: a LoadError at the offending member's pointer.
EvaluationRecord readEvaluation(const Node& n);

}  // namespace scaffold::core
