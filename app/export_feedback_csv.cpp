#include "app/export_feedback_csv.h"

#include <numeric>
#include <sstream>

#include "core/csv.h"
#include "core/operators.h"

namespace scaffold::app {

std::vector<std::string> feedbackCsvHeader() {
  return {"run_id", "course", "policy", "phase", "item", "first_step", "last_step", "t_first", "t_last", "credit",
          "operator", "operator_name", "parameter", "parameter_name", "points", "suggested", "given_at",
          "run_recorded_at"};
}

std::string feedbackCsv(const core::Session& s) {
  std::ostringstream os;
  os.precision(17);
  const auto h = feedbackCsvHeader();
  for (std::size_t i = 0; i < h.size(); ++i) os << (i ? "," : "") << h[i];
  os << "\n";
  const auto& ops = core::operatorTable();
  for (const core::RunRecord& r : s.history)
    for (std::size_t k = 0; k < r.feedback.size(); ++k) {
      const core::FeedbackRecord& f = r.feedback[k];
      const core::FeedbackItem& it = f.item;
      const bool op = !it.credit && it.op >= 0 && it.op < static_cast<int>(ops.size());
      const auto& info = ops[static_cast<std::size_t>(op ? it.op : 0)];
      const bool param = op && it.param >= 0 && it.param < static_cast<int>(info.params.size());
      // The loader keeps every segment within its run's steps; the times are the steps' starts.
      const double t0 = r.trace.at(static_cast<std::size_t>(it.first)).t, t1 = r.trace.at(static_cast<std::size_t>(it.last)).t;
      os << r.id << "," << core::csvField(r.course.name()) << "," << core::csvField(r.policy) << "," << r.phase << ","
         << k << "," << it.first << "," << it.last << "," << t0 << "," << t1 << "," << (it.credit ? 1 : 0) << ","
         << (op ? it.op : -1) << "," << (op ? core::csvField(info.name) : "") << "," << (param ? it.param : -1) << ","
         << (param ? info.params[static_cast<std::size_t>(it.param)] : "") << ","
         << std::accumulate(f.added.begin(), f.added.end(), std::size_t{0}) << "," << (f.suggested ? 1 : 0) << ","
         << f.given_at << "," << r.recorded_at << "\n";
    }
  return os.str();
}

}  // namespace scaffold::app
