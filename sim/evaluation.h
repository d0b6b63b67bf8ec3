// N executions of a policy on a course, optionally spread over threads; results do not
// depend on the number of threads (run i always uses seed streamSeed(seed, 1000 + i)).
#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/evaluation_record.h"
#include "core/learner.h"
#include "sim/episode.h"

namespace scaffold::sim {

struct RunResult {
  int index = 0;
  std::uint64_t seed = 0;
  core::Outcome outcome = core::Outcome::Aborted;
  Metrics metrics;
};

using Summary = core::EvalSummary;  // the paper's metrics over N executions
Summary summarize(const std::vector<RunResult>& runs);

// For a caller that shows progress and can cancel (the workstation): `done` counts finished
// executions; once `cancel` is set no new execution starts and core::Cancelled is thrown.
struct EvalControl {
  std::atomic<int>* done = nullptr;
  const std::atomic<bool>* cancel = nullptr;
};

// Any controller: `make` builds one per execution (called from worker threads).
using ControllerFactory = std::function<std::unique_ptr<Controller>()>;
std::vector<RunResult> evaluateController(const Track& track, const ControllerFactory& make, const Course& course, int runs,
                                          std::uint64_t seed, int jobs, const EpisodeConfig& cfg = {},
                                          std::vector<std::vector<core::TraceStep>>* traces = nullptr,
                                          const EvalControl& control = {});

std::vector<RunResult> evaluatePolicy(const Track& track, const core::Learner& learner, core::PolicyId policy,
                                      const Course& course,
                                      int runs, std::uint64_t seed, int jobs, const EpisodeConfig& cfg = {},
                                      std::vector<std::vector<core::TraceStep>>* traces = nullptr,
                                      const EvalControl& control = {});

}  // namespace scaffold::sim
