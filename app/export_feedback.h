// What the export formats (robomimic HDF5, csv-runs) say about each step of a run beside its
// trace: the feedback item that covers it and the action after that item's correction.
#pragma once
#include <vector>

#include "core/history.h"
#include "core/learner.h"

namespace scaffold::app {

struct StepFeedback {
  int op = -1;         // advice-operator id 0..8 of the covering item; -1 none, or credit
  bool credit = false;  // the covering item is credit
  core::Act corrected = core::Act::Zero();  // the action after the correction; executed (a) elsewhere
};

// One entry per step of `run` (which must hold its full trace). An item covers the steps
// [first, last] that the robot drove (mode Robot): teleoperated and taken-over steps receive
// no feedback. Where items overlap, the one given last (later in run.feedback) wins, as it is
// the teacher's latest word on those steps; the learner's datasets hold the points of both.
// Corrections come from core::Learner::correctedActions (only the learner's operator amounts
// and limits are used: no policy needs deriving). Throws std::invalid_argument for an item
// outside the trace.
std::vector<StepFeedback> stepFeedback(const core::Learner& learner, const core::RunRecord& run);

}  // namespace scaffold::app
