// Reading seed folders for `scaffold sweep --collect`: small hand-made results.json files, each
// refused (exit 2, "FILE: /pointer: problem") or read; the binary runs only where the old
// failure was a hang or a crash, which would take the test process with it.
#include "app/sweep_read.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "app/cli_common.h"
#include "tests/test_files.h"

namespace fs = std::filesystem;
using nlohmann::json;
using scaffold::app::readSeedResults;
using scaffold::app::UsageError;

namespace {
const std::string kCollectBin = SCAFFOLD_BINARY;

// A fresh folder per test (tests of this file run in parallel processes).
fs::path scratch(const std::string& name) {
  static const fs::path base = testfiles::freshDir("scaffold_sweep_read_test");
  const fs::path d = base / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The smallest results.json the summary reads, as `reproduce` shapes it.
json minimalResults(std::uint64_t seed = 1) {
  return {{"seed", seed},
          {"track", "paper"},
          {"quick", true},
          {"policies", {{"SF_F", {{"completion_mean", 95.0}, {"speed_mean", 2.1}, {"complete", 8}, {"runs", 10},
                                  {"course", "full"}, {"max_curvature", 0.4}}}}},
          {"development", {{"SF_F", {{"practice_runs", 40}, {"datapoints", 900}, {"stop_reason", "satisfied"}}}}},
          {"methods", {{{"method", "fps"}, {"final_policy", "SF_F"}, {"teacher", {{"teacher_seconds", 600.0}}},
                        {"curve", {{{"practice_runs", 0}, {"completion_mean", 50.0}, {"teacher_seconds", 100.0}}}},
                        {"first_90", nullptr}}}}};
}

fs::path writeSeedResults(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir / name);
  std::ofstream(dir / name / "results.json") << text;
  return dir / name / "results.json";
}

// The message readSeedResults throws, or "" when it reads the folder.
std::string collectRefusal(const fs::path& dir) {
  try {
    readSeedResults(dir.string());
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

testfiles::Result runCollect(const fs::path& dir) {
  return testfiles::run("timeout 60 " + kCollectBin, dir.parent_path(), "sweep --collect " + dir.string());
}
}  // namespace

TEST(SweepRead, AReproductionsResultsAreRead) {
  const fs::path d = scratch("good");
  writeSeedResults(d, "seed-1", minimalResults(1).dump());
  writeSeedResults(d, "seed-2", minimalResults(2).dump());
  const auto seeds = readSeedResults(d.string());
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_EQ(seeds[1].first, 2u);
  EXPECT_EQ(seeds[1].second["policies"]["SF_F"]["complete"], 8);
  EXPECT_EQ(seeds[1].second["development"]["SF_F"]["stop_reason"], "satisfied");
  EXPECT_EQ(seeds[1].second["methods"][0]["teacher"]["teacher_seconds"], 600.0);
  // The teacher's settings, when recorded, are read by their kinds.
  json with = minimalResults(1);
  with["teacher_settings"] = {{"take_back", false}, {"patience", 60}, {"slow_fraction", 0.9}};
  writeSeedResults(d, "seed-1", with.dump());
  const auto again = readSeedResults(d.string());
  EXPECT_EQ(again[0].second["teacher_settings"]["take_back"], false);
  EXPECT_EQ(again[0].second["teacher_settings"]["patience"], 60);
  EXPECT_FALSE(again[1].second.contains("teacher_settings"));
}

TEST(SweepRead, SpecialAndOversizedFilesAreRefusedWithoutBlocking) {
  const fs::path d = scratch("fifo");
  fs::create_directories(d / "seed-1");
  ASSERT_EQ(::mkfifo((d / "seed-1" / "results.json").c_str(), 0600), 0);
  testfiles::Result r = runCollect(d);
  EXPECT_EQ(r.code, 2) << r.err;  // 124: timeout killed it
  EXPECT_NE(r.err.find("seed-1/results.json: is a FIFO (named pipe), not a regular file"), std::string::npos) << r.err;
  const fs::path big = scratch("big");
  std::string text = minimalResults().dump();
  text.resize(scaffold::app::kMaxResultsBytes + 1, ' ');  // valid JSON, one byte over the limit
  writeSeedResults(big, "seed-1", text);
  EXPECT_NE(collectRefusal(big).find("seed-1/results.json: the file is larger than the limit of 16 MiB"), std::string::npos)
      << collectRefusal(big);
}

TEST(SweepRead, WrongShapesExit2NamingTheFileAndThePlace) {
  // Each crashed (a spread over no seeds) or exited 1 as an internal error.
  for (const char* text : {R"({"policies":{},"development":5})", R"({"policies":{},"development":[1,2]})"}) {
    const fs::path d = scratch("crash");
    writeSeedResults(d, "seed-1", text);
    const testfiles::Result r = runCollect(d);
    EXPECT_EQ(r.code, 2) << text << "\n" << r.err;
    EXPECT_NE(r.err.find("seed-1/results.json: /development: expected an object, found "), std::string::npos) << r.err;
  }
  const std::vector<std::pair<std::function<void(json&)>, std::string>> cases = {
      {[](json& j) { j["track"] = 5; }, "/track: expected a string, found number"},
      {[](json& j) { j["quick"] = "yes"; }, "/quick: expected true or false, found string"},
      {[](json& j) { j["development"]["SF_F"]["stop_reason"] = 7; }, "/development/SF_F/stop_reason: expected a string"},
      {[](json& j) { j["development"]["SF_F"] = 5; }, "/development/SF_F: expected an object, found number"},
      {[](json& j) { j["development"]["SF_F"].erase("datapoints"); }, "/development/SF_F: missing required field \"datapoints\""},
      {[](json& j) { j["methods"][0] = 5; }, "/methods/0: expected an object, found number"},
      {[](json& j) { j["methods"][0]["teacher"] = "x"; }, "/methods/0/teacher: expected an object, found string"},
      {[](json& j) { j["methods"][0]["curve"][0]["completion_mean"] = 101; }, "/methods/0/curve/0/completion_mean: value 101"},
      {[](json& j) { j["methods"][0]["first_90"] = 3; }, "/methods/0/first_90: expected an object or null, found number"},
      {[](json& j) { j["policies"]["SF_F"]["speed_mean"] = "fast"; }, "/policies/SF_F/speed_mean: expected a number"},
      {[](json& j) { j["policies"]["SF_F"]["completion_mean"] = 250; }, "/policies/SF_F/completion_mean: value 250 is outside [0, 100]"},
      {[](json& j) { j["policies"] = json::array(); }, "/policies: expected an object, found array"},
      // Names are printed in sweep.md's tables: one line, without | or ` (a policy named
      // "SF_F@x|y\n# evil" had broken the tables and added a heading).
      {[](json& j) { j["policies"]["SF_F@x|y\n# evil"] = j["policies"]["SF_F"]; },
       "/policies: the policy's name \"SF_F@x|y\\n# evil\" holds \"|\""},
      {[](json& j) { j["methods"][0]["method"] = "fps\n# x"; }, "/methods/0/method: \"fps\\n# x\" holds a control character"},
      {[](json& j) { j["track"] = "a`b"; }, "/track: \"a`b\" holds \"`\""},
      // The final FPS policy is read from every seed: a seed without it had been left out of the
      // goals while sweep.md's heading counted it.
      {[](json& j) { j["policies"].erase("SF_F"); }, "/policies: missing required field \"SF_F\""},
      {[](json& j) { j["development"].erase("SF_F"); }, "/development: missing required field \"SF_F\""},
      // More policies than a reproduction writes: the summary's figure took minutes to draw 5,000.
      {[](json& j) {
         for (int i = 0; j["policies"].size() < 64; ++i) j["policies"]["SF_F@t" + std::to_string(i)] = j["policies"]["SF_F"];
       },
       "/policies: 64 policies, more than a reproduction writes (at most 63)"},
      {[](json& j) {
         j["methods"] = json::array();
         for (int i = 0; i < 17; ++i) j["methods"].push_back(json::object());
       },
       "/methods: array has 17 elements, more than the limit of 16"},
      {[](json& j) { j["seed"] = 2; }, "/seed: the results of seed 2 in the folder of seed 1"},
      // Counts: integers, 0 <= complete <= runs.
      {[](json& j) { j["policies"]["SF_F"]["complete"] = 50; }, "/policies/SF_F/complete: more complete runs (50) than runs (10)"},
      {[](json& j) { j["policies"]["SF_F"]["runs"] = -5; }, "/policies/SF_F/runs: value -5 is outside [0, 1000000000]"},
      {[](json& j) { j["policies"]["SF_F"]["runs"] = 2.5; }, "/policies/SF_F/runs: expected an integer, found number"},
      // A policy evaluated on no runs has no figures (it was summarised as 100 % complete), and
      // a method listed twice was counted twice ("first ≥ 90 %: 2 of 2" over one seed).
      {[](json& j) { j["policies"]["SF_F"]["runs"] = 0, j["policies"]["SF_F"]["complete"] = 0; },
       "/policies/SF_F/runs: no evaluation runs, so its completion and speed are not figures"},
      {[](json& j) { j["methods"].push_back(j["methods"][0]); }, "/methods/1/method: method \"fps\" is listed twice"},
      // The teacher's settings: known names, each of its kind.
      {[](json& j) { j["teacher_settings"] = 3; }, "/teacher_settings: expected an object, found number"},
      {[](json& j) { j["teacher_settings"] = {{"patiense", 3}}; }, "/teacher_settings/patiense: is not a setting of the scripted teacher"},
      {[](json& j) { j["teacher_settings"] = {{"take_back", 1}}; }, "/teacher_settings/take_back: expected true or false, found number"},
      {[](json& j) { j["teacher_settings"] = {{"patience", 2.5}}; }, "/teacher_settings/patience: expected an integer, found number"},
      // Values --teacher would refuse are refused here too, with its words.
      {[](json& j) { j["teacher_settings"] = {{"window", 0}}; }, "/teacher_settings/window: window: \"0\" is not a whole number from 1"},
      {[](json& j) { j["teacher_settings"] = {{"top_speed", -1.0}}; }, "/teacher_settings/top_speed: top_speed: \"-1.0\" is not a number from 0.01"},
  };
  for (const auto& [edit, problem] : cases) {
    const fs::path d = scratch("shape");
    json j = minimalResults();
    edit(j);
    const fs::path f = writeSeedResults(d, "seed-1", j.dump());
    EXPECT_NE(collectRefusal(d).find(f.string() + ": " + problem), std::string::npos) << problem << "\n" << collectRefusal(d);
  }
  const fs::path d = scratch("type");
  json j = minimalResults();
  j["track"] = 5;
  writeSeedResults(d, "seed-1", j.dump());
  const testfiles::Result r = runCollect(d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

TEST(SweepRead, SeedsThatDifferInTrackOrModeAreRefused) {
  const fs::path d = scratch("mixed");
  writeSeedResults(d, "seed-1", minimalResults(1).dump());
  json j = minimalResults(2);
  j["quick"] = false;
  writeSeedResults(d, "seed-2", j.dump());
  EXPECT_NE(collectRefusal(d).find("seed-2/results.json: /quick: false, but seed 1 has true"), std::string::npos) << collectRefusal(d);
}

TEST(SweepRead, TwoFoldersOfOneSeedAreRefused) {
  const fs::path d = scratch("twice");
  writeSeedResults(d, "seed-1", minimalResults(1).dump());
  writeSeedResults(d, "seed-01", minimalResults(1).dump());
  EXPECT_EQ(collectRefusal(d), d.string() + ": seed-01 and seed-1 are both seed 1; keep one");
}

TEST(SweepRead, EverySeedReproduceAcceptsIsCollected) {
  const fs::path d = scratch("large");
  writeSeedResults(d, "seed-10000000000", minimalResults(10000000000ull).dump());
  writeSeedResults(d, "seed-18446744073709551615", minimalResults(18446744073709551615ull).dump());
  writeSeedResults(d, "seed-007", minimalResults(7).dump());
  const auto seeds = readSeedResults(d.string());
  ASSERT_EQ(seeds.size(), 3u);
  EXPECT_EQ(seeds[0].first, 7u);
  EXPECT_EQ(seeds[1].first, 10000000000ull);
  EXPECT_EQ(seeds[2].first, 18446744073709551615ull);
  // One past the largest is named, not skipped.
  writeSeedResults(d, "seed-18446744073709551616", minimalResults(1).dump());
  EXPECT_NE(collectRefusal(d).find("seed-18446744073709551616: seed 18446744073709551616 is beyond the largest seed"),
            std::string::npos)
      << collectRefusal(d);
}

TEST(SweepRead, UnreadableSeedFoldersSayWhy) {
  const fs::path d = scratch("loop");
  fs::create_directory_symlink("seed-2", d / "seed-1");
  fs::create_directory_symlink("seed-1", d / "seed-2");
  const testfiles::Result r = runCollect(d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("seed-1: cannot open the seed folder: Too many levels of symbolic links"), std::string::npos) << r.err;
  const fs::path f = scratch("file");
  std::ofstream(f / "seed-1") << "not a folder";
  EXPECT_EQ(collectRefusal(f), (f / "seed-1").string() + ": is a regular file, not a seed folder");
  const fs::path l = scratch("file_loop");
  fs::create_directories(l / "seed-1");
  fs::create_symlink("results.json", l / "seed-1" / "results.json");
  EXPECT_NE(collectRefusal(l).find("results.json: cannot open file: Too many levels of symbolic links"), std::string::npos)
      << collectRefusal(l);
  const fs::path m = scratch("missing");
  fs::create_directories(m / "seed-1");
  EXPECT_NE(collectRefusal(m).find("seed-1/results.json: cannot open file: No such file or directory (an unfinished seed?)"),
            std::string::npos)
      << collectRefusal(m);
}

TEST(SweepRead, PermissionDeniedSaysSo) {
  const fs::path d = scratch("denied");
  // As an unprivileged user: root reads files whatever their permissions.
  EXPECT_EQ(testfiles::asUnprivileged(d, [&]() -> std::string {
              const fs::path f = writeSeedResults(d, "seed-1", minimalResults().dump());
              fs::permissions(f, fs::perms::none);
              std::string got = collectRefusal(d);
              if (got.find(f.string() + ": cannot open file: Permission denied") == std::string::npos) return "file: " + got;
              fs::permissions(f, fs::perms::owner_all);
              fs::permissions(d / "seed-1", fs::perms::none);
              got = collectRefusal(d);
              fs::permissions(d / "seed-1", fs::perms::owner_all);
              return got.find("Permission denied") == std::string::npos ? "folder: " + got : "";
            }),
            "");
}

// A sweep summarises the seeds it ran: the folders of other seeds an earlier sweep left (here
// one of another mode, which would refuse the whole summary) are named and not read.
TEST(SweepRead, OnlyTheSeedsAskedForAreRead) {
  const fs::path d = scratch("only");
  json full = minimalResults(1);
  full["quick"] = false;
  writeSeedResults(d, "seed-1", full.dump());
  writeSeedResults(d, "seed-2", minimalResults(2).dump());
  writeSeedResults(d, "seed-3", minimalResults(3).dump());
  const std::vector<std::uint64_t> only{2, 3};
  std::vector<std::string> left_out;
  const auto seeds = readSeedResults(d.string(), &only, &left_out);
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_EQ(seeds[0].first, 2u);
  EXPECT_EQ(seeds[1].first, 3u);
  EXPECT_EQ(left_out, (std::vector<std::string>{"seed-1"}));
  // Without the list, every folder, and the mixed modes are refused.
  EXPECT_THROW(readSeedResults(d.string()), UsageError);
}

// Before a sweep writes its seed folders: another name for one of its seeds, and a seed folder
// that is a link, are refused up front (the first was refused only after the seed had run; a
// link sent the seed's outputs elsewhere, and a dangling one made its target).
TEST(SweepRead, SeedFoldersASweepWouldWriteAreCheckedFirst) {
  const fs::path d = scratch("to-write");
  writeSeedResults(d, "seed-03", minimalResults(3).dump());
  EXPECT_NO_THROW(scaffold::app::checkSeedFoldersToWrite(d.string(), {1, 2, 4}));
  try {
    scaffold::app::checkSeedFoldersToWrite(d.string(), {3});
    ADD_FAILURE() << "seed-03 was not refused";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), d.string() + ": seed-03 is seed 3, which this sweep writes as seed-3; rename or remove "
                                                  "it (a summary cannot hold both)");
  }
  fs::create_symlink("/nonexistent-scaffold-target", d / "seed-5");
  EXPECT_THROW(scaffold::app::checkSeedFoldersToWrite(d.string(), {5}), UsageError);
  EXPECT_FALSE(fs::exists("/nonexistent-scaffold-target"));
  EXPECT_NO_THROW(scaffold::app::checkSeedFoldersToWrite(d.string(), {6}));
}
