// The line over each frame of a run's video: its speeds for a run that has them, and a word
// instead for an older run that keeps only its path (it once read "v 0.00 m/s" throughout).
#include "ui/video.h"

#include <gtest/gtest.h>

using namespace scaffold;

namespace {
core::RunRecord twoSteps(bool full) {
  core::RunRecord r;
  r.id = 7;
  r.full_trace = full;
  for (int k = 0; k < 2; ++k) {
    core::TraceStep s;
    s.t = 0.5 * k;
    s.a = core::Act(full ? 1.25 : 0.0, full ? -0.5 : 0.0);
    r.trace.push_back(s);
  }
  return r;
}
}  // namespace

TEST(VideoCaption, SaysTheSpeedsOfARunThatHasThem) {
  EXPECT_EQ(ui::videoCaption(twoSteps(true), 1), "run #7  t  0.50 s   v 1.25 m/s   w -0.50 rad/s");
}

TEST(VideoCaption, SaysAPathOnlyRunHasNoSpeeds) {
  const std::string c = ui::videoCaption(twoSteps(false), 1);
  EXPECT_EQ(c, "run #7  t  0.50 s   (path only: speeds not kept)");
  EXPECT_EQ(c.find("m/s"), std::string::npos);
  EXPECT_THROW(ui::videoCaption(twoSteps(false), 2), std::out_of_range);
}
