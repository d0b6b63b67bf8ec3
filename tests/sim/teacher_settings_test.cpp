// The teacher's settings by name: every field of TeacherConfig listed with its value, set from
// text of the right kind, and refused with the reason otherwise.
#include "sim/teacher_settings.h"

#include <gtest/gtest.h>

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
  ASSERT_EQ(all.size(), 23u);  // every field of TeacherConfig
  EXPECT_EQ(all.front().name, "top_speed");
  EXPECT_EQ(all.front().kind, sim::SettingKind::Number);
  EXPECT_EQ(valueOf(c, "top_speed"), 3.0);
  EXPECT_EQ(valueOf(c, "patience"), 30);
  EXPECT_EQ(valueOf(c, "take_back"), 1);
  EXPECT_EQ(valueOf(c, "take_back_margin"), 0.05);
  for (const auto& s : all)
    if (s.name == "answer_good_runs" || s.name == "take_back") EXPECT_EQ(s.kind, sim::SettingKind::Flag) << s.name;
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
}

TEST(TeacherSettings, WrongNamesAndValuesAreRefusedWithTheReason) {
  sim::TeacherConfig c;
  const std::string unknown = sim::setTeacherSetting(c, "patiense", "3");
  EXPECT_NE(unknown.find("no teacher setting \"patiense\""), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("patience"), std::string::npos) << unknown;  // the names are listed
  EXPECT_EQ(sim::setTeacherSetting(c, "take_back", "1"), "take_back: \"1\" is not true or false");
  EXPECT_EQ(sim::setTeacherSetting(c, "patience", "2.5"), "patience: \"2.5\" is not a whole number of 1 or more");
  EXPECT_EQ(sim::setTeacherSetting(c, "window", "0"), "window: \"0\" is not a whole number of 1 or more");
  EXPECT_EQ(sim::setTeacherSetting(c, "max_items", "-1"), "max_items: \"-1\" is not a whole number of 0 or more");
  EXPECT_EQ(sim::setTeacherSetting(c, "preview", "inf"), "preview: \"inf\" is not a number of 0 or more");
  EXPECT_EQ(sim::setTeacherSetting(c, "preview", ""), "preview: \"\" is not a number of 0 or more");
  EXPECT_EQ(sim::setTeacherSetting(c, "top_speed", "0"), "top_speed: \"0\" is not a number of 0.01 or more");
  EXPECT_EQ(sim::setTeacherSetting(c, "preview", "1.5 m"), "preview: \"1.5 m\" is not a number of 0 or more");
  // Nothing refused changed anything.
  EXPECT_TRUE(c.take_back);
  EXPECT_EQ(c.patience, 30);
  EXPECT_EQ(c.window, 30);
}
