#include "sim/replay.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace scaffold::sim {

RunReplay::RunReplay(const Track& track, const Camera& camera, const core::RunRecord& run, const EpisodeConfig& cfg)
    : track_(track), camera_(camera), run_(run), cfg_(cfg), course_(courseFor(track, run.course)) {
  if (!run.full_trace || run.trace.empty())
    throw std::invalid_argument("run " + std::to_string(run.id) + " keeps only its path: it cannot be replayed");
  episode_ = std::make_unique<Episode>(track_, camera_, course_, run_.seed, cfg_);
  keep();
}

void RunReplay::keep() {
  ReplayStep s;
  s.frame.pixels = episode_->frame().pixels;
  s.frame.pixel_side = episode_->frame().pixel_side;
  s.fit = episode_->features().lastFit();
  s.z = episode_->observation();
  s.pose = episode_->pose();
  s.time = episode_->time();
  kept_.push_back(std::move(s));
}

const ReplayStep& RunReplay::seek(int k) {
  if (k < 0 || k >= steps()) throw std::out_of_range("step " + std::to_string(k) + " is outside the run");
  while (simulated() <= k) {
    // An episode that ended early (it cannot, replaying its own actions) would leave the
    // remaining steps unreachable.
    if (episode_->done()) throw std::logic_error("replay ended at step " + std::to_string(simulated() - 1));
    Decision d;
    const core::TraceStep& st = run_.trace[static_cast<std::size_t>(episode_->stepIndex())];
    d.a = st.a;
    d.mode = st.mode;
    episode_->step(d);
    keep();
  }
  return kept_[static_cast<std::size_t>(k)];
}

cv::Mat annotatedCameraImage(const Camera& camera, const CameraFrame& frame, const EdgeFit& fit, double track_width,
                             int scale) {
  cv::Mat small = camera.render(frame), img;
  cv::resize(small, img, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const cv::Matx33d& H = camera.groundToImage();
  // A ground point (robot frame) to image pixels; false behind the camera.
  auto project = [&](double x, double y, cv::Point& out) {
    const cv::Vec3d q = H * cv::Vec3d(x, y, 1.0);
    if (q[2] <= 1e-9) return false;
    out = cv::Point(static_cast<int>(std::lround(q[0] / q[2] * scale)), static_cast<int>(std::lround(q[1] / q[2] * scale)));
    return true;
  };
  for (const double offset : {0.0, track_width}) {
    std::vector<cv::Point> line;
    for (double x = 0.2; x <= camera.config().range; x += 0.05) {
      cv::Point p;
      const double y = ((fit.a * x + fit.b) * x + fit.c) * x + fit.d + offset;
      if (project(x, y, p)) line.push_back(p);
    }
    if (line.size() > 1)
      cv::polylines(img, line, false, offset == 0 ? cv::Scalar(255, 255, 0) : cv::Scalar(255, 0, 255), 2, cv::LINE_AA);
  }
  return img;
}

}  // namespace scaffold::sim
