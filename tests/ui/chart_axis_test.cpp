// Tick choice: steps of 1, 2 or 5 x 10^k and ranges widened to whole steps, checked against
// values worked out by hand.
#include "ui/chart_axis.h"

#include <gtest/gtest.h>

using scaffold::ui::nextNiceStep;
using scaffold::ui::roundTicks;
using scaffold::ui::Ticks;

namespace {
void expectTicks(const Ticks& t, double lo, double hi, double step, int decimals) {
  EXPECT_DOUBLE_EQ(t.lo, lo);
  EXPECT_DOUBLE_EQ(t.hi, hi);
  EXPECT_DOUBLE_EQ(t.step, step);
  EXPECT_EQ(t.decimals, decimals);
}
}  // namespace

TEST(ChartAxis, LearningCurveRangeGetsRoundTicks) {
  // 0..22 in at most 5 intervals: 22/5 = 4.4 -> 5; the top widened to 25 (0, 5, ..., 25),
  // not ticks at fifths of the range (0, 4.4, 8.8, ...).
  const Ticks t = roundTicks(0, 22, 5);
  expectTicks(t, 0, 25, 5, 0);
  EXPECT_EQ(t.intervals(), 5);
  // With up to 10 intervals: 2.2 -> 5 still (2 would need 11).
  expectTicks(roundTicks(0, 22, 10), 0, 25, 5, 0);
}

TEST(ChartAxis, ExactMultiplesAreNotWidened) {
  expectTicks(roundTicks(0, 20, 4), 0, 20, 5, 0);     // 20/4 = 5
  expectTicks(roundTicks(0, 100, 5), 0, 100, 20, 0);  // 100/5 = 20
  expectTicks(roundTicks(0, 10, 5), 0, 10, 2, 0);     // 10/5 = 2
  // 0.3 / 3 is 0.0999... in floating point: still step 0.1 and top 0.3, one decimal.
  expectTicks(roundTicks(0, 0.3, 3), 0, 0.3, 0.1, 1);
}

TEST(ChartAxis, TooManyIntervalsAfterWideningTakeTheNextStep) {
  // 21/4 = 5.25 -> 10: 0, 10, 20, 30.
  expectTicks(roundTicks(0, 21, 4), 0, 30, 10, 0);
  // 4..11 in 1 interval: 7 -> 10, but floor 0 and ceil 20 make 2: step 20, 0..20.
  expectTicks(roundTicks(4, 11, 1), 0, 20, 20, 0);
}

TEST(ChartAxis, SpeedsAndFractions) {
  expectTicks(roundTicks(0, 3.3, 5), 0, 4, 1, 0);     // 0.66 -> 1: 0, 1, 2, 3, 4
  expectTicks(roundTicks(0, 0.72, 4), 0, 0.8, 0.2, 1);  // 0.18 -> 0.2
  expectTicks(roundTicks(0, 2.4, 5), 0, 2.5, 0.5, 1);   // 0.48 -> 0.5
  expectTicks(roundTicks(0, 0.07, 5), 0, 0.08, 0.02, 2);  // 0.014 -> 0.02
  expectTicks(roundTicks(3, 22, 5), 0, 25, 5, 0);     // the bottom widened down to a tick too
}

TEST(ChartAxis, EmptyRangeBecomesOneUnit) {
  expectTicks(roundTicks(0, 0, 5), 0, 1, 0.2, 1);
  expectTicks(roundTicks(0, -3, 5), 0, 1, 0.2, 1);
}

TEST(ChartAxis, NextStepCyclesOneTwoFive) {
  EXPECT_DOUBLE_EQ(nextNiceStep(1), 2);
  EXPECT_DOUBLE_EQ(nextNiceStep(2), 5);
  EXPECT_DOUBLE_EQ(nextNiceStep(5), 10);
  EXPECT_DOUBLE_EQ(nextNiceStep(0.5), 1);
  EXPECT_DOUBLE_EQ(nextNiceStep(20), 50);
}
