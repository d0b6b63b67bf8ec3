#include "ui/video.h"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string_view>

#include "core/atomic_file.h"
#include "ui/media.h"
#include "ui/osmesa_render.h"

namespace scaffold::ui {

std::string videoCaption(const core::RunRecord& run, int k) {
  const auto& s = run.trace.at(static_cast<std::size_t>(k));
  char hud[160];
  if (run.full_trace)
    std::snprintf(hud, sizeof hud, "run #%d  t %5.2f s   v %4.2f m/s   w %+5.2f rad/s", run.id, s.t, s.a[0], s.a[1]);
  else
    std::snprintf(hud, sizeof hud, "run #%d  t %5.2f s   (path only: speeds not kept)", run.id, s.t);
  return hud;
}

int writeRunVideo(const std::string& path, const core::Session& session, const sim::Track& track,
                  const core::RunRecord& run, const VideoOptions& opt) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".mp4" && ext != ".avi") throw std::runtime_error(path + ": the video file must end in .mp4 or .avi");
  if (run.trace.empty()) throw std::runtime_error("run " + std::to_string(run.id) + " has no path to play");
  // Even sizes: MPEG-4 encoders reject odd frame dimensions.
  const int w = opt.width & ~1, h = opt.height & ~1;
  OffscreenRenderer renderer(w, h);
  const ViewTransform view = ViewTransform::fit(track, w, h);
  // Written to a hidden temporary beside the target (core/atomic_file.h), which keeps the
  // extension the encoder picks the container by; a failed or cancelled export leaves the
  // old file as it was.
  core::AtomicFile file(path, ext);
  const std::unique_ptr<media::VideoSink> writer = media::openVideo(file.tempPath(), ext, opt.fps, w, h);
  if (!writer) {
    // The encoder says only that it could not open: a byte written to the temporary gives the
    // system's reason (a full disk), which is what a person can act on.
    file.write(std::string_view("\0", 1));
    throw core::WriteError(path + ": the video encoder (OpenCV with FFmpeg) cannot open a writer for this file; "
                           "nothing was replaced");
  }
  Scene scene;
  scene.track = &track;
  const int n = static_cast<int>(run.trace.size());
  const int prims = static_cast<int>(session.primitives.size());
  const int levels = static_cast<int>(session.config.support.kappas.size());
  for (int k = 0; k < n; ++k) {
    setRunPath(scene, run, opt.by_selection, prims, levels, k);
    cv::Mat frame = renderer.render(scene, view);
    cv::putText(frame, videoCaption(run, k), cv::Point(12, 28), cv::FONT_HERSHEY_SIMPLEX, 0.7, cv::Scalar(40, 40, 40), 2,
                cv::LINE_AA);
    writer->write(frame);
    if (opt.progress && !opt.progress(k + 1, n)) throw std::runtime_error("cancelled");
  }
  writer->close();
  // The encoder reports no write errors: on a full disk it leaves a file without its index
  // (unplayable). So the file is read back: it must open, hold n frames, and give the last.
  if (!media::api().video_complete(file.tempPath(), n))
    throw core::WriteError(path + ": the video could not be written completely (is the disk full?); nothing was replaced");
  file.commit();
  return n;
}

}  // namespace scaffold::ui
