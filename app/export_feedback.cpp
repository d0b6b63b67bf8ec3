#include "app/export_feedback.h"

namespace scaffold::app {

std::vector<StepFeedback> stepFeedback(const core::Learner& learner, const core::RunRecord& run) {
  std::vector<StepFeedback> out(run.trace.size());
  for (std::size_t i = 0; i < run.trace.size(); ++i) out[i].corrected = run.trace[i].a;
  for (const core::FeedbackRecord& f : run.feedback) {  // in the order given: a later item overwrites
    const std::vector<core::Act> corrected = learner.correctedActions(run.trace, f.item);
    for (int i = f.item.first; i <= f.item.last; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (run.trace[k].mode != core::ActionMode::Robot) continue;
      out[k].op = f.item.credit ? -1 : f.item.op;
      out[k].credit = f.item.credit;
      out[k].corrected = corrected[static_cast<std::size_t>(i - f.item.first)];
    }
  }
  return out;
}

}  // namespace scaffold::app
