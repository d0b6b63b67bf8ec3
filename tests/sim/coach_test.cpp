// COACH's keys: what a teacher watching a practice run presses, when and on which step. The
// wish is DAgger's label at the pose (1.0 m/s, steering at the point 1.2 m ahead on the centre
// line); the expectations below count keys by the rules, independently of the code.
#include "sim/coach.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

using namespace scaffold;

namespace {
// A robot 0.2 m left of the start straight's centre line heading along it (-x), at 0.5 m/s:
// the wish is v = 1.0 m/s (cruise; straight ahead within 1.5 m) and omega = -2.5 atan(0.2/1.2).
const double kWishW = -2.5 * std::atan(0.2 / 1.2);
std::vector<core::TraceStep> still(int n, double v, double w) {
  std::vector<core::TraceStep> trace(static_cast<std::size_t>(n));
  for (auto& st : trace) st.x = -1.0, st.y = -0.2, st.theta = std::acos(-1.0), st.z[0] = 0.5, st.a = core::Act(v, w);
  return trace;
}
std::vector<core::FeedbackItem> keys(const std::vector<core::TraceStep>& trace, const sim::CoachConfig& cfg = {}) {
  return sim::coachKeys(test::paperTrack(), sim::DemonstratorConfig{}, core::OperatorAmounts{}, trace, cfg);
}
core::FeedbackItem key(int step, int op, const char* param) { return {step, step, false, op, core::parameterIndex(op, param)}; }
}  // namespace

TEST(Coach, ARobotDoingWhatTheTeacherWantsGetsNoKey) {
  EXPECT_TRUE(keys(still(40, 1.0, kWishW)).empty());
  // Off by less than one correction amount in each dimension (0.5 of 0.2 m/s, 0.8 of 0.25 rad/s).
  EXPECT_TRUE(keys(still(40, 1.1, kWishW + 0.2)).empty());
}

TEST(Coach, TooSlowGetsFasterOnTheStepSeenAtTenKeysASecond) {
  // 0.5 m/s under the wish (2.5 amounts): operator 1 inc. Frames 6..19 may press; one key
  // every 3 frames from frame 6, each on the step seen 6 frames before: steps 0, 3, 6, 9, 12.
  const auto k = keys(still(20, 0.5, kWishW));
  EXPECT_EQ(k, (std::vector<core::FeedbackItem>{key(0, 1, "inc"), key(3, 1, "inc"), key(6, 1, "inc"), key(9, 1, "inc"),
                                                key(12, 1, "inc")}));
  // Too fast: dec.
  EXPECT_EQ(keys(still(8, 1.5, kWishW)), (std::vector<core::FeedbackItem>{key(0, 1, "dec")}));
}

TEST(Coach, TheDimensionFurtherOffInCorrectionAmountsGetsTheKey) {
  // Turning left (omega 0) where the wish turns right by 0.456 rad/s (1.82 amounts): cw.
  EXPECT_EQ(keys(still(7, 1.0, 0.0)), (std::vector<core::FeedbackItem>{key(0, 0, "cw")}));
  // v 2.0 amounts under, omega 2.62 amounts over: the turn.
  EXPECT_EQ(keys(still(7, 0.6, 0.2)), (std::vector<core::FeedbackItem>{key(0, 0, "cw")}));
  // v 3.0 amounts under, omega 1.82: the speed.
  EXPECT_EQ(keys(still(7, 0.4, 0.0)), (std::vector<core::FeedbackItem>{key(0, 1, "inc")}));
  // Turning right too hard: ccw.
  EXPECT_EQ(keys(still(7, 1.0, kWishW - 0.5)), (std::vector<core::FeedbackItem>{key(0, 0, "ccw")}));
}

TEST(Coach, AKeyComesAsSoonAsTheTeacherSeesTheMistakeAndTheLastStepsGetNone) {
  // One wrong step (10) in a good run: pressed at frame 16, on step 10 itself.
  auto trace = still(30, 1.0, kWishW);
  trace[10].a = core::Act(0.3, kWishW);
  EXPECT_EQ(keys(trace), (std::vector<core::FeedbackItem>{key(10, 1, "inc")}));
  // A mistake in the last 6 steps is seen after the run has ended: no key.
  trace[10].a = core::Act(1.0, kWishW);
  trace[25].a = core::Act(0.3, kWishW);
  EXPECT_TRUE(keys(trace).empty());
  // With no reaction delay and a key every frame, every wrong step gets one.
  const sim::CoachConfig eager{1, 0, 1.0};
  EXPECT_EQ(keys(still(5, 0.5, kWishW), eager).size(), 5u);
  // A higher threshold (3 amounts) lets 2.5 amounts pass.
  EXPECT_TRUE(keys(still(20, 0.5, kWishW), {3, 6, 3.0}).empty());
}

TEST(Coach, TheWindowsKeysAreTheSameOperatorsAndReactionDelay) {
  EXPECT_EQ(sim::coachKey(5, true, true), key(5, 1, "inc"));
  EXPECT_EQ(sim::coachKey(5, true, false), key(5, 1, "dec"));
  EXPECT_EQ(sim::coachKey(7, false, true), key(7, 0, "ccw"));
  EXPECT_EQ(sim::coachKey(7, false, false), key(7, 0, "cw"));
  // 0.2 s: 6 steps at real time (30 steps/s, the clock's 33 ms: 30.3), 3 at half speed.
  EXPECT_EQ(sim::coachReactionSteps(30.0), 6);
  EXPECT_EQ(sim::coachReactionSteps(1000.0 / 33), 6);
  EXPECT_EQ(sim::coachReactionSteps(1000.0 / 66), 3);
}

TEST(Coach, ASpeedWishOfItsOwnReplacesTheCruise) {
  // The critic's good speed there, 2.6 m/s, against the robot's 2.0 m/s (3 amounts under):
  // faster, where the demonstrator's 1.0 m/s cruise would have said slower.
  const auto trace = still(7, 2.0, kWishW);
  EXPECT_EQ(keys(trace), (std::vector<core::FeedbackItem>{key(0, 1, "dec")}));
  const auto k = sim::coachKeys(test::paperTrack(), sim::DemonstratorConfig{}, core::OperatorAmounts{}, trace, {},
                                [](double s) { return s >= 0 ? 2.6 : 0.0; });
  EXPECT_EQ(k, (std::vector<core::FeedbackItem>{key(0, 1, "inc")}));
  // Within one amount of it (2.5 against 2.6 m/s), the turn is off by less than one amount too: none.
  EXPECT_TRUE(sim::coachKeys(test::paperTrack(), sim::DemonstratorConfig{}, core::OperatorAmounts{}, still(7, 2.5, kWishW), {},
                             [](double) { return 2.6; })
                  .empty());
}
