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
