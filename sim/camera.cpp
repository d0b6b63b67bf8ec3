#include "sim/camera.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <algorithm>
#include <cstdint>

namespace scaffold::sim {

namespace {

void addBorder(const std::vector<Vec2>& b, double spacing, BorderSide side, std::vector<cv::Point2d>& pts,
               std::vector<BorderSide>& sides) {
  // Resample along the polyline at `spacing`.
  double carry = 0;
  pts.emplace_back(b.front().x, b.front().y);
  sides.push_back(side);
  for (std::size_t i = 1; i < b.size(); ++i) {
    const double dx = b[i].x - b[i - 1].x, dy = b[i].y - b[i - 1].y, L = std::hypot(dx, dy);
    double u = spacing - carry;
    while (u <= L) {
      pts.emplace_back(b[i - 1].x + dx * u / L, b[i - 1].y + dy * u / L);
      sides.push_back(side);
      u += spacing;
    }
    carry = L - (u - spacing);
  }
}
}  // namespace

Camera::Camera(const Track& track, CameraConfig cfg) : cfg_(cfg) {
  // Intrinsics: square pixels, principal point at the centre, focal length from the FOV.
  const double fx = (cfg.width / 2.0) / std::tan(cfg.fov_deg / 2 * kDeg);
  const cv::Matx33d K(fx, 0, cfg.width / 2.0, 0, fx, cfg.height / 2.0, 0, 0, 1);
  // Rotation robot -> camera for a camera pitched down by phi: rows are the camera axes
  // (X right, Y down, Z forward) in robot coordinates.
  const double ph = cfg.pitch_deg * kDeg, c = std::cos(ph), s = std::sin(ph);
  const cv::Matx33d R(0, -1, 0, -s, 0, -c, c, 0, -s);
  const cv::Vec3d C(0, 0, cfg.mount_height);
  const cv::Vec3d t = -(R * C);
  // Ground plane z = 0: [u v 1]^T ~ K [r1 r2 t] [x y 1]^T.
  const cv::Matx33d M(R(0, 0), R(0, 1), t[0], R(1, 0), R(1, 1), t[1], R(2, 0), R(2, 1), t[2]);
  H_ = K * M;
  Hinv_ = H_.inv();

  addBorder(track.leftBorder(), cfg.border_spacing, BorderSide::Left, pts_, pts_side_);
  addBorder(track.rightBorder(), cfg.border_spacing, BorderSide::Right, pts_, pts_side_);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : pts_) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  gx0_ = x0, gy0_ = y0;
  gw_ = static_cast<int>((x1 - x0) / cell_) + 1;
  gh_ = static_cast<int>((y1 - y0) / cell_) + 1;
  grid_.assign(static_cast<std::size_t>(gw_) * static_cast<std::size_t>(gh_), {});
  for (std::size_t i = 0; i < pts_.size(); ++i) {
    const int cx = static_cast<int>((pts_[i].x - gx0_) / cell_), cy = static_cast<int>((pts_[i].y - gy0_) / cell_);
    grid_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(gw_) + static_cast<std::size_t>(cx)].push_back(static_cast<int>(i));
  }
}

CameraFrame Camera::capture(const Pose& p, Rng& rng) const {
  CameraFrame f;
  capture(p, rng, f);
  return f;
}

void Camera::capture(const Pose& p, Rng& rng, CameraFrame& f) const {
  f.pixels.clear(), f.pixel_side.clear(), f.ground.clear(), f.side.clear();
  const double ct = std::cos(p.theta), st = std::sin(p.theta);
  const double reach = cfg_.range + 0.5;  // pixels near the range limit may back-project just inside it
  const int cx0 = std::max(0, static_cast<int>((p.x - reach - gx0_) / cell_));
  const int cx1 = std::min(gw_ - 1, static_cast<int>((p.x + reach - gx0_) / cell_));
  const int cy0 = std::max(0, static_cast<int>((p.y - reach - gy0_) / cell_));
  const int cy1 = std::min(gh_ - 1, static_cast<int>((p.y + reach - gy0_) / cell_));
  // 1. Draw: project border points in front of the camera into the image, one per pixel and
  // border. Which (pixel, side) keys are taken is kept in a per-thread array stamped with the
  // frame's number, so nothing is cleared or allocated per frame (cameras are shared by threads).
  thread_local std::vector<std::uint32_t> stamp;
  thread_local std::uint32_t frame_no = 0;
  const std::size_t keys = static_cast<std::size_t>(cfg_.width) * static_cast<std::size_t>(cfg_.height) * 2;
  if (stamp.size() < keys) stamp.assign(keys, 0), frame_no = 0;
  if (++frame_no == 0) std::fill(stamp.begin(), stamp.end(), 0), frame_no = 1;
  const double zmin = 0.05;  // m: points must lie in front of the camera
  // A cell whose centre lies more than its half-diagonal (plus a margin) behind the robot holds
  // only points with rx < 0, which the test below rejects anyway: skip it whole.
  const double behind = -0.75 * cell_ * std::sqrt(2.0);
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx) {
      const double ccx = gx0_ + (cx + 0.5) * cell_ - p.x, ccy = gy0_ + (cy + 0.5) * cell_ - p.y;
      if (ct * ccx + st * ccy < behind) continue;
      for (int idx : grid_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(gw_) + static_cast<std::size_t>(cx)]) {
        const cv::Point2d& w = pts_[static_cast<std::size_t>(idx)];
        const double dx = w.x - p.x, dy = w.y - p.y;
        const double rx = ct * dx + st * dy, ry = -st * dx + ct * dy;  // robot frame
        if (rx <= 0 || rx * rx + ry * ry > reach * reach) continue;
        const cv::Vec3d q = H_ * cv::Vec3d(rx, ry, 1.0);
        if (q[2] <= zmin) continue;
        const double u = q[0] / q[2], v = q[1] / q[2];
        if (u < 0 || v < 0 || u >= cfg_.width || v >= cfg_.height) continue;
        const int iu = static_cast<int>(u), iv = static_cast<int>(v);
        const BorderSide side = pts_side_[static_cast<std::size_t>(idx)];
        const std::uint64_t key = (static_cast<std::uint64_t>(iv) * static_cast<std::uint64_t>(cfg_.width) +
                                   static_cast<std::uint64_t>(iu)) * 2u + static_cast<std::uint64_t>(side);
        if (stamp[key] == frame_no) continue;
        stamp[key] = frame_no;
        f.pixels.emplace_back(static_cast<float>(iu + 0.5), static_cast<float>(iv + 0.5));
        f.pixel_side.push_back(side);
      }
    }
  // 2. Back-project every border pixel to the ground plane, add noise, keep those in range.
  // Bearing test |atan2(gy, gx)| <= half FOV without the atan2, for a FOV below 180 degrees.
  const double half_fov = cfg_.fov_deg / 2 * kDeg, tan_half = std::tan(half_fov);
  const bool narrow = half_fov < std::numbers::pi / 2;
  for (std::size_t i = 0; i < f.pixels.size(); ++i) {
    const cv::Vec3d g = Hinv_ * cv::Vec3d(f.pixels[i].x, f.pixels[i].y, 1.0);
    const double gx = g[0] / g[2] + rng.normal(cfg_.noise_sd);
    const double gy = g[1] / g[2] + rng.normal(cfg_.noise_sd);
    if (gx * gx + gy * gy > cfg_.range * cfg_.range) continue;
    if (narrow ? !(gx > 0 && std::abs(gy) <= gx * tan_half) : std::abs(std::atan2(gy, gx)) > half_fov) continue;
    f.ground.emplace_back(gx, gy);
    f.side.push_back(f.pixel_side[i]);
  }
}

cv::Mat Camera::render(const CameraFrame& f) const {
  cv::Mat img(cfg_.height, cfg_.width, CV_8UC3, cv::Scalar(90, 90, 90));
  // Sky above the horizon (points at infinity map to the horizon row).
  const cv::Vec3d hz = H_ * cv::Vec3d(1e6, 0, 1.0);
  const int horizon = static_cast<int>(std::clamp(hz[1] / hz[2], 0.0, static_cast<double>(cfg_.height)));
  if (horizon > 0) img(cv::Rect(0, 0, cfg_.width, horizon)).setTo(cv::Scalar(200, 170, 140));
  for (std::size_t i = 0; i < f.pixels.size(); ++i) {
    const cv::Vec3b colour = f.pixel_side[i] == BorderSide::Left ? cv::Vec3b(255, 255, 255) : cv::Vec3b(0, 220, 255);
    img.at<cv::Vec3b>(static_cast<int>(f.pixels[i].y), static_cast<int>(f.pixels[i].x)) = colour;
  }
  return img;
}

}  // namespace scaffold::sim
