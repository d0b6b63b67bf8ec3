#include "sim/live_practice.h"

namespace scaffold::sim {

LivePractice::LivePractice(std::unique_ptr<Controller> robot, TeleopConfig cfg) : robot_(std::move(robot)), teleop_(cfg) {}

void LivePractice::begin() {
  robot_->begin();
  teleop_.reset();
  last_ = core::Act::Zero();
  person_ = false;
  takeovers_ = steps_ = keys_ = 0;
}

Decision LivePractice::decide(const core::Obs& z, int step, const Pose& pose) {
  Decision d;
  if (person_) {
    // A teleoperated step: no dataset predicted it (selected -1), as in a demonstration.
    d.a = teleop_.target();
    d.mode = core::ActionMode::Intervention;
    ++steps_;
  } else {
    d = robot_->decide(z, step, pose);
    d.mode = core::ActionMode::Robot;
  }
  last_ = d.a;
  return d;
}

void LivePractice::takeOver() {
  if (person_) return;
  person_ = true;
  ++takeovers_;
  teleop_.reset(last_);
}

void LivePractice::handBack() { person_ = false; }

bool LivePractice::press(Key k) {
  if (!person_) return false;
  teleop_.press(k);
  ++keys_;
  return true;
}

bool isTakeoverData(const core::TraceStep& s) {
  return s.mode == core::ActionMode::Intervention && s.a != core::Act::Zero();
}

TakeoverCount countTakeovers(const std::vector<core::TraceStep>& trace) {
  TakeoverCount n;
  bool in = false;
  for (const core::TraceStep& s : trace) {
    const bool driven = s.mode == core::ActionMode::Intervention;
    if (driven && !in) ++n.takeovers;
    n.steps += driven;
    n.data += isTakeoverData(s);
    in = driven;
  }
  return n;
}

}  // namespace scaffold::sim
