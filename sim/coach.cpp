#include "sim/coach.h"

#include <cmath>

namespace scaffold::sim {

core::FeedbackItem coachKey(int step, bool speed, bool more) {
  return speed ? core::FeedbackItem{step, step, false, 1, core::parameterIndex(1, more ? "inc" : "dec")}
               : core::FeedbackItem{step, step, false, 0, core::parameterIndex(0, more ? "ccw" : "cw")};
}

int coachReactionSteps(double steps_per_second) {
  return static_cast<int>(std::lround(CoachConfig{}.reaction_frames / 30.0 * steps_per_second));
}

std::vector<core::FeedbackItem> coachKeys(const Track& track, const DemonstratorConfig& wish,
                                          const core::OperatorAmounts& amounts,
                                          const std::vector<core::TraceStep>& trace, const CoachConfig& cfg,
                                          const std::function<double(double)>& speed_at) {
  std::vector<core::FeedbackItem> keys;
  const int n = static_cast<int>(trace.size()), delay = std::max(0, cfg.reaction_frames);
  std::vector<Track::Projection> proj(trace.size());
  for (int i = 0; i < n; ++i) {
    const core::TraceStep& st = trace[static_cast<std::size_t>(i)];
    proj[static_cast<std::size_t>(i)] = track.project(st.x, st.y, i ? &proj[static_cast<std::size_t>(i - 1)] : nullptr);
  }
  int next_key = delay;  // the first frame a key may be pressed on
  for (int frame = delay; frame < n; ++frame) {
    if (frame < next_key) continue;
    const int k = frame - delay;  // the step the teacher sees
    const core::TraceStep& st = trace[static_cast<std::size_t>(k)];
    const Track::Projection& pk = proj[static_cast<std::size_t>(k)];
    core::Act want = wantedAction(track, wish, {st.x, st.y, st.theta}, pk, wish.cruise, 0.0, st.z[0]);
    if (speed_at) want[0] = speed_at(pk.s);
    want = wish.teleop.limits.clamp(want);
    // How far off, in correction amounts: the keys' own unit.
    const double off_v = (want[0] - st.a[0]) / amounts.static_tr, off_w = (want[1] - st.a[1]) / amounts.static_rot;
    const bool speed = std::abs(off_v) >= std::abs(off_w);
    const double off = speed ? off_v : off_w;
    if (std::abs(off) < cfg.threshold) continue;
    keys.push_back(coachKey(k, speed, off > 0));
    next_key = frame + std::max(1, cfg.key_interval);
  }
  return keys;
}

}  // namespace scaffold::sim
