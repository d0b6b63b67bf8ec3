#include "core/trace.h"

#include <gtest/gtest.h>

using namespace scaffold::core;

TEST(Trace, OutcomeNamesRoundTrip) {
  for (Outcome o : {Outcome::Success, Outcome::OffTrack, Outcome::Stopped, Outcome::Timeout, Outcome::Aborted}) {
    Outcome back = Outcome::Success;
    EXPECT_TRUE(parseOutcome(outcomeName(o), back)) << outcomeName(o);
    EXPECT_EQ(back, o);
  }
  EXPECT_EQ(outcomeName(Outcome::OffTrack), "off_track");
  Outcome o = Outcome::Timeout;
  EXPECT_FALSE(parseOutcome("crashed", o));
  EXPECT_EQ(o, Outcome::Timeout);
}
