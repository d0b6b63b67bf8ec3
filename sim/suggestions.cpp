#include "sim/suggestions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/operators.h"
#include "sim/correction_check.h"

namespace scaffold::sim {

namespace {
// Below this mean curvature (1/m) a stretch reads as straight: the teacher's own threshold.
constexpr double kStraight = 0.05;

std::string bend(double k) { return std::abs(k) < kStraight ? "a straight" : k > 0 ? "a left turn" : "a right turn"; }

std::string format(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// A speed-changing operator: 1, 3, 5 or 6 with "inc" (raising) or "dec" (lowering).
bool changesSpeed(const core::FeedbackItem& it, const char* param) {
  if (it.credit || (it.op != 1 && it.op != 3 && it.op != 5 && it.op != 6)) return false;
  return core::operatorTable()[static_cast<std::size_t>(it.op)].params[static_cast<std::size_t>(it.param)] == param;
}
}  // namespace

std::string reasonFor(const Teacher& teacher, const Track& track, const View& view, const core::FeedbackItem& it) {
  const int n = static_cast<int>(view.steps.size());
  const int a = std::clamp(it.first, 0, std::max(0, n - 1)), b = std::clamp(it.last, a, std::max(0, n - 1));
  if (n == 0) return "nothing to read on an empty run";
  // Read the stretch against the track as the teacher does: arc length, lateral offset (+ left
  // of the centreline), curvature, commanded speed, support colour.
  Track::Projection pr = track.project(view.steps[0].x, view.steps[0].y);
  double k = 0, vm = 0, vg = 0, maxlat = 0, lat_end = 0;
  int weak = 0;
  for (int i = 0; i <= b; ++i) {
    const ViewStep& st = view.steps[static_cast<std::size_t>(i)];
    pr = track.project(st.x, st.y, i ? &pr : nullptr);
    if (i < a) continue;
    k += track.samples()[pr.index].curvature;
    vm += st.v;
    vg += teacher.goodSpeed(pr.s);
    if (std::abs(pr.lateral) > std::abs(maxlat)) maxlat = pr.lateral;
    lat_end = pr.lateral;
    weak += st.support_level >= teacher.config().weak_level;
  }
  const int len = b - a + 1;
  k /= len, vm /= len, vg /= len;
  const bool turn = std::abs(k) >= kStraight;
  // Outside of a turn: the side away from its centre (a left turn's centre is on the left).
  auto side = [&](double lat) {
    if (!turn) return std::string(lat > 0 ? "left" : "right");
    return std::string((k > 0) == (lat > 0) ? "inside" : "outside");
  };
  const bool at_end = b == n - 1;
  if (at_end && view.outcome == core::Outcome::OffTrack) {
    return turn ? "left the track on the " + side(lat_end) + " of " + bend(k)
                : "left the track on the " + side(lat_end) + " side of a straight";
  }
  if (at_end && view.outcome == core::Outcome::Stopped) return "the robot stopped here";
  if (at_end && view.outcome == core::Outcome::Timeout) return "the run ran out of time here";
  if (it.credit)
    return format("no fault here, but %.0f of %.0f steps show thin data (orange or red): credit adds them as driven",
                  weak, len);
  if (changesSpeed(it, "inc"))
    return format("slower than a good speed here: %.1f m/s where %.1f m/s would do", vm, vg) + " on " + bend(k);
  if (changesSpeed(it, "dec"))
    return format("faster than a good speed here: %.1f m/s where %.1f m/s would do", vm, vg) + " on " + bend(k);
  const double gap = std::max(0.0, track.freeHalfWidth() - std::abs(maxlat));
  return (turn ? "came close to the " + side(maxlat) + " border of " + bend(k)
               : "drifted toward the " + side(maxlat) + " border of a straight") +
         format(" (the robot's edge %.2f m from it)", gap);  // the path's dots are its centre
}

const core::RunRecord* feedbackToTakeBack(const Teacher& teacher, const Course& course, const core::History& h,
                                          const core::RunRecord& latest) {
  CorrectionCheck check(teacher.config(), course.length());
  const core::RunRecord* answered = nullptr;  // the run before, if it was answered
  for (const core::RunRecord& r : h.runs) {
    if (r.kind != core::RunKind::Practice || !(r.course == latest.course)) continue;
    const bool back = check.ran(r.outcome, r.trace.empty() ? 0.0 : r.trace.back().progress);
    if (&r == &latest) return back ? answered : nullptr;
    std::vector<AnsweredSpan> spans;
    for (const core::FeedbackRecord& f : r.feedback)
      spans.push_back({r.trace[static_cast<std::size_t>(f.item.first)].progress,
                       r.trace[static_cast<std::size_t>(f.item.last)].progress});
    answered = spans.empty() ? nullptr : &r;
    check.answered(std::move(spans));
  }
  return nullptr;
}

std::vector<core::FeedbackItem> joinAdjacent(std::vector<core::FeedbackItem> items) {
  auto same = [](const core::FeedbackItem& x, const core::FeedbackItem& y) {
    return x.credit == y.credit && (x.credit || (x.op == y.op && x.param == y.param));
  };
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t i = 0; i < items.size() && !joined; ++i)
      for (std::size_t j = i + 1; j < items.size() && !joined; ++j) {
        core::FeedbackItem& x = items[i];
        const core::FeedbackItem& y = items[j];
        if (!same(x, y) || (x.last + 1 != y.first && y.last + 1 != x.first)) continue;
        x.first = std::min(x.first, y.first), x.last = std::max(x.last, y.last);
        items.erase(items.begin() + static_cast<std::ptrdiff_t>(j));
        joined = true;
      }
  }
  return items;
}

std::vector<Suggestion> suggestFeedback(const Teacher& teacher, const Track& track, const View& view) {
  std::vector<Suggestion> out;
  for (const core::FeedbackItem& it : joinAdjacent(teacher.critique(view)))
    out.push_back({it, reasonFor(teacher, track, view, it)});
  return out;
}

}  // namespace scaffold::sim
