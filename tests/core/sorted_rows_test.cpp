#include "core/sorted_rows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace scaffold::core;

namespace {
ObsMatrix randomRows(int n, unsigned seed) {
  std::mt19937 g(seed);
  std::normal_distribution<double> d(0, 1);
  ObsMatrix Z(n, kObsDim);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < kObsDim; ++k) Z(i, k) = d(g) * (k + 1);
  return Z;
}
}  // namespace

TEST(SortedRows, RowsAreTheStoredOnesInColumnOrderWithTiesInStoredOrder) {
  ObsMatrix Z = randomRows(200, 1);
  for (int i = 0; i < 200; i += 7) Z(i, 2) = 0.5;  // ties
  const SortedRows r(Z, 2);
  ASSERT_EQ(r.rows(), 200u);
  const kernel::Columns c = r.columns(0, r.rows());
  for (std::size_t i = 0; i < r.rows(); ++i) {
    for (int k = 0; k < kObsDim; ++k) EXPECT_EQ(c.z[k][i], Z(static_cast<Eigen::Index>(r.storedRow(i)), k));
    if (i > 0) {
      ASSERT_LE(c.z[2][i - 1], c.z[2][i]);
      if (c.z[2][i - 1] == c.z[2][i]) {
        EXPECT_LT(r.storedRow(i - 1), r.storedRow(i));
      }
    }
  }
}

TEST(SortedRows, TheWindowHoldsEveryRowWhoseTermIsWithinTheBound) {
  // Checked against the term of every row computed here: each row with s (z_c - q_c)^2 <= bound
  // is inside [lo, hi), and the window is not much wider than those rows.
  const ObsMatrix Z = randomRows(3000, 2);
  const SortedRows r(Z, 4);
  std::mt19937 g(3);
  std::uniform_real_distribution<double> q(-8, 8), b(0.0, 3.0);
  for (int t = 0; t < 200; ++t) {
    const double qc = q(g), s = 0.37, bound = t == 0 ? 0.0 : b(g);
    const auto [lo, hi] = r.window(qc, s, bound);
    ASSERT_LE(lo, hi);
    ASSERT_LE(hi, r.rows());
    std::size_t within = 0;
    for (std::size_t i = 0; i < r.rows(); ++i) {
      const double d = r.columns(0, r.rows()).z[4][i] - qc;
      if (s * (d * d) <= bound) {
        ++within;
        ASSERT_TRUE(i >= lo && i < hi) << "row " << i << " of window [" << lo << ", " << hi << ")";
      }
    }
    EXPECT_LE(hi - lo, within + 2);
  }
}

TEST(SortedRows, RowsThatAreNotANumberComeLastOutsideEveryWindow) {
  ObsMatrix Z = randomRows(50, 4);
  Z(3, 1) = std::numeric_limits<double>::quiet_NaN();
  Z(40, 1) = std::numeric_limits<double>::quiet_NaN();
  const SortedRows r(Z, 1);
  ASSERT_EQ(r.rows(), 50u);
  EXPECT_EQ(r.storedRow(48), 3u);
  EXPECT_EQ(r.storedRow(49), 40u);
  const auto [lo, hi] = r.window(0.0, 1e-12, 1e300);  // every number is within this
  EXPECT_EQ(lo, 0u);
  EXPECT_EQ(hi, 48u);
}

TEST(SortedRows, TheNarrowestColumnIsTheWidestInTheMetric) {
  ObsMatrix Z = randomRows(500, 5);  // column k has a standard deviation of about k + 1
  InvBandwidth s = InvBandwidth::Ones();
  EXPECT_EQ(SortedRows::narrowestColumn(Z, s), 5);
  s[1] = 100;  // 100 * 2^2 beats 1 * 6^2
  EXPECT_EQ(SortedRows::narrowestColumn(Z, s), 1);
  EXPECT_EQ(SortedRows::narrowestColumn(Z, InvBandwidth::Zero()), -1);
  EXPECT_EQ(SortedRows::narrowestColumn(Z.topRows(1), s), -1);
  const SortedRows none(Z, -1);
  EXPECT_EQ(none.column(), -1);
  EXPECT_EQ(none.rows(), 0u);
}
