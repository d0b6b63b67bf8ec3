// The method comparison over seeds, from hand-made results: medians, the seeds that reached
// 90 %, and the table's rows.
#include "app/sweep_methods.h"

#include <gtest/gtest.h>

using nlohmann::json;
using namespace scaffold;

namespace {
json seedResult(double fps_seconds, json fps_first, double dagger_labels, int taken_back = 0) {
  const auto teacher = [](double s, double labels, int back) {
    return json{{"key_presses", 10},       {"feedback_items", 3},     {"stretches", 0},      {"demonstrations", 9},
                {"takeovers", 0},          {"labels", labels},        {"taken_back", back},  {"practice_runs", 20},
                {"driven_seconds", 60.0}, {"watched_seconds", 300.0}, {"datapoints", 1000}, {"teacher_seconds", s}};
  };
  return {{"methods",
           {{{"method", "fps"},
             {"final_policy", "SF_F"},
             {"teacher", teacher(fps_seconds, 0, taken_back)},
             {"first_90", fps_first}},
            {{"method", "dagger"}, {"final_policy", "SA_F"}, {"teacher", teacher(500, dagger_labels, 0)},
             {"first_90", nullptr}}}}};
}
}  // namespace

TEST(SweepMethods, MediansOverSeedsAndTheSeedsThatReached90) {
  const std::vector<std::pair<std::uint64_t, json>> seeds = {
      {1, seedResult(600, {{"practice_runs", 30}, {"teacher_seconds", 400.0}}, 100, 2)},
      {2, seedResult(900, nullptr, 300, 7)},
      {3, seedResult(1200, {{"practice_runs", 50}, {"teacher_seconds", 800.0}}, 200, 4)}};
  const json policies = {{"SF_F", {{"completion", {{"median", 90.0}, {"min", 80.0}, {"max", 95.0}}},
                                   {"speed", {{"median", 2.0}, {"min", 1.9}, {"max", 2.2}}},
                                   {"success", {{"complete", 120}, {"runs", 150}, {"wilson95", {0.73, 0.86}}}}}}};
  const json m = app::methodsSummary(seeds, policies);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0]["method"], "fps");
  EXPECT_EQ(m[0]["seeds"], 3);
  EXPECT_DOUBLE_EQ(m[0]["teacher"]["teacher_seconds"]["median"].get<double>(), 900.0);
  EXPECT_DOUBLE_EQ(m[0]["teacher"]["teacher_seconds"]["min"].get<double>(), 600.0);
  EXPECT_EQ(m[0]["first_90"]["seeds_reached"], 2);
  EXPECT_DOUBLE_EQ(m[0]["first_90"]["teacher_seconds"]["median"].get<double>(), 600.0);  // of 400 and 800
  EXPECT_DOUBLE_EQ(m[0]["first_90"]["practice_runs"]["max"].get<double>(), 50.0);
  EXPECT_EQ(m[0]["success"]["complete"], 120);
  EXPECT_DOUBLE_EQ(m[1]["teacher"]["labels"]["median"].get<double>(), 200.0);
  EXPECT_EQ(m[1]["first_90"]["seeds_reached"], 0);
  EXPECT_TRUE(m[1]["first_90"]["teacher_seconds"].is_null());
  EXPECT_FALSE(m[1].contains("completion"));  // SA_F was not among the policies

  const std::string md = app::methodsSweepMarkdown({{"methods", m}});
  EXPECT_NE(md.find("| fps | SF_F | 90.0 [80.0, 95.0] | 120/150 | 73.0–86.0 % | 2.00 [1.90, 2.20] | 20 [20, 20] |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 15.0 [10.0, 20.0] | 2 of 3; 40 [30, 50]; 10.0 [6.7, 13.3] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| dagger | SA_F | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("0 of 3 |"), std::string::npos) << md;
  // The effort table: keys, items, stretches, demonstrations, take-overs, labels, answers taken
  // back (median of 2, 7, 4), driven and watched seconds.
  EXPECT_NE(md.find("| fps | 10 | 3 | 0 | 9 | 0 | 0 | 4 | 60 | 300 |"), std::string::npos) << md;
  EXPECT_EQ(app::methodsSweepMarkdown({{"methods", json::array()}}), "");
}

// Medians of counts keep their .5: "%.0f" printed SD_STAR's 61.5 runs as 62 (and 64.5 as 64).
TEST(SweepMethods, CountMediansKeepTheirHalf) {
  EXPECT_EQ(app::countText(66), "66");
  EXPECT_EQ(app::countText(61.5), "61.5");
  EXPECT_EQ(app::countText(64.5), "64.5");
  EXPECT_EQ(app::countText(3195), "3195");
  EXPECT_EQ(app::countText(0), "0");
}
