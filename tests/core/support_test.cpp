#include "core/support.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scaffold::core;

TEST(Support, NearestNeighbourDistancesOnALine) {
  // Points at x = 0, 1, 3, 7: 1-NN distances 1, 1, 2, 4.
  ObsMatrix Z = ObsMatrix::Zero(4, kObsDim);
  Z(1, 0) = 1, Z(2, 0) = 3, Z(3, 0) = 7;
  const auto d = nearestNeighbourDistances(Z, InvBandwidth::Ones());
  ASSERT_EQ(d.size(), 4u);
  EXPECT_DOUBLE_EQ(d[0], 1);
  EXPECT_DOUBLE_EQ(d[1], 1);
  EXPECT_DOUBLE_EQ(d[2], 2);
  EXPECT_DOUBLE_EQ(d[3], 4);
  // Scaled metric: s = 4 on x doubles every distance.
  InvBandwidth s = InvBandwidth::Ones();
  s[0] = 4;
  EXPECT_DOUBLE_EQ(nearestNeighbourDistances(Z, s)[3], 8);
}

TEST(Support, PoissonThresholdsOnKnownSet) {
  // Distances 0.5, 1, 1.5, 12.5 over 50 bins of [0, 12.5]: width 0.25 (exact in binary),
  // bin indices 2, 4, 6 and 49 (12.5 / 0.25 = 50 clamps to the last bin).
  // lambda = 61 / 4 = 15.25; mu = lambda * w; sigma = sqrt(lambda) * w.
  SupportConfig cfg;
  const SupportModel m = fitSupport({0.5, 1.0, 1.5, 12.5}, cfg);
  EXPECT_DOUBLE_EQ(m.bin_width, 0.25);
  EXPECT_DOUBLE_EQ(m.lambda, 15.25);
  EXPECT_DOUBLE_EQ(m.mu, 3.8125);
  EXPECT_NEAR(m.sigma, std::sqrt(15.25) * 0.25, 1e-15);
  EXPECT_NEAR(m.threshold(5), 3.8125 + 5 * std::sqrt(15.25) * 0.25, 1e-12);
  EXPECT_TRUE(m.strong(m.threshold(5) - 1e-9));
  EXPECT_FALSE(m.strong(m.threshold(5)));
  EXPECT_EQ(m.level(0.0), 0);
  EXPECT_EQ(m.level(m.threshold(1) + 1e-9), 1);
  EXPECT_EQ(m.level(m.threshold(3) + 1e-9), 2);
  EXPECT_EQ(m.level(m.threshold(5) + 1e-9), 3);
}

TEST(Support, DegenerateSetsAreWeakEverywhere) {
  const SupportModel none = fitSupport({}, {});
  EXPECT_FALSE(none.strong(0.0));
  const SupportModel same = fitSupport({0, 0, 0}, {});
  EXPECT_FALSE(same.strong(0.0));
  EXPECT_EQ(same.level(1.0), 3);
}

TEST(Support, DuplicatePointsHaveZeroDistance) {
  ObsMatrix Z = ObsMatrix::Zero(3, kObsDim);
  Z(2, 0) = 5;
  const auto d = nearestNeighbourDistances(Z, InvBandwidth::Ones());
  EXPECT_DOUBLE_EQ(d[0], 0);
  EXPECT_DOUBLE_EQ(d[1], 0);
  EXPECT_DOUBLE_EQ(d[2], 5);
}
