// The learner after each practice run of one arm, for the comparisons at equal practice
// (SF_STAR, SD_STAR: the arm after n* runs, n* known only once both arms have stopped).
//
// Kept cheaply: one copy of the datasets as last recorded, and per run each dataset's length
// with the bandwidths. Practice mostly appends points, so a run's datasets are a prefix of the
// latest copy. When a record finds a dataset changed inside that prefix (an answer taken back
// removes points, and later points take their places), the runs recorded before whose prefix
// reached past the change keep the points they lose as a tail of their own. A full copy per run
// grows with runs times points: seed 3 (80 FPS and 131 baseline runs) peaked at 307 MB with
// copies and at 148 MB with this (docs/performance.md).
#pragma once
#include <cstddef>
#include <vector>

#include "core/learner.h"

namespace scaffold::sim {

class LearnerTape {
 public:
  // Records `l` as the learner after run size() (the first record: before any run).
  void record(const core::Learner& l);
  std::size_t size() const { return entries_.size(); }
  // `base` (the arm's learner, for its settings and primitives) with every dataset, bandwidth
  // and the selection bandwidth as recorded at k < size(), re-derived without re-tuning.
  core::Learner rebuild(const core::Learner& base, std::size_t k) const;
  // The points of dataset j as recorded at k.
  core::Dataset dataset(std::size_t k, int j) const;

 private:
  struct Entry {
    std::vector<std::size_t> shared;             // per dataset: points shared with live_
    std::vector<std::vector<core::DataPoint>> tail;  // per dataset: its own points after those
    std::vector<core::BandwidthState> bandwidths;
    core::BandwidthState selection;
  };
  std::vector<core::Dataset> live_;  // the datasets as last recorded
  std::vector<Entry> entries_;
};

}  // namespace scaffold::sim
