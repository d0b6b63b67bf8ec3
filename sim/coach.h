// COACH's corrective keys (Celemin & Ruiz-del-Solar 2015; D-COACH, Perez-Dattari et al. 2018):
// a teacher watching the robot drive presses "more" or "less" of one action dimension when it
// sees the robot do clearly other than it wants, and the learner adds the observation it saw
// with that action moved by a fixed amount in the key's direction. Here each key is a one-step
// advice-operator: operator 1 inc / dec (v +- the static amount, 0.2 m/s) or operator 0 ccw /
// cw (omega +- 0.25 rad/s), on the step the teacher reacted to (docs/methods.md).
#pragma once
#include <functional>
#include <vector>

#include "core/operators.h"
#include "core/trace.h"
#include "sim/demonstrator.h"
#include "sim/track.h"

namespace scaffold::sim {

struct CoachConfig {
  int key_interval = 3;     // frames between keys: 10 keys/s, the demonstrator's hands
  int reaction_frames = 6;  // frames from what the teacher sees to its key (0.2 s)
  // A key when the commanded action is off the wish by at least this many correction amounts
  // in one dimension: a person corrects what is clearly wrong, not every wobble.
  double threshold = 1.0;
  // The protocol's watching teacher wants the critic's good speed (true) or the
  // demonstrator's cruise, as DAgger's labeller does (false). docs/methods.md has both.
  bool critic_speed = true;
};

// The window's reaction delay, in steps, for a person pressing a key at `steps_per_second`
// (30 at real time, 15 at half speed): the same 0.2 s as the scripted teacher's.
int coachReactionSteps(double steps_per_second);

// One key on `step`: of the speed (operator 1 inc if `more`, else dec) or of the turn rate
// (operator 0 ccw if `more`, a turn further left; else cw). The window's arrow keys and the
// scripted teacher's keys both become feedback through this.
core::FeedbackItem coachKey(int step, bool speed, bool more);

// The keys a teacher gives while watching one practice run, as one-step feedback items in
// step order. The wish at a step is the action DAgger's labels give there (wantedAction with
// the demonstrator's mean cruise, on the centre line, at the measured speed; teleop limits),
// but for its speed when `speed_at` is given: speed_at(s), m/s, at the step's arc length s on
// the track (the protocol gives the critic's good speed, Teacher::goodSpeed: a person who
// advises while watching judges speed as FPS's teacher does, not as fast as they can drive).
// At step i the teacher sees step i - reaction_frames; it presses at most one key every
// key_interval frames, for the dimension that is more correction amounts off, when that is at
// least `threshold` amounts. The last reaction_frames steps get no key: the run was over.
std::vector<core::FeedbackItem> coachKeys(const Track& track, const DemonstratorConfig& wish,
                                          const core::OperatorAmounts& amounts,
                                          const std::vector<core::TraceStep>& trace, const CoachConfig& cfg = {},
                                          const std::function<double(double)>& speed_at = {});

}  // namespace scaffold::sim
