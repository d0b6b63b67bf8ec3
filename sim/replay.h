// Re-simulation of a recorded run, to recover what the robot saw at any step: the camera
// frame, the track-edge fit and the observation. An execution is a deterministic function
// of its seed and the actions it took (the world's and the camera's noise come from streams
// of the seed), so re-driving the recorded actions gives the same frames bit for bit. Needs
// the run's actions, i.e. a full trace (older runs keep only their path).
#pragma once
#include <memory>
#include <vector>
#include <opencv2/core.hpp>

#include "core/history.h"
#include "sim/episode.h"

namespace scaffold::sim {

// What the robot saw at one step of a replayed run: the camera frame's image part (its border
// pixels and their sides; the ground points are left out), the edge fit, the observation, the
// pose and the time (s) at that step.
struct ReplayStep {
  CameraFrame frame;
  EdgeFit fit;
  core::Obs z = core::Obs::Zero();
  Pose pose;
  double time = 0;
};

class RunReplay {
 public:
  // Throws std::invalid_argument when the run has no actions to replay.
  RunReplay(const Track& track, const Camera& camera, const core::RunRecord& run, const EpisodeConfig& cfg = {});
  // Step k (0 <= k < steps()). Every step is simulated once, in order, and kept, so going back
  // costs nothing: dragging a segment's end backwards near the end of a long run had
  // re-simulated it from its start at every move (some 17 µs a step). Kept: the image part of
  // each frame, about 1.5 kB a step (7 MB for a 160 s run).
  const ReplayStep& seek(int k);
  int steps() const { return static_cast<int>(run_.trace.size()); }
  // Steps simulated so far (each at most once).
  int simulated() const { return static_cast<int>(kept_.size()); }

 private:
  void keep();
  const Track& track_;
  const Camera& camera_;
  const core::RunRecord& run_;
  EpisodeConfig cfg_;
  Course course_;
  std::unique_ptr<Episode> episode_;
  std::vector<ReplayStep> kept_;  // steps 0 .. simulated() - 1
};

// The robot's-eye image of a frame with the fitted right edge y = a x^3 + b x^2 + c x + d (cyan)
// and the left edge it implies at +track width (magenta) projected through the camera's
// ground-to-image homography, drawn over the border pixels. 8-bit BGR, `scale` times the
// camera's resolution.
cv::Mat annotatedCameraImage(const Camera& camera, const CameraFrame& frame, const EdgeFit& fit, double track_width,
                             int scale = 2);

}  // namespace scaffold::sim
