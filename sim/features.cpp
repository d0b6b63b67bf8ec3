#include "sim/features.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace scaffold::sim {

EdgeFit fitCubic(const std::vector<cv::Point2d>& pts, double ridge) {
  EdgeFit f;
  f.points = static_cast<int>(pts.size());
  // Normal equations with r = (x^3, x^2, x, 1): the 10 distinct entries of sum r r^T and the
  // 4 of sum r y, each accumulated product by product in point order, exactly as the outer
  // product would accumulate that entry (so the values are the same), in independent sums.
  double m00 = 0, m01 = 0, m02 = 0, m03 = 0, m11 = 0, m12 = 0, m13 = 0, m22 = 0, m23 = 0, m33 = 0;
  double v0 = 0, v1 = 0, v2 = 0, v3 = 0;
  for (const auto& p : pts) {
    const double r2 = p.x, r1 = r2 * r2, r0 = r1 * r2, r3 = 1.0, y = p.y;
    m00 += r0 * r0, m01 += r0 * r1, m02 += r0 * r2, m03 += r0 * r3;
    m11 += r1 * r1, m12 += r1 * r2, m13 += r1 * r3;
    m22 += r2 * r2, m23 += r2 * r3, m33 += r3 * r3;
    v0 += r0 * y, v1 += r1 * y, v2 += r2 * y, v3 += r3 * y;
  }
  Eigen::Matrix4d AtA;
  AtA << m00, m01, m02, m03, m01, m11, m12, m13, m02, m12, m22, m23, m03, m13, m23, m33;
  Eigen::Vector4d Aty(v0, v1, v2, v3);
  const double lam = ridge * static_cast<double>(pts.size());
  AtA(0, 0) += lam;
  AtA(1, 1) += lam;
  const Eigen::Vector4d beta = AtA.ldlt().solve(Aty);
  f.a = beta[0], f.b = beta[1], f.c = beta[2], f.d = beta[3];
  return f;
}

FeatureExtractor::FeatureExtractor(double track_width, FeatureConfig cfg) : width_(track_width), cfg_(cfg) { reset(); }

void FeatureExtractor::reset() {
  history_.clear();
  fit_ = EdgeFit{};
  fit_.d = -width_ / 2;
  fit_.held = true;
  fit_pts_.clear();
  fit_sides_.clear();
}

core::Obs FeatureExtractor::update(const CameraFrame& frame, const Pose& p, const core::Act& vel) {
  const double ct = std::cos(p.theta), st = std::sin(p.theta);
  // The frame leaving the history lends its storage to the new one.
  Past now;
  while (static_cast<int>(history_.size()) >= std::max(1, cfg_.history_frames)) {
    now = std::move(history_.back());
    history_.pop_back();
  }
  now.world.clear();
  for (const auto& g : frame.ground) now.world.emplace_back(p.x + ct * g.x - st * g.y, p.y + st * g.x + ct * g.y);
  now.side.assign(frame.side.begin(), frame.side.end());
  history_.push_front(std::move(now));

  fit_pts_.clear();
  fit_sides_.clear();
  std::vector<cv::Point2d>& shifted = shifted_;
  shifted.clear();
  for (const Past& h : history_)
    for (std::size_t i = 0; i < h.world.size(); ++i) {
      const double dx = h.world[i].x - p.x, dy = h.world[i].y - p.y;
      const cv::Point2d r(ct * dx + st * dy, -st * dx + ct * dy);
      fit_pts_.push_back(r);
      fit_sides_.push_back(h.side[i]);
      shifted.emplace_back(r.x, h.side[i] == BorderSide::Left ? r.y - width_ : r.y);
    }
  if (static_cast<int>(shifted.size()) >= cfg_.min_points) {
    fit_ = fitCubic(shifted, cfg_.ridge);
    fit_.held = false;
  } else {
    fit_.held = true;
    fit_.points = static_cast<int>(shifted.size());
  }
  core::Obs z;
  z << vel[0], vel[1], fit_.a, fit_.b, fit_.c, fit_.d;
  return z;
}

}  // namespace scaffold::sim
