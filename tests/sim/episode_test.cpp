#include "sim/episode.h"

#include <gtest/gtest.h>

#include <cstring>

#include "sim/demonstrator.h"
#include "test_util.h"

using namespace scaffold;

namespace {
std::uint64_t fnv(std::uint64_t h, double v) {
  unsigned char b[8];
  std::memcpy(b, &v, 8);
  for (unsigned char c : b) h = (h ^ c) * 0x100000001B3ull;
  return h;
}
std::uint64_t traceHash(const std::vector<core::TraceStep>& tr) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const auto& s : tr) {
    for (int k = 0; k < core::kObsDim; ++k) h = fnv(h, s.z[k]);
    h = fnv(fnv(fnv(fnv(fnv(h, s.a[0]), s.a[1]), s.x), s.y), s.theta);
  }
  return h;
}
struct Constant : sim::Controller {
  core::Act a;
  explicit Constant(core::Act x) : a(x) {}
  sim::Decision decide(const core::Obs&, int, const sim::Pose&) override { return {a}; }
};
}  // namespace

TEST(Episode, GoldenHashOfASeeded300StepEpisode) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const sim::Course c = sim::courseFor(t, core::CourseId::full());
  sim::Demonstrator d(t, c, 5);
  sim::Episode e(t, cam, c, 42);
  d.begin();
  for (int k = 0; k < 300 && !e.done(); ++k) e.step(d.decide(e.observation(), e.stepIndex(), e.pose()));
  ASSERT_EQ(e.trace().size(), 300u);
  // Pinned from this implementation; any change to the world, camera, features, noise
  // streams or the demonstrator changes it.
  EXPECT_EQ(traceHash(e.trace()), 6347647847693189854ull) << std::hex << traceHash(e.trace());
}

TEST(Episode, SameSeedSameRunOtherSeedOtherRun) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const sim::Course c = sim::courseFor(t, core::CourseId::region("left"));
  sim::Demonstrator d1(t, c, 1), d2(t, c, 1), d3(t, c, 1);
  const auto a = sim::runEpisode(t, cam, c, d1, 7), b = sim::runEpisode(t, cam, c, d2, 7), x = sim::runEpisode(t, cam, c, d3, 8);
  EXPECT_EQ(traceHash(a.trace), traceHash(b.trace));
  EXPECT_NE(traceHash(a.trace), traceHash(x.trace));
}

TEST(Episode, StartPoseIsOnTheStartLineFacingForward) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    sim::Episode e(t, cam, sim::courseFor(t, core::CourseId::region("right")), seed);
    const auto pr = t.project(e.pose().x, e.pose().y);
    EXPECT_NEAR(pr.s, t.region("right")->from, 1e-6);
    EXPECT_LE(std::abs(pr.lateral), 0.5 * t.freeHalfWidth() + 1e-9);
    const double dh = std::remainder(e.pose().theta - t.poseAt(pr.s).theta, 2 * M_PI);
    EXPECT_LE(std::abs(dh), 10 * M_PI / 180 + 1e-9);
  }
}

TEST(Episode, OutcomesAndMetrics) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const sim::Course c = sim::courseFor(t, core::CourseId::region("straight"));
  // Standing still: stopped once the start grace (2 s) is over.
  Constant still(core::Act(0, 0));
  auto r = sim::runEpisode(t, cam, c, still, 1);
  EXPECT_EQ(r.outcome, core::Outcome::Stopped);
  EXPECT_EQ(r.metrics.steps, 60);
  EXPECT_LT(r.metrics.completion, 2);  // only actuation noise moved it
  // Turning hard: off the track, partly completed.
  Constant spin(core::Act(1.5, 3.0));
  r = sim::runEpisode(t, cam, c, spin, 1);
  EXPECT_EQ(r.outcome, core::Outcome::OffTrack);
  EXPECT_GT(r.metrics.completion, 0);
  EXPECT_LT(r.metrics.completion, 30);
  EXPECT_DOUBLE_EQ(r.metrics.speed_mean, 1.5);
  EXPECT_DOUBLE_EQ(r.metrics.rot_max, 3.0);
  // The demonstrator drives the region to the finish.
  sim::Demonstrator d(t, c, 3);
  r = sim::runEpisode(t, cam, c, d, 2);
  EXPECT_EQ(r.outcome, core::Outcome::Success);
  EXPECT_EQ(r.metrics.completion, 100);
  EXPECT_NEAR(r.metrics.time, r.metrics.steps / 30.0, 1e-9);
  EXPECT_GT(r.metrics.speed_max, r.metrics.speed_mean);
}

TEST(Episode, FinishCrossedBeforeLeavingInTheSameStepIsASuccess) {
  // A step from s = 9.9 to 10.1 crosses the finish at s = 10 halfway through its motion.
  EXPECT_TRUE(sim::finishedBeforeLeaving(9.9, 10.1, 10.0, 0.6));   // border later: finished first
  EXPECT_TRUE(sim::finishedBeforeLeaving(9.9, 10.1, 10.0, 0.5));   // the same instant counts as finished
  EXPECT_FALSE(sim::finishedBeforeLeaving(9.9, 10.1, 10.0, 0.4));  // border first: off track
  EXPECT_FALSE(sim::finishedBeforeLeaving(9.5, 9.9, 10.0, 1.0));   // the finish not reached
  EXPECT_FALSE(sim::finishedBeforeLeaving(10.1, 10.3, 10.0, 1.0)); // already past it before the step
}

TEST(Episode, StartsFromAGivenPoseAndVelocity) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const sim::Course full = sim::courseFor(t, core::CourseId::full());
  const sim::Pose p = t.poseAt(17.0);
  const sim::Course stretch{17.0, 20.0, core::CourseId::full()};
  const sim::StartState st{{p.x, p.y, p.theta + 0.05}, core::Act(1.7, -0.4)};
  sim::Episode e(t, cam, stretch, 9, {}, st);
  EXPECT_DOUBLE_EQ(e.pose().theta, p.theta + 0.05);
  EXPECT_DOUBLE_EQ(e.observation()[0], 1.7);  // the encoders report the robot's velocity
  EXPECT_DOUBLE_EQ(e.observation()[1], -0.4);
  EXPECT_NEAR(e.progress(), 0.0, 1e-9);
  // Driven straight ahead at 2 m/s for 0.5 s it makes about 1 m of progress along the stretch.
  Constant c(core::Act(2.0, 0.0));
  for (int i = 0; i < 15 && !e.done(); ++i) e.step(c.decide(e.observation(), i, e.pose()));
  EXPECT_NEAR(e.progress(), 1.0, 0.15);
  // A start-line episode is unchanged by the option: same first observation as before.
  sim::Episode a(t, cam, full, 9), b(t, cam, full, 9, {}, std::nullopt);
  EXPECT_EQ(a.observation(), b.observation());
  EXPECT_EQ(a.observation()[0], 0.0);
}

TEST(Episode, DemonstratorTakesOverAtTheRobotsVelocity) {
  const sim::Track& t = test::paperTrack();
  const sim::Course c = sim::courseFor(t, core::CourseId::full());
  sim::Demonstrator d(t, c, 3);
  d.setStartTarget(core::Act(1.5, 0.25));
  d.begin();
  EXPECT_DOUBLE_EQ(d.teleop().target()[0], 1.5);
  EXPECT_DOUBLE_EQ(d.teleop().target()[1], 0.25);
}
