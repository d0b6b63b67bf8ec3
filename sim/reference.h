// The reference controller: a hand-written pursuit controller that reads only the observation
// z = (v, omega, a, b, c, d), as a learned policy does. It shows what the features permit (the
// ceiling row of the reproduction report) and is the perfect teacher of the learner's
// behaviour-cloning tests. It is not the scripted teacher: it gives no feedback and uses no
// keys, and it never sees the pose.
//
// Robot frame: x forward, y left, metres. The observation's cubic y = a x^3 + b x^2 + c x + d
// is the right track edge; the centre line is that edge shifted left by half the track width.
//  - omega: pure pursuit of the centre-line point `lookahead` metres from the robot:
//    omega = v * 2 y_L / L^2 for the point (x_L, y_L), L = lookahead.
//  - v: the sharpest curvature of the edge cubic over x in [0, `preview`] limits the speed to
//    sqrt(lateral_accel / kappa), capped at `top_speed`.
#pragma once
#include "sim/episode.h"

namespace scaffold::sim {

struct ReferenceConfig {
  double lookahead = 0.8;      // m, pure-pursuit distance
  double preview = 1.5;        // m ahead over which the edge's curvature limits the speed
  double lateral_accel = 3.0;  // m/s^2 accepted in turns
  double top_speed = 3.0;      // m/s
  double min_speed = 0.3;      // m/s: never slower (a standing robot counts as stopped)
};

class ReferenceController : public Controller {
 public:
  // track_width: metres between the two visible borders (the centre line is width/2 left of
  // the right edge).
  ReferenceController(double track_width, ReferenceConfig cfg = {});
  Decision decide(const core::Obs& z, int step, const Pose& pose) override;
  // The action for observation z (the same as decide).
  core::Act act(const core::Obs& z) const;
  const ReferenceConfig& config() const { return cfg_; }

 private:
  double width_;
  ReferenceConfig cfg_;
};

}  // namespace scaffold::sim
