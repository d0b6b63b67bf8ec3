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

  std::vector<cv::Point2d> pts;
  std::vector<BorderSide> sides;
  addBorder(track.leftBorder(), cfg.border_spacing, BorderSide::Left, pts, sides);
  addBorder(track.rightBorder(), cfg.border_spacing, BorderSide::Right, pts, sides);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : pts) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  gx0_ = x0, gy0_ = y0;
  gw_ = static_cast<int>((x1 - x0) / cell_) + 1;
  gh_ = static_cast<int>((y1 - y0) / cell_) + 1;
  // Counting sort by cell, stable: within a cell the points keep their border order, which is
  // the order they are drawn in (and so which of two points on one pixel is kept).
  const std::size_t cells = static_cast<std::size_t>(gw_) * static_cast<std::size_t>(gh_);
  std::vector<std::size_t> cell_of(pts.size());
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const int cx = static_cast<int>((pts[i].x - gx0_) / cell_), cy = static_cast<int>((pts[i].y - gy0_) / cell_);
    cell_of[i] = static_cast<std::size_t>(cy) * static_cast<std::size_t>(gw_) + static_cast<std::size_t>(cx);
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
  px_.resize(pts.size()), py_.resize(pts.size()), pside_.resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::uint32_t j = next[cell_of[i]]++;
    px_[j] = pts[i].x, py_[j] = pts[i].y, pside_[j] = sides[i];
  }
}

CameraFrame Camera::capture(const Pose& p, Rng& rng) const {
  CameraFrame f;
  capture(p, rng, f);
  return f;
}

namespace {
// Per-thread scratch of a capture (cameras are shared by threads): the candidate points of the
// frame in the robot frame and their projections, and which (pixel, side) keys are taken, as
// bits cleared after each frame through the list of keys set.
struct CaptureScratch {
  std::vector<double> x, y, rx, r2, q2, u, v;
  std::vector<BorderSide> side;
  std::vector<std::uint64_t> taken;
  std::vector<std::uint32_t> keys;
  void resize(std::size_t n) {
    for (auto* a : {&x, &y, &rx, &r2, &q2, &u, &v}) a->resize(n);
    side.resize(n);
  }
};

// Robot frame (rx, squared range r2) and image position (u, v; q2 the depth term) of n world
// points seen from (ox, oy) with heading cosine/sine (ct, st), through the ground-to-image
// homography H. Branch-free so the compiler vectorises it; the sums are in the order of
// cv::Matx's product, so the values are those of H * Vec3d(rx, ry, 1).
void projectAll(const cv::Matx33d& H, double ox, double oy, double ct, double st, std::size_t n,
                const double* __restrict xs, const double* __restrict ys, double* __restrict rxo,
                double* __restrict r2o, double* __restrict q2o, double* __restrict uo, double* __restrict vo) {
  const double h00 = H(0, 0), h01 = H(0, 1), h02 = H(0, 2), h10 = H(1, 0), h11 = H(1, 1), h12 = H(1, 2);
  const double h20 = H(2, 0), h21 = H(2, 1), h22 = H(2, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = xs[i] - ox, dy = ys[i] - oy;
    const double rx = ct * dx + st * dy, ry = -st * dx + ct * dy;
    double q0 = 0.0, q1 = 0.0, q2 = 0.0;
    q0 += h00 * rx, q0 += h01 * ry, q0 += h02 * 1.0;
    q1 += h10 * rx, q1 += h11 * ry, q1 += h12 * 1.0;
    q2 += h20 * rx, q2 += h21 * ry, q2 += h22 * 1.0;
    rxo[i] = rx, r2o[i] = rx * rx + ry * ry, q2o[i] = q2, uo[i] = q0 / q2, vo[i] = q1 / q2;
  }
}
}  // namespace

void Camera::capture(const Pose& p, Rng& rng, CameraFrame& f) const {
  f.pixels.clear(), f.pixel_side.clear(), f.ground.clear(), f.side.clear();
  const double ct = std::cos(p.theta), st = std::sin(p.theta);
  const double reach = cfg_.range + 0.5;  // pixels near the range limit may back-project just inside it
  const int cx0 = std::max(0, static_cast<int>((p.x - reach - gx0_) / cell_));
  const int cx1 = std::min(gw_ - 1, static_cast<int>((p.x + reach - gx0_) / cell_));
  const int cy0 = std::max(0, static_cast<int>((p.y - reach - gy0_) / cell_));
  const int cy1 = std::min(gh_ - 1, static_cast<int>((p.y + reach - gy0_) / cell_));
  thread_local CaptureScratch sc;
  const std::size_t keys = static_cast<std::size_t>(cfg_.width) * static_cast<std::size_t>(cfg_.height) * 2;
  if (sc.taken.size() * 64 < keys) sc.taken.assign(keys / 64 + 1, 0);

  // 1. Gather the border points of the cells in reach, in cell order. A cell whose centre lies
  // more than its half-diagonal (plus a margin) behind the robot holds only points with rx < 0,
  // which the test below rejects anyway: skip it whole.
  const double behind = -0.75 * cell_ * std::sqrt(2.0);
  std::size_t n = 0;
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx) {
      const double ccx = gx0_ + (cx + 0.5) * cell_ - p.x, ccy = gy0_ + (cy + 0.5) * cell_ - p.y;
      if (ct * ccx + st * ccy < behind) continue;
      const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(gw_) + static_cast<std::size_t>(cx);
      const std::size_t a = cell_start_[c], b = cell_start_[c + 1];
      if (sc.x.size() < n + (b - a)) sc.resize(2 * (n + (b - a)));
      std::copy(px_.begin() + static_cast<std::ptrdiff_t>(a), px_.begin() + static_cast<std::ptrdiff_t>(b), sc.x.begin() + static_cast<std::ptrdiff_t>(n));
      std::copy(py_.begin() + static_cast<std::ptrdiff_t>(a), py_.begin() + static_cast<std::ptrdiff_t>(b), sc.y.begin() + static_cast<std::ptrdiff_t>(n));
      std::copy(pside_.begin() + static_cast<std::ptrdiff_t>(a), pside_.begin() + static_cast<std::ptrdiff_t>(b), sc.side.begin() + static_cast<std::ptrdiff_t>(n));
      n += b - a;
    }
  // 2. Project them all, without branches.
  projectAll(H_, p.x, p.y, ct, st, n, sc.x.data(), sc.y.data(), sc.rx.data(), sc.r2.data(), sc.q2.data(), sc.u.data(),
             sc.v.data());
  // 3. Draw: the points in front of the camera, one per pixel and border, in gathering order.
  const double zmin = 0.05;  // m: points must lie in front of the camera
  sc.keys.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (sc.rx[i] <= 0 || sc.r2[i] > reach * reach) continue;
    if (sc.q2[i] <= zmin) continue;
    const double u = sc.u[i], v = sc.v[i];
    if (u < 0 || v < 0 || u >= cfg_.width || v >= cfg_.height) continue;
    const int iu = static_cast<int>(u), iv = static_cast<int>(v);
    const BorderSide side = sc.side[i];
    const std::uint32_t key = (static_cast<std::uint32_t>(iv) * static_cast<std::uint32_t>(cfg_.width) +
                               static_cast<std::uint32_t>(iu)) * 2u + static_cast<std::uint32_t>(side);
    std::uint64_t& word = sc.taken[key >> 6];
    const std::uint64_t bit = std::uint64_t{1} << (key & 63u);
    if (word & bit) continue;
    word |= bit;
    sc.keys.push_back(key);
    f.pixels.emplace_back(static_cast<float>(iu + 0.5), static_cast<float>(iv + 0.5));
    f.pixel_side.push_back(side);
  }
  for (const std::uint32_t key : sc.keys) sc.taken[key >> 6] = 0;
  // 4. Back-project every border pixel to the ground plane, add noise, keep those in range.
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
