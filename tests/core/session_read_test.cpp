// The session loader (core/session_read.cpp): what it refuses, with which words, and that it
// stays linear in time and bounded in memory on large and pathological files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/session.h"

using namespace scaffold::core;
namespace fs = std::filesystem;

namespace {
// Two demonstrated points, one practice run with feedback whose points came from it.
json good() {
  Session s;
  s.track = {{"format", "scaffold-track"}, {"name", "t"}};
  s.datasets.resize(6);
  s.bandwidths.resize(6);
  for (std::size_t j = 0; j < 6; ++j) s.datasets[j].name = j < 3 ? s.primitives[j] : s.primitives[j - 3] + ".feedback";
  for (int i = 0; i < 2; ++i)
    s.datasets[0].points.push_back({Obs::Constant(0.1 * i), Act(1, 0), {OriginKind::Demo, -1, -1, 1}});
  s.datasets[3].points.push_back({Obs::Constant(0.3), Act(1, 0.5), {OriginKind::Operator, 7, 1, 2}});
  RunRecord r;
  r.id = 2, r.policy = "left", r.outcome = Outcome::Success, r.completion = 100, r.duration = 1, r.speed_mean = 1;
  for (int i = 0; i < 3; ++i) {
    TraceStep st;
    st.x = i, st.t = i / 30.0, st.selected = 0;
    r.trace.push_back(st);
  }
  r.feedback.push_back({{0, 2, false, 7, 1}, {0, 0, 0, 1, 0, 0}});
  s.history.push_back(r);
  s.next_id = 3;
  return sessionToJson(s);
}

std::string error(const json& j, const SessionLimits& lim = {}) {
  try {
    sessionFromJson(j, lim);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}
std::string errorText(const std::string& text, const SessionLimits& lim = {}) {
  try {
    sessionFromText(text, lim);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

fs::path dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("scaffold_session_read_test_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}
}  // namespace

TEST(SessionRead, TheSampleLoads) { EXPECT_EQ(error(good()), ""); }

TEST(SessionRead, ReferencesAreChecked) {
  json j = good();
  j["history"].push_back(j["history"][0]);
  EXPECT_EQ(error(j), "/history/1/id: run id 2 appears twice");
  j = good();
  j["next_id"] = 2;
  EXPECT_EQ(error(j), "/next_id: next_id 2 is not above the largest id in use (2)");
  j = good();
  j["datasets"][3]["points"][0][11] = 9;
  EXPECT_EQ(error(j), "/datasets/3/points/0/11: the point was made from run 9, which the history does not hold");
  j = good();
  j["history"][0]["trace"]["selected"][1] = 6;
  EXPECT_EQ(error(j), "/history/0/trace/selected: dataset index 6 does not exist (the session has 6)");
  j = good();
  j["history"][0]["feedback"][0]["added"] = {0, 0, 0, 0, 0, 0, 1};
  EXPECT_EQ(error(j), "/history/0/feedback: \"added\" counts more datasets than the session's 6");
}

TEST(SessionRead, DuplicateKeysAreRefusedWithTheirPointer) {
  std::string text = good().dump();
  const std::string from = "\"kind\":\"practice\"";
  text.replace(text.find(from), from.size(), from + ",\"kind\":\"demo\"");
  EXPECT_EQ(errorText(text), "/history/0/kind: duplicate key \"kind\" (each key may appear once in an object)");
}

TEST(SessionRead, VersionsAndOtherFiles) {
  json j = good();
  j["version"] = 2000000000;
  EXPECT_EQ(error(j), "/version: written by a newer Scaffold (session format version 2000000000; this program reads "
                      "version 1): update Scaffold to open it");
  j["version"] = 0;
  EXPECT_EQ(error(j), "/version: unknown session format version 0");
  // A newer version is the explanation even when the file fails earlier (the version comes
  // last in a file Scaffold writes).
  j = good();
  j["version"] = 3;
  j["datasets"][0]["points"][0] = "a newer point format";
  EXPECT_NE(error(j).find("/version: written by a newer Scaffold"), std::string::npos) << error(j);
  const json track = {{"format", "scaffold-track"}, {"version", 1}, {"segments", json::array()}};
  EXPECT_EQ(error(track), "/format: not a Scaffold session (expected \"scaffold-session\")");
}

TEST(SessionRead, ValuesOutsideTheSharedRangesAreRefused) {
  json j = good();
  j["datasets"][0]["points"][0][2] = 1e160;  // an import could once write this; nothing can now
  EXPECT_EQ(error(j), "/datasets/0/points/0/2: value 1e+160 is outside [-1e+06, 1e+06]");
  j = good();
  j["datasets"][1]["bandwidth"] = {{"inv_bandwidth", {1, 1, 1, 1e300, 1, 1}}};
  EXPECT_EQ(error(j), "/datasets/1/bandwidth/inv_bandwidth/3: value 1e+300 is outside [1e-100, 1e+100]");
  j = good();
  j["history"][0]["trace"]["z"][0][5] = -2e6;
  EXPECT_EQ(error(j), "/history/0/trace/z/0/5: value -2e+06 is outside [-1e+06, 1e+06]");
}

TEST(SessionRead, TuningSettingsBeyondTheirLimitsAreRefusedNamingTheSetting) {
  json j = good();
  j["settings"]["tune_global_grid"] = json::array();
  for (int i = 0; i < 20; ++i) j["settings"]["tune_global_grid"].push_back(1.0 + i);
  j["settings"]["tune_sweeps"] = 2;
  j["settings"]["tune_dim_factors"] = {0.25, 0.5, 2, 4};
  EXPECT_EQ(error(j), "/settings: tune_global_grid, tune_sweeps and tune_dim_factors ask the tuning search to try 20 + 2 "
                      "x 6 x 4 = 68 candidate bandwidths, more than the limit of 64 (which keeps re-tuning at load "
                      "within seconds)");
  j = good();
  j["settings"]["tune_max_points"] = 1001;
  EXPECT_EQ(error(j), "/settings/tune_max_points: value 1001 is outside [10, 1000]");
  j = good();
  j["settings"]["cv_folds"] = 1000;
  EXPECT_EQ(error(j), "/settings/cv_folds: value 1000 is outside [2, 100]");
  j = good();
  j["settings"]["k_select"] = 17;
  EXPECT_EQ(error(j), "/settings/k_select: value 17 is outside [1, 16]");
}

TEST(SessionRead, ZAndAOfRunsWithoutAFullTraceAreDropped) {
  json j = good();
  j["history"][0]["full_trace"] = false;
  const Session s = sessionFromJson(j);
  EXPECT_EQ(s.history[0].trace[0].z, Obs::Zero());
  j["history"][0]["full_trace"] = true;
  j["history"][0]["trace"].erase("z");
  EXPECT_EQ(error(j), "/history/0/trace: missing required field \"z\"");
}

TEST(SessionRead, TraceColumnsMustAgree) {
  json j = good();
  j["history"][0]["trace"]["y"].push_back(1);
  EXPECT_NE(error(j).find("/history/0/trace/y: has more entries than"), std::string::npos) << error(j);
  j = good();
  j["history"][0]["trace"]["z"][1] = {1, 2, 3};
  EXPECT_EQ(error(j), "/history/0/trace/z/1: expected 6 numbers");
}

TEST(SessionRead, FifosAndFoldersAreRefusedWithoutBlocking) {
  const fs::path fifo = dir() / "s.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    loadSession(fifo.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), fifo.string() + ": is a FIFO (named pipe), not a regular file");
  }
  try {
    loadSession(dir().string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir().string() + ": is a folder, not a file");
  }
}

// Linear time: a million small objects and the largest datasets are refused at the first
// value beyond the limit, long before the end (the old loader parsed everything first, with
// a quadratic callback). The ctest TIMEOUT guards; the speed is in BM_LoadSession.
TEST(SessionRead, LinearTimeForAMillionRunObjects) {
  std::string text = good().dump();
  std::string runs = "\"history\":[";
  for (int i = 0; i < 1'000'000; ++i) runs += i ? ",{}" : "{}";
  text.replace(text.find("\"history\":["), 11, runs);
  EXPECT_EQ(errorText(text), "/history/0: missing required field \"id\"");
  // Valid runs beyond the count: refused at the first one too many.
  const json g = good();
  std::string many = "\"history\":[";
  for (int i = 0; i < 2000; ++i) many += (i ? "," : "") + g["history"][0].dump();
  text = g.dump();
  text.replace(text.find("\"history\":["), 11, many);
  SessionLimits lim;
  lim.max_runs = 1000;
  EXPECT_EQ(errorText(text, lim), "/history: has more than the limit of 1000 runs");
}

TEST(SessionRead, LinearTimeForTooManyPoints) {
  std::string text = good().dump();
  std::string pts = "\"points\":[";
  for (int i = 0; i < 1'000'000; ++i) pts += "[0,0,0,0,0,0,0,0,0,-1,-1,1],";
  text.replace(text.find("\"points\":["), 10, pts);
  SessionLimits lim;
  lim.max_points = 100'000;
  EXPECT_EQ(errorText(text, lim), "/datasets/0/points: has more than the limit of 100000 points per dataset");
  EXPECT_EQ(errorText(text), "");  // within the real limit it loads
}

// Memory: what a session needs in memory is bounded by its file's size. Long traces of "0"
// take 128 bytes per step from 18 bytes of text; beyond twice the text plus 48 MiB they are
// refused as they arrive.
TEST(SessionRead, MemoryIsBoundedByTheFileSize) {
  json j = good();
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
  for (const char* c : {"nn_distance", "progress", "selected", "strong", "support_level", "t", "theta", "x", "y"}) {
    const std::string key = "\"" + std::string(c) + "\":[";
    const auto b = text.find(key) + key.size() - 1;
    text.replace(b, text.find(']', b) - b + 1, zeros);
  }
  EXPECT_NE(errorText(text).find("/history/0/trace/nn_distance: holding this session would take more than"), std::string::npos)
      << errorText(text);
}
