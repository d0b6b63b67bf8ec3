// Teaching by intervention: the scripted teacher watches a practice run as it happens and
// takes over when its own judgement says the robot is heading for trouble (HG-DAgger's human
// gate), drives with teleop keys until it judges the robot safe again, and hands back; and
// DAgger's labels, the action the teacher wants at each visited pose. docs/methods.md.
#pragma once
#include <deque>
#include <utility>
#include <vector>

#include "sim/demonstrator.h"

namespace scaffold::sim {

// The gate's rule. It uses only what has happened so far, seen with the teacher's reaction
// delay: the pose then, projected `horizon` seconds ahead at the speeds commanded then.
struct InterventionConfig {
  // s: the reaction delay plus the time the hands need to turn a command around (about 5
  // keys at 10 keys/s), so that a take-over comes while it can still help
  double horizon = 1.0;
  // Take over: the projected |lateral offset| above this fraction of the free half width, and
  // moving outward. The demonstrator's own driving never reaches it (docs/methods.md).
  double take_fraction = 0.7;
  double release_fraction = 0.3;  // hand back: the offset now and projected both within this
  int min_frames = 30;            // frames the teacher drives at least once it took over (1 s)
  int reaction_frames = 6;        // frames of delay (0.2 s), as when demonstrating
  double stall_speed = 0.15;      // m/s: a commanded speed below this...
  double stall_time = 0.5;        // s: ...this long after the first 2 s is a robot stopping
  double dt = 1.0 / 30;           // s per frame
};

// Drives a practice run: the robot's controller until the teacher takes over, then the
// teacher's hands (a Demonstrator, its teleop target starting from the robot's last
// command), whose steps are marked ActionMode::Intervention.
class Supervisor : public Controller {
 public:
  Supervisor(const Track& track, Controller& robot, Demonstrator& hands, InterventionConfig cfg = {});
  void begin() override;
  Decision decide(const core::Obs& z, int step, const Pose& pose) override;
  int takeovers() const { return takeovers_; }
  int keysPressed() const { return keys_ + (teacher_ ? hands_.keysPressed() : 0); }
  int interventionSteps() const { return steps_; }
  // The step at which the teacher first took over (-1: never): how far the robot got alone.
  int firstTakeoverStep() const { return first_step_; }

 private:
  bool trouble(const core::Act& commanded, double lateral_now, double lateral_ahead) const;
  const Track& track_;
  Controller& robot_;
  Demonstrator& hands_;
  InterventionConfig cfg_;
  std::deque<std::pair<Pose, core::Act>> seen_;  // pose and command of the last frames
  Track::Projection proj_;
  bool have_proj_ = false, teacher_ = false;
  int takeovers_ = 0, keys_ = 0, steps_ = 0, since_take_ = 0, first_step_ = -1;
  double slow_ = 0;
  core::Act last_ = core::Act::Zero();
};

// DAgger's labels for a practice run: at every `every`-th step, the action the demonstrator
// wants at that step's pose (wantedAction with its mean cruise, on the centre line, at the
// measured speed), within the teleop limits. No key steps and no reaction delay: the label is
// the wish, not what the hands would have managed.
std::vector<std::pair<int, core::Act>> daggerLabels(const Track& track, const DemonstratorConfig& cfg,
                                                    const std::vector<core::TraceStep>& trace, int every = 3);

}  // namespace scaffold::sim
