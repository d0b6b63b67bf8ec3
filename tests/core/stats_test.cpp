#include "core/stats.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scaffold::core;

TEST(Stats, SampleMeanAndStd) {
  const MeanStd m = meanStd({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(m.mean, 5);
  EXPECT_NEAR(m.std, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_EQ(meanStd({3}).std, 0);
  EXPECT_EQ(meanStd({}).n, 0u);
}

TEST(Stats, MedianOfOddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(median({}), 0);
}

// Reference values: the Wilson score intervals tabulated by Newcombe (Stat. Med. 17, 1998,
// Table I) and by R's prop.test(correct = FALSE): 81/263 -> 0.2553..0.3662, 15/148 ->
// 0.0624..0.1605, 0/20 -> 0..0.1611, 1/29 -> 0.0061..0.1718.
TEST(Stats, WilsonIntervalMatchesPublishedValues) {
  const auto a = wilson(81, 263), b = wilson(15, 148), c = wilson(0, 20), d = wilson(1, 29);
  EXPECT_NEAR(a.lo, 0.2553, 5e-5);
  EXPECT_NEAR(a.hi, 0.3662, 5e-5);
  EXPECT_NEAR(b.lo, 0.0624, 5e-5);
  EXPECT_NEAR(b.hi, 0.1605, 5e-5);
  EXPECT_DOUBLE_EQ(c.lo, 0);
  EXPECT_NEAR(c.hi, 0.1611, 5e-5);
  EXPECT_NEAR(d.lo, 0.0061, 5e-5);
  EXPECT_NEAR(d.hi, 0.1718, 5e-5);
  EXPECT_DOUBLE_EQ(wilson(0, 0).hi, 1);
}
