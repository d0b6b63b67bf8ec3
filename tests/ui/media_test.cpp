// The media module (ui/media.h), opened from where the build put it: PNG bytes that decode to
// the pixels given, videos that the read-back accepts only when they hold every frame.
#include "ui/media.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_files.h"

using namespace scaffold::ui;
namespace fs = std::filesystem;

namespace {
fs::path dir() {
  static const fs::path d = testfiles::freshDir("scaffold_media_test");
  return d;
}
// A 64 x 48 BGR picture with a different value in every pixel and channel.
cv::Mat pattern() {
  cv::Mat m(48, 64, CV_8UC3);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(x * 4), uchar(y * 5), uchar((x + y) * 2));
  return m;
}
}  // namespace

TEST(Media, PngIsLosslessAndNamesItsFileOnFailure) {
  const cv::Mat img = pattern();
  const std::vector<unsigned char> png = media::encodePng("a.png", img);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(std::string(png.begin() + 1, png.begin() + 4), "PNG");
  const cv::Mat back = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
  // An empty image cannot be encoded: the error names the file, nothing escapes the module.
  try {
    media::encodePng("empty.png", cv::Mat());
    FAIL() << "an empty image was encoded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("empty.png: PNG encoding failed"), std::string::npos) << e.what();
  }
}

TEST(Media, VideoIsCompleteOnlyWithEveryFrame) {
  for (const char* ext : {".mp4", ".avi"}) {
    const std::string path = (dir() / (std::string("v") + ext)).string();
    auto sink = media::openVideo(path, ext, 30, 64, 48);
    ASSERT_TRUE(sink) << ext;
    for (int k = 0; k < 5; ++k) sink->write(pattern());
    sink->close();
    EXPECT_TRUE(media::api().video_complete(path, 5)) << ext;
    EXPECT_FALSE(media::api().video_complete(path, 6)) << ext;
  }
  // A file cut short (what a full disk leaves) is not a complete video.
  const std::string cut = (dir() / "cut.mp4").string();
  fs::copy_file(dir() / "v.mp4", cut);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  EXPECT_FALSE(media::api().video_complete(cut, 5));
  EXPECT_FALSE(media::api().video_complete((dir() / "none.mp4").string(), 1));
}

TEST(Media, UnknownContainerIsNotOpened) {
  EXPECT_FALSE(media::openVideo((dir() / "v.mkv").string(), ".mkv", 30, 64, 48));
  EXPECT_FALSE(fs::exists(dir() / "v.mkv"));
}
