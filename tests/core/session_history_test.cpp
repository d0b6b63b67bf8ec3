// The runs of a session file (core/session_history.cpp): traces, feedback, counts, memory.
#include <gtest/gtest.h>

#include "session_fixture.h"

using namespace scaffold::core;
using scaffold::test::goodSession;
using scaffold::test::sessionError;
using scaffold::test::sessionTextError;

TEST(SessionHistory, ZAndAOfRunsWithoutAFullTraceAreDropped) {
  json j = goodSession();
  j["history"][0]["full_trace"] = false;
  const Session s = sessionFromJson(j);
  EXPECT_EQ(s.history[0].trace[0].z, Obs::Zero());
  j["history"][0]["full_trace"] = true;
  j["history"][0]["trace"].erase("z");
  EXPECT_EQ(sessionError(j), "/history/0/trace: missing required field \"z\"");
}

TEST(SessionHistory, TraceColumnsMustAgree) {
  json j = goodSession();
  j["history"][0]["trace"]["y"].push_back(1);
  EXPECT_NE(sessionError(j).find("/history/0/trace/y: has more entries than"), std::string::npos) << sessionError(j);
  j = goodSession();
  j["history"][0]["trace"]["z"][1] = {1, 2, 3};
  EXPECT_EQ(sessionError(j), "/history/0/trace/z/1: expected 6 numbers");
}

// Feedback must lie on the run's steps; a run with no steps has none (such a file was read as
// valid and failed only when exported, with no place named).
TEST(SessionHistory, FeedbackLiesOnTheRunsSteps) {
  json j = goodSession();
  j["history"][0]["feedback"][0]["last"] = 3;
  EXPECT_EQ(sessionError(j), "/history/0/feedback: a segment ends past the run's last step");
  j = goodSession();
  for (auto& [name, column] : j["history"][0]["trace"].items()) column = json::array();
  EXPECT_EQ(sessionError(j), "/history/0/feedback: feedback on a run with no steps");
  j["history"][0]["feedback"] = json::array();
  EXPECT_EQ(sessionError(j), "");
}

// A run's time goes forward step by step: a file whose t went back (or stood still) was read
// as valid, and its exports held negative or zero time steps.
TEST(SessionHistory, TimeGoesForwardStepByStep) {
  json j = goodSession();
  j["history"][0]["trace"]["t"][2] = 0.0;
  EXPECT_EQ(sessionError(j), "/history/0/trace/t/2: a step's time is not after the step before it's");
  j["history"][0]["trace"]["t"][2] = 1 / 30.0;  // the same time as step 1
  EXPECT_EQ(sessionError(j), "/history/0/trace/t/2: a step's time is not after the step before it's");
  j["history"][0]["trace"]["t"][2] = 0.05;
  EXPECT_EQ(sessionError(j), "");
}

TEST(SessionHistory, LinearTimeForAMillionRunObjects) {
  std::string text = goodSession().dump();
  std::string runs = "\"history\":[";
  for (int i = 0; i < 1'000'000; ++i) runs += i ? ",{}" : "{}";
  text.replace(text.find("\"history\":["), 11, runs);
  EXPECT_EQ(sessionTextError(text), "/history/0: missing required field \"id\"");
  // Valid runs beyond the count: refused at the first one too many.
  const json g = goodSession();
  std::string many = "\"history\":[";
  const std::string run = g["history"][0].dump();
  for (int i = 0; i < 2000; ++i) many.append(i ? "," : "").append(run);
  text = g.dump();
  text.replace(text.find("\"history\":["), 11, many);
  SessionLimits lim;
  lim.max_runs = 1000;
  EXPECT_EQ(sessionTextError(text, lim), "/history: has more than the limit of 1000 runs");
}

// Memory: what a session needs in memory is bounded by its file's size. Long traces of "0"
// take 144 bytes per step from 18 bytes of text; beyond twice the text plus 48 MiB they are
// refused as they arrive.
TEST(SessionHistory, MemoryIsBoundedByTheFileSize) {
  json j = goodSession();
  auto& tr = j["history"][0]["trace"];
  j["history"][0]["full_trace"] = false;
  j["history"][0]["feedback"] = json::array();
  j["datasets"][3]["points"] = json::array();
  tr.erase("z"), tr.erase("a");
  std::string text = j.dump();
  // 900,000 steps of zeros in every column.
  std::string zeros = "[";
  for (int i = 0; i < 900'000; ++i) zeros += i ? ",0" : "0";
  zeros += "]";
  for (const char* c : {"mode", "nn_distance", "progress", "selected", "strong", "support_level", "t", "theta", "x", "y"}) {
    std::string key = "\"";  // (built in steps: GCC 12 warns falsely about the one-line form)
    key.append(c).append("\":[");
    const auto b = text.find(key) + key.size() - 1;
    text.replace(b, text.find(']', b) - b + 1, zeros);
  }
  EXPECT_NE(sessionTextError(text).find("/history/0/trace/mode: holding this session would take more than"), std::string::npos)
      << sessionTextError(text);
}

TEST(SessionHistory, TotalStepsAreLimited) {
  json j = goodSession();
  for (int i = 0; i < 3; ++i) {
    j["history"].push_back(j["history"][0]);
    j["history"].back()["id"] = 10 + i;
  }
  j["next_id"] = 20;
  SessionLimits lim;
  lim.max_total_steps = 10;  // 4 runs of 3 steps
  EXPECT_EQ(sessionError(j, lim), "/history/3/trace/a: the session's traces hold more than the limit of 10 steps (all "
                                  "runs together)");
  lim.max_total_steps = 12;
  EXPECT_EQ(sessionError(j, lim), "");
}

TEST(SessionHistory, WhoDroveEachStepRoundTrips) {
  json j = goodSession();
  j["history"][0]["trace"]["mode"] = {0, 1, 1};
  const Session s = sessionFromJson(j);
  EXPECT_EQ(s.history[0].trace[0].mode, ActionMode::Robot);
  EXPECT_EQ(s.history[0].trace[2].mode, ActionMode::Intervention);
  EXPECT_EQ(sessionToJson(s)["history"][0]["trace"]["mode"], json({0, 1, 1}));
  EXPECT_EQ(sessionToText(s), sessionToJson(s).dump(1) + "\n") << "the streamed writer and the DOM agree";
  j["history"][0]["trace"]["mode"] = {0, 2, 1};
  EXPECT_EQ(sessionError(j), "/history/0/trace/mode/1: value 2 is outside [-1, 1]");
  j["history"][0]["trace"]["mode"] = {0, 1};
  EXPECT_NE(sessionError(j).find("/history/0/trace/mode: has 2 entries"), std::string::npos) << sessionError(j);
}

// A demonstration of a stretch names the run and step it took over at; a whole demonstration
// and a practice run name none.
TEST(SessionHistory, AStretchDemonstrationNamesWhereItTookOver) {
  json j = goodSession();
  json demo = j["history"][0];
  demo["id"] = 1, demo["kind"] = "demo", demo["feedback"] = json::array(), demo["trace"]["mode"] = {-1, -1, -1};
  demo["stretch"] = {{"run", 7}, {"step", 12}};
  j["history"].insert(j["history"].begin(), demo);
  const Session s = sessionFromJson(j);
  EXPECT_EQ(s.history[0].stretch_run, 7);
  EXPECT_EQ(s.history[0].stretch_step, 12);
  EXPECT_EQ(s.history[1].stretch_run, -1);
  const json back = sessionToJson(s);
  EXPECT_EQ(back["history"][0]["stretch"], json({{"run", 7}, {"step", 12}}));
  EXPECT_FALSE(back["history"][1].contains("stretch"));
  EXPECT_EQ(sessionToText(s), back.dump(1) + "\n") << "the streamed writer and the DOM agree";
  EXPECT_TRUE(sessionFromJson(back) == s);
  j["history"][1]["stretch"] = {{"run", 7}, {"step", 12}};
  EXPECT_EQ(sessionError(j), "/history/1/stretch: only a demonstration takes over a stretch of a run");
  j["history"][1].erase("stretch");
  j["history"][0]["stretch"] = {{"run", 7}, {"step", -3}};
  EXPECT_NE(sessionError(j).find("/history/0/stretch/step: "), std::string::npos) << sessionError(j);
  j["history"][0]["stretch"] = 7;
  EXPECT_NE(sessionError(j).find("/history/0/stretch"), std::string::npos) << sessionError(j);
}

TEST(SessionHistory, AVersionOneFileGetsTheModesItsRunKindsImply) {
  json j = goodSession();
  j["version"] = 1;
  j["history"][0]["trace"].erase("mode");
  json demo = j["history"][0];
  demo["id"] = 1, demo["kind"] = "demo", demo["feedback"] = json::array();
  j["history"].insert(j["history"].begin(), demo);
  const Session s = sessionFromJson(j);
  for (const auto& st : s.history[0].trace) EXPECT_EQ(st.mode, ActionMode::Teleop);
  for (const auto& st : s.history[1].trace) EXPECT_EQ(st.mode, ActionMode::Robot);
  EXPECT_EQ(sessionToJson(s)["version"], 2);
  // In any version, a demonstration is teleoperated throughout.
  j["history"][0]["trace"]["mode"] = {-1, 0, -1};
  EXPECT_EQ(sessionError(j), "/history/0/trace/mode: a demonstration's steps are all teleoperated (-1)");
}

TEST(SessionHistory, LabelAndInterventionPointsNameTheirRun) {
  json j = goodSession();
  j["datasets"][1]["points"] = {{0, 0, 0, 0, 0, 0, 1, 0, 3, -1, -1, 2}, {0, 0, 0, 0, 0, 0, 1, 0, 4, -1, -1, 2}};
  const Session s = sessionFromJson(j);
  EXPECT_EQ(s.datasets[1].points[0].origin.kind, OriginKind::Label);
  EXPECT_EQ(s.datasets[1].points[1].origin.kind, OriginKind::Intervention);
  j["datasets"][1]["points"][1][11] = 7;  // no run 7
  EXPECT_NE(sessionError(j), "");
  j["datasets"][1]["points"][1][8] = 5;
  EXPECT_NE(sessionError(j).find("/datasets/1/points/1/8"), std::string::npos) << sessionError(j);
}

// For studies of teaching: whether an item was a suggestion taken as suggested, when it was
// given and when a run was recorded (UTC) round-trip; a time in another form is refused with
// its pointer; a session without them keeps its bytes (no such members are written).
TEST(SessionHistory, SuggestionsAndWallClockTimesRoundTrip) {
  Session s = sessionFromJson(goodSession());
  EXPECT_EQ(sessionToText(s).find("given_at"), std::string::npos);
  EXPECT_EQ(sessionToText(s).find("suggested"), std::string::npos);
  s.history[0].recorded_at = "2026-12-24T16:40:00Z";
  s.history[0].feedback[0].suggested = true;
  s.history[0].feedback[0].given_at = "2026-12-24T16:40:05.123Z";
  const Session back = sessionFromText(sessionToText(s));
  EXPECT_EQ(back.history, s.history);
  EXPECT_TRUE(back.history[0].feedback[0].suggested);
  json j = sessionToJson(s);
  j["history"][0]["feedback"][0]["given_at"] = "24/12/2026 16:40";
  EXPECT_EQ(sessionError(j), "/history/0/feedback/0/given_at: \"24/12/2026 16:40\" is not a UTC time such as "
                             "\"2026-12-24T16:40:05.123Z\"");
  j = sessionToJson(s);
  j["history"][0]["recorded_at"] = "2026-13-24T16:40:00Z";
  EXPECT_EQ(sessionError(j), "/history/0/recorded_at: \"2026-13-24T16:40:00Z\" is not a valid date and time");
  j = sessionToJson(s);
  j["history"][0]["feedback"][0]["suggested"] = "yes";
  EXPECT_EQ(sessionError(j), "/history/0/feedback/0/suggested: expected true or false, found string");
}
