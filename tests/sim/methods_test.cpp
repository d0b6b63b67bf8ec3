// The teaching methods' names and the teacher-effort arithmetic.
#include "sim/methods.h"

#include <gtest/gtest.h>

using namespace scaffold;
using sim::Method;

TEST(Methods, ListsParseInTheirCanonicalOrder) {
  EXPECT_EQ(sim::parseMethods("hgdagger,fps,demo"), (std::vector<Method>{Method::Fps, Method::Demo, Method::HgDagger}));
  EXPECT_EQ(sim::parseMethods("dagger"), (std::vector<Method>{Method::Dagger}));
  EXPECT_EQ(sim::parseMethods("coach,demo,fps"), (std::vector<Method>{Method::Fps, Method::Demo, Method::Coach}));
  for (Method m : {Method::Fps, Method::Demo, Method::Dagger, Method::HgDagger, Method::Coach}) {
    Method back;
    ASSERT_TRUE(sim::parseMethod(sim::methodName(m), back));
    EXPECT_EQ(back, m);
  }
  EXPECT_EQ(std::string(1, sim::methodLetter(Method::Fps)) + sim::methodLetter(Method::Demo) +
                sim::methodLetter(Method::Dagger) + sim::methodLetter(Method::HgDagger) + sim::methodLetter(Method::Coach),
            "FDAHC");
}

TEST(Methods, BadListsNameTheProblem) {
  const auto error = [](const std::string& s) {
    try {
      sim::parseMethods(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("fps,bc").find("unknown method \"bc\""), std::string::npos);
  EXPECT_NE(error("fps,fps").find("listed twice"), std::string::npos);
  EXPECT_NE(error("").find("no method"), std::string::npos);
  EXPECT_NE(error("fps,").find("ends with a comma"), std::string::npos);
  EXPECT_NE(error("fps,,demo").find("unknown method \"\""), std::string::npos);
}

TEST(TeacherEffort, SumsCountsAndEstimatesSeconds) {
  sim::TeacherEffort a;
  a.feedback_items = 3, a.stretches = 1, a.demonstrations = 2, a.takeovers = 4, a.labels = 50;
  a.watched_seconds = 100, a.driven_seconds = 20, a.key_presses = 7, a.practice_runs = 5, a.datapoints = 9;
  // 100 + 20 + 10 * (3 + 1) + 5 * 2 + 3 * 4 + 0.1 * 50 = 187
  EXPECT_DOUBLE_EQ(a.seconds(), 187.0);
  sim::EffortModel m;
  m.per_segment = 0, m.per_demonstration = 0, m.per_takeover = 0, m.per_label = 1;
  EXPECT_DOUBLE_EQ(a.seconds(m), 170.0);
  sim::TeacherEffort b = a;
  b += a;
  EXPECT_EQ(b.feedback_items, 6);
  EXPECT_EQ(b.key_presses, 14);
  EXPECT_EQ(b.practice_runs, 10);
  EXPECT_EQ(b.datapoints, 18u);
  EXPECT_DOUBLE_EQ(b.seconds(), 374.0);
}
