// Integration tests of the scaffold binary's headless subcommands.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/csv.h"
#include "sim/demonstrator.h"

using namespace scaffold;
namespace fs = std::filesystem;

namespace {
struct Result {
  int code;
  std::string out, err;
};

const fs::path& dir() {
  static const fs::path d = [] {
    // One folder per process: ctest runs the cases of this file in parallel processes.
    fs::path p = fs::temp_directory_path() / ("scaffold_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Result run(const std::string& args, const std::string& stdin_text = "") {
  const fs::path in = dir() / "stdin.txt", out = dir() / "stdout.txt", err = dir() / "stderr.txt";
  std::ofstream(in) << stdin_text;
  const std::string cmd = std::string(SCAFFOLD_BINARY) + " " + args + " <" + in.string() + " >" + out.string() + " 2>" +
                          err.string();
  const int st = std::system(cmd.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(out), slurp(err)};
}

std::string trackFile() { return std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json"; }

// Demonstrations of each region written as CSV, and the session imported from them.
const fs::path& session() {
  static const fs::path s = [] {
    const sim::Track t = sim::Track::load(trackFile());
    const sim::Camera cam(t);
    std::string args = "import --track " + trackFile();
    for (const std::string r : {"left", "straight", "right"}) {
      core::Dataset d;
      const sim::Course c = sim::courseFor(t, core::CourseId::region(r));
      for (int k = 0; k < 2; ++k) {
        sim::Demonstrator dm(t, c, static_cast<std::uint64_t>(k));
        for (const auto& st : sim::runEpisode(t, cam, c, dm, 10 + static_cast<std::uint64_t>(k)).trace)
          d.points.push_back({st.z, st.a, {}});
      }
      std::ofstream(dir() / (r + ".csv")) << core::datasetToCsv(d);
      args += " --dataset " + r + "=" + (dir() / (r + ".csv")).string();
    }
    const fs::path out = dir() / "s.json";
    const Result res = run(args + " --out " + out.string());
    EXPECT_EQ(res.code, 0) << res.err;
    return out;
  }();
  return s;
}

std::size_t csvRows(const fs::path& p) {
  std::ifstream in(p);
  return core::readCsv(in, p.string(), 8, core::datasetCsvHeader()).rows();
}
}  // namespace

TEST(Cli, ImportThenInspect) {
  const Result r = run("inspect " + session().string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["datasets"].size(), 6u);
  EXPECT_EQ(j["datasets"][0]["name"], "left");
  EXPECT_EQ(j["datasets"][0]["size"], csvRows(dir() / "left.csv"));
  EXPECT_EQ(j["datasets"][3]["size"], 0);
  const auto& sup = j["datasets"][2]["support"];
  EXPECT_GT(sup["mu"].get<double>(), 0);
  EXPECT_NEAR(sup["thresholds"]["5"].get<double>(), sup["mu"].get<double>() + 5 * sup["sigma"].get<double>(), 1e-9);
  EXPECT_EQ(j["datasets"][1]["inv_bandwidth"].size(), 6u);
  const Result text = run("inspect " + session().string());
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("straight.feedback"), std::string::npos);
}

TEST(Cli, PredictWritesOneRowPerQuery) {
  const std::string queries = "v,omega,a,b,c,d\n1.0,0.2,0,0.15,0,-0.75\n0.5,-0.3,0,-0.2,0.1,-0.7\n1e6,0,0,0,0,0\n";
  const Result r = run("predict " + session().string() + " --policy scaffold", queries);
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "target_v,target_omega,nn_distance,strongly_supported,selected");
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::stringstream ls(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 5u) << line;
    EXPECT_TRUE(std::isfinite(std::stod(cells[0])) && std::isfinite(std::stod(cells[1])));
    EXPECT_TRUE(cells[4] == "left" || cells[4] == "straight" || cells[4] == "right") << cells[4];
    if (rows == 3) {
      EXPECT_EQ(cells[3], "0");  // far from all data: weakly supported
    }
  }
  EXPECT_EQ(rows, 3);
  const Result one = run("predict " + session().string() + " --policy right", "1,0,0,-0.2,0,-0.75\n");
  ASSERT_EQ(one.code, 0);
  EXPECT_NE(one.out.find(",right\n"), std::string::npos);
}

TEST(Cli, ExportReturnsTheImportedRows) {
  const fs::path out = dir() / "export.csv";
  const Result r = run("export " + session().string() + " --dataset straight --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(out), slurp(dir() / "straight.csv"));
}

TEST(Cli, EvaluateJson) {
  const Result r = run("evaluate " + session().string() + " --policy straight --runs 3 --seed 4 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["runs"], 3);
  EXPECT_EQ(j["region"], "straight");
  for (const char* k : {"completion_mean", "completion_std", "speed_mean", "speed_mean_std", "speed_max", "rot_max",
                        "steps", "sim_seconds", "wall_seconds"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GT(j["steps"].get<int>(), 0);
  const Result again = run("evaluate " + session().string() + " --policy straight --runs 3 --seed 4 --json --jobs 2");
  auto j2 = nlohmann::json::parse(again.out);
  EXPECT_EQ(j2["completion_mean"], j["completion_mean"]);
  EXPECT_EQ(j2["speed_mean"], j["speed_mean"]);
}

TEST(Cli, FixedInverseBandwidth) {
  session();  // writes the CSVs
  const fs::path out = dir() / "fixed.json";
  const Result r = run("import --dataset left=" + (dir() / "left.csv").string() +
                       " --inv-bandwidth 1,2,3,4,5,6 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(run("inspect " + out.string() + " --json").out);
  EXPECT_EQ(j["datasets"][0]["inv_bandwidth"], nlohmann::json({1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(j["datasets"][0]["bandwidth_fixed"], true);
}

TEST(Cli, BadInputExitsTwoWithAMessage) {
  std::ofstream(dir() / "nan.csv") << "v,omega,a,b,c,d,target_v,target_omega\n1,2,3,4,5,6,7,8\n1,2,3,nan,5,6,7,8\n";
  Result r = run("import --dataset left=" + (dir() / "nan.csv").string() + " --out " + (dir() / "x.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nan.csv:3: column 4: value is not finite"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "x.json"));
  r = run("inspect " + (dir() / "missing.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing.json: cannot open file"), std::string::npos) << r.err;
  std::ofstream(dir() / "broken.json") << "{\"format\": \"scaffold-session\", \"version\": 1}";
  r = run("evaluate " + (dir() / "broken.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("broken.json: /: missing required field"), std::string::npos) << r.err;
  r = run("predict " + session().string() + " --policy nope", "");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown dataset \"nope\""), std::string::npos);
  r = run("predict " + session().string(), "1,2,3\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("stdin:1: expected 6 columns, found 3"), std::string::npos) << r.err;
  r = run("evaluate " + session().string() + " --runs zero");
  EXPECT_EQ(r.code, 2);
  r = run("evaluate " + session().string() + " --region nowhere");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no region \"nowhere\""), std::string::npos);
  r = run("frobnicate");
  EXPECT_EQ(r.code, 2);
  r = run("export " + session().string() + " --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--dataset"), std::string::npos);
}
