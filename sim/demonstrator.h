// The scripted teacher's hands: it teleoperates with key presses on the same Teleop
// controller the GUI uses, from what a person sees in the world view (the track and the
// robot), like a careful human (docs/teacher.md):
//  - it aims at a point on the track `lookahead` metres ahead, shifted sideways by a
//    per-demonstration line offset (people do not drive the exact centre line);
//  - it wants a cautious speed: `cruise` on straights, less where the track ahead curves
//    (lateral acceleration at most `lateral_accel`); cruise varies between demonstrations;
//  - it sees the robot with a reaction delay, and presses at most one key every
//    `key_interval` frames, choosing the speed or turn key that is further off target.
#pragma once
#include <deque>

#include "sim/episode.h"
#include "sim/teleop.h"

namespace scaffold::sim {

struct DemonstratorConfig {
  double cruise = 1.0;            // m/s on straights (mean over demonstrations)
  double cruise_spread = 0.2;     // fraction: each demonstration's cruise in +/- this
  double lateral_accel = 0.8;     // m/s^2 the teacher is comfortable with in turns
  double lookahead = 1.2;         // m
  double line_spread = 0.12;      // m: each demonstration's line offset in +/- this
  double steer_gain = 2.5;        // 1/s: omega wanted per radian of bearing error
  int key_interval = 3;           // frames between key presses (10 keys/s)
  int reaction_frames = 6;        // frames of delay (0.2 s)
  TeleopConfig teleop;
};

// What the teacher wants the robot to do at `pose` (world frame): v toward its cruise, slower
// where the track within max(1.5 m, 1.5 s at `v_now`) ahead curves (lateral acceleration at
// most lateral_accel), and omega steering at the point `lookahead` ahead on its line (`line`
// metres left of the centre). `proj` is the pose's projection on the track. m/s, rad/s.
core::Act wantedAction(const Track& track, const DemonstratorConfig& cfg, const Pose& pose,
                       const Track::Projection& proj, double cruise, double line, double v_now);

class Demonstrator : public Controller {
 public:
  // seed: varies cruise and line between demonstrations.
  Demonstrator(const Track& track, const Course& course, std::uint64_t seed, DemonstratorConfig cfg = {});
  void begin() override;
  // The teleop target at the start: zero from the start line, the robot's velocity when a
  // demonstration takes over a moving robot.
  void setStartTarget(const core::Act& target) { start_target_ = target; }
  Decision decide(const core::Obs& z, int step, const Pose& pose) override;
  const Teleop& teleop() const { return teleop_; }
  int keysPressed() const { return keys_; }
  double cruise() const { return cruise_; }

 private:
  const Track& track_;
  Course course_;
  DemonstratorConfig cfg_;
  Teleop teleop_;
  double cruise_, line_;
  std::deque<Pose> seen_;
  Track::Projection proj_;
  bool have_proj_ = false;
  int keys_ = 0;
  core::Act start_target_ = core::Act::Zero();
};

}  // namespace scaffold::sim
