// The support map: the data support of the scaffolded policy for a robot driving
// exactly along the centreline at a constant speed, so a teacher sees where data is thin
// before practising. The robot is moved kinematically (no actuation noise) through the
// course at `speed`; at every 30 Hz step the camera observes the borders (its noise from a
// fixed seed, so the map is deterministic) and the features are formed as in an execution
// with the measured velocity (speed, speed * curvature). The policy then selects a dataset
// and reports the support of its prediction, exactly as it would while driving.
#pragma once
#include <cstdint>
#include <vector>

#include "core/learner.h"
#include "sim/episode.h"

namespace scaffold::sim {

struct SupportMapConfig {
  double speed = 1.0;       // m/s along the centreline
  std::uint64_t seed = 1;   // camera noise stream
  FeatureConfig features;
  double dt = 1.0 / 30.0;   // s, as the world's step
};

struct SupportSample {
  double s = 0;             // arc length, m
  Pose pose;                // on the centreline
  int selected = -1;        // dataset the scaffolded policy selects
  double nn_distance = 0;   // in that dataset's support metric
  int support_level = 0;    // index into the display kappas; == kappas.size() when weak
  bool strong = false;
};

// One sample per step over the course; empty when no dataset has data.
std::vector<SupportSample> supportMap(const Track& track, const Camera& camera, const core::Learner& learner,
                                      const Course& course, const SupportMapConfig& cfg = {});

}  // namespace scaffold::sim
