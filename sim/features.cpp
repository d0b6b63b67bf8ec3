#include "sim/features.h"

#include <Eigen/Dense>
#include <cmath>

namespace scaffold::sim {

EdgeFit fitCubic(const std::vector<cv::Point2d>& pts, double ridge) {
  EdgeFit f;
  f.points = static_cast<int>(pts.size());
  Eigen::Matrix4d AtA = Eigen::Matrix4d::Zero();
  Eigen::Vector4d Aty = Eigen::Vector4d::Zero();
  for (const auto& p : pts) {
    const double x = p.x;
    const Eigen::Vector4d r(x * x * x, x * x, x, 1.0);
    AtA.noalias() += r * r.transpose();
    Aty.noalias() += r * p.y;
  }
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
  Past now;
  now.world.reserve(frame.ground.size());
  for (const auto& g : frame.ground) now.world.emplace_back(p.x + ct * g.x - st * g.y, p.y + st * g.x + ct * g.y);
  now.side = frame.side;
  history_.push_front(std::move(now));
  while (static_cast<int>(history_.size()) > cfg_.history_frames) history_.pop_back();

  fit_pts_.clear();
  fit_sides_.clear();
  std::vector<cv::Point2d> shifted;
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
