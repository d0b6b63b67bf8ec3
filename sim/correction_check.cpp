#include "sim/correction_check.h"

#include <algorithm>

namespace scaffold::sim {

CorrectionCheck::CorrectionCheck(const TeacherConfig& cfg, double course_length) : cfg_(cfg), length_(course_length) {}

bool CorrectionCheck::ran(core::Outcome outcome, double reached) {
  bool back = false;
  // Failing: the robot left the track, stopped or ran out of time (a run a person ended is not
  // the policy's failure).
  const bool failed =
      outcome == core::Outcome::OffTrack || outcome == core::Outcome::Stopped || outcome == core::Outcome::Timeout;
  if (pending_ && failed && reached < pending_->line)
    for (const AnsweredSpan& s : pending_->spans)
      back = back || (reached >= s.from - cfg_.take_back_before && reached <= s.to + cfg_.take_back_after);
  pending_.reset();
  // The runs before this one, should this one be answered.
  const auto n = static_cast<std::size_t>(std::max(0, cfg_.take_back_runs));
  line_.reset();
  if (cfg_.take_back && n > 0 && reached_.size() >= n)
    line_ = *std::min_element(reached_.end() - static_cast<std::ptrdiff_t>(n), reached_.end()) - cfg_.take_back_margin * length_;
  reached_.push_back(reached);
  return back;
}

void CorrectionCheck::answered(std::vector<AnsweredSpan> spans) {
  if (line_ && !spans.empty()) pending_ = Pending{*line_, std::move(spans)};
  line_.reset();
}

}  // namespace scaffold::sim
