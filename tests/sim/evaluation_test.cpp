#include "sim/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/demonstrator.h"
#include "test_util.h"

#define PINNED_EVAL \
  {{7.7764243775552586, 1.0347336250313333}, {13.711108646854399, 1.012501772244969}, {5.287958525012618, 1.0045372374124286}}
#define PINNED_STEPS {150, 259, 102}

using namespace scaffold;

TEST(Evaluation, ResultsDoNotDependOnThreads) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  core::Learner l({"left", "straight", "right"}, {});
  core::Dataset d;
  const sim::Course c = sim::courseFor(t, core::CourseId::region("left"));
  for (int k = 0; k < 2; ++k) {
    sim::Demonstrator dm(t, c, k);
    for (const auto& s : sim::runEpisode(t, cam, c, dm, k).trace) d.points.push_back({s.z, s.a, {}});
  }
  l.setDataset(0, d);
  l.update();
  const auto a = sim::evaluatePolicy(t, l, core::PolicyId::dataset(0), c, 6, 5, 1), b = sim::evaluatePolicy(t, l, core::PolicyId::dataset(0), c, 6, 5, 2);
  ASSERT_EQ(a.size(), 6u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].metrics.completion, b[i].metrics.completion);
    EXPECT_EQ(a[i].metrics.speed_mean, b[i].metrics.speed_mean);
  }
}

TEST(Evaluation, SummaryStatistics) {
  std::vector<sim::RunResult> runs(3);
  runs[0].metrics.completion = 100, runs[0].metrics.complete = true, runs[0].metrics.time = 10, runs[0].metrics.speed_mean = 1;
  runs[1].metrics.completion = 50, runs[1].metrics.time = 4, runs[1].metrics.speed_mean = 2;
  runs[2].metrics.completion = 100, runs[2].metrics.complete = true, runs[2].metrics.time = 12, runs[2].metrics.speed_mean = 3;
  const sim::Summary s = sim::summarize(runs);
  EXPECT_NEAR(s.completion_mean, 250.0 / 3, 1e-12);
  EXPECT_NEAR(s.speed_mean, 2.0, 1e-12);
  EXPECT_NEAR(s.speed_mean_std, 1.0, 1e-12);
  ASSERT_TRUE(s.efficiency_mean.has_value());
  EXPECT_NEAR(*s.efficiency_mean, 11.0, 1e-12);
  ASSERT_TRUE(s.efficiency_std.has_value());
  EXPECT_NEAR(*s.efficiency_std, std::sqrt(2.0), 1e-12);  // times 10 and 12: sd (n − 1) = √2
  EXPECT_EQ(s.complete, 2);
  // One complete run has a mean time but no spread (it was reported as 0).
  const sim::Summary one = sim::summarize({runs[0], runs[1]});
  ASSERT_TRUE(one.efficiency_mean.has_value());
  EXPECT_EQ(*one.efficiency_mean, 10.0);
  EXPECT_FALSE(one.efficiency_std.has_value());
  runs.erase(runs.begin());
  runs.erase(runs.begin() + 1);
  EXPECT_FALSE(sim::summarize(runs).efficiency_mean.has_value());
}

TEST(Evaluation, ProgressCountsRunsAndCancelStops) {
  const sim::Track& t = test::paperTrack();
  core::Learner l({"left", "straight", "right"}, {});
  core::Dataset d;
  d.points.push_back({core::Obs::Zero(), core::Act(0.5, 0.0), {}});
  l.setDataset(1, d);
  l.update();
  const sim::Course c = sim::courseFor(t, core::CourseId::region("straight"));
  std::atomic<int> done{0};
  std::atomic<bool> cancel{false};
  const auto runs = sim::evaluatePolicy(t, l, core::PolicyId::dataset(1), c, 3, 2, 2, {}, nullptr, {&done, &cancel});
  EXPECT_EQ(runs.size(), 3u);
  EXPECT_EQ(done.load(), 3);
  cancel = true;
  done = 0;
  EXPECT_THROW(sim::evaluatePolicy(t, l, core::PolicyId::dataset(1), c, 3, 2, 1, {}, nullptr, {&done, &cancel}), core::Cancelled);
  EXPECT_EQ(done.load(), 0);  // set before the start: no execution ran
}

TEST(Evaluation, AFailingRunIsAnErrorForTheCallerWithAnyNumberOfJobs) {
  // A stale policy cannot drive (the learner refuses to predict): with 2 jobs the runs fail
  // on worker threads, and the caller gets the learner's error, not a terminated process.
  const sim::Track& t = test::paperTrack();
  core::Learner l({"left", "straight", "right"}, {});
  core::Dataset d;
  d.points.push_back({core::Obs::Zero(), core::Act(0.5, 0.0), {}});
  l.setDataset(1, d);  // not updated: stale
  const sim::Course c = sim::courseFor(t, core::CourseId::region("straight"));
  for (int jobs : {1, 2}) EXPECT_THROW(sim::evaluatePolicy(t, l, core::PolicyId::dataset(1), c, 4, 2, jobs), core::StalePolicy) << jobs;
}

// Pinned: a scaffolded policy learned from scripted demonstrations (tuned bandwidths, the
// search of docs/learner.md), evaluated on the full track. The values were taken from the
// kernels as they are and re-taken when the bandwidth search changed; an optimisation that
// reorders sums may change their last bits, but must not move these closed-loop results beyond
// 1e-9.
TEST(EvaluationPinned, ScaffoldedResultsUnchangedBySpeedWork) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  core::Learner l({"left", "straight", "right"}, {});
  const char* regions[] = {"left", "straight", "right"};
  for (int j = 0; j < 3; ++j) {
    core::Dataset d;
    const sim::Course c = sim::courseFor(t, core::CourseId::region(regions[j]));
    for (int k = 0; k < 2; ++k) {
      sim::Demonstrator dm(t, c, static_cast<std::uint64_t>(k + 10 * j));
      for (const auto& s : sim::runEpisode(t, cam, c, dm, static_cast<std::uint64_t>(k + 10 * j)).trace)
        d.points.push_back({s.z, s.a, {}});
    }
    l.setDataset(j, d);
  }
  l.update();
  const auto runs = sim::evaluatePolicy(t, l, core::PolicyId::scaffold(), sim::courseFor(t, core::CourseId::full()), 3, 7, 2);
  const double want[3][2] = PINNED_EVAL;
  const int want_steps[3] = PINNED_STEPS;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_NEAR(runs[i].metrics.completion, want[i][0], 1e-9 * want[i][0]) << i;
    EXPECT_NEAR(runs[i].metrics.speed_mean, want[i][1], 1e-9 * want[i][1]) << i;
    EXPECT_EQ(runs[i].metrics.steps, want_steps[i]) << i;
  }
}
