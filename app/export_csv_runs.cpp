#include "app/export_csv_runs.h"

#include <sstream>

#include "app/export_feedback.h"
#include "core/csv.h"

namespace scaffold::app {

std::vector<std::string> csvRunsHeader() {
  return {"run_id", "kind", "course", "policy", "step", "t", "x", "y", "theta", "z0", "z1", "z2", "z3", "z4", "z5",
          "v", "omega", "action_mode", "feedback_operator", "credit", "corrected_v", "corrected_omega", "stretch_run",
          "stretch_step"};
}

std::string csvRuns(const core::Session& s) {
  std::ostringstream os;
  os.precision(17);
  const auto h = csvRunsHeader();
  for (std::size_t i = 0; i < h.size(); ++i) os << (i ? "," : "") << h[i];
  os << "\n";
  const core::Learner learner(s.primitives, s.config);  // operator amounts and limits only
  for (const core::RunRecord& r : s.history) {
    if (!r.full_trace) continue;
    const std::vector<StepFeedback> fb = stepFeedback(learner, r);
    const std::string run = std::to_string(r.id) + "," + core::csvField(core::runKindName(r.kind)) + "," +
                            core::csvField(r.course.name()) + "," + core::csvField(r.policy) + ",";
    for (std::size_t i = 0; i < r.trace.size(); ++i) {
      const core::TraceStep& st = r.trace[i];
      os << run << i << "," << st.t << "," << st.x << "," << st.y << "," << st.theta;
      for (int k = 0; k < core::kObsDim; ++k) os << "," << st.z[k];
      os << "," << st.a[0] << "," << st.a[1] << "," << static_cast<int>(st.mode) << "," << fb[i].op << ","
         << (fb[i].credit ? 1 : 0) << "," << fb[i].corrected[0] << "," << fb[i].corrected[1] << "," << r.stretch_run
         << "," << r.stretch_step << "\n";
    }
  }
  return os.str();
}

}  // namespace scaffold::app
