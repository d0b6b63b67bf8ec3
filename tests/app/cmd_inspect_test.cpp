// scaffold inspect (app/cmd_inspect.cpp): the evaluations and the feedback a session holds,
// as text and as JSON.
#include <gtest/gtest.h>

#include <filesystem>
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
