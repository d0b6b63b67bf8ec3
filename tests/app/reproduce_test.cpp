// Integration test of `scaffold reproduce --quick`: files, schema, determinism across runs
// and --jobs, a different seed gives different runs, and feedback raises completion over SF_I.
#include <gtest/gtest.h>

#include <algorithm>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace {
// Shared by the test processes of this file (ctest runs each case in its own process): a
// ctest fixture empties it before they run, and a file lock makes each quick run happen once.
const fs::path& base() {
  static const fs::path d = [] {
    fs::path p = SCAFFOLD_REPRODUCE_DIR;
    fs::create_directories(p);
    return p;
  }();
  return d;
}
struct Lock {
  int fd;
  Lock() : fd(::open((base() / "lock").c_str(), O_CREAT | O_RDWR, 0644)) { ::flock(fd, LOCK_EX); }
  ~Lock() { ::flock(fd, LOCK_UN), ::close(fd); }
};
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
int run(const std::string& args) {
  const std::string cmd = std::string(SCAFFOLD_BINARY) + " " + args + " 2>" + (base() / ("stderr" + std::to_string(::getpid()))).string();
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
// Output folder of a quick run, made once per (seed, jobs).
fs::path quick(int seed, int jobs) {
  const fs::path out = base() / ("s" + std::to_string(seed) + "_j" + std::to_string(jobs));
  Lock lock;
  if (!fs::exists(out / "results.json")) {
    EXPECT_EQ(run("reproduce --quick --seed " + std::to_string(seed) + " --jobs " + std::to_string(jobs) + " --out " +
                  out.string()),
              0)
        << slurp(base() / ("stderr" + std::to_string(::getpid())));
  }
  return out;
}
}  // namespace

TEST(Reproduce, WritesEveryFileWithTheSchema) {
  const fs::path out = quick(1, 2);
  for (const char* f : {"results.json", "report.md", "evaluations.csv", "learning_curve.csv", "session.json",
                        "session_demo.json", "fig3_selection.png", "fig4_completion_primitives.png",
                        "fig5_speed_primitives.png", "fig6_learning_curve.png", "fig7_completion_scaffolded.png",
                        "fig8_speed_scaffolded.png"})
    EXPECT_TRUE(fs::exists(out / f) && fs::file_size(out / f) > 0) << f;
  const auto j = nlohmann::json::parse(slurp(out / "results.json"));
  EXPECT_EQ(j["seed"], 1);
  EXPECT_EQ(j["track"], "paper");
  EXPECT_EQ(j["quick"], true);
  for (const char* set : {"PD_I", "PF_F", "PD_F"})
    for (const char* p : {"left", "straight", "right"}) EXPECT_TRUE(j["policies"].contains(std::string(set) + "." + p));
  for (const char* name : {"SF_I", "SF_STAR", "SF_F", "SD_I", "SD_STAR", "SD_F", "SF_F@tight", "SF_F@shuffle"}) {
    ASSERT_TRUE(j["policies"].contains(name)) << name;
    const auto& p = j["policies"][name];
    for (const char* k : {"completion_mean", "completion_std", "speed_mean", "speed_mean_std", "speed_max", "rot_max",
                          "efficiency_mean", "efficiency_std", "runs"})
      EXPECT_TRUE(p.contains(k)) << name << " " << k;
    EXPECT_EQ(p["runs"], 10);
    EXPECT_GE(p["completion_mean"].get<double>(), 0);
    EXPECT_LE(p["completion_mean"].get<double>(), 100);
    EXPECT_TRUE(p["efficiency_mean"].is_null() == (p["complete"].get<int>() == 0));
  }
  EXPECT_EQ(j["policies"]["SF_F@shuffle"]["track"], "shuffle");
  EXPECT_EQ(j["policies"]["SF_F"]["track"], "paper");
  for (const char* d : {"PF_F.left", "PD_F.right", "SF_F", "SF_STAR", "SD_F", "SD_STAR"}) {
    EXPECT_GE(j["development"][d]["practice_runs"].get<int>(), 1) << d;
    EXPECT_TRUE(j["development"][d].contains("datapoints"));
  }
  ASSERT_GE(j["learning_curve"].size(), 2u);
  EXPECT_EQ(j["learning_curve"][0]["practice_runs"], 0);
  // evaluations.csv: a header and one row per evaluation run (17 policies x 10 runs: 9
  // primitives, SF_I/STAR/F, SD_I/STAR/F, SF_F on two other tracks).
  std::istringstream csv(slurp(out / "evaluations.csv"));
  std::string line;
  int rows = -1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 170);
  // The report puts the paper's figures beside ours.
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("Table 5"), std::string::npos);
  EXPECT_NE(report.find("97.5 ± 7.9"), std::string::npos);
  // The final session loads in `scaffold evaluate`.
  EXPECT_EQ(run("evaluate " + (out / "session.json").string() + " --runs 2 --json >" + (base() / ("e" + std::to_string(::getpid()) + ".json")).string()), 0)
      << slurp(base() / ("stderr" + std::to_string(::getpid())));
  EXPECT_EQ(nlohmann::json::parse(slurp(base() / ("e" + std::to_string(::getpid()) + ".json")))["runs"], 2);
}

TEST(Reproduce, DeterministicForASeedAndAcrossJobs) {
  const std::string a = slurp(quick(1, 2) / "results.json"), b = slurp(quick(1, 1) / "results.json");
  EXPECT_EQ(a, b);
  EXPECT_EQ(slurp(quick(1, 2) / "session.json"), slurp(quick(1, 1) / "session.json"));
  const std::string c = slurp(quick(2, 2) / "results.json");
  EXPECT_NE(a, c);
}

// Full-track feedback raises the scaffolded policy above where it started during practice. (The
// final quick-mode policy need not be the best: seed 1's learning curve goes 50, 90, 12, 45,
// 100, 33 % — the instability docs/reproduction.md reports.)
TEST(Reproduce, FeedbackRaisesCompletionDuringPractice) {
  const auto j = nlohmann::json::parse(slurp(quick(1, 2) / "results.json"));
  const auto& curve = j["learning_curve"];
  ASSERT_GE(curve.size(), 2u);
  double best = 0;
  for (std::size_t i = 1; i < curve.size(); ++i) best = std::max(best, curve[i]["completion_mean"].get<double>());
  EXPECT_GT(best, curve[0]["completion_mean"].get<double>() + 20);
}

TEST(Reproduce, BadArgumentsExitTwo) {
  EXPECT_EQ(run("reproduce --quick --seed x --out " + (base() / "bad").string()), 2);
  EXPECT_EQ(run("reproduce --quick --track /nonexistent.json --out " + (base() / "bad").string()), 2);
}
