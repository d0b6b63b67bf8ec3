// The teacher's check of an answer on the run after it (sim/correction_check.h), on a 100 m
// course: the line is where the weakest of the last 5 runs before the answered one got, less
// 5 m (5 % of the course); an answered stretch covers its arc lengths from 1 m before to 3 m past.
#include "sim/correction_check.h"

#include <gtest/gtest.h>

using namespace scaffold;
using core::Outcome;

namespace {
constexpr double kLength = 100;  // m

// Five runs that got to 60, 80, 70, 90 and 65 m (line: 60 - 5 = 55 m), then an answered run
// with one stretch from 40 to 45 m: the answer covers 39-48 m.
sim::CorrectionCheck answeredAt40(const sim::TeacherConfig& cfg = {}) {
  sim::CorrectionCheck c(cfg, kLength);
  for (double got : {60.0, 80.0, 70.0, 90.0, 65.0}) EXPECT_FALSE(c.ran(Outcome::OffTrack, got));
  EXPECT_FALSE(c.ran(Outcome::OffTrack, 75));  // the answered run itself
  c.answered({{40, 45}});
  return c;
}
}  // namespace

TEST(CorrectionCheck, AFailureWhereTheAnswerWasAndShortOfEveryEarlierRunTakesItBack) {
  EXPECT_TRUE(answeredAt40().ran(Outcome::OffTrack, 42));
  EXPECT_TRUE(answeredAt40().ran(Outcome::OffTrack, 39.5));  // 1 m before the stretch counts
  EXPECT_TRUE(answeredAt40().ran(Outcome::OffTrack, 47.9));  // 3 m past it too
  EXPECT_TRUE(answeredAt40().ran(Outcome::Stopped, 44));     // stopping is failing
  EXPECT_TRUE(answeredAt40().ran(Outcome::Timeout, 44));
}

TEST(CorrectionCheck, AFailureElsewhereOrNotShortOfTheEarlierRunsKeepsTheAnswer) {
  EXPECT_FALSE(answeredAt40().ran(Outcome::OffTrack, 38.5));  // before the answered stretch
  EXPECT_FALSE(answeredAt40().ran(Outcome::OffTrack, 48.5));  // past it
  EXPECT_FALSE(answeredAt40().ran(Outcome::Success, 100));
  // Short of where the runs got is judged against the weakest of the 5 (60 m) less 5 m.
  sim::CorrectionCheck c(sim::TeacherConfig{}, kLength);
  for (double got : {60.0, 80.0, 70.0, 90.0, 65.0}) c.ran(Outcome::OffTrack, got);
  c.ran(Outcome::OffTrack, 75);
  c.answered({{54, 58}});
  EXPECT_FALSE(c.ran(Outcome::OffTrack, 56));  // 56 m: only 4 m short of 60
  sim::CorrectionCheck d(sim::TeacherConfig{}, kLength);
  for (double got : {60.0, 80.0, 70.0, 90.0, 65.0}) d.ran(Outcome::OffTrack, got);
  d.ran(Outcome::OffTrack, 75);
  d.answered({{50, 58}});
  EXPECT_TRUE(d.ran(Outcome::OffTrack, 54.9));
}

TEST(CorrectionCheck, OnlyTheRunRightAfterAnAnswerIsJudgedAndOnlyAfterFiveRuns) {
  sim::CorrectionCheck c = answeredAt40();
  EXPECT_FALSE(c.ran(Outcome::OffTrack, 80));  // the answer held
  EXPECT_FALSE(c.ran(Outcome::OffTrack, 42));  // no answer since: nothing to take back
  // With fewer than 5 runs before the answered one (here 4) there is no line to judge by.
  sim::CorrectionCheck early(sim::TeacherConfig{}, kLength);
  for (double got : {60.0, 80.0, 70.0, 90.0, 65.0}) early.ran(Outcome::OffTrack, got);
  early.answered({{40, 45}});
  EXPECT_FALSE(early.ran(Outcome::OffTrack, 42));
  // An answer with no stretch, and a teacher who does not check, take nothing back.
  sim::CorrectionCheck empty(sim::TeacherConfig{}, kLength);
  for (double got : {60.0, 80.0, 70.0, 90.0, 65.0, 75.0}) empty.ran(Outcome::OffTrack, got);
  empty.answered({});
  EXPECT_FALSE(empty.ran(Outcome::OffTrack, 42));
  sim::TeacherConfig off;
  off.take_back = false;
  EXPECT_FALSE(answeredAt40(off).ran(Outcome::OffTrack, 42));
}

// An answer is worth keeping for a take-back only when the next run will judge it: from the
// run with 5 runs before it on, and never when the teacher does not check.
TEST(CorrectionCheck, JudgesTheNextRunOnlyWithFiveRunsBefore) {
  sim::CorrectionCheck c(sim::TeacherConfig{}, kLength);
  for (int i = 0; i < 5; ++i) {
    c.ran(Outcome::OffTrack, 50);
    EXPECT_FALSE(c.judgesNext()) << i;  // 0 to 4 runs before this one
  }
  c.ran(Outcome::OffTrack, 50);
  EXPECT_TRUE(c.judgesNext());
  c.answered({});
  EXPECT_FALSE(c.judgesNext());  // until the next run is given
  sim::TeacherConfig off;
  off.take_back = false;
  sim::CorrectionCheck never(off, kLength);
  for (int i = 0; i < 10; ++i) never.ran(Outcome::OffTrack, 50);
  EXPECT_FALSE(never.judgesNext());
}
