#include "sim/intervention.h"

#include <cmath>

#include "sim/teaching.h"

namespace scaffold::sim {

Supervisor::Supervisor(const Track& track, Controller& robot, Demonstrator& hands, InterventionConfig cfg)
    : track_(track), robot_(robot), hands_(hands), cfg_(cfg) {}

void Supervisor::begin() {
  robot_.begin();
  seen_.clear();
  have_proj_ = teacher_ = false;
  takeovers_ = keys_ = steps_ = since_take_ = 0;
  first_step_ = -1;
  slow_ = 0;
  last_ = core::Act::Zero();
}

bool Supervisor::trouble(const core::Act& commanded, double lat_now, double lat_ahead) const {
  const double free = track_.freeHalfWidth();
  if (std::abs(lat_ahead) > cfg_.take_fraction * free && std::abs(lat_ahead) > std::abs(lat_now)) return true;
  return commanded[0] < cfg_.stall_speed && slow_ >= cfg_.stall_time - 1e-9;
}

Decision Supervisor::decide(const core::Obs& z, int step, const Pose& pose) {
  // The teacher sees the robot reaction_frames late, with the command it had then.
  seen_.push_back({pose, last_});
  if (static_cast<int>(seen_.size()) > cfg_.reaction_frames + 1) seen_.pop_front();
  const auto& [p, cmd] = seen_.front();
  proj_ = track_.project(p.x, p.y, have_proj_ ? &proj_ : nullptr);
  have_proj_ = true;
  const int n = static_cast<int>(std::lround(cfg_.horizon / cfg_.dt));
  const Vec2 ahead = drivenPath(p, std::vector<core::Act>(static_cast<std::size_t>(n), cmd), cfg_.dt).back();
  const double lat_ahead = track_.project(ahead.x, ahead.y, &proj_).lateral;
  const double t_seen = (step - static_cast<int>(seen_.size()) + 1) * cfg_.dt;
  slow_ = t_seen >= 2.0 && cmd[0] < cfg_.stall_speed ? slow_ + cfg_.dt : 0.0;

  if (!teacher_ && trouble(cmd, proj_.lateral, lat_ahead)) {
    teacher_ = true, since_take_ = 0, slow_ = 0;
    if (takeovers_++ == 0) first_step_ = step;
    hands_.setStartTarget(last_);
    hands_.begin();
  } else if (teacher_ && since_take_ >= cfg_.min_frames) {
    const double calm = cfg_.release_fraction * track_.freeHalfWidth();
    if (std::abs(proj_.lateral) < calm && std::abs(lat_ahead) < calm) {
      teacher_ = false;
      keys_ += hands_.keysPressed();
    }
  }
  Decision d;
  if (teacher_) {
    d = hands_.decide(z, step, pose);
    d.mode = core::ActionMode::Intervention;
    ++since_take_, ++steps_;
  } else {
    d = robot_.decide(z, step, pose);
  }
  last_ = d.a;
  return d;
}

std::vector<std::pair<int, core::Act>> daggerLabels(const Track& track, const DemonstratorConfig& cfg,
                                                    const std::vector<core::TraceStep>& trace, int every) {
  std::vector<std::pair<int, core::Act>> out;
  Track::Projection proj;
  bool have = false;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const core::TraceStep& st = trace[i];
    proj = track.project(st.x, st.y, have ? &proj : nullptr);
    have = true;
    if (i % static_cast<std::size_t>(std::max(1, every)) != 0) continue;
    const core::Act want = wantedAction(track, cfg, {st.x, st.y, st.theta}, proj, cfg.cruise, 0.0, st.z[0]);
    out.emplace_back(static_cast<int>(i), cfg.teleop.limits.clamp(want));
  }
  return out;
}

}  // namespace scaffold::sim
