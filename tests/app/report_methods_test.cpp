// The reproduction's method comparison from a hand-made result: effort in results.json, the
// first sample at 90 %, the report's row and the curve CSV.
#include "app/report_methods.h"

#include <gtest/gtest.h>

using namespace scaffold;

namespace {
sim::CurvePoint point(int runs, double completion, double watched) {
  sim::CurvePoint c;
  c.practice_runs = runs;
  c.summary.completion_mean = completion;
  c.summary.speed_mean = 1.5;
  c.effort.watched_seconds = watched;
  c.effort.datapoints = static_cast<std::size_t>(10 * runs);
  return c;
}

sim::ProtocolResult result() {
  sim::ProtocolResult r;
  sim::MethodResult m;
  m.method = sim::Method::HgDagger;
  m.final_policy = "SH_F";
  m.effort.takeovers = 4, m.effort.key_presses = 30, m.effort.driven_seconds = 12, m.effort.watched_seconds = 288;
  m.effort.datapoints = 360;
  m.curve = {point(0, 10, 0), point(10, 89.9, 100), point(20, 90.0, 200), point(25, 95, 288)};
  r.methods.push_back(m);
  r.development["SH_F"].practice_runs = 25;
  sim::PolicyEvaluation e;
  e.name = "SH_F";
  e.summary.completion_mean = 93.25, e.summary.completion_std = 4.0, e.summary.speed_mean = 1.234;
  r.evaluations.push_back(e);
  return r;
}
}  // namespace

TEST(ReportMethods, EffortIsWrittenWithItsEstimate) {
  sim::TeacherEffort e;
  e.feedback_items = 2, e.watched_seconds = 50;
  const nlohmann::json j = app::effortJson(e, {});
  EXPECT_EQ(j["feedback_items"], 2);
  EXPECT_DOUBLE_EQ(j["teacher_seconds"].get<double>(), 70.0);  // 50 + 10 * 2
  EXPECT_DOUBLE_EQ(app::effortModelJson({})["per_takeover"].get<double>(), 3.0);
}

TEST(ReportMethods, TheFirstSampleAt90PercentAndTheTable) {
  const sim::ProtocolResult r = result();
  const sim::CurvePoint* f = app::firstReaching(r.methods[0].curve, 90.0);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->practice_runs, 20);  // 89.9 at 10 runs is not there yet
  EXPECT_EQ(app::firstReaching(r.methods[0].curve, 96.0), nullptr);
  const nlohmann::json j = app::methodsJson(r, {});
  EXPECT_EQ(j[0]["method"], "hgdagger");
  EXPECT_EQ(j[0]["first_90"]["practice_runs"], 20);
  EXPECT_DOUBLE_EQ(j[0]["first_90"]["teacher_seconds"].get<double>(), 200.0);
  // 288 watched + 12 driven + 3 * 4 take-overs = 312 s = 5.2 min
  EXPECT_DOUBLE_EQ(j[0]["teacher"]["teacher_seconds"].get<double>(), 312.0);
  EXPECT_EQ(j[0]["curve"].size(), 4u);
  const std::string md = app::methodsMarkdown(r, {});
  EXPECT_NE(md.find("| hgdagger | SH_F | 93.2 ± 4.0 | 1.23 | 25 | 360 | 30 | 0 | 0 | 4 | 0 | 12 | 5.2 | 20, 3.3 |"),
            std::string::npos)
      << md;
  const std::string csv = app::methodsCurveCsv(r, {});
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "method,practice_runs,completion_mean,completion_std,speed_mean,teacher_seconds,datapoints");
  EXPECT_NE(csv.find("\nhgdagger,20,90,0,1.5,200,200\n"), std::string::npos) << csv;
}

// The teacher's settings as results.json records them, and the ones a run changed, in words.
TEST(ReportMethods, TeacherSettingsAndWhatWasChanged) {
  sim::TeacherConfig c;
  const nlohmann::json d = app::teacherSettingsJson(c);
  EXPECT_EQ(d["take_back"], true);
  EXPECT_EQ(d["window"], 30);
  EXPECT_DOUBLE_EQ(d["good_fraction"].get<double>(), 0.8);
  EXPECT_EQ(app::teacherChangesText(d), "");
  c.take_back = false, c.patience = 60;
  EXPECT_EQ(app::teacherChangesText(app::teacherSettingsJson(c)), "patience = 60, take_back = false");
}

// COACH's entry says what its watching teacher aimed at; no other method's has the member.
TEST(ReportMethods, CoachsEntryRecordsItsSpeedWish) {
  sim::ProtocolResult r = result();
  r.methods.push_back(r.methods[0]);
  r.methods[1].method = sim::Method::Coach;
  EXPECT_EQ(app::methodsJson(r, {})[1]["speed_wish"], "critic");
  sim::CoachConfig cruise;
  cruise.critic_speed = false;
  const nlohmann::json j = app::methodsJson(r, {}, cruise);
  EXPECT_EQ(j[1]["speed_wish"], "cruise");
  EXPECT_FALSE(j[0].contains("speed_wish"));
}
