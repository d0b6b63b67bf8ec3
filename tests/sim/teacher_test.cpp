// The scripted teacher's eyes and judgement, on a track whose geometry is known exactly.
#include "sim/teacher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/operators.h"
#include "test_util.h"

using namespace scaffold;
using test::lTrack;
using test::op;

namespace {
const sim::Course kFirstStraight{0.0, 10.0, core::CourseId::full()};

// A view of a run along the first straight: step i at x = spacing * i, y = lateral(i).
sim::View straightRun(int n, double spacing, double v, core::Outcome outcome, double (*lateral)(int) = nullptr) {
  sim::View view{{}, outcome, kFirstStraight};
  for (int i = 0; i < n; ++i) view.steps.push_back({spacing * i, lateral ? lateral(i) : 0.0, 0.0, v, 0.0, 0});
  return view;
}
}  // namespace

TEST(Teacher, ViewShowsWhatTheF3mrpViewShows) {
  std::vector<core::TraceStep> trace(2);
  trace[1].x = 1, trace[1].y = 2, trace[1].theta = 0.5, trace[1].a = core::Act(1.5, -0.2), trace[1].support_level = 3;
  trace[1].z = core::Obs::Constant(9);  // not shown
  const sim::View v = sim::viewOf(trace, core::Outcome::Stopped, kFirstStraight);
  ASSERT_EQ(v.steps.size(), 2u);
  EXPECT_EQ(v.steps[1].x, 1);
  EXPECT_EQ(v.steps[1].y, 2);
  EXPECT_EQ(v.steps[1].theta, 0.5);
  EXPECT_EQ(v.steps[1].v, 1.5);
  EXPECT_EQ(v.steps[1].omega, -0.2);
  EXPECT_EQ(v.steps[1].support_level, 3);
  EXPECT_EQ(v.outcome, core::Outcome::Stopped);
}

TEST(Teacher, GoodSpeedIsTopSpeedOnStraightsAndTheLateralAccelerationLimitInTurns) {
  const sim::Teacher t(lTrack());  // top 3 m/s, 2 m/s^2, preview 1.5 m
  EXPECT_DOUBLE_EQ(t.goodSpeed(5.0), 3.0);
  // In the arc, and just before it (within the preview): sqrt(a / k) = sqrt(2 * 3).
  EXPECT_NEAR(t.goodSpeed(22.0), std::sqrt(6.0), 1e-6);
  EXPECT_NEAR(t.goodSpeed(19.0), std::sqrt(6.0), 1e-6);
  EXPECT_DOUBLE_EQ(t.courseGoodSpeed(kFirstStraight), 3.0);
}

// Credit goes where the robot drove on thin data, not where it stood: a run that waits a second
// at the start (commanded v 0) and then drives, every step thin, off the track at its end. The
// first window used to get the credit (the earlier of two equal candidates), teaching the
// robot to stand; now the second, driven one does.
TEST(Teacher, NoCreditForStandingStill) {
  const sim::Teacher t(lTrack());
  sim::View view{{}, core::Outcome::OffTrack, kFirstStraight};
  for (int i = 0; i < 120; ++i) {
    const bool standing = i < 30;
    view.steps.push_back({standing ? 0.0 : 0.05 * (i - 29), 0.0, 0.0, standing ? 0.0 : 1.5, 0.0, 3});
  }
  const auto items = t.critique(view);
  ASSERT_EQ(items.size(), 2u);  // the exit's correction, then the credit
  // good_until: the exit's window starts at 89, minus one window before it: 58.
  EXPECT_EQ(items[1], (core::FeedbackItem{30, 58, true, -1, -1}));
  sim::TeacherConfig cfg;
  cfg.standing_speed = 0;  // the rule off: the standing window is credited
  EXPECT_EQ(sim::Teacher(lTrack(), cfg).critique(view)[1], (core::FeedbackItem{0, 29, true, -1, -1}));
}

TEST(Teacher, AStoppedRunGetsFasterAtItsEnd) {
  const sim::Teacher t(lTrack());
  const auto items = t.critique(straightRun(100, 0.05, 0.0, core::Outcome::Stopped));
  // The last window (30 steps before the end) gets "faster"; nothing else is wrong to see.
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], op(69, 99, 1, "inc"));
}

TEST(Teacher, DriftingOffAStraightIsRotatedBackTowardTheCentre) {
  const sim::Teacher t(lTrack());
  // Drifts left (+y) until it crosses the collision border (0.45 m from the centre).
  const auto left = [](int i) { return 0.01 * i; };
  auto items = t.critique(straightRun(60, 0.05, 1.0, core::Outcome::OffTrack, left));
  ASSERT_EQ(items.size(), 1u);  // the stretch before it belongs to the same mistake
  EXPECT_EQ(items[0], op(29, 59, 0, "cw"));
  const auto right = [](int i) { return -0.01 * i; };
  items = t.critique(straightRun(60, 0.05, 1.0, core::Outcome::OffTrack, right));
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], op(29, 59, 0, "ccw"));
}

TEST(Teacher, ASlowCompleteRunIsMadeFasterWhereItIsSlowest) {
  const sim::Teacher t(lTrack());
  EXPECT_TRUE(t.critique(straightRun(0, 0.05, 1.0, core::Outcome::Success)).empty());
  // 1 m/s where 3 m/s is good: every window is too slow; at most max_items (2) are given, the
  // first windows first among equals.
  const auto items = t.critique(straightRun(120, 0.05, 1.0, core::Outcome::Success));
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0], op(0, 29, 3, "inc"));
  EXPECT_EQ(items[1], op(30, 59, 3, "inc"));
  // At the good speed there is nothing to say.
  EXPECT_TRUE(t.critique(straightRun(120, 0.05, 3.0, core::Outcome::Success)).empty());
}

TEST(Teacher, ARunThatRacesIsSlowedWhereItDoesInTurnsAtTheSameRadius) {
  const sim::Teacher t(lTrack());
  // 3.6 m/s on the straight, where 3 m/s is good: above 1.15 of it in every window, so the
  // first two windows get "slower" (operator 3 dec), whether or not the run got round.
  auto items = t.critique(straightRun(120, 0.05, 3.6, core::Outcome::Success));
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0], op(0, 29, 3, "dec"));
  EXPECT_EQ(items[1], op(30, 59, 3, "dec"));
  items = t.critique(straightRun(120, 0.05, 3.6, core::Outcome::Timeout));
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[1], op(0, 29, 3, "dec"));  // after the timeout's own item
  // 3.4 m/s is within the margin: nothing to say.
  EXPECT_TRUE(t.critique(straightRun(120, 0.05, 3.4, core::Outcome::Success)).empty());
  // In the arc (radius 3 m: good speed sqrt(2 * 3) = 2.45 m/s), 3 m/s is too fast: slower at
  // the same radius (operator 6 dec). The arc starts at (20, 0) heading +x, centre (20, 3).
  sim::View arc{{}, core::Outcome::Success, sim::Course{20.0, 24.7, core::CourseId::full()}};
  for (int i = 0; i < 46; ++i) {
    const double phi = std::numbers::pi / 2 * i / 46;
    arc.steps.push_back({20 + 3 * std::sin(phi), 3 - 3 * std::cos(phi), phi, 3.0, 1.0, 0});
  }
  items = t.critique(arc);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0], op(0, 29, 6, "dec"));
  EXPECT_EQ(items[1], op(30, 45, 6, "dec"));
  for (auto& st : arc.steps) st.v = 2.6, st.omega = 2.6 / 3;  // within 1.15 of 2.45
  EXPECT_TRUE(t.critique(arc).empty());
}

namespace {
// A run into the left arc that drifts from the centre line (radius 3 m) to radius 3 + drift
// (negative: toward the inside) and leaves the track there, commanding v and omega all along.
sim::View arcExit(double drift, double v, double omega) {
  sim::View view{{}, core::Outcome::OffTrack, sim::Course{20.0, 24.7, core::CourseId::full()}};
  for (int i = 0; i < 46; ++i) {
    const double phi = std::numbers::pi / 4 * i / 45, r = 3 + drift * i / 45;
    view.steps.push_back({20 + r * std::sin(phi), 3 - r * std::cos(phi), phi, v, omega, 0});
  }
  return view;
}
}  // namespace

// Leaving a turn: tighten when out on the outside, loosen on the inside, when the path turned
// with the turn (operator 7 scales omega); a path that did not turn with it is rotated toward
// the centre (operator 0): 0.75 x omega = 0 would have changed only the speed.
TEST(Teacher, LeavingATurnIsCorrectedByWhatTheRobotDidThere) {
  const sim::Teacher t(lTrack());
  // Inside (left of a left turn), turning with it (omega / v = 0.5 1/m): loosen.
  auto items = t.critique(arcExit(-0.6, 2.0, 1.0));
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], op(15, 45, 7, "loosen"));
  // Inside, driving straight (omega 0), or barely turning (0.04 1/m): rotate clockwise, to the right.
  for (const double w : {0.0, 0.08}) {
    items = t.critique(arcExit(-0.6, 2.0, w));
    ASSERT_EQ(items.size(), 1u) << w;
    EXPECT_EQ(items[0], op(15, 45, 0, "cw")) << w;
  }
  // Outside, turning with it but too little: tighten; turning the other way: counter-clockwise.
  items = t.critique(arcExit(0.6, 2.0, 0.3));
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], op(15, 45, 7, "tighten"));
  items = t.critique(arcExit(0.6, 2.0, -0.3));
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], op(15, 45, 0, "ccw"));
  // The same in a complete run that comes close to the inner border (0.35 m in, growing;
  // "too close" beyond 0.27 m) at the good speed: loosen when turning with the turn, else
  // clockwise.
  sim::View close = arcExit(-0.55, std::sqrt(6.0), std::sqrt(6.0) / 2.8);  // 0.35 m in at step 29
  close.outcome = core::Outcome::Success;
  close.steps.resize(30);
  items = t.critique(close);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], op(0, 29, 7, "loosen"));
  for (auto& st : close.steps) st.omega = 0;
  items = t.critique(close);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], op(0, 29, 0, "cw"));
}

TEST(Teacher, HeadingForABorderIsSteeredBackBeforeItIsReached) {
  const sim::Teacher t(lTrack());  // free half width 0.45 m: "too close" beyond 0.27 m
  // A complete run at the good speed (3 m/s), 0.2 m left of the centre all along: never too
  // close. In steps 30-59 its heading points 0.3 rad to the left: 0.5 s on it would be
  // 0.2 + 3 sin(0.3) 0.5 = 0.64 m out, past the border. That window, and only it, gets
  // "rotate clockwise" (toward the centre).
  sim::View view = straightRun(90, 0.1, 3.0, core::Outcome::Success, [](int) { return 0.2; });
  for (int i = 30; i < 60; ++i) view.steps[static_cast<std::size_t>(i)].theta = 0.3;
  auto items = t.critique(view);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], op(30, 59, 0, "cw"));
  // Heading back toward the centre from the same place is no cause for a correction.
  for (int i = 30; i < 60; ++i) view.steps[static_cast<std::size_t>(i)].theta = -0.3;
  EXPECT_TRUE(t.critique(view).empty());
  // Without the look-ahead the teacher sees nothing wrong in the first case.
  sim::TeacherConfig cfg;
  cfg.heading_lookahead = 0;
  const sim::Teacher blind(lTrack(), cfg);
  for (int i = 30; i < 60; ++i) view.steps[static_cast<std::size_t>(i)].theta = 0.3;
  EXPECT_TRUE(blind.critique(view).empty());
}

TEST(PracticeJudge, StopsAtTheBudget) {
  const sim::Teacher t(lTrack());
  sim::PracticeJudge judge(t, kFirstStraight, 3);
  const sim::View failed = straightRun(10, 0.05, 1.0, core::Outcome::OffTrack);
  EXPECT_FALSE(judge.record(failed, 10, 1.0));
  EXPECT_FALSE(judge.record(failed, 20, 1.0));
  EXPECT_TRUE(judge.record(failed, 30, 1.0));
  EXPECT_EQ(judge.runs(), 3);
  EXPECT_EQ(judge.reason(), "budget");
}

TEST(PracticeJudge, IsSatisfiedAfterTenGoodRunsInARow) {
  const sim::Teacher t(lTrack());
  sim::PracticeJudge judge(t, kFirstStraight, 100);
  const sim::View complete = straightRun(10, 0.05, 2.5, core::Outcome::Success);
  // 2.5 m/s >= 0.8 * 3 m/s; a slower run in between restarts the count.
  for (int i = 0; i < 9; ++i) EXPECT_FALSE(judge.record(complete, 100, 2.5));
  EXPECT_FALSE(judge.record(complete, 100, 2.0));
  for (int i = 0; i < 9; ++i) EXPECT_FALSE(judge.record(complete, 100, 2.5));
  EXPECT_TRUE(judge.record(complete, 100, 2.5));
  EXPECT_EQ(judge.runs(), 20);
  EXPECT_EQ(judge.reason(), "satisfied");
}

// A streak is of one policy: a run that counts toward it gets no answer, so the next run is
// driven by the same policy; a run that breaks it, or any run before a streak, is answered.
TEST(PracticeJudge, AnswersOnlyRunsThatDoNotCountTowardTheStreak) {
  const sim::Teacher t(lTrack());
  sim::PracticeJudge judge(t, kFirstStraight, 100);
  const sim::View complete = straightRun(10, 0.05, 2.5, core::Outcome::Success);
  const sim::View failed = straightRun(10, 0.05, 2.5, core::Outcome::OffTrack);
  judge.record(failed, 40, 2.5);
  EXPECT_TRUE(judge.answersLastRun());
  judge.record(complete, 100, 2.0);  // complete but slow (below 0.8 of 3 m/s): answered
  EXPECT_TRUE(judge.answersLastRun());
  for (int i = 0; i < 3; ++i) {
    judge.record(complete, 100, 2.5);
    EXPECT_FALSE(judge.answersLastRun()) << "good run " << i + 1;
  }
  judge.record(failed, 60, 2.5);
  EXPECT_TRUE(judge.answersLastRun());
  // The run that ends practice is never answered.
  for (int i = 0; i < 9; ++i) judge.record(complete, 100, 2.5);
  EXPECT_TRUE(judge.record(complete, 100, 2.5));
  EXPECT_FALSE(judge.answersLastRun());
  // A teacher that comments on good runs too (the earlier habit) answers every run but the last.
  sim::TeacherConfig cfg;
  cfg.answer_good_runs = true;
  const sim::Teacher talkative(lTrack(), cfg);
  sim::PracticeJudge j2(talkative, kFirstStraight, 100);
  j2.record(complete, 100, 2.5);
  EXPECT_TRUE(j2.answersLastRun());
}

TEST(PracticeJudge, GivesUpWhenTheTrendStopsImproving) {
  const sim::Teacher t(lTrack());
  sim::PracticeJudge judge(t, kFirstStraight, 1000);
  const sim::View failed = straightRun(10, 0.05, 1.0, core::Outcome::OffTrack);
  // The same rank every run: the first full window of 10 runs sets the best trend, then
  // `patience` (30) runs without an improvement of the trend by its margin.
  int runs = 0;
  while (!judge.record(failed, 40, 1.0)) ++runs;
  EXPECT_EQ(judge.runs(), 40);
  EXPECT_EQ(judge.reason(), "no further improvement");
}

TEST(PracticeJudge, ALuckyFirstRunDoesNotSetTheTrendToBeat) {
  const sim::Teacher t(lTrack());
  sim::PracticeJudge judge(t, kFirstStraight, 1000);
  const sim::View failed = straightRun(10, 0.05, 1.0, core::Outcome::OffTrack);
  const sim::View complete = straightRun(10, 0.05, 1.0, core::Outcome::Success);
  // Run 1 completes by luck; then the runs improve steadily from 23 % by 1.5 points a run.
  // Judged from run 1 (a window of one), the trend to beat would be 100 %, which no window of
  // these runs reaches before run 31; judged over full windows the trend keeps improving.
  EXPECT_FALSE(judge.record(complete, 100, 1.0));
  for (int i = 2; i <= 45; ++i) EXPECT_FALSE(judge.record(failed, 20 + 1.5 * i, 1.0)) << "run " << i;
  EXPECT_EQ(judge.runs(), 45);
}
