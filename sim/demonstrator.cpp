#include "sim/demonstrator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scaffold::sim {

namespace {
double wrap(double a) {
  while (a > std::numbers::pi) a -= 2 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2 * std::numbers::pi;
  return a;
}
}  // namespace

core::Act wantedAction(const Track& track, const DemonstratorConfig& cfg, const Pose& p, const Track::Projection& proj,
                       double cruise, double line, double v_now) {
  // Aim point ahead on the teacher's line.
  const Pose aim = track.poseAt(proj.s + cfg.lookahead);
  const double ax = aim.x - line * std::sin(aim.theta), ay = aim.y + line * std::cos(aim.theta);
  const double bearing = wrap(std::atan2(ay - p.y, ax - p.x) - p.theta);
  // Speed: cautious where the track ahead curves.
  double kmax = 0;
  const double horizon = std::max(1.5, 1.5 * v_now);
  const auto& sm = track.samples();
  auto it = std::lower_bound(sm.begin(), sm.end(), proj.s, [](const TrackSample& a, double x) { return a.s < x; });
  for (; it != sm.end() && it->s <= proj.s + horizon; ++it) kmax = std::max(kmax, std::abs(it->curvature));
  double v_want = cruise;
  if (kmax > 1e-6) v_want = std::min(v_want, std::sqrt(cfg.lateral_accel / kmax));
  return core::Act(v_want, cfg.steer_gain * bearing);
}

Demonstrator::Demonstrator(const Track& track, const Course& course, std::uint64_t seed, DemonstratorConfig cfg)
    : track_(track), course_(course), cfg_(cfg), teleop_(cfg.teleop) {
  Rng rng(streamSeed(seed, 77));
  cruise_ = cfg.cruise * (1.0 + rng.uniform(-1, 1) * cfg.cruise_spread);
  line_ = rng.uniform(-1, 1) * cfg.line_spread;
}

void Demonstrator::begin() {
  teleop_.reset(start_target_);
  seen_.clear();
  have_proj_ = false;
  keys_ = 0;
}

Decision Demonstrator::decide(const core::Obs&, int step, const Pose& pose) {
  seen_.push_back(pose);
  if (static_cast<int>(seen_.size()) > cfg_.reaction_frames + 1) seen_.pop_front();
  if (step % cfg_.key_interval == 0) {
    // What the teacher sees now is where the robot was reaction_frames ago.
    const Pose& p = seen_.front();
    proj_ = track_.project(p.x, p.y, have_proj_ ? &proj_ : nullptr);
    have_proj_ = true;
    const core::Act want = wantedAction(track_, cfg_, p, proj_, cruise_, line_, teleop_.target()[0]);
    const double v_want = want[0], w_want = want[1];
    // One key: whichever target is further off, in key steps, beyond half a step.
    const double ev = (v_want - teleop_.target()[0]) / cfg_.teleop.dv;
    const double ew = (w_want - teleop_.target()[1]) / cfg_.teleop.domega;
    if (std::max(std::abs(ev), std::abs(ew)) > 0.5) {
      if (std::abs(ew) >= std::abs(ev)) teleop_.press(ew > 0 ? Key::Left : Key::Right);
      else teleop_.press(ev > 0 ? Key::Up : Key::Down);
      ++keys_;
    }
  }
  Decision d;
  d.a = teleop_.target();
  d.mode = core::ActionMode::Teleop;
  return d;
}

}  // namespace scaffold::sim
