#include "core/support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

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

// Duplicates (a robot standing still): the distances equal a brute-force computation, on a
// set where some rows appear once, twice and many times.
TEST(Support, NearestNeighbourDistancesWithDuplicatesMatchBruteForce) {
  const int n = 300;
  ObsMatrix Z(n, kObsDim);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < kObsDim; ++k) Z(i, k) = std::sin(0.7 * (i % 97) + 1.3 * k) * (k + 1);  // rows repeat every 97
  for (int i = 250; i < n; ++i) Z.row(i) = Z.row(0);  // one row many times
  Z.row(96) << 9, 9, 9, 9, 9, 9;                        // and one alone, far away
  Z.row(193) = Z.row(96) + ObsMatrix::Constant(1, kObsDim, 1e-3);
  InvBandwidth s;
  s << 1, 2, 0.5, 3, 1, 0.25;
  const auto d = nearestNeighbourDistances(Z, s);
  ASSERT_EQ(d.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double best = 1e300;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      double acc = 0;
      for (int k = 0; k < kObsDim; ++k) {
        const double diff = (Z(i, k) - Z(j, k)) * std::sqrt(s[k]);
        acc += diff * diff;
      }
      best = std::min(best, acc);
    }
    EXPECT_NEAR(d[static_cast<std::size_t>(i)], std::sqrt(best), 1e-12) << "row " << i;
  }
  EXPECT_EQ(d[0], 0.0);
  EXPECT_NEAR(d[96], std::sqrt(1e-6 * s.sum()), 1e-12);
}

// Practice runs: laps of one loop with noise, and a jump between runs. A point's nearest
// neighbour is often on another lap rather than next in time (the search's starting bound),
// and the distances are exactly brute force's (scaled first, summed in dimension order).
TEST(Support, NearestNeighbourDistancesAlongLapsAreExact) {
  const int n = 3000;
  ObsMatrix Z(n, kObsDim);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.01);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i % 700) / 700.0 + (i >= 2100 ? 3.0 : 0.0);  // the last run starts elsewhere
    for (int k = 0; k < kObsDim; ++k) Z(i, k) = std::sin(t * (1 + k % 3) + k) + noise(rng);
  }
  InvBandwidth s;
  s << 4, 1, 0.5, 2, 1, 8;
  const auto d = nearestNeighbourDistances(Z, s, 2);
  ASSERT_EQ(d.size(), static_cast<std::size_t>(n));
  int elsewhere = 0;  // points whose nearest neighbour is not next to them in time
  for (int i = 0; i < n; ++i) {
    double best = HUGE_VAL;
    int arg = -1;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      double acc = 0;
      for (int k = 0; k < kObsDim; ++k) {
        const double diff = Z(i, k) * std::sqrt(s[k]) - Z(j, k) * std::sqrt(s[k]);
        acc += diff * diff;
      }
      if (acc < best) best = acc, arg = j;
    }
    elsewhere += std::abs(arg - i) > 1;
    ASSERT_EQ(d[static_cast<std::size_t>(i)], std::sqrt(best)) << "row " << i;
  }
  EXPECT_GT(elsewhere, n / 4);
}

// 150,000 identical points: O(n^2) before (20,000 took 2 s), now a sort. Guarded by the ctest
// TIMEOUT; the speed is in BM_ImportIdentical.
TEST(Support, LinearTimeForIdenticalPoints) {
  ObsMatrix Z(150'000, kObsDim);
  for (Eigen::Index i = 0; i < Z.rows(); ++i) Z.row(i) << 0.5, 0.1, 0.01, 0.2, -0.3, -0.75;
  const auto d = nearestNeighbourDistances(Z, InvBandwidth::Ones());
  EXPECT_EQ(*std::max_element(d.begin(), d.end()), 0.0);
  const SupportModel m = fitSupport(d, SupportConfig{});
  EXPECT_TRUE(std::isfinite(m.mu) && std::isfinite(m.sigma));
}
