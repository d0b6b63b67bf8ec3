// The simulated monocular camera (SPEC section 1). A pinhole camera (OpenCV conventions)
// mounted on the robot looks forward and down at the ground. The track borders are drawn
// into its image; each border pixel is projected back to the ground plane through the
// ground-to-image homography, noise N(0, 0.01) (variance) is added per ground coordinate,
// and points beyond 5 m or outside the 130 degree field of view are dropped. Which pixels
// are border pixels is given, as in the paper (its image classifier is out of scope).
//
// Frames: robot frame x forward, y left, metres. Image: u right, v down, pixels.
#pragma once
#include <opencv2/core.hpp>
#include <cstdint>
#include <vector>

#include "sim/rng.h"
#include "sim/track.h"

namespace scaffold::sim {

struct CameraConfig {
  int width = 320, height = 120;  // pixels
  double fov_deg = 130;           // horizontal field of view, and the ground-plane bearing limit
  double range = 5.0;             // m
  double mount_height = 0.6;      // m above the ground
  double pitch_deg = 20;          // downward tilt of the optical axis
  double noise_sd = 0.1;          // m, per ground coordinate (variance 0.01)
  double border_spacing = 0.05;   // m between drawn border points
};

enum class BorderSide : unsigned char { Left = 0, Right = 1 };

struct CameraFrame {
  std::vector<cv::Point2f> pixels;  // border pixel centres in the image
  std::vector<BorderSide> pixel_side;
  std::vector<cv::Point2d> ground;  // the kept points, robot frame, with noise
  std::vector<BorderSide> side;
};

class Camera {
 public:
  Camera(const Track& track, CameraConfig cfg = {});
  // Observes the borders from robot pose p; noise from rng.
  CameraFrame capture(const Pose& p, Rng& rng) const;
  // The same into `out`, reusing its storage (the per-step path of an episode).
  void capture(const Pose& p, Rng& rng, CameraFrame& out) const;
  // The robot's-eye image: ground in grey, the frame's border pixels in white (left) and
  // yellow (right). 8-bit BGR, width x height.
  cv::Mat render(const CameraFrame& f) const;

  const cv::Matx33d& groundToImage() const { return H_; }
  const cv::Matx33d& imageToGround() const { return Hinv_; }
  const CameraConfig& config() const { return cfg_; }

 private:
  CameraConfig cfg_;
  cv::Matx33d H_, Hinv_;
  // Visible border points in the world frame (m), sorted by the cell of a uniform grid for range
  // queries: the points of cell c are [cell_start_[c], cell_start_[c + 1]), in border order.
  std::vector<double> px_, py_;
  std::vector<BorderSide> pside_;
  double cell_ = 1.0, gx0_ = 0, gy0_ = 0;  // m
  int gw_ = 0, gh_ = 0;
  std::vector<std::uint32_t> cell_start_;
};

}  // namespace scaffold::sim
