// A practice run driven live, with a person watching who may take over: the robot's
// controller (the learned policy) decides each step until the person takes control; then the
// person's teleop target decides, steered by the arrow keys with the demonstration's static
// steps, starting from the robot's last command (so the robot does not jump or stop when the
// hands take over), until the person hands back. The person's steps are marked
// ActionMode::Intervention; the robot's keep the policy's own decision (ActionMode::Robot,
// its selected dataset and support). The window's live practice mode (ui/teleop_loop) steps
// an Episode with it at 30 Hz; headless tests step it the same way.
#pragma once
#include <memory>
#include <vector>

#include "core/trace.h"
#include "sim/episode.h"
#include "sim/teleop.h"

namespace scaffold::sim {

class LivePractice : public Controller {
 public:
  explicit LivePractice(std::unique_ptr<Controller> robot, TeleopConfig cfg = {});
  void begin() override;
  Decision decide(const core::Obs& z, int step, const Pose& pose) override;

  // The person takes control: the teleop target is set to the last command (zero before the
  // first step). No effect while the person already drives.
  void takeOver();
  // Control goes back to the robot from the next step. No effect while the robot drives.
  void handBack();
  // A teleoperation key: true if it changed the target (only while the person drives).
  bool press(Key k);

  bool personDriving() const { return person_; }
  const Teleop& teleop() const { return teleop_; }
  // The action of the last step decided (m/s, rad/s), by whoever decided it.
  const core::Act& lastCommand() const { return last_; }
  int takeovers() const { return takeovers_; }
  int interventionSteps() const { return steps_; }
  int keysPressed() const { return keys_; }

 private:
  std::unique_ptr<Controller> robot_;
  Teleop teleop_;
  core::Act last_ = core::Act::Zero();
  bool person_ = false;
  int takeovers_ = 0, steps_ = 0, keys_ = 0;
};

// A step a person drove after taking over that becomes data: every one but those that command
// the robot to stand (0 m/s, 0 rad/s). Taken over before it moved, the robot stands until the
// first key, and those steps would teach it to stand at the start of the course.
bool isTakeoverData(const core::TraceStep& s);

// The take-overs of a recorded run: how many stretches of consecutive Intervention steps, how
// many steps they hold, and how many of those are data (isTakeoverData).
struct TakeoverCount {
  int takeovers = 0;
  int steps = 0;
  int data = 0;
};
TakeoverCount countTakeovers(const std::vector<core::TraceStep>& trace);

}  // namespace scaffold::sim
