// Learned policies as episode controllers.
#pragma once
#include "core/learner.h"
#include "sim/episode.h"

namespace scaffold::sim {

// One dataset's policy alone (phase 1 on a region, or `--policy NAME`).
class DatasetPolicy : public Controller {
 public:
  DatasetPolicy(const core::Learner& l, int dataset) : l_(l), j_(dataset) {}
  Decision decide(const core::Obs& z, int, const Pose&) override;

 private:
  const core::Learner& l_;
  int j_;
};

// The scaffolded policy: selection among every non-empty dataset, then its prediction.
class ScaffoldPolicy : public Controller {
 public:
  explicit ScaffoldPolicy(const core::Learner& l) : l_(l) {}
  Decision decide(const core::Obs& z, int, const Pose&) override;

 private:
  const core::Learner& l_;
};

Decision toDecision(const core::PolicyOutput& o);

}  // namespace scaffold::sim
