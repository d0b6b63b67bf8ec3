#include "sim/support_map.h"

#include <cmath>
#include <stdexcept>

namespace scaffold::sim {

std::vector<SupportSample> supportMap(const Track& track, const Camera& camera, const core::Learner& learner,
                                      const Course& course, const SupportMapConfig& cfg) {
  if (!(cfg.speed > 0) || !std::isfinite(cfg.speed)) throw std::invalid_argument("support map speed must be > 0 m/s");
  std::vector<SupportSample> out;
  if (!learner.hasData(core::PolicyId::scaffold())) return out;
  Rng rng(streamSeed(cfg.seed, 3));
  FeatureExtractor fx(track.width(), cfg.features);
  const double ds = cfg.speed * cfg.dt;
  const auto n = static_cast<std::size_t>(std::floor(course.length() / ds));
  out.reserve(n + 1);
  Pose prev = track.poseAt(course.s_start);
  core::SelectionHint hint;  // the samples follow the centre line: each query is near the last
  for (std::size_t i = 0; i <= n; ++i) {
    const double s = course.s_start + static_cast<double>(i) * ds;
    const Pose p = track.poseAt(s);
    // The heading change over the last step, wrapped: the turn rate the encoders would see.
    const double dth = std::remainder(p.theta - prev.theta, 2 * M_PI);
    const core::Act measured(i == 0 ? 0.0 : cfg.speed, i == 0 ? 0.0 : dth / cfg.dt);
    const core::Obs z = fx.update(camera.capture(p, rng), p, measured);
    const core::PolicyOutput o = learner.scaffold(z, &hint);
    out.push_back({s, p, o.selected, o.nn_distance, o.support_level, o.strong});
    prev = p;
  }
  return out;
}

}  // namespace scaffold::sim
