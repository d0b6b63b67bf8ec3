#include "core/lwl.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scaffold::core;

namespace {
Dataset threePoints() {
  Dataset d;
  DataPoint p;
  p.z = Obs::Zero();
  p.a = Act(1.0, 0.0);
  d.points.push_back(p);
  p.z = Obs::Zero();
  p.z[0] = 1.0;
  p.a = Act(2.0, 1.0);
  d.points.push_back(p);
  p.z = Obs::Zero();
  p.z[1] = 2.0;
  p.a = Act(0.0, -1.0);
  d.points.push_back(p);
  return d;
}
}  // namespace

TEST(Lwl, MatchesHandComputedWeights) {
  LwlModel m;
  InvBandwidth s = InvBandwidth::Ones();
  s[1] = 0.5;
  m.build(threePoints(), s);
  Obs z = Obs::Zero();
  z[0] = 0.5;
  // d = (0.25, 0.25, 0.25 + 0.5*4 = 2.25); weights e^-d normalised.
  const double w0 = std::exp(-0.25), w1 = std::exp(-0.25), w2 = std::exp(-2.25), W = w0 + w1 + w2;
  const LwlPrediction p = m.predict(z);
  EXPECT_NEAR(p.a[0], (w0 * 1 + w1 * 2 + w2 * 0) / W, 1e-12);
  EXPECT_NEAR(p.a[1], (w0 * 0 + w1 * 1 + w2 * -1) / W, 1e-12);
  EXPECT_NEAR(p.nn_distance, 0.5, 1e-12);
}

TEST(Lwl, FarQueryGivesNearestNeighbourActionFinite) {
  LwlModel m;
  m.build(threePoints(), InvBandwidth::Ones());
  Obs z = Obs::Zero();
  z[0] = 1e6;  // exp(-1e12) underflows: without log-sum-exp this would be 0/0
  const LwlPrediction p = m.predict(z);
  ASSERT_TRUE(std::isfinite(p.a[0]) && std::isfinite(p.a[1]));
  EXPECT_DOUBLE_EQ(p.a[0], 2.0);
  EXPECT_DOUBLE_EQ(p.a[1], 1.0);
  EXPECT_EQ(p.nn_index, 1);
}

TEST(Lwl, EmptyModelHasInfiniteDistance) {
  LwlModel m;
  m.build(Dataset{}, InvBandwidth::Ones());
  EXPECT_TRUE(std::isinf(m.predict(Obs::Zero()).nn_distance));
}

TEST(Lwl, ScaledDistancesUseDiagonalMetric) {
  ObsMatrix Z(1, kObsDim);
  Z << 1, 2, 3, 4, 5, 6;
  InvBandwidth s;
  s << 1, 2, 3, 4, 5, 6;
  Eigen::ArrayXd d;
  scaledSquaredDistances(Z, Obs::Zero(), s, d);
  EXPECT_DOUBLE_EQ(d[0], 1 + 8 + 27 + 64 + 125 + 216);
}
