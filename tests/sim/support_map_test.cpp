#include "sim/support_map.h"

#include <gtest/gtest.h>

#include "sim/demonstrator.h"
#include "test_util.h"

using namespace scaffold;

namespace {
// A learner whose "straight" primitive has one demonstration of its region.
core::Learner straightLearner(const sim::Track& t, const sim::Camera& cam) {
  core::Learner l({"left", "straight", "right"}, {});
  const sim::Course c = sim::courseFor(t, core::CourseId::region("straight"));
  sim::Demonstrator dm(t, c, 1);
  core::Dataset d;
  for (const auto& s : sim::runEpisode(t, cam, c, dm, 1).trace) d.points.push_back({s.z, s.a, {}});
  l.setDataset(1, d);
  l.update();
  return l;
}
}  // namespace

TEST(SupportMap, CoversTheCourseAtTheSpeedAndIsDeterministic) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const core::Learner l = straightLearner(t, cam);
  const sim::Course full = sim::courseFor(t, core::CourseId::full());
  sim::SupportMapConfig cfg;
  cfg.speed = 1.5;
  const auto m = sim::supportMap(t, cam, l, full, cfg);
  // One sample per 1.5/30 m step from the start line to the finish line.
  EXPECT_EQ(m.size(), static_cast<std::size_t>(std::floor(full.length() / (1.5 / 30))) + 1);
  EXPECT_DOUBLE_EQ(m.front().s, full.s_start);
  EXPECT_LE(m.back().s, full.s_end);
  const auto again = sim::supportMap(t, cam, l, full, cfg);
  ASSERT_EQ(again.size(), m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(again[i].nn_distance, m[i].nn_distance);
    EXPECT_EQ(again[i].support_level, m[i].support_level);
  }
  for (const auto& s : m) EXPECT_EQ(s.selected, 1);  // the only dataset with data
}

TEST(SupportMap, SupportIsStrongerOnTheDemonstratedRegion) {
  // Data from the straight only: along the straight region the support is better (a lower
  // level) than along the turns, which nobody demonstrated.
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const core::Learner l = straightLearner(t, cam);
  sim::SupportMapConfig cfg;
  cfg.speed = 0.8;  // about the demonstrator's speed on the straight
  const auto m = sim::supportMap(t, cam, l, sim::courseFor(t, core::CourseId::full()), cfg);
  const sim::Region* st = t.region("straight");
  const sim::Region* lt = t.region("left");
  ASSERT_TRUE(st && lt);
  double on = 0, off = 0;
  int n_on = 0, n_off = 0;
  for (const auto& s : m) {
    if (s.s > st->from + 2 && s.s < st->to - 2) on += s.nn_distance, ++n_on;
    if (s.s > lt->from + 1 && s.s < lt->to - 1) off += s.nn_distance, ++n_off;
  }
  ASSERT_GT(n_on, 10);
  ASSERT_GT(n_off, 10);
  EXPECT_LT(on / n_on, off / n_off);
}

TEST(SupportMap, EmptyLearnerAndBadSpeed) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const core::Learner empty({"left", "straight", "right"}, {});
  EXPECT_TRUE(sim::supportMap(t, cam, empty, sim::courseFor(t, core::CourseId::full())).empty());
  sim::SupportMapConfig bad;
  bad.speed = 0;
  EXPECT_THROW(sim::supportMap(t, cam, empty, sim::courseFor(t, core::CourseId::full()), bad), std::invalid_argument);
}
