// `scaffold render` with no display: a fixed session's render against a stored golden image.
// Tolerance: mean absolute difference per channel below 2 grey levels, and fewer than 1% of
// pixels differing by more than 48 in any channel (room for antialiasing differences between
// Mesa versions; a missing path, track or wrong colouring changes far more).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/session.h"
#include "sim/demonstrator.h"

using namespace scaffold;
namespace fs = std::filesystem;

namespace {
fs::path dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("scaffold_render_test_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}
// A fixed session: the paper track and one seeded demonstration of the full track.
fs::path fixedSession() {
  const sim::Track t = sim::Track::load(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json");
  const sim::Camera cam(t);
  const sim::Course c = sim::courseFor(t, core::CourseId::full());
  sim::Demonstrator d(t, c, 3);
  const auto r = sim::runEpisode(t, cam, c, d, 11);
  const core::Session defaults;
  const core::Learner l(defaults.primitives, defaults.config);
  core::History h;
  core::RunRecord rec;
  rec.id = h.takeId(), rec.kind = core::RunKind::Practice, rec.phase = 2, rec.policy = "scaffold", rec.seed = 11, rec.outcome = r.outcome;
  rec.completion = r.metrics.completion, rec.duration = r.metrics.time, rec.trace = r.trace;
  // A practice run of the robot's (the demonstrator's steps stand in for a policy's).
  for (std::size_t i = 0; i < rec.trace.size(); ++i)
    rec.trace[i].support_level = static_cast<int>(i / 300 % 4), rec.trace[i].mode = core::ActionMode::Robot;
  h.add(rec);
  const core::Session s = core::sessionImage(l, h, t.json(), "");
  const fs::path p = dir() / "render_session.json";
  core::saveSession(p.string(), s);
  return p;
}
int run(const std::string& args) {
  const int st = std::system(("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(SCAFFOLD_BINARY) + " " + args).c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
}  // namespace

TEST(Render, MatchesTheGoldenImageWithNoDisplay) {
  const fs::path out = dir() / "render.png";
  ASSERT_EQ(run("render " + fixedSession().string() + " --out " + out.string() + " --size 640x480"), 0);
  const cv::Mat got = cv::imread(out.string());
  ASSERT_EQ(got.cols, 640);
  ASSERT_EQ(got.rows, 480);
  const std::string golden = std::string(SCAFFOLD_SOURCE_DIR) + "/tests/data/render_golden.png";
  if (std::getenv("SCAFFOLD_UPDATE_GOLDEN")) cv::imwrite(golden, got);
  const cv::Mat want = cv::imread(golden);
  ASSERT_FALSE(want.empty()) << "missing " << golden;
  cv::Mat diff;
  cv::absdiff(got, want, diff);
  const cv::Scalar mean = cv::mean(diff);
  EXPECT_LT((mean[0] + mean[1] + mean[2]) / 3, 2.0);
  cv::Mat maxc;
  cv::extractChannel(diff, maxc, 0);
  for (int c = 1; c < 3; ++c) {
    cv::Mat ch;
    cv::extractChannel(diff, ch, c);
    maxc = cv::max(maxc, ch);
  }
  const double share = cv::countNonZero(maxc > 48) / static_cast<double>(maxc.total());
  EXPECT_LT(share, 0.01);
  // The path is drawn in its support colours: red (weak) and green (kappa 1) pixels exist.
  std::vector<cv::Mat> ch;
  cv::split(got, ch);  // B, G, R
  EXPECT_GT(cv::countNonZero((ch[2] > 180) & (ch[1] < 80) & (ch[0] < 80)), 50);
  EXPECT_GT(cv::countNonZero((ch[1] > 130) & (ch[2] < 90) & (ch[0] < 110)), 50);
}

// The software rasterizer (libOSMesa and the LLVM it brings, ~45 MB resident) is loaded by a
// command that draws, not by every command at start. The dynamic loader's own log says which
// libraries it loads.
// libOSMesa and the media module (with FFmpeg and the image codecs behind it) are opened only
// by commands that draw or encode: the rest start without them.
TEST(Render, DrawingAndMediaLibrariesAreLoadedOnlyByCommandsThatUseThem) {
  const fs::path log = dir() / "ld.log";
  const auto loaded = [&](const std::string& args) {
    const int st = std::system(("env -u DISPLAY LD_DEBUG=files " + std::string(SCAFFOLD_BINARY) + " " + args + " >/dev/null 2>" +
                                log.string()).c_str());
    EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << args;
    std::ifstream f(log);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("libQt6Core"), std::string::npos) << "no loader log for " << args;
    std::string out;
    for (const char* lib : {"libOSMesa", "scaffold_media", "libavcodec", "libopencv_imgcodecs", "libgdal"})
      if (text.find(lib) != std::string::npos) out += std::string(out.empty() ? "" : " ") + lib;
    return out;
  };
  EXPECT_EQ(loaded("inspect " + fixedSession().string()), "");
  EXPECT_EQ(loaded("render " + fixedSession().string() + " --out " + (dir() / "drawn.png").string() + " --size 64x48"),
            "libOSMesa scaffold_media libavcodec libopencv_imgcodecs libgdal");
}

TEST(Render, MissingMediaModuleIsNamedAndWritesNothing) {
  const fs::path out = dir() / "nomodule.png";
  const fs::path err = dir() / "nomodule.err";
  const int st = std::system(("env -u DISPLAY SCAFFOLD_MEDIA_MODULE=/nonexistent/scaffold_media.so " + std::string(SCAFFOLD_BINARY) +
                              " render " + fixedSession().string() + " --out " + out.string() + " --size 64x48 2>" + err.string())
                                 .c_str());
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 1);  // the installation, not the input (2)
  std::ifstream f(err);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("cannot load the media module"), std::string::npos) << text;
  EXPECT_NE(text.find("/nonexistent/scaffold_media.so: no such file"), std::string::npos) << text;
  // Said as what it is, with what to do: not an "internal error".
  EXPECT_EQ(text.find("internal error"), std::string::npos) << text;
  EXPECT_NE(text.find("put scaffold_media.so beside the scaffold binary, or set SCAFFOLD_MEDIA_MODULE"), std::string::npos)
      << text;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Render, BadArguments) {
  EXPECT_EQ(run("render " + fixedSession().string() + " --out " + (dir() / "x.png").string() + " --size 10"), 2);
  EXPECT_EQ(run("render " + fixedSession().string() + " --out " + (dir() / "x.png").string() + " --run 99"), 2);
  EXPECT_EQ(run("render " + fixedSession().string() + " --out " + (dir() / "x.png").string() + " --colour rainbow"), 2);
}

namespace {
// Pixels of the path's support colours (the world view's OSMesa drawing): red and green.
std::pair<int, int> pathColours(const cv::Mat& img) {
  std::vector<cv::Mat> ch;
  cv::split(img, ch);  // B, G, R
  return {cv::countNonZero((ch[2] > 180) & (ch[1] < 80) & (ch[0] < 80)),
          cv::countNonZero((ch[1] > 130) & (ch[2] < 90) & (ch[0] < 110))};
}
}  // namespace

TEST(Screenshot, WholeWindowWithNoDisplay) {
#ifndef SCAFFOLD_HAS_UI
  GTEST_SKIP() << "built without the workstation (SCAFFOLD_BUILD_UI=OFF)";
#endif
  const fs::path out = dir() / "main.png";
  // No DISPLAY, no platform chosen: the command itself picks Qt's offscreen platform.
  ASSERT_EQ(run("screenshot " + fixedSession().string() + " --out " + out.string() + " --size 1400x900"), 0);
  const cv::Mat got = cv::imread(out.string());
  ASSERT_EQ(got.cols, 1400);
  ASSERT_EQ(got.rows, 900);
  // The world view inside the window was drawn: the run's path in its support colours.
  const auto [red, green] = pathColours(got);
  EXPECT_GT(red, 50);
  EXPECT_GT(green, 50);
}

TEST(Screenshot, CameraAndSelectionViews) {
#ifndef SCAFFOLD_HAS_UI
  GTEST_SKIP() << "built without the workstation (SCAFFOLD_BUILD_UI=OFF)";
#endif
  const fs::path cam = dir() / "camera.png", sel = dir() / "selection.png";
  ASSERT_EQ(run("screenshot " + fixedSession().string() + " --out " + cam.string() + " --view camera --step 200"), 0);
  const cv::Mat c = cv::imread(cam.string());
  ASSERT_FALSE(c.empty());
  // The fitted right edge (cyan) over the robot's-eye image.
  std::vector<cv::Mat> ch;
  cv::split(c, ch);
  EXPECT_GT(cv::countNonZero((ch[0] > 240) & (ch[1] > 240) & (ch[2] < 30)), 40);
  ASSERT_EQ(run("screenshot " + fixedSession().string() + " --out " + sel.string() + " --view selection --size 900x300"), 0);
  const cv::Mat s = cv::imread(sel.string());
  EXPECT_EQ(s.cols, 900);
  EXPECT_EQ(s.rows, 300);
}

TEST(Screenshot, BadArguments) {
  const std::string out = " --out " + (dir() / "x.png").string();
  EXPECT_EQ(run("screenshot " + fixedSession().string() + out + " --view nowhere"), 2);
  EXPECT_EQ(run("screenshot " + fixedSession().string() + out + " --run 42"), 2);
  EXPECT_EQ(run("screenshot " + (dir() / "missing.json").string() + out), 2);
  // Options the view does not use (they were dropped without a word).
  EXPECT_EQ(run("screenshot " + fixedSession().string() + out + " --view camera --runs 3"), 2);
  EXPECT_EQ(run("screenshot " + fixedSession().string() + out + " --view camera --support-map 1.0"), 2);
  EXPECT_EQ(run("screenshot " + fixedSession().string() + out + " --view learning --step 3"), 2);
  EXPECT_FALSE(fs::exists(dir() / "x.png"));
  // The session itself as the output, by its name or through a link: refused, and kept.
  const fs::path copy = dir() / "shot_session.json", link = dir() / "shot_session.png";
  fs::copy_file(fixedSession(), copy, fs::copy_options::overwrite_existing);
  fs::remove(link);
  fs::create_symlink(copy.filename(), link);
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string before = bytes(copy);
  EXPECT_EQ(run("screenshot " + copy.string() + " --out " + copy.string() + " --view camera"), 2);
  EXPECT_EQ(run("screenshot " + copy.string() + " --out " + link.string()), 2);
  EXPECT_EQ(bytes(copy), before);
}

// A video's name is chosen by its extension, as the encoder is: ".mp4" alone has none (it was
// an internal error, exit 1); a run with no steps has no path to play (also exit 1).
TEST(Video, BadNamesAndEmptyRunsAreBadInput) {
  EXPECT_EQ(run("video " + fixedSession().string() + " --out " + (dir() / ".mp4").string()), 2);
  EXPECT_EQ(run("video " + fixedSession().string() + " --out " + (dir() / "x.MP4.txt").string()), 2);
  core::Session s = core::loadSession(fixedSession().string());
  s.history.back().trace.clear();
  const fs::path empty = dir() / "empty_run.json";
  core::saveSession(empty.string(), s);
  EXPECT_EQ(run("video " + empty.string() + " --run " + std::to_string(s.history.back().id) + " --out " +
                (dir() / "e.avi").string()),
            2);
  EXPECT_EQ(run("screenshot " + empty.string() + " --run " + std::to_string(s.history.back().id) + " --view camera --out " +
                (dir() / "e.png").string()),
            2);
  EXPECT_FALSE(fs::exists(dir() / "e.avi"));
}

TEST(Video, RunAtRealTimeReadsBack) {
  const fs::path out = dir() / "run.avi";
  ASSERT_EQ(run("video " + fixedSession().string() + " --run 1 --out " + out.string() + " --size 320x240"), 0);
  const core::Session s = core::loadSession(fixedSession().string());
  cv::VideoCapture cap(out.string());
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH)), 320);
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT)), 240);
  EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), 30.0, 1e-6);
  // One frame per recorded step: the run plays at real time.
  int frames = 0;
  cv::Mat f, first, last;
  while (cap.read(f)) {
    if (frames == 0) first = f.clone();
    last = f;
    ++frames;
  }
  EXPECT_EQ(frames, static_cast<int>(s.history.front().trace.size()));
  // The path grows: the last frame has far more path pixels than the first.
  const auto a = pathColours(first), b = pathColours(last);
  EXPECT_GT(b.first + b.second, a.first + a.second + 200);
  EXPECT_FALSE(fs::exists(out.string() + ".part.avi"));
  EXPECT_EQ(run("video " + fixedSession().string() + " --out " + (dir() / "x.mkv").string()), 2);
}
