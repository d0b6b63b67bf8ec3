// A run played back as a video at real time: one frame per 30 Hz step, the path growing
// behind the robot, drawn by the world view's renderer through OSMesa (no display, no Qt).
// Written with OpenCV's VideoWriter: .mp4 as MPEG-4 Part 2 ("mp4v"), .avi as Motion JPEG.
#pragma once
#include <functional>
#include <string>

#include "core/session.h"
#include "sim/track.h"

namespace scaffold::ui {

struct VideoOptions {
  int width = 960, height = 720;  // pixels
  bool by_selection = false;      // path colour: selected policy instead of data support
  double fps = 30;                // frames per second: 1 / the world's step, i.e. real time
  // Called after each frame with (frames written, total); returning false cancels.
  std::function<bool(int, int)> progress;
};

// The line written over frame k: the run, the time and the commanded speeds; for a run that
// keeps only its path (an older run, core::RunRecord::full_trace false) no speeds, which it
// does not have, and a word that says so.
std::string videoCaption(const core::RunRecord& run, int k);

// Returns the number of frames written. The file is replaced atomically and read back before
// (core/atomic_file.h): a full disk or an unwritable target is a core::WriteError and the old
// file stays. Throws std::runtime_error for an unknown extension or a run without a path, and
// std::runtime_error("cancelled").
int writeRunVideo(const std::string& path, const core::Session& session, const sim::Track& track,
                  const core::RunRecord& run, const VideoOptions& opt = {});

}  // namespace scaffold::ui
