// The media module (ui/media.h): the only code linked with OpenCV's imgcodecs and videoio.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "ui/media.h"

namespace scaffold::ui::media {
namespace {

class CvVideoSink : public VideoSink {
 public:
  explicit CvVideoSink(cv::VideoWriter w) : w_(std::move(w)) {}
  // A frame the encoder refuses is left out; the read-back (video_complete) then fails.
  void write(const cv::Mat& bgr) override {
    try {
      w_.write(bgr);
    } catch (const cv::Exception&) {
    }
  }
  void close() override { w_.release(); }

 private:
  cv::VideoWriter w_;
};

bool encodePngImpl(const cv::Mat& image, std::vector<unsigned char>& out) {
  try {
    return cv::imencode(".png", image, out);
  } catch (const cv::Exception&) {
    return false;
  }
}

VideoSink* openVideoImpl(const std::string& path, const std::string& ext, double fps, int width, int height) {
  int fourcc = 0;
  if (ext == ".mp4") fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  else if (ext == ".avi") fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  else return nullptr;
  try {
    cv::VideoWriter w(path, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height));
    return w.isOpened() ? new CvVideoSink(std::move(w)) : nullptr;
  } catch (const cv::Exception&) {
    return nullptr;
  }
}

bool videoCompleteImpl(const std::string& path, int frames) {
  try {
    cv::VideoCapture check(path, cv::CAP_FFMPEG);
    bool ok = check.isOpened() && static_cast<int>(check.get(cv::CAP_PROP_FRAME_COUNT)) == frames;
    if (ok && frames > 1) ok = check.set(cv::CAP_PROP_POS_FRAMES, frames - 1);
    return ok && check.grab();
  } catch (const cv::Exception&) {
    return false;
  }
}

const Api kApi{kApiVersion, &encodePngImpl, &openVideoImpl, &videoCompleteImpl};

}  // namespace
}  // namespace scaffold::ui::media

extern "C" __attribute__((visibility("default"))) const scaffold::ui::media::Api* scaffold_media_api() {
  return &scaffold::ui::media::kApi;
}
