// The scripted teacher's second opinion on a run a person is teaching: the teacher's own
// critique of the run's view (Teacher::critique) with, for each item, the reason a person can
// check on the screen — how the run ended on that stretch, which border it came close to in
// what kind of bend, how fast it went against the teacher's idea of a good speed, how much of
// it showed thin data. The reasons describe the stretch as the view shows it (path over the
// track, speeds, support colours); choosing the items stays the teacher's (sim/teacher).
#pragma once
#include <string>
#include <vector>

#include "core/history.h"
#include "sim/teacher.h"

namespace scaffold::sim {

struct Suggestion {
  core::FeedbackItem item;
  std::string reason;  // e.g. "left the track on the outside of a right turn"
};

// `teacher` judges `view` on `track` (the teacher's own track). The teacher's 1-s windows that
// touch with the same advice are one suggestion (joinAdjacent): a person drags once along the
// stretch, and two items side by side read as a duplicate. They add the same points as the
// teacher's items do in the protocol, which gives them as chosen (docs/teacher.md).
std::vector<Suggestion> suggestFeedback(const Teacher& teacher, const Track& track, const View& view);

// Items side by side (one's last step + 1 is the other's first) with the same advice, or both
// credit, joined into one segment in the place of the first-listed of them (the teacher lists
// the most important first), until none touch.
std::vector<core::FeedbackItem> joinAdjacent(std::vector<core::FeedbackItem> items);

// The practice run whose feedback the teacher would take back on seeing `latest`, a practice run
// on `course` (CorrectionCheck): the history's practice runs on that course up to `latest`, in
// order, each answered by the feedback recorded on it. Null when it would keep every answer.
const core::RunRecord* feedbackToTakeBack(const Teacher& teacher, const Course& course, const core::History& h,
                                          const core::RunRecord& latest);

// The reason for one item on `view`, as suggestFeedback gives it.
std::string reasonFor(const Teacher& teacher, const Track& track, const View& view, const core::FeedbackItem& item);

}  // namespace scaffold::sim
