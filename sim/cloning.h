// Behaviour cloning of the reference controller with the FPS learner: the learner's own test,
// with a perfect teacher and no feedback. N reference runs on a track become one dataset; its
// policy (LWL with the learner's tuned bandwidth) then drives the full track of the same or
// another track file. Used by `scaffold clone` (the table of docs/learner.md) and the tests.
#pragma once
#include <vector>

#include "core/learner.h"
#include "sim/evaluation.h"
#include "sim/reference.h"

namespace scaffold::sim {

struct CloneConfig {
  int runs = 5;                      // reference runs cloned
  std::uint64_t train_seed = 100;    // their starts and noise (run i as an evaluation's run i)
  int eval_runs = 50;
  std::uint64_t eval_seed = 1;
  int jobs = 1;
  ReferenceConfig reference;
  core::LearnerConfig learner;
};

struct CloneResult {
  std::size_t points = 0;
  core::InvBandwidth inv_bandwidth = core::InvBandwidth::Ones();
  Summary reference;  // the reference controller's own runs
  Summary clone;      // the cloned policy on the evaluation track
};

// The learner holding the clone (dataset 1, "straight": the dataset name does not matter).
core::Learner cloneLearner(const Track& train, const CloneConfig& cfg, Summary* reference = nullptr);
CloneResult cloneReference(const Track& train, const Track& eval, const CloneConfig& cfg);

}  // namespace scaffold::sim
