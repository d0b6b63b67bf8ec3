#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_util.h"

using namespace scaffold;

namespace {
sim::WorldConfig noiseFree() {
  sim::WorldConfig c;
  c.noise_v_sd = c.noise_omega_sd = 0;
  return c;
}
}  // namespace

TEST(World, NoiseFreeDynamicsMatchClosedForm) {
  sim::World w(test::paperTrack(), noiseFree());
  sim::Rng rng(1);
  const sim::Pose p0{0.0, 0.0, std::numbers::pi};
  w.reset(p0);
  const double v = 1.2, om = 0.6, dt = 1.0 / 30;
  const int N = 60;
  for (int k = 0; k < N; ++k) w.step(core::Act(v, om), rng);
  // Euler recursion of Eq. 3: x_N = x_0 + v dt sum_k cos(theta_0 + k om dt).
  double x = p0.x, y = p0.y;
  for (int k = 0; k < N; ++k) x += v * dt * std::cos(p0.theta + k * om * dt), y += v * dt * std::sin(p0.theta + k * om * dt);
  const sim::Pose p = w.pose();
  EXPECT_NEAR(p.x, x, 2e-4);  // Box2D is single precision
  EXPECT_NEAR(p.y, y, 2e-4);
  EXPECT_NEAR(p.theta, p0.theta + N * om * dt, 1e-5);
  // And close to the continuous circle of radius v / om.
  const double R = v / om, th = N * om * dt;
  const double cx = p0.x + R * std::sin(p0.theta) * -1, cy = p0.y + R * std::cos(p0.theta);
  EXPECT_NEAR(std::hypot(p.x - cx, p.y - cy), R, 0.03);
  EXPECT_NEAR(std::atan2(p.y - cy, p.x - cx), std::atan2(p0.y - cy, p0.x - cx) + th, 0.03);
}

TEST(World, ActionsAreClampedToTheLimits) {
  sim::World w(test::paperTrack(), noiseFree());
  sim::Rng rng(1);
  w.reset({0, 0, std::numbers::pi});
  w.step(core::Act(10.0, -9.0), rng);
  EXPECT_DOUBLE_EQ(w.measuredVelocity()[0], 3.5);
  EXPECT_DOUBLE_EQ(w.measuredVelocity()[1], -5.0);
}

TEST(World, ActuationNoiseHasTheSpecifiedVariance) {
  sim::World w(test::paperTrack());
  sim::Rng rng(9);
  w.reset({0, 0, std::numbers::pi});
  double s = 0, ss = 0;
  const int N = 20000;
  for (int k = 0; k < N; ++k) {
    w.reset({0, 0, std::numbers::pi});
    w.step(core::Act(1.0, 0.0), rng);
    const double e = w.measuredVelocity()[0] - 1.0;
    s += e, ss += e * e;
  }
  EXPECT_NEAR(s / N, 0.0, 0.005);
  EXPECT_NEAR(ss / N, 0.01, 0.0005);  // variance 0.01
}

TEST(World, LeavingTheTrackIsDetectedWhenTheBorderIsCrossed) {
  sim::World w(test::paperTrack(), noiseFree());
  sim::Rng rng(1);
  // Start on the centreline of the first straight (heading west) and drive north, straight
  // at the left collision border 0.45 m away: crossed during step 14 (0.45 / (1/30) = 13.5).
  w.reset({-2.0, 0.0, std::numbers::pi / 2});
  int k = 0;
  while (w.step(core::Act(1.0, 0.0), rng)) ++k;
  EXPECT_EQ(k + 1, 14);
  EXPECT_TRUE(w.offTrack());
  EXPECT_GT(w.pose().y, 0.45);
  // The border was met halfway through that step: 13.5 steps of 1/30 m.
  EXPECT_NEAR(w.crossingFraction(), 0.5, 1e-3);
}
