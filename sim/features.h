// The 6-D observation z = (v, omega, a, b, c, d) (paper Table 2).
//
// v, omega: the velocity the wheel encoders measured in the last step.
// a..d: y = a x^3 + b x^2 + c x + d, the RIGHT track edge in the current robot frame
// (x forward, y left, metres), fitted by least squares to the border points of the current
// and the previous `history_frames - 1` camera frames. Earlier frames are carried into the
// current robot frame by odometry (the Eq. 3 pose). Left-edge points are moved to the right
// edge by subtracting the track width from their y, so both edges inform one polynomial.
// A small ridge penalty on a and b keeps the cubic tame when the points span a short x
// range. With fewer than `min_points` points the previous polynomial is held (or, before
// any, a straight edge at -width/2).
#pragma once
#include <deque>

#include "core/types.h"
#include "sim/camera.h"

namespace scaffold::sim {

struct FeatureConfig {
  int history_frames = 4;  // current + 3 previous (0.1 s at 30 Hz)
  int min_points = 8;
  double ridge = 0.01;     // per point, on a and b
};

struct EdgeFit {
  double a = 0, b = 0, c = 0, d = 0;
  int points = 0;
  bool held = false;  // true when too few points were seen and the previous fit was kept
};

class FeatureExtractor {
 public:
  FeatureExtractor(double track_width, FeatureConfig cfg = {});
  void reset();
  // Adds the frame seen at pose p and returns the observation.
  core::Obs update(const CameraFrame& frame, const Pose& p, const core::Act& measured_velocity);
  const EdgeFit& lastFit() const { return fit_; }
  // All points used in the last fit, in the current robot frame, with the edge they came from.
  const std::vector<cv::Point2d>& fitPoints() const { return fit_pts_; }
  const std::vector<BorderSide>& fitSides() const { return fit_sides_; }

 private:
  struct Past {
    std::vector<cv::Point2d> world;
    std::vector<BorderSide> side;
  };
  double width_;
  FeatureConfig cfg_;
  std::deque<Past> history_;
  EdgeFit fit_;
  std::vector<cv::Point2d> fit_pts_;
  std::vector<BorderSide> fit_sides_;
  std::vector<cv::Point2d> shifted_;  // fit input, kept to reuse its storage
};

// Least-squares cubic with ridge on a and b (exposed for tests).
EdgeFit fitCubic(const std::vector<cv::Point2d>& pts, double ridge_per_point);

}  // namespace scaffold::sim
