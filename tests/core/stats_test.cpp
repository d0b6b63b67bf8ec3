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

// Student's t quantiles against published tables (e.g. NIST/SEMATECH e-Handbook, Table of
// the t distribution).
TEST(Stats, StudentTQuantilesMatchPublishedValues) {
  EXPECT_NEAR(studentT(0.975, 1), 12.706204736, 1e-8);
  EXPECT_NEAR(studentT(0.975, 2), 4.302652730, 1e-8);
  EXPECT_NEAR(studentT(0.975, 9), 2.262157163, 1e-8);
  EXPECT_NEAR(studentT(0.975, 30), 2.042272456, 1e-8);
  EXPECT_NEAR(studentT(0.995, 9), 3.249835542, 1e-8);
  EXPECT_NEAR(studentT(0.975, 120), 1.979930405, 1e-8);
  EXPECT_NEAR(studentT(0.025, 9), -2.262157163, 1e-8);
  EXPECT_EQ(studentT(0.5, 4), 0.0);
}

// The mean's interval over seeds: mean ± t(0.975, n-1) sd / sqrt(n); none for one value.
TEST(Stats, MeanIntervalOverSeeds) {
  EXPECT_FALSE(meanInterval95({97.5}).has_value());
  // {90, 95, 100}: mean 95, sd 5, t(0.975, 2) = 4.302652730 → half width 12.42069...
  const auto ci = meanInterval95({90, 95, 100});
  ASSERT_TRUE(ci.has_value());
  EXPECT_NEAR(ci->lo, 95 - 4.302652730 * 5 / std::sqrt(3.0), 1e-7);
  EXPECT_NEAR(ci->hi, 95 + 4.302652730 * 5 / std::sqrt(3.0), 1e-7);
}
