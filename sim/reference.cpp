#include "sim/reference.h"

#include <algorithm>
#include <cmath>

namespace scaffold::sim {

ReferenceController::ReferenceController(double track_width, ReferenceConfig cfg) : width_(track_width), cfg_(cfg) {}

core::Act ReferenceController::act(const core::Obs& z) const {
  const double a = z[2], b = z[3], c = z[4], d = z[5] + width_ / 2;  // centre line y(x)
  const auto centre = [&](double x) { return ((a * x + b) * x + c) * x + d; };
  // The centre-line point at distance L: x_L^2 + y(x_L)^2 = L^2, by fixed-point iteration
  // from x = L (converges fast while |y| is well below L; else the point straight ahead).
  const double L = cfg_.lookahead;
  double x = L;
  for (int it = 0; it < 8; ++it) {
    const double y = centre(x);
    if (std::abs(y) >= L) break;
    x = std::sqrt(L * L - y * y);
  }
  const double y = centre(x);
  const double kappa_pursuit = 2.0 * y / (x * x + y * y);
  // Speed from the sharpest curvature of the edge ahead (kappa = y'' / (1 + y'^2)^1.5).
  double kmax = 0;
  for (double s = 0; s <= cfg_.preview + 1e-9; s += 0.1) {
    const double d1 = (3 * a * s + 2 * b) * s + c, d2 = 6 * a * s + 2 * b;
    kmax = std::max(kmax, std::abs(d2) / std::pow(1 + d1 * d1, 1.5));
  }
  double v = cfg_.top_speed;
  if (kmax > 1e-9) v = std::min(v, std::sqrt(cfg_.lateral_accel / kmax));
  v = std::max(v, cfg_.min_speed);
  return {v, v * kappa_pursuit};
}

Decision ReferenceController::decide(const core::Obs& z, int, const Pose&) {
  Decision dec;
  dec.a = act(z);
  dec.mode = core::ActionMode::Teleop;  // it stands in for a demonstrating person
  return dec;
}

}  // namespace scaffold::sim
