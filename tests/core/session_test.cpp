#include "core/session.h"

#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace scaffold::core;
namespace fs = std::filesystem;

namespace {
Session sample() {
  const Session defaults;
  Learner l(defaults.primitives, defaults.config);
  for (int j = 0; j < 4; ++j) {
    Dataset d;
    for (int i = 0; i < 10; ++i) {
      DataPoint p;
      for (int k = 0; k < kObsDim; ++k) p.z[k] = 0.1 * i + k + j + 1.0 / 3.0;
      p.a = Act(0.7 * i, -0.3 * j);
      // Operator points name the practice run they came from (run 4 below); demos their demo id.
      p.origin = {i % 3 == 2 ? OriginKind::Operator : OriginKind::Demo, i % 3 == 2 ? 7 : -1, i % 3 == 2 ? 1 : -1,
                  i % 3 == 2 ? 4 : j};
      d.points.push_back(p);
    }
    l.setDataset(j, d);
  }
  l.update();
  History h;
  h.phase = 2;
  h.next_id = 5;
  RunRecord r;
  r.id = 4, r.phase = 2, r.policy = "scaffold", r.seed = 17808913328784842955ull, r.outcome = Outcome::OffTrack;
  r.completion = 42.5, r.duration = 3.2, r.speed_mean = 1.1;
  for (int i = 0; i < 5; ++i) {
    TraceStep st;
    st.z = Obs::Constant(i / 7.0), st.a = Act(i, -i / 3.0), st.x = i * 0.1, st.y = -i, st.theta = 0.3, st.t = i / 30.0;
    st.selected = i % 6, st.nn_distance = 0.01 * i, st.strong = i % 2, st.support_level = i % 4, st.progress = i;
    r.trace.push_back(st);
  }
  r.feedback.push_back({{1, 3, false, 7, 1}, {0, 2, 0, 1, 0, 0}, false, ""});
  h.add(r);
  return sessionImage(l, h, {{"format", "scaffold-track"}, {"name", "t"}}, "t.json");
}

std::string tempPath(const std::string& name) { return (fs::temp_directory_path() / ("scaffold_test_" + name)).string(); }

std::string loadError(const nlohmann::json& j) {
  try {
    sessionFromJson(j);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Session, SaveLoadRoundTripIsEqual) {
  const Session s = sample();
  const std::string path = tempPath("roundtrip.json");
  saveSession(path, s);
  const Session back = loadSession(path);
  EXPECT_TRUE(back == s);
  EXPECT_EQ(sessionToText(back), sessionToText(s));
  fs::remove(path);
}

// A session the loader would refuse is not written: the file it would replace stays. (An
// evaluation taken after a run that was then undone had made a session that saved, replaced
// the good file, and did not open.)
TEST(Session, ASessionThatWouldNotOpenAgainIsNotSaved) {
  Session s = sample();
  const std::string path = tempPath("unopenable.json");
  saveSession(path, s);
  const std::string before = sessionToText(loadSession(path));
  EvaluationRecord e;
  e.label = "x", e.policy = "scaffold";
  e.summary.runs = 2, e.summary.complete = 3;  // more complete than runs: the loader refuses it
  s.evaluations = {e};
  try {
    saveSession(path, s);
    ADD_FAILURE() << "saved";
  } catch (const WriteError& err) {
    EXPECT_EQ(std::string(err.what()), path + ": the session would not open again (/evaluations/0/complete: value 3 is "
                                              "outside [0, 2]); nothing was replaced");
  }
  EXPECT_EQ(sessionToText(loadSession(path)), before);
  fs::remove(path);
}

TEST(Session, LearnerRebuiltFromSessionPredictsTheSame) {
  const Session s = sample();
  Learner a = learnerOf(s);
  a.update();
  const Session back = sessionFromJson(parseJsonText(sessionToText(s)));
  Learner b = learnerOf(back);
  b.update();
  const Obs z = Obs::Constant(1.5);
  EXPECT_EQ(a.scaffold(z).a, b.scaffold(z).a);
  EXPECT_EQ(a.bandwidth(0).s, b.bandwidth(0).s);
}

TEST(Session, OldTracesDropObservations) {
  Session s = sample();
  s.keep_full_traces = 1;
  RunRecord r = s.history[0];
  r.id = 9;
  s.history.push_back(r);
  keepFullTraces(s.history, s.keep_full_traces);
  s.next_id = 10;
  EXPECT_FALSE(s.history[0].full_trace);
  EXPECT_TRUE(s.history[1].full_trace);
  EXPECT_EQ(s.history[0].trace[2].x, r.trace[2].x);
  const Session back = sessionFromJson(parseJsonText(sessionToText(s)));
  EXPECT_TRUE(back == s);
}

TEST(Session, MalformedFilesNameThePlaceAndProblem) {
  const nlohmann::json good = sessionToJson(sample());
  auto j = good;
  j["datasets"][1]["points"][3][2] = "x";
  EXPECT_EQ(loadError(j), "/datasets/1/points/3/2: expected a number, found string");
  j = good;
  j["datasets"][0]["points"][0].erase(11);
  EXPECT_NE(loadError(j).find("/datasets/0/points/0: a point needs 12 values"), std::string::npos);
  j = good;
  j.erase("history");
  EXPECT_EQ(loadError(j), "missing required field \"history\"");
  j = good;
  j["version"] = 99;
  EXPECT_NE(loadError(j).find("/version: written by a newer Scaffold (session format version 99"), std::string::npos);
  j = good;
  j["datasets"].erase(5);
  EXPECT_NE(loadError(j).find("/datasets: expected 6 datasets"), std::string::npos);
  j = good;
  j["history"][0]["trace"]["y"].erase(0);
  EXPECT_NE(loadError(j).find("/history/0/trace/y: has 4 entries"), std::string::npos);
  j = good;
  j["datasets"][2]["bandwidth"]["inv_bandwidth"][4] = -1.0;
  EXPECT_NE(loadError(j).find("/datasets/2/bandwidth/inv_bandwidth/4: inverse bandwidth must be > 0"), std::string::npos);
  j = good;
  j["format"] = "other";
  EXPECT_NE(loadError(j).find("/format: not a Scaffold session"), std::string::npos);
}

TEST(Session, FileErrorsNameTheFile) {
  const std::string path = tempPath("bad.json");
  {
    std::ofstream o(path);
    o << "{\n  \"format\": \"scaffold-session\",\n  \"version\": 1,\n  oops\n}";
  }
  try {
    loadSession(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": line 4, column 3: invalid JSON", 0), 0u) << m;
  }
  fs::remove(path);
  EXPECT_THROW(loadSession(tempPath("missing.json")), std::runtime_error);
}

TEST(Session, DeepNestingIsRefused) {
  std::string deep(200, '[');
  deep += std::string(200, ']');
  EXPECT_THROW(parseJsonText(deep), LoadError);
}

// sessionToText writes the bulk (points, traces) without a DOM: its text must be exactly
// the DOM's dump, for full and short traces, empty datasets and runs without steps.
TEST(Session, TextEqualsTheDomsDump) {
  Session s = sample();
  EXPECT_EQ(sessionToText(s), sessionToJson(s).dump(1) + "\n");
  RunRecord full = s.history[0];
  full.id = 9, full.full_trace = true;
  s.history.push_back(full);
  RunRecord empty;
  empty.id = 10;
  s.history.push_back(empty);
  s.next_id = 11;
  s.datasets[1].points.clear();
  EXPECT_EQ(sessionToText(s), sessionToJson(s).dump(1) + "\n");
  // A name that holds the placeholder's spelling: still the same text.
  s.track_file = "\x01scaffold-bulk-P0";
  s.datasets[0].points[0].z[0] = 1e-300;
  EXPECT_EQ(sessionToText(s), sessionToJson(s).dump(1) + "\n");
  EXPECT_EQ(sessionFromText(sessionToText(s)), s);
}
