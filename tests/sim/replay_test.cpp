#include "sim/replay.h"

#include <gtest/gtest.h>

#include "sim/demonstrator.h"
#include "test_util.h"

using namespace scaffold;

namespace {
core::RunRecord demoRun(const sim::Track& t, const sim::Camera& cam, const std::string& region, std::uint64_t seed,
                        std::vector<core::Obs>* obs_seen = nullptr, std::vector<sim::EdgeFit>* fits = nullptr) {
  const sim::Course c = sim::courseFor(t, core::CourseId::region(region));
  sim::Demonstrator dm(t, c, 3);
  sim::Episode e(t, cam, c, seed);
  dm.begin();
  while (!e.done()) {
    if (obs_seen) obs_seen->push_back(e.observation());
    if (fits) fits->push_back(e.features().lastFit());
    e.step(dm.decide(e.observation(), e.stepIndex(), e.pose()));
  }
  core::RunRecord r;
  r.id = 4, r.course = core::CourseId::region(region), r.seed = seed, r.trace = e.trace();
  return r;
}
}  // namespace

TEST(RunReplay, ReproducesEveryStepExactly) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  std::vector<core::Obs> obs;
  std::vector<sim::EdgeFit> fits;
  const core::RunRecord r = demoRun(t, cam, "left", 17, &obs, &fits);
  ASSERT_GT(r.trace.size(), 100u);
  sim::RunReplay rp(t, cam, r);
  // Forward, backward and forward again: each lands on the recorded state.
  for (const int k : {0, 57, 20, static_cast<int>(r.trace.size()) - 1, 3}) {
    const sim::ReplayStep& st = rp.seek(k);
    const auto& s = r.trace[static_cast<std::size_t>(k)];
    EXPECT_EQ(st.pose.x, s.x) << k;
    EXPECT_EQ(st.pose.y, s.y) << k;
    EXPECT_EQ(st.pose.theta, s.theta) << k;
    EXPECT_EQ(st.z, s.z) << k;
    EXPECT_EQ(st.z, obs[static_cast<std::size_t>(k)]) << k;
    EXPECT_EQ(st.fit.c, fits[static_cast<std::size_t>(k)].c) << k;
    EXPECT_DOUBLE_EQ(st.time, k / 30.0) << k;
  }
  EXPECT_THROW(rp.seek(static_cast<int>(r.trace.size())), std::out_of_range);
}

// Going back is served from the steps already simulated: no step is simulated twice, and the
// frame kept is the frame a fresh replay computes.
TEST(RunReplay, GoingBackSimulatesNothingAgain) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const core::RunRecord r = demoRun(t, cam, "right", 9);
  const int last = static_cast<int>(r.trace.size()) - 1;
  sim::RunReplay rp(t, cam, r);
  EXPECT_EQ(rp.simulated(), 1);  // step 0, the start
  rp.seek(last);
  EXPECT_EQ(rp.simulated(), last + 1);
  for (int k = last; k >= 0; k -= 7) rp.seek(k);
  EXPECT_EQ(rp.simulated(), last + 1);
  sim::RunReplay fresh(t, cam, r);
  const int k = last / 3;
  const sim::ReplayStep& kept = rp.seek(k);
  const sim::ReplayStep& anew = fresh.seek(k);
  EXPECT_GT(kept.frame.pixels.size(), 10u);
  ASSERT_EQ(kept.frame.pixels.size(), anew.frame.pixels.size());
  for (std::size_t i = 0; i < kept.frame.pixels.size(); ++i) {
    EXPECT_EQ(kept.frame.pixels[i], anew.frame.pixels[i]);
    EXPECT_EQ(kept.frame.pixel_side[i], anew.frame.pixel_side[i]);
  }
  EXPECT_EQ(kept.z, anew.z);
}

TEST(RunReplay, TrimmedRunIsRefused) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  core::RunRecord r = demoRun(t, cam, "straight", 2);
  r.full_trace = false;
  EXPECT_THROW(sim::RunReplay(t, cam, r), std::invalid_argument);
}

TEST(RunReplay, AnnotatedImageDrawsTheFittedEdges) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const core::RunRecord r = demoRun(t, cam, "straight", 5);
  sim::RunReplay rp(t, cam, r);
  const sim::ReplayStep& st = rp.seek(40);
  const cv::Mat img = sim::annotatedCameraImage(cam, st.frame, st.fit, t.width(), 2);
  EXPECT_EQ(img.cols, 2 * cam.config().width);
  EXPECT_EQ(img.rows, 2 * cam.config().height);
  int cyan = 0, magenta = 0;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      const auto p = img.at<cv::Vec3b>(v, u);
      cyan += p == cv::Vec3b(255, 255, 0);
      magenta += p == cv::Vec3b(255, 0, 255);
    }
  // On a straight, both fitted edges lie in view: a line of at least a few dozen pixels each.
  EXPECT_GT(cyan, 40);
  EXPECT_GT(magenta, 40);
}
