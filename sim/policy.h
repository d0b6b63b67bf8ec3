// Learned policies as episode controllers.
#pragma once
#include "core/learner.h"
#include "sim/episode.h"

namespace scaffold::sim {

// A learned policy driving: one dataset's policy alone (phase 1 on a region, or `--policy
// NAME`), or the scaffolded policy (selection among every non-empty dataset).
class LearnedPolicy : public Controller {
 public:
  LearnedPolicy(const core::Learner& l, core::PolicyId policy) : l_(l), policy_(policy) {}
  Decision decide(const core::Obs& z, int, const Pose&) override;

 private:
  const core::Learner& l_;
  core::PolicyId policy_;
  core::SelectionHint hint_;  // this execution's previous selection
};

Decision toDecision(const core::PolicyOutput& o);

}  // namespace scaffold::sim
