// PNG and video encoding, kept in a module of its own (scaffold_media.so) that is opened the
// first time an image or a video is written. OpenCV's imgcodecs and videoio bring most of the
// system's media stack (FFmpeg, GStreamer, GDAL: about 170 shared libraries, 50 MB resident and
// 0.2 s of start-up); linked into the binary, every command would pay for them at start.
#pragma once
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace scaffold::ui::media {

// An open video file. Frames are 8-bit BGR of the size it was opened with.
class VideoSink {
 public:
  virtual ~VideoSink() = default;
  virtual void write(const cv::Mat& bgr) = 0;
  // Finishes the file (its index); no frame may be written after.
  virtual void close() = 0;
};

// The module's entry points (version kApiVersion). Nothing here throws across the module's
// boundary: failures are returned.
struct Api {
  int version;
  // PNG bytes of an 8-bit BGR (or grey) image; false if the encoder refuses it.
  bool (*encode_png)(const cv::Mat& image, std::vector<unsigned char>& out);
  // A writer for `path` in the container its extension names (".mp4": MPEG-4 Part 2, ".avi":
  // Motion JPEG); nullptr if the encoder cannot open the file or the extension is neither.
  VideoSink* (*open_video)(const std::string& path, const std::string& ext, double fps, int width, int height);
  // Whether the file at `path` opens as a video of exactly `frames` frames whose last frame
  // can be read: the encoder reports no write errors, so this is how a full disk is seen.
  bool (*video_complete)(const std::string& path, int frames);
};
inline constexpr int kApiVersion = 1;
// The module exports this C symbol: `const Api* scaffold_media_api()`.
inline constexpr const char* kEntryPoint = "scaffold_media_api";

// The module cannot be opened: the installation is incomplete (not a problem of the input).
struct ModuleMissing : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The module, opened on first use: from $SCAFFOLD_MEDIA_MODULE if set, else beside the
// executable, else where the build put it. Throws ModuleMissing naming each file tried, the
// loader's reason and what to do.
const Api& api();

// Convenience wrappers that throw std::runtime_error naming `path`.
std::vector<unsigned char> encodePng(const std::string& path, const cv::Mat& image);
std::unique_ptr<VideoSink> openVideo(const std::string& path, const std::string& ext, double fps, int width, int height);

}  // namespace scaffold::ui::media
