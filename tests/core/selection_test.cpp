#include "core/selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace scaffold::core;

TEST(Routing, FourCases) {
  const int N = 3;
  // Primitive, strong: its own dataset. Primitive, weak: its feedback dataset.
  EXPECT_EQ(routeTarget(1, true, N, 2), 1);
  EXPECT_EQ(routeTarget(1, false, N, 2), 4);
  // Feedback policy, strong or weak: always its own dataset.
  EXPECT_EQ(routeTarget(5, true, N, 2), 5);
  EXPECT_EQ(routeTarget(5, false, N, 2), 5);
  // Phase 1: the executing policy's dataset.
  EXPECT_EQ(routeTarget(0, false, N, 1), 0);
}

TEST(Selection, SeparatedClustersAreSelected) {
  std::mt19937 g(3);
  std::normal_distribution<double> n(0, 0.3);
  std::vector<ObsMatrix> sets(3, ObsMatrix(100, kObsDim));
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 100; ++i)
      for (int k = 0; k < kObsDim; ++k) sets[static_cast<std::size_t>(c)](i, k) = n(g) + (k == 3 ? 2.0 * c : 0.0);
  ObsMatrix empty(0, kObsDim);
  std::vector<const ObsMatrix*> ptrs = {&sets[0], &empty, &sets[1], &sets[2]};
  for (int c = 0; c < 3; ++c) {
    Obs z = Obs::Zero();
    z[3] = 2.0 * c;
    const int expect = c == 0 ? 0 : c + 1;  // index 1 is the empty dataset
    std::vector<double> w;
    EXPECT_EQ(selectDataset(ptrs, z, InvBandwidth::Ones(), 5, &w), expect);
    EXPECT_TRUE(std::isinf(w[1]) && w[1] < 0);
  }
}

TEST(Selection, TopKSumMatchesHandComputation) {
  ObsMatrix Z = ObsMatrix::Zero(3, kObsDim);
  Z(0, 0) = 1, Z(1, 0) = 2, Z(2, 0) = 3;
  // k = 2 largest kernels at z = 0: e^-1 + e^-4.
  EXPECT_NEAR(selectionLogWeight(Z, Obs::Zero(), InvBandwidth::Ones(), 2), std::log(std::exp(-1) + std::exp(-4)),
              1e-12);
  // Far away the log weight is still finite and ordered.
  Obs far = Obs::Zero();
  far[0] = 1e4;
  EXPECT_TRUE(std::isfinite(selectionLogWeight(Z, far, InvBandwidth::Ones(), 5)));
}

TEST(Selection, AllEmptyGivesMinusOne) {
  ObsMatrix empty(0, kObsDim);
  EXPECT_EQ(selectDataset({&empty, &empty}, Obs::Zero(), InvBandwidth::Ones(), 5), -1);
}
