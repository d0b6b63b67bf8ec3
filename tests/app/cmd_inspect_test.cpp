// scaffold inspect (app/cmd_inspect.cpp): the evaluations and the feedback a session holds,
// as text and as JSON.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/session.h"
#include "tests/test_files.h"

using namespace scaffold;
namespace fs = std::filesystem;

namespace {
const fs::path& inspectDir() {
  static const fs::path d = testfiles::freshDir("scaffold_inspect_test");
  return d;
}
testfiles::Result inspectRun(const std::string& args) { return testfiles::run(SCAFFOLD_BINARY, inspectDir(), args, ""); }
// The example session (the scripted teacher's), made once.
const fs::path& exampleSession() {
  static const fs::path p = [] {
    const fs::path out = inspectDir() / "example.json";
    EXPECT_EQ(inspectRun("example --out " + out.string()).code, 0);
    return out;
  }();
  return p;
}
}  // namespace

// The window's evaluations, saved with a session, are listed by inspect (JSON: as saved).
TEST(Inspect, ListsTheEvaluations) {
  core::Session s = core::loadSession(exampleSession().string());
  EXPECT_TRUE(nlohmann::json::parse(inspectRun("inspect " + exampleSession().string() + " --json").out)["evaluations"].empty());
  core::EvaluationRecord e;
  e.label = "left primitive on its region (N=4, seed 2)";
  e.policy = "left", e.region = "left", e.seed = 2;
  e.summary.runs = 4, e.summary.complete = 3, e.summary.completion_mean = 87.5, e.summary.speed_mean = 0.875;
  e.summary.efficiency_mean = 6.5, e.summary.efficiency_std = 0.25;
  s.evaluations = {e};
  const fs::path with = inspectDir() / "with_evaluations.json";
  core::saveSession(with.string(), s);
  const testfiles::Result j = inspectRun("inspect " + with.string() + " --json");
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["evaluations"], nlohmann::json::array({core::evaluationJson(e)}));
  const testfiles::Result text = inspectRun("inspect " + with.string());
  EXPECT_NE(text.out.find("\n1 evaluation: complete/N, completion % mean, speed m/s mean\n3/4   87.5  0.88  left "
                          "primitive on its region (N=4, seed 2)\n"),
            std::string::npos)
      << text.out;
}

// How much feedback was given, how much of it suggestions taken as suggested, and when.
TEST(Inspect, SummarisesTheFeedback) {
  core::Session s = core::loadSession(exampleSession().string());
  std::size_t items = 0, runs = 0;
  for (const auto& r : s.history) items += r.feedback.size(), runs += !r.feedback.empty();
  ASSERT_GT(items, 2u);
  auto j = nlohmann::json::parse(inspectRun("inspect " + exampleSession().string() + " --json").out)["feedback"];
  EXPECT_EQ(j, (nlohmann::json{{"items", items}, {"runs", runs}, {"suggested", 0}, {"first_given_at", nullptr},
                               {"last_given_at", nullptr}}));
  for (auto& r : s.history)
    for (auto& f : r.feedback) f.given_at = "2026-12-24T16:40:0" + std::to_string(items-- % 10) + "Z";
  for (auto& r : s.history)  // the first run with feedback: one item taken as suggested
    if (!r.feedback.empty()) {
      r.feedback.front().suggested = true;
      break;
    }
  const fs::path with = inspectDir() / "with_times.json";
  core::saveSession(with.string(), s);
  j = nlohmann::json::parse(inspectRun("inspect " + with.string() + " --json").out)["feedback"];
  EXPECT_EQ(j["suggested"], 1);
  EXPECT_EQ(j["first_given_at"], "2026-12-24T16:40:00Z");
  EXPECT_EQ(j["last_given_at"], "2026-12-24T16:40:09Z");
  const std::string text = inspectRun("inspect " + with.string()).out;
  EXPECT_NE(text.find("of them the teacher's suggestions taken as suggested; given from 2026-12-24T16:40:00Z to "
                      "2026-12-24T16:40:09Z (UTC)\n"),
            std::string::npos)
      << text;
}

// Support values keep their column whatever their size: fixed inverse bandwidths of 1e100 make
// distances of about 1e50, which "%.4f" printed as 50-digit numbers.
TEST(Inspect, HugeSupportValuesKeepTheirColumn) {
  const fs::path csv = inspectDir() / "far.csv";
  std::ofstream(csv) << "v,omega,a,b,c,d,target_v,target_omega\n1,0,0,0,0,0,1,0\n2,0,1,0,0,0,1,0\n3,0,5,0,0,0,1,0\n";
  const fs::path out = inspectDir() / "far.json";
  ASSERT_EQ(inspectRun("import --dataset left=" + csv.string() + " --inv-bandwidth 1e100,1e100,1e100,1e100,1e100,1e100" +
                       " --out " + out.string())
                .code,
            0);
  const testfiles::Result r = inspectRun("inspect " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t at = r.out.find("\nleft ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
  // Name (20), points (8), then three 10-character columns and the bandwidths.
  EXPECT_EQ(line.substr(28, 32), "  2.28e+50  4.34e+49  4.45e+50  ") << line;
  EXPECT_EQ(line.substr(60), "1e+100 1e+100 1e+100 1e+100 1e+100 1e+100") << line;
}
