#include "sim/features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

using namespace scaffold;

namespace {
// Observation after a few frames at the centreline pose at arc length s, noise free.
sim::EdgeFit fitAt(double s) {
  const sim::Track& t = test::paperTrack();
  sim::CameraConfig cc;
  cc.noise_sd = 0;
  const sim::Camera cam(t, cc);
  sim::FeatureExtractor fx(t.width());
  sim::Rng rng(1);
  for (int k = 0; k < 4; ++k) {
    const sim::Pose p = t.poseAt(s + k * 0.03);
    fx.update(cam.capture(p, rng), p, core::Act(1.0, 0.0));
  }
  return fx.lastFit();
}
}  // namespace

TEST(Features, CubicFitRecoversAPolynomial) {
  std::vector<cv::Point2d> pts;
  for (double x = 0.5; x <= 5.0; x += 0.1) pts.emplace_back(x, 0.01 * x * x * x - 0.2 * x * x + 0.3 * x - 0.7);
  const sim::EdgeFit f = sim::fitCubic(pts, 0.0);
  EXPECT_NEAR(f.a, 0.01, 1e-9);
  EXPECT_NEAR(f.b, -0.2, 1e-9);
  EXPECT_NEAR(f.c, 0.3, 1e-9);
  EXPECT_NEAR(f.d, -0.7, 1e-9);
}

TEST(Features, CurvatureSignFollowsLeftAndRightArcs) {
  // Inside the left arc (s 11.7-16.4), the right arc (27.4-32.1) and on the long straight.
  const sim::EdgeFit left = fitAt(13.0), right = fitAt(28.5), straight = fitAt(49.0);
  EXPECT_GT(left.b, 0.05);
  EXPECT_LT(right.b, -0.05);
  EXPECT_LT(std::abs(straight.b), 0.02);
  // The right edge lies 0.75 m to the right of a centred robot.
  EXPECT_NEAR(straight.d, -0.75, 0.05);
  EXPECT_NEAR(straight.c, 0.0, 0.05);
}

TEST(Features, ObservationCarriesMeasuredVelocity) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  sim::FeatureExtractor fx(t.width());
  sim::Rng rng(2);
  const core::Obs z = fx.update(cam.capture(t.poseAt(49.0), rng), t.poseAt(49.0), core::Act(1.3, -0.4));
  EXPECT_EQ(z[0], 1.3);
  EXPECT_EQ(z[1], -0.4);
}

TEST(Features, TooFewPointsHoldThePreviousFit) {
  sim::FeatureExtractor fx(1.5);
  const core::Obs z = fx.update(sim::CameraFrame{}, sim::Pose{}, core::Act(0, 0));
  EXPECT_TRUE(fx.lastFit().held);
  EXPECT_EQ(z[5], -0.75);
}
