#include "core/selection.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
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

TEST(Selection, AHintChangesNothingButKeepsTheNearestRows) {
  // Queries along a path through datasets laid out as laps: with a hint carried from query to
  // query (and with a stale one: rows of another dataset, rows beyond the end) the selection
  // and every log weight are the same, to the bit, as without, also when the hinted search
  // looks only at a window of the rows sorted by a column; the hint then holds the k nearest
  // rows of each dataset.
  std::mt19937 g(5);
  std::normal_distribution<double> n(0, 0.05);
  std::vector<ObsMatrix> sets;
  for (int c = 0; c < 3; ++c) {
    ObsMatrix Z(700 + 300 * c, kObsDim);
    for (Eigen::Index i = 0; i < Z.rows(); ++i) {
      const double t = 0.03 * static_cast<double>(i);
      for (int k = 0; k < kObsDim; ++k) Z(i, k) = n(g);
      Z(i, 0) += std::cos(t + c), Z(i, 1) += std::sin(t + c), Z(i, 3) += 0.3 * c;
    }
    sets.push_back(Z);
  }
  std::vector<const ObsMatrix*> ptrs = {&sets[0], &sets[1], &sets[2]};
  const InvBandwidth s = InvBandwidth::Constant(4.0);
  // Sorted copies by another column each; the third dataset's is of another dataset (its row
  // count differs), which selection must not use.
  const std::vector<SortedRows> sorted_rows = {SortedRows(sets[0], 1), SortedRows(sets[1], 3), SortedRows(sets[0], 0)};
  const std::vector<const SortedRows*> sorted = {&sorted_rows[0], &sorted_rows[1], &sorted_rows[2]};
  SelectionHint carried, stale, windowed;
  stale.rows = {{1, 2, 3, 4, 5}, {999999, 0, 1, 2, 3}, {7}};
  int changes = 0, last = -1;
  for (int step = 0; step < 400; ++step) {
    Obs z = Obs::Zero();
    z[0] = std::cos(0.02 * step), z[1] = std::sin(0.02 * step), z[3] = 0.6 * std::sin(0.01 * step) + 0.3;
    std::vector<double> plain, hinted, from_stale;
    const int a = selectDataset(ptrs, z, s, 5, &plain);
    const int b = selectDataset(ptrs, z, s, 5, &hinted, &carried);
    SelectionHint st = stale;
    const int c = selectDataset(ptrs, z, s, 5, &from_stale, &st);
    std::vector<double> in_window;
    const int d = selectDataset(ptrs, z, s, 5, &in_window, &windowed, &sorted);
    ASSERT_EQ(a, b);
    ASSERT_EQ(a, c);
    ASSERT_EQ(a, d);
    ASSERT_EQ(carried.rows, windowed.rows) << "step " << step;  // stored rows, not sorted ones
    for (std::size_t j = 0; j < ptrs.size(); ++j) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(plain[j]), std::bit_cast<std::uint64_t>(hinted[j])) << "step " << step;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(plain[j]), std::bit_cast<std::uint64_t>(from_stale[j])) << "step " << step;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(plain[j]), std::bit_cast<std::uint64_t>(in_window[j])) << "step " << step;
      // The hint's rows are 5 distinct rows whose kernel values sum to the weight.
      ASSERT_EQ(carried.rows[j].size(), 5u);
      double sum = 0;
      for (std::size_t r : carried.rows[j]) {
        const Eigen::Index i = static_cast<Eigen::Index>(r);
        sum += std::exp(-((ptrs[j]->row(i).transpose() - z).array().square() * s.array()).sum());
      }
      ASSERT_NEAR(std::log(sum), plain[j], 1e-9);
    }
    changes += a != last, last = a;
  }
  EXPECT_GT(changes, 1);  // the path crosses from one dataset's region to another's
}

TEST(Selection, ASortedWindowIsNotUsedWhereItsTermsCouldUnderflow) {
  // Values about 1e-162 from the query: their squares round to 0 in the kernel's distance
  // although the window's arithmetic says they lie beyond the bound. Row 1 is at distance 0 to
  // z = 0 (its only value, 1e-162, squares to 0); the hint from the previous query (row 0, at
  // distance 4.9e-324) bounds the search at about 1e-323, whose window in column 1 would leave
  // row 1 out. The result must be the plain search's, bit for bit.
  ObsMatrix Z0 = ObsMatrix::Zero(4, kObsDim), Z1 = ObsMatrix::Zero(1, kObsDim);
  Z0(0, 0) = 2.3e-162, Z0(1, 1) = 1e-162, Z0(2, 1) = 1, Z0(3, 1) = -1;
  InvBandwidth s = InvBandwidth::Ones();
  s[1] = 4;
  const SortedRows r0(Z0, SortedRows::narrowestColumn(Z0, s)), r1(Z1, SortedRows::narrowestColumn(Z1, s));
  ASSERT_EQ(r0.column(), 1);
  const std::vector<const ObsMatrix*> ptrs = {&Z0, &Z1};
  const std::vector<const SortedRows*> sorted = {&r0, &r1};
  Obs before = Obs::Zero();
  before[0] = 2.3e-162;
  SelectionHint hint;
  selectDataset(ptrs, before, s, 1, nullptr, &hint, &sorted);
  ASSERT_EQ(hint.rows[0], std::vector<std::size_t>{0});
  std::vector<double> plain, windowed;
  const int a = selectDataset(ptrs, Obs::Zero(), s, 1, &plain);
  const int b = selectDataset(ptrs, Obs::Zero(), s, 1, &windowed, &hint, &sorted);
  EXPECT_EQ(a, 0);
  EXPECT_EQ(b, a);
  for (std::size_t j = 0; j < 2; ++j) EXPECT_EQ(std::bit_cast<std::uint64_t>(windowed[j]), std::bit_cast<std::uint64_t>(plain[j]));
  EXPECT_FALSE(SortedRows::windowExact(4, 1e-323));
  EXPECT_TRUE(SortedRows::windowExact(4, 0.5));
  EXPECT_FALSE(SortedRows::windowExact(1e-300, 0.5));  // bound / s beyond 2^960
}
