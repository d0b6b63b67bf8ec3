// Evaluations kept with a session (core/evaluation_record.cpp): written and read back exactly,
// refused with their pointer when inconsistent, and absent from a session that has none.
#include "core/evaluation_record.h"

#include <gtest/gtest.h>

#include "core/session.h"
#include "session_fixture.h"

using namespace scaffold::core;
using scaffold::test::goodSession;
using scaffold::test::sessionError;

namespace {

EvaluationRecord sampleEvaluation() {
  EvaluationRecord e;
  e.label = "scaffolded policy on the full track after run #2 (N=4, seed 7)";
  e.policy = "scaffold";
  e.track_file = "/data/tracks/a, b.json";
  e.after_run = 2;
  e.seed = 18'446'744'073'709'551'615ULL;  // 64-bit seeds survive
  EvalSummary& s = e.summary;
  s.runs = 4, s.complete = 3;
  s.completion_mean = 91.25, s.completion_std = 17.5;
  s.speed_mean = 2.0123456789012345, s.speed_mean_std = 0.1;
  s.speed_max = 2.9, s.speed_max_std = 0.05;
  s.rot_max = 1.2, s.rot_max_std = 0.3;
  s.efficiency_mean = 31.7, s.efficiency_std = 0.4;
  s.steps = 3600, s.sim_seconds = 120;
  return e;
}

json sessionWith(const json& evaluation) {
  json j = goodSession();
  j["evaluations"] = json::array({evaluation});
  return j;
}

}  // namespace

TEST(EvaluationRecord, ASessionKeepsItsEvaluationsExactly) {
  Session s = sessionFromJson(goodSession());
  s.evaluations.push_back(sampleEvaluation());
  EvaluationRecord region = sampleEvaluation();
  region.policy = "left", region.region = "left", region.track_file.clear();
  region.summary.complete = 1, region.summary.efficiency_std.reset();  // one complete run: no spread
  s.evaluations.push_back(region);
  const std::string text = sessionToText(s);
  const Session back = sessionFromText(text);
  EXPECT_EQ(back.evaluations, s.evaluations);
  EXPECT_EQ(sessionToText(back), text);  // save, load, save: the same bytes
  EXPECT_EQ(back.evaluations[0].seed, 18'446'744'073'709'551'615ULL);
  EXPECT_TRUE(sessionToJson(back)["evaluations"][1]["efficiency_std"].is_null());
}

TEST(EvaluationRecord, ASessionWithoutEvaluationsHasNoSuchMember) {
  const Session s = sessionFromJson(goodSession());
  EXPECT_FALSE(sessionToJson(s).contains("evaluations"));
  EXPECT_EQ(sessionToText(s).find("evaluations"), std::string::npos);
}

TEST(EvaluationRecord, InconsistentFiguresAreRefusedWithTheirPointer) {
  const json e = evaluationJson(sampleEvaluation());
  EXPECT_EQ(sessionError(sessionWith(e)), "");
  json bad = e;
  bad["complete"] = 5;
  EXPECT_EQ(sessionError(sessionWith(bad)), "/evaluations/0/complete: value 5 is outside [0, 4]");
  bad = e;
  bad["efficiency_mean"] = nullptr;
  EXPECT_EQ(sessionError(sessionWith(bad)),
            "/evaluations/0/efficiency_mean: a time of the complete runs is needed when some completed");
  bad = e;
  bad["complete"] = 0;
  EXPECT_EQ(sessionError(sessionWith(bad)),
            "/evaluations/0/efficiency_mean: no run completed, so there is no time of complete runs");
  bad = e;
  bad["complete"] = 1;
  EXPECT_EQ(sessionError(sessionWith(bad)), "/evaluations/0/efficiency_std: a spread of the complete runs' time needs "
                                            "two of them (null otherwise)");
  bad = e;
  bad["completion_mean"] = 100.5;
  EXPECT_EQ(sessionError(sessionWith(bad)), "/evaluations/0/completion_mean: value 100.5 is outside [0, 100]");
  bad = e;
  bad.erase("label");
  EXPECT_EQ(sessionError(sessionWith(bad)), "/evaluations/0: missing required field \"label\"");
  bad = e;
  bad["policy"] = "";
  EXPECT_EQ(sessionError(sessionWith(bad)), "/evaluations/0/policy: names no policy");
  // Taken after a run that was undone since (undo takes next_id back): still read. A session
  // saved after evaluating and undoing the run had been refused on opening.
  bad = e;
  bad["after_run"] = 3;  // the sample's next_id is 3
  EXPECT_EQ(sessionError(sessionWith(bad)), "");
  bad["label"] = "two\nlines";
  EXPECT_EQ(sessionError(sessionWith(bad)), "/evaluations/0/label: holds a control character");
  bad = e;
  bad["region"] = "full";
  EXPECT_EQ(sessionError(sessionWith(bad)), "/evaluations/0/region: \"full\" names the whole track: leave it empty");
  bad = e;
  bad["runs"] = "4";
  EXPECT_EQ(sessionError(sessionWith(bad)), "/evaluations/0/runs: expected an integer, found string");
  json j = goodSession();
  j["evaluations"] = json::object();
  EXPECT_EQ(sessionError(j), "/evaluations: expected an array, found object");
}

TEST(EvaluationRecord, TooManyAreRefusedAsTheyArrive) {
  json j = goodSession();
  j["evaluations"] = json::array();
  const json e = evaluationJson(sampleEvaluation());
  for (std::size_t i = 0; i <= kMaxEvaluations; ++i) j["evaluations"].push_back(e);
  EXPECT_EQ(sessionError(j), "/evaluations: array has more than the limit of 5000 elements");
  j["evaluations"].erase(0);
  EXPECT_EQ(sessionError(j), "");
}
