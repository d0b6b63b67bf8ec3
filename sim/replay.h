// Re-simulation of a recorded run, to recover what the robot saw at any step: the camera
// frame, the track-edge fit and the observation. An execution is a deterministic function
// of its seed and the actions it took (the world's and the camera's noise come from streams
// of the seed), so re-driving the recorded actions gives the same frames bit for bit. Needs
// the run's actions, i.e. a full trace (older runs keep only their path).
#pragma once
#include <memory>
#include <opencv2/core.hpp>

#include "core/history.h"
#include "sim/episode.h"

namespace scaffold::sim {

class RunReplay {
 public:
  // Throws std::invalid_argument when the run has no actions to replay.
  RunReplay(const Track& track, const Camera& camera, const core::RunRecord& run, const EpisodeConfig& cfg = {});
  // Moves to step k (0 <= k < steps()): forward by stepping, backward by restarting.
  void seek(int k);
  int step() const { return episode_->stepIndex(); }
  int steps() const { return static_cast<int>(run_.trace.size()); }
  const Episode& episode() const { return *episode_; }

 private:
  const Track& track_;
  const Camera& camera_;
  const core::RunRecord& run_;
  EpisodeConfig cfg_;
  Course course_;
  std::unique_ptr<Episode> episode_;
};

// The robot's-eye image of a frame with the fitted right edge y = a x^3 + b x^2 + c x + d (cyan)
// and the left edge it implies at +track width (magenta) projected through the camera's
// ground-to-image homography, drawn over the border pixels. 8-bit BGR, `scale` times the
// camera's resolution.
cv::Mat annotatedCameraImage(const Camera& camera, const CameraFrame& frame, const EdgeFit& fit, double track_width,
                             int scale = 2);

}  // namespace scaffold::sim
