#include "core/history.h"

#include <gtest/gtest.h>

using namespace scaffold::core;

namespace {
RunRecord run(int id, RunKind kind, int steps) {
  RunRecord r;
  r.id = id, r.kind = kind;
  for (int i = 0; i < steps; ++i) {
    TraceStep s;
    s.z = Obs::Constant(i + 1), s.a = Act(i, -i), s.x = i;
    r.trace.push_back(s);
  }
  return r;
}
}  // namespace

TEST(History, RunKindsAreReadAndWrittenAsTheFileNamesThem) {
  EXPECT_EQ(runKindName(RunKind::Practice), "practice");
  EXPECT_EQ(runKindName(RunKind::Demo), "demo");
  RunKind k = RunKind::Practice;
  EXPECT_TRUE(parseRunKind("demo", k));
  EXPECT_EQ(k, RunKind::Demo);
  EXPECT_FALSE(parseRunKind("Demo", k));
  EXPECT_EQ(k, RunKind::Demo);  // unchanged on failure
}

TEST(History, TheFullTrackIsACourseValue) {
  EXPECT_TRUE(CourseId::full().isFull());
  EXPECT_EQ(CourseId::full().region(), "");  // the session file's "region" for the full track
  EXPECT_EQ(CourseId::full().name(), "full");
  EXPECT_EQ(CourseId::parse(""), CourseId::full());
  EXPECT_EQ(CourseId::parse("full"), CourseId::full());
  const CourseId left = CourseId::parse("left");
  EXPECT_FALSE(left.isFull());
  EXPECT_EQ(left, CourseId::region("left"));
  EXPECT_EQ(left.name(), "left");
  EXPECT_NE(left, CourseId::region("right"));
  EXPECT_LT(CourseId::full(), left);
  EXPECT_THROW(CourseId::region(""), std::invalid_argument);
  EXPECT_THROW(CourseId::region("full"), std::invalid_argument);
}

TEST(History, AddingKeepsOnlyTheNewestFullTraces) {
  History h;
  h.keep_full_traces = 2;
  for (int i = 0; i < 4; ++i) h.add(run(h.takeId(), RunKind::Practice, 3));
  EXPECT_EQ(h.next_id, 5);
  ASSERT_EQ(h.runs.size(), 4u);
  EXPECT_FALSE(h.runs[0].full_trace);
  EXPECT_FALSE(h.runs[1].full_trace);
  EXPECT_TRUE(h.runs[2].full_trace);
  EXPECT_TRUE(h.runs[3].full_trace);
  // Dropped: z and a; the path stays.
  EXPECT_EQ(h.runs[0].trace[2].z, Obs::Zero());
  EXPECT_EQ(h.runs[0].trace[2].a, Act::Zero());
  EXPECT_EQ(h.runs[0].trace[2].x, 2.0);
  EXPECT_EQ(h.runs[3].trace[2].z, Obs::Constant(3));
}

TEST(History, FindsRunsAndTheLatestPracticeRun) {
  History h;
  EXPECT_EQ(h.latestPractice(), nullptr);
  h.add(run(h.takeId(), RunKind::Practice, 2));
  h.add(run(h.takeId(), RunKind::Demo, 2));
  ASSERT_NE(h.latestPractice(), nullptr);
  EXPECT_EQ(h.latestPractice()->id, 1);  // the demonstration is not practice
  EXPECT_EQ(h.find(2)->kind, RunKind::Demo);
  EXPECT_EQ(h.find(3), nullptr);
  h.keep_full_traces = 0;
  h.add(run(h.takeId(), RunKind::Practice, 2));  // trimmed at once: no trace to correct
  EXPECT_EQ(h.latestPractice(), nullptr);
  EXPECT_TRUE(h.remove(2));
  EXPECT_FALSE(h.remove(2));
  EXPECT_EQ(h.runs.size(), 2u);
}

TEST(History, UtcTimesAreTheWindowsForm) {
  EXPECT_EQ(utcTimeProblem("2026-12-24T16:40:05Z"), "");
  EXPECT_EQ(utcTimeProblem("2026-12-24T16:40:05.123Z"), "");
  EXPECT_EQ(utcTimeProblem("2026-12-24T16:40:05.123456789Z"), "");
  for (const std::string bad : {"", "2026-12-24T16:40:05", "2026-12-24 16:40:05Z", "2026-12-24T16:40:05.Z",
                                "2026-12-24T16:40:05+01:00", "2026-12-24T16:40:05.1234567890Z", "x026-12-24T16:40:05Z"})
    EXPECT_EQ(utcTimeProblem(bad), "is not a UTC time such as \"2026-12-24T16:40:05.123Z\"") << bad;
  EXPECT_EQ(utcTimeProblem("2026-00-24T16:40:05Z"), "is not a valid date and time");
  EXPECT_EQ(utcTimeProblem("2026-12-24T24:00:00Z"), "is not a valid date and time");
}
