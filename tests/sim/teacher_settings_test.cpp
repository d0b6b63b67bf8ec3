// The teacher's settings by name: every field of TeacherConfig listed with its value, set from
// text of the right kind, and refused with the reason otherwise.
#include "sim/teacher_settings.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scaffold;

namespace {
double valueOf(const sim::TeacherConfig& c, const std::string& name) {
  for (const auto& s : sim::teacherSettings(c))
    if (s.name == name) return s.value;
  ADD_FAILURE() << "no setting " << name;
  return -1;
}
}  // namespace

TEST(TeacherSettings, EveryDefaultIsListedWithItsKind) {
  const sim::TeacherConfig c;
  const auto all = sim::teacherSettings(c);
  ASSERT_EQ(all.size(), 24u);  // every field of TeacherConfig
  EXPECT_EQ(all.front().name, "top_speed");
  EXPECT_EQ(all.front().kind, sim::SettingKind::Number);
  EXPECT_EQ(valueOf(c, "top_speed"), 3.0);
  EXPECT_EQ(valueOf(c, "patience"), 30);
  EXPECT_EQ(valueOf(c, "take_back"), 1);
  EXPECT_EQ(valueOf(c, "take_back_margin"), 0.05);
  int flags = 0;
  for (const auto& s : all) flags += s.kind == sim::SettingKind::Flag;
  EXPECT_EQ(flags, 2);  // answer_good_runs, take_back
}

TEST(TeacherSettings, SetFromTextOfTheRightKind) {
  sim::TeacherConfig c;
  EXPECT_EQ(sim::setTeacherSetting(c, "take_back", "false"), "");
  EXPECT_FALSE(c.take_back);
  EXPECT_EQ(sim::setTeacherSetting(c, "patience", "60"), "");
  EXPECT_EQ(c.patience, 60);
  EXPECT_EQ(sim::setTeacherSetting(c, "slow_fraction", "0.9"), "");
  EXPECT_EQ(c.slow_fraction, 0.9);
  EXPECT_EQ(sim::setTeacherSetting(c, "take_back_after", "1e1"), "");
  EXPECT_EQ(c.take_back_after, 10.0);
  EXPECT_EQ(sim::setTeacherSetting(c, "preview", "-0"), "");  // recorded as 0, not -0
  EXPECT_FALSE(std::signbit(c.preview));
}

TEST(TeacherSettings, WrongNamesAndValuesAreRefusedWithTheReason) {
  sim::TeacherConfig c;
  const std::string unknown = sim::setTeacherSetting(c, "patiense", "3");
  EXPECT_NE(unknown.find("no teacher setting \"patiense\""), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("patience"), std::string::npos) << unknown;  // the names are listed
  EXPECT_EQ(sim::setTeacherSetting(c, "take_back", "1"), "take_back: \"1\" is not true or false");
  EXPECT_EQ(sim::setTeacherSetting(c, "patience", "2.5"), "patience: \"2.5\" is not a whole number from 1 to 1000000000");
  EXPECT_EQ(sim::setTeacherSetting(c, "window", "0"), "window: \"0\" is not a whole number from 1 to 1000000000");
  EXPECT_EQ(sim::setTeacherSetting(c, "max_items", "-1"), "max_items: \"-1\" is not a whole number from 0 to 1000000000");
  // Beyond an int, and beyond what the readers of the tool's files accept: too large.
  EXPECT_EQ(sim::setTeacherSetting(c, "patience", "2147483648"),
            "patience: \"2147483648\" is not a whole number from 1 to 1000000000");
  EXPECT_EQ(sim::setTeacherSetting(c, "top_speed", "1e300"), "top_speed: \"1e300\" is not a number from 0.01 to 1000000");
  EXPECT_EQ(sim::setTeacherSetting(c, "top_speed", "1e400"), "top_speed: \"1e400\" is not a number from 0.01 to 1000000");
  EXPECT_EQ(sim::setTeacherSetting(c, "preview", "inf"), "preview: \"inf\" is not a number from 0 to 1000000");
  EXPECT_EQ(sim::setTeacherSetting(c, "preview", ""), "preview: \"\" is not a number from 0 to 1000000");
  EXPECT_EQ(sim::setTeacherSetting(c, "top_speed", "0"), "top_speed: \"0\" is not a number from 0.01 to 1000000");
  EXPECT_EQ(sim::setTeacherSetting(c, "preview", "1.5 m"), "preview: \"1.5 m\" is not a number from 0 to 1000000");
  // A fraction of the good speed, the free half width or the course is at most 1, and "too
  // fast" is above the good speed.
  EXPECT_EQ(sim::setTeacherSetting(c, "slow_fraction", "1.5"), "slow_fraction: \"1.5\" is not a number from 0 to 1");
  EXPECT_EQ(sim::setTeacherSetting(c, "border_fraction", "2"), "border_fraction: \"2\" is not a number from 0 to 1");
  EXPECT_EQ(sim::setTeacherSetting(c, "good_fraction", "1.01"), "good_fraction: \"1.01\" is not a number from 0 to 1");
  EXPECT_EQ(sim::setTeacherSetting(c, "take_back_margin", "3"), "take_back_margin: \"3\" is not a number from 0 to 1");
  EXPECT_EQ(sim::setTeacherSetting(c, "fast_fraction", "0.9"), "fast_fraction: \"0.9\" is not a number from 1 to 1000000");
  EXPECT_EQ(sim::setTeacherSetting(c, "slow_fraction", "1"), "");  // the ends themselves are allowed
  EXPECT_EQ(sim::setTeacherSetting(c, "fast_fraction", "1"), "");
  // Nothing refused changed anything.
  EXPECT_TRUE(c.take_back);
  EXPECT_EQ(c.patience, 30);
  EXPECT_EQ(c.window, 30);
}
