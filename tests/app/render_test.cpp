// `scaffold render` with no display: a fixed session's render against a stored golden image.
// Tolerance: mean absolute difference per channel below 2 grey levels, and fewer than 1% of
// pixels differing by more than 48 in any channel (room for antialiasing differences between
// Mesa versions; a missing path, track or wrong colouring changes far more).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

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
  const sim::Course c = sim::courseFor(t, "");
  sim::Demonstrator d(t, c, 3);
  const auto r = sim::runEpisode(t, cam, c, d, 11);
  core::Session s;
  s.track = t.json();
  core::Learner l(s.primitives, s.config);
  core::storeLearner(l, s);
  core::RunRecord rec;
  rec.id = 1, rec.kind = "practice", rec.phase = 2, rec.policy = "scaffold", rec.seed = 11, rec.outcome = r.outcome;
  rec.completion = r.metrics.completion, rec.duration = r.metrics.time, rec.trace = r.trace;
  for (std::size_t i = 0; i < rec.trace.size(); ++i) rec.trace[i].support_level = static_cast<int>(i / 300 % 4);
  s.addRun(rec);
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

TEST(Render, BadArguments) {
  EXPECT_EQ(run("render " + fixedSession().string() + " --out " + (dir() / "x.png").string() + " --size 10"), 2);
  EXPECT_EQ(run("render " + fixedSession().string() + " --out " + (dir() / "x.png").string() + " --run 99"), 2);
  EXPECT_EQ(run("render " + fixedSession().string() + " --out " + (dir() / "x.png").string() + " --colour rainbow"), 2);
}
