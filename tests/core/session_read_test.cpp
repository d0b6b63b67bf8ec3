// The session loader (core/session_read.cpp): what it refuses, with which words, and that it
// stays linear in time and bounded in memory on large and pathological files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/session.h"
#include "session_fixture.h"

using namespace scaffold::core;
namespace fs = std::filesystem;

using scaffold::test::goodSession;
using scaffold::test::sessionError;
using scaffold::test::sessionTextError;

namespace {
json good() { return goodSession(); }
std::string error(const json& j, const SessionLimits& lim = {}) { return sessionError(j, lim); }
std::string errorText(const std::string& t, const SessionLimits& lim = {}) { return sessionTextError(t, lim); }
fs::path dir() { return scaffold::test::sessionTestDir(); }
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
                      "version 2): update Scaffold to open it");
  j["version"] = 3;
  EXPECT_NE(error(j).find("written by a newer Scaffold (session format version 3"), std::string::npos);
  j["version"] = 0;
  EXPECT_EQ(error(j), "/version: unknown session format version 0");
  // 2^64 and beyond do not fit an integer: still a newer version, not "expected an integer".
  std::string text = good().dump();
  text.replace(text.find("\"version\":2"), 11, "\"version\":18446744073709551616");
  EXPECT_NE(errorText(text).find("/version: written by a newer Scaffold"), std::string::npos) << errorText(text);
  j["version"] = 2.5;
  EXPECT_EQ(error(j), "/version: expected an integer, found number");
  // A newer version is the explanation even when the file fails earlier (the version comes
  // last in a file Scaffold writes).
  j = good();
  j["version"] = 3;
  j["datasets"][0]["points"][0] = "a newer point format";
  EXPECT_NE(error(j).find("/version: written by a newer Scaffold"), std::string::npos) << error(j);
  const json track = {{"format", "scaffold-track"}, {"version", 1}, {"segments", json::array()}};
  EXPECT_EQ(error(track), "/format: not a Scaffold session (expected \"scaffold-session\")");
  // JSON of another kind with no "format" at all is said to be no session, also when one of
  // its members would fail first.
  const std::string no_session = "not a Scaffold session (it has no \"format\": \"scaffold-session\")";
  EXPECT_EQ(error(json{{"foo", 1}}), no_session);
  EXPECT_EQ(error(json::array({1, 2})), "not a Scaffold session (a session is a JSON object, not an array)");
  EXPECT_EQ(error(json(3)), "not a Scaffold session (a session is a JSON object, not a number)");
  EXPECT_EQ(error(json{{"datasets", "x"}, {"foo", 1}}), no_session);
  // A session that lost its "format" is not one either; one with it keeps its own error.
  j = good();
  j.erase("format");
  EXPECT_EQ(error(j), no_session);
  j = good();
  j["datasets"] = "x";
  EXPECT_NE(error(j).find("/datasets"), std::string::npos) << error(j);
}

// A newer Scaffold's file may hold JSON this version cannot parse: when it ends with a newer
// top-level version, the message says to update (and still gives the syntax error); it had
// given the syntax error alone. A file of this version keeps its syntax error.
TEST(SessionRead, JsonThisVersionCannotReadOfANewerVersionSaysToUpdate) {
  std::string text = good().dump(1);
  text.replace(text.find("\"next_id\""), 0, "\"new\": [1,,2],\n ");
  EXPECT_EQ(errorText(text).rfind("line ", 0), 0u) << errorText(text);  // version 2: the syntax
  const std::size_t v = text.rfind("\"version\": 2");
  ASSERT_NE(v, std::string::npos);
  text.replace(v, 12, "\"version\": 3");
  const std::string said = errorText(text);
  EXPECT_EQ(said.rfind("/version: written by a newer Scaffold (session format version 3; this program reads version 2): "
                       "update Scaffold to open it (this version cannot read its JSON: line ", 0), 0u) << said;
  // From a file, where the format's name straddles the 1 MiB chunks it is searched in.
  const std::string tail = "\"format\": \"scaffold-session\", \"x\": [1,,2], \"version\": 3}";
  const std::size_t pad = (std::size_t(1) << 20) - 8 - 1 - 10;  // "scaffold-session" from 8 bytes before 1 MiB
  const fs::path file = fs::path(::testing::TempDir()) / "scaffold_newer_syntax.json";
  std::ofstream(file) << "{" << std::string(pad, ' ') << tail;
  try {
    (void)loadSession(file.string());
    ADD_FAILURE() << "loaded";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(": /version: written by a newer Scaffold (session format version 3;"), std::string::npos)
        << e.what();
  }
  fs::remove(file);
  EXPECT_EQ(newerVersionNote("\"version\": 2\n}"), "");
  EXPECT_EQ(newerVersionNote("\"version\": 3, \"more\": 1}"), "");  // not the last member
}

TEST(SessionRead, ValuesOutsideTheSharedRangesAreRefused) {
  json j = good();
  j["datasets"][0]["points"][0][2] = 1e160;  // an import could once write this; nothing can now
  EXPECT_EQ(error(j), "/datasets/0/points/0/2: value 1e+160 is outside [-1e+06, 1e+06]");
  j = good();
  j["history"][0]["trace"]["z"][0][5] = -2e6;
  EXPECT_EQ(error(j), "/history/0/trace/z/0/5: value -2e+06 is outside [-1e+06, 1e+06]");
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

TEST(SessionRead, LinearTimeForTooManyPoints) {
  std::string text = good().dump();
  std::string pts = "\"points\":[";
  for (int i = 0; i < 1'000'000; ++i) pts += "[0,0,0,0,0,0,0,0,0,-1,-1,1],";
  text.replace(text.find("\"points\":["), 10, pts);
  SessionLimits lim;
  lim.max_points = 100'000;
  EXPECT_EQ(errorText(text, lim),
            "/datasets/0/points: the session holds more than the limit of 100000 points (all datasets together)");
  EXPECT_EQ(errorText(text), "/datasets/0/points: the session holds more than the limit of 200000 points (all datasets "
                             "together)");
}

