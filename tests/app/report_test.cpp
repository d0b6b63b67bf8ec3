// The report's reading of the paper's ordering of the scaffolded policies.
#include "app/report.h"

#include <gtest/gtest.h>

using namespace scaffold;

TEST(Report, TheOrderingOfThePoliciesIsReadWithItsTies) {
  EXPECT_EQ(app::orderingText(18.8, 94.0, 100.0), "holds");
  // FPS at the ceiling both times (or stopped before the baseline): a tie, not a failure.
  EXPECT_EQ(app::orderingText(10.1, 100.0, 100.0), "holds but for a tie: Feedback* completes as much as Feedback Final");
  EXPECT_EQ(app::orderingText(18.8, 98.0, 97.0), "does not hold");
  EXPECT_EQ(app::orderingText(50.0, 40.0, 100.0), "does not hold");
  EXPECT_EQ(app::orderingText(40.0, 40.0, 40.0), "does not hold");
}
