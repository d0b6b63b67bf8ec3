#include "sim/episode.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace scaffold::sim {

bool finishedBeforeLeaving(double s_before, double s_after, double s_end, double crossing_fraction) {
  if (!(s_before < s_end && s_after >= s_end)) return false;
  // Progress along the centreline is close to linear over one 30 Hz step.
  return (s_end - s_before) / (s_after - s_before) <= crossing_fraction;
}

Course courseFor(const Track& t, const core::CourseId& id) {
  if (id.isFull()) return {t.startS(), t.finishS(), id};
  const Region* r = t.region(id.region());
  if (!r) throw std::invalid_argument("track \"" + t.name() + "\" has no region \"" + id.region() + "\"");
  return {r->from, r->to, id};
}

Episode::Episode(const Track& track, const Camera& camera, Course course, std::uint64_t seed, const EpisodeConfig& cfg,
                 const std::optional<StartState>& start)
    : track_(track),
      camera_(camera),
      course_(course),
      cfg_(cfg),
      world_(track, cfg.world),
      start_rng_(streamSeed(seed, 1)),
      act_rng_(streamSeed(seed, 2)),
      cam_rng_(streamSeed(seed, 3)),
      features_(track.width(), cfg.features) {
  const Pose on = track.poseAt(course.s_start);
  const double lat = start_rng_.uniform(-1, 1) * cfg.start_lateral * track.freeHalfWidth();
  const double dh = start_rng_.uniform(-1, 1) * cfg.start_heading_deg * std::numbers::pi / 180.0;
  pose_ = {on.x - lat * std::sin(on.theta), on.y + lat * std::cos(on.theta), on.theta + dh};
  if (start) pose_ = start->pose;
  // From the start line the robot starts at rest: the first observation has zero measured velocity.
  world_.reset(pose_, start ? start->velocity : core::Act::Zero());
  if (start) {
    // Projected near the course's start (a course passing near itself must not start elsewhere).
    Track::Projection hint;
    hint.s = course.s_start;
    hint.index = track.project(on.x, on.y).index;
    proj_ = track.project(pose_.x, pose_.y, &hint);
  } else {
    proj_ = track.project(pose_.x, pose_.y);
  }
  observe();
}

void Episode::observe() {
  camera_.capture(pose_, cam_rng_, frame_);
  z_ = features_.update(frame_, pose_, world_.measuredVelocity());
}

void Episode::step(const Decision& d) {
  if (done()) return;
  core::TraceStep st;
  st.z = z_;
  st.a = cfg_.world.limits.clamp(d.a);
  st.x = pose_.x, st.y = pose_.y, st.theta = pose_.theta;
  st.t = time();
  st.selected = d.selected;
  st.nn_distance = d.nn_distance;
  st.strong = d.strong;
  st.support_level = d.support_level;
  st.progress = best_progress_;
  st.mode = d.mode;
  trace_.push_back(st);

  const bool on_track = world_.step(st.a, act_rng_);
  const double s_before = proj_.s;
  pose_ = world_.pose();
  proj_ = track_.project(pose_.x, pose_.y, &proj_);
  best_progress_ = std::max(best_progress_, std::min(proj_.s, course_.s_end) - course_.s_start);
  const double t = time();
  slow_time_ = st.a[0] < cfg_.stop_speed ? slow_time_ + cfg_.world.dt : 0.0;
  if (!on_track)
    outcome_ = finishedBeforeLeaving(s_before, proj_.s, course_.s_end, world_.crossingFraction()) ? core::Outcome::Success
                                                                                                 : core::Outcome::OffTrack;
  else if (proj_.s >= course_.s_end) outcome_ = core::Outcome::Success;
  else if (t >= cfg_.start_grace && slow_time_ >= cfg_.stop_time - 1e-9) outcome_ = core::Outcome::Stopped;
  else if (t >= cfg_.max_time - 1e-9) outcome_ = core::Outcome::Timeout;
  if (!done()) observe();
}

void Episode::abort() {
  if (!done()) outcome_ = core::Outcome::Aborted;
}

void Episode::runToEnd(Controller& c) {
  c.begin();
  while (!done()) step(c.decide(z_, stepIndex(), pose_));
}

Metrics Episode::metrics() const {
  Metrics m;
  m.steps = static_cast<int>(trace_.size());
  m.time = time();
  m.complete = outcome_ == core::Outcome::Success;
  m.completion = m.complete ? 100.0 : std::clamp(100.0 * best_progress_ / course_.length(), 0.0, 100.0);
  double sum = 0;
  for (const auto& s : trace_) {
    sum += s.a[0];
    m.speed_max = std::max(m.speed_max, s.a[0]);
    m.rot_max = std::max(m.rot_max, std::abs(s.a[1]));
  }
  if (!trace_.empty()) m.speed_mean = sum / static_cast<double>(trace_.size());
  return m;
}

EpisodeResult runEpisode(const Track& track, const Camera& camera, const Course& course, Controller& c,
                         std::uint64_t seed, const EpisodeConfig& cfg, const std::optional<StartState>& start) {
  Episode e(track, camera, course, seed, cfg, start);
  e.runToEnd(c);
  return {e.outcome(), e.trace(), e.metrics()};
}

}  // namespace scaffold::sim
