// The features separate the three primitives (paper section 3.3.1): a classifier trained on
// demonstrations of each region labels held-out demonstrations' points correctly.
#include "sim/policy.h"

#include <gtest/gtest.h>

#include "core/selection.h"
#include "core/tuning.h"
#include "sim/demonstrator.h"
#include "test_util.h"

using namespace scaffold;

namespace {
core::Dataset demos(const sim::Track& t, const sim::Camera& cam, const std::string& region, std::uint64_t first, int n) {
  core::Dataset d;
  const sim::Course c = sim::courseFor(t, core::CourseId::region(region));
  for (int k = 0; k < n; ++k) {
    sim::Demonstrator dm(t, c, first + static_cast<std::uint64_t>(k));
    const auto r = sim::runEpisode(t, cam, c, dm, 1000 + first + static_cast<std::uint64_t>(k));
    EXPECT_EQ(r.outcome, core::Outcome::Success);
    for (const auto& s : r.trace) d.points.push_back({s.z, s.a, {}});
  }
  return d;
}
}  // namespace

TEST(Policy, FeaturesSeparateThePrimitives) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  const std::vector<std::string> regions = {"left", "straight", "right"};
  std::vector<core::Dataset> train, test;
  for (const auto& r : regions) train.push_back(demos(t, cam, r, 0, 3)), test.push_back(demos(t, cam, r, 50, 2));
  const core::InvBandwidth s = core::tuneClassification({&train[0], &train[1], &train[2]}, 5, {});
  std::vector<core::ObsMatrix> Z;
  for (const auto& d : train) Z.push_back(core::observationMatrix(d));
  std::vector<const core::ObsMatrix*> ptrs = {&Z[0], &Z[1], &Z[2]};
  int right = 0, total = 0;
  for (int c = 0; c < 3; ++c)
    for (const auto& p : test[static_cast<std::size_t>(c)].points) {
      right += core::selectDataset(ptrs, p.z, s, 5) == c;
      ++total;
    }
  const double acc = static_cast<double>(right) / total;
  RecordProperty("accuracy", std::to_string(acc));
  std::printf("held-out primitive classification accuracy: %.3f (%d points)\n", acc, total);
  // Measured 0.802 (chance: 0.33). Part of each turn region is straight lead-in and lead-out,
  // so a perfect curvature classifier could not reach 1.
  EXPECT_GT(acc, 0.75);
}

TEST(Policy, DatasetPolicyDrivesLikeItsDemonstrations) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  core::Learner l({"left", "straight", "right"}, {});
  l.setDataset(1, demos(t, cam, "straight", 0, 3));
  l.update();
  sim::LearnedPolicy p(l, core::PolicyId::dataset(1));
  const auto r = sim::runEpisode(t, cam, sim::courseFor(t, core::CourseId::region("straight")), p, 99);
  EXPECT_GT(r.metrics.completion, 50);
  for (const auto& s : r.trace) EXPECT_EQ(s.selected, 1);
}
