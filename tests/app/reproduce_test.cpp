// Integration test of `scaffold reproduce --quick`: files, schema, determinism across runs
// and --jobs, a different seed gives different runs, feedback raises completion over SF_I, and
// the runs that count toward the teacher's streak get no feedback.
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

#include "core/session.h"
#include "sim/episode.h"
#include "sim/protocol.h"
#include "sim/teacher.h"
#include "sim/teacher_settings.h"
#include "sim/track.h"
#include "tests/figure_files.h"
#include "tests/test_files.h"

namespace fs = std::filesystem;
using namespace scaffold;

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
using testfiles::slurp;
int run(const std::string& args) {
  const std::string cmd = std::string(SCAFFOLD_BINARY) + " " + args + " 2>" + (base() / ("stderr" + std::to_string(::getpid()))).string();
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
// Output folder of a quick run, made once per (seed, jobs).
fs::path quick(int seed, int jobs) {
  std::string name = "s";  // built by appends: GCC 12 warns falsely (-Wrestrict) on "s" + std::string
  name += std::to_string(seed) + "_j" + std::to_string(jobs);
  const fs::path out = base() / name;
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
                        "session_demo.json"})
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
  double speed_sum = 0;  // SF_F's speed_mean column, summed in the rows' order as the mean is
  int speed_rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    if (line.rfind("SF_F,", 0) != 0) continue;
    std::istringstream fields(line);
    std::string f;
    for (int c = 0; c <= 6 && std::getline(fields, f, ','); ++c) {}
    speed_sum += std::strtod(f.c_str(), nullptr), ++speed_rows;
  }
  EXPECT_EQ(rows, 170);
  // The rows hold every digit: results.json's mean is theirs exactly (10 digits had left it
  // 1e-9 off).
  ASSERT_EQ(speed_rows, 10);
  EXPECT_EQ(speed_sum / speed_rows, j["policies"]["SF_F"]["speed_mean"].get<double>());
  // The report puts the paper's figures beside ours.
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("Table 5"), std::string::npos);
  EXPECT_NE(report.find("97.5 ± 7.9"), std::string::npos);
  // Each generalisation track beside its sharpest turn: tight.json's r = 2 m turns are
  // sharper than paper.json's r = 2.5 m.
  EXPECT_NE(report.find("The training track's sharpest turn has a radius of 2.50 m."), std::string::npos);
  EXPECT_NE(report.find("| tight | 2.00 | "), std::string::npos);
  EXPECT_DOUBLE_EQ(j["policies"]["SF_F@tight"]["max_curvature"].get<double>(), 0.5);
  // The final session loads in `scaffold evaluate`.
  EXPECT_EQ(run("evaluate " + (out / "session.json").string() + " --runs 2 --json >" + (base() / ("e" + std::to_string(::getpid()) + ".json")).string()), 0)
      << slurp(base() / ("stderr" + std::to_string(::getpid())));
  EXPECT_EQ(nlohmann::json::parse(slurp(base() / ("e" + std::to_string(::getpid()) + ".json")))["runs"], 2);
}

#ifdef SCAFFOLD_HAS_UI
// Every figure as PNG and SVG; the SVGs' axes at round ticks that cover the plotted values;
// report.md embeds the SVGs.
TEST(Reproduce, FiguresAsPngAndSvgWithRoundTicks) {
  const fs::path out = quick(1, 2);
  const auto j = nlohmann::json::parse(slurp(out / "results.json"));
  const std::string report = slurp(out / "report.md");
  const std::vector<double> percent = {0, 20, 40, 60, 80, 100};
  for (const char* f : {"fig4_completion_primitives", "fig7_completion_scaffolded"}) {
    const svgtest::Svg s = figtest::checkFigure(out / f, 900, 520);
    EXPECT_EQ(figtest::axisLabels(s, false, 900, 520), percent) << f;
    EXPECT_NE(report.find(std::string("](") + f + ".svg)"), std::string::npos) << f;
  }
  // Speeds: the axis reaches the largest bar with its error bar.
  double reach5 = 0, reach8 = 0;
  for (const auto& [name, p] : j["policies"].items()) {
    const double top = p["speed_mean"].get<double>() + p["speed_mean_std"].get<double>();
    if (name.find('.') != std::string::npos) reach5 = std::max(reach5, top);
    if (name == "SF_I" || name == "SF_STAR" || name == "SF_F" || name == "SD_I" || name == "SD_F")
      for (const char* k : {"speed_mean", "speed_max", "rot_max"})
        reach8 = std::max(reach8, p[k].get<double>() + p[std::string(k) + "_std"].get<double>());
  }
  figtest::expectRoundTicks(figtest::axisLabels(figtest::checkFigure(out / "fig5_speed_primitives", 900, 520), false, 900, 520),
                            reach5, "fig5");
  figtest::expectRoundTicks(figtest::axisLabels(figtest::checkFigure(out / "fig8_speed_scaffolded", 900, 520), false, 900, 520),
                            reach8, "fig8");
  // The learning curve: x to the last practice run, y in percent.
  const svgtest::Svg lc = figtest::checkFigure(out / "fig6_learning_curve", 900, 520);
  figtest::expectRoundTicks(figtest::axisLabels(lc, true, 900, 520), j["learning_curve"].back()["practice_runs"].get<double>(),
                            "fig6 x");
  EXPECT_EQ(figtest::axisLabels(lc, false, 900, 520), percent);
  // Fig. 3: three 300-pixel panels per selection run under a 46-pixel head; run A's panels named.
  const cv::Mat f3 = cv::imread((out / "fig3_selection.png").string());
  ASSERT_FALSE(f3.empty());
  EXPECT_EQ((f3.rows - 46) % 300, 0);
  const svgtest::Svg s3 = figtest::checkFigure(out / "fig3_selection", 900, f3.rows);
  int named = 0;
  for (const auto& t : s3.texts) named += t.text.rfind("A: left (", 0) == 0 || t.text.rfind("A: right (", 0) == 0;
  EXPECT_EQ(named, 2);
  // Figs. 9, 10: one named curve per method; x to the last full-track run, and to the teacher's
  // minutes of the costliest method.
  const svgtest::Svg f9 = figtest::checkFigure(out / "fig9_methods_by_runs", 900, 520);
  const svgtest::Svg f10 = figtest::checkFigure(out / "fig10_methods_by_effort", 900, 520);
  double runs = 0, minutes = 0;
  for (const auto& m : j["methods"])
    for (const auto& c : m["curve"])
      runs = std::max(runs, c["practice_runs"].get<double>()), minutes = std::max(minutes, c["teacher_seconds"].get<double>() / 60);
  figtest::expectRoundTicks(figtest::axisLabels(f9, true, 900, 520), runs, "fig9 x");
  figtest::expectRoundTicks(figtest::axisLabels(f10, true, 900, 520), minutes, "fig10 x");
  for (const svgtest::Svg* s : {&f9, &f10}) {
    int names = 0;
    for (const auto& t : s->texts) names += t.text == "fps (SF_F)" || t.text == "demo (SD_F)";
    EXPECT_EQ(names, 2);
  }
  for (const char* f : {"fig4_completion_primitives", "fig5_speed_primitives", "fig6_learning_curve", "fig7_completion_scaffolded",
                        "fig8_speed_scaffolded", "fig9_methods_by_runs", "fig10_methods_by_effort", "fig3_selection"})
    EXPECT_NE(report.find(std::string("](") + f + ".svg)"), std::string::npos) << f;
  EXPECT_EQ(report.find(".png)"), std::string::npos);
}
#else
TEST(Reproduce, ReportSaysFiguresWereNotDrawn) {
  const fs::path out = quick(1, 2);
  EXPECT_NE(slurp(out / "report.md").find("figures not drawn: this build has no UI"), std::string::npos);
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().filename().string().rfind("fig", 0), 0u) << e.path();
}
#endif

TEST(Reproduce, DeterministicForASeedAndAcrossJobs) {
  const std::string a = slurp(quick(1, 2) / "results.json"), b = slurp(quick(1, 1) / "results.json");
  EXPECT_EQ(a, b);
  EXPECT_EQ(slurp(quick(1, 2) / "session.json"), slurp(quick(1, 1) / "session.json"));
#ifdef SCAFFOLD_HAS_UI
  for (const char* f : {"fig3_selection.svg", "fig6_learning_curve.svg", "fig6_learning_curve.png"})
    EXPECT_EQ(slurp(quick(1, 2) / f), slurp(quick(1, 1) / f)) << f;
#endif
  const std::string c = slurp(quick(2, 2) / "results.json");
  EXPECT_NE(a, c);
}

// Full-track feedback raises the scaffolded policy above where it started during practice. (The
// final quick-mode policy need not be the best: seed 1's learning curve goes 45, 62, 85, 100,
// 98, 37, 18 % — the instability docs/reproduction.md reports.)
TEST(Reproduce, FeedbackRaisesCompletionDuringPractice) {
  const auto j = nlohmann::json::parse(slurp(quick(1, 2) / "results.json"));
  const auto& curve = j["learning_curve"];
  ASSERT_GE(curve.size(), 2u);
  double best = 0;
  for (std::size_t i = 1; i < curve.size(); ++i) best = std::max(best, curve[i]["completion_mean"].get<double>());
  EXPECT_GT(best, curve[0]["completion_mean"].get<double>() + 20);
}

// A report's figure can be checked from its session: `evaluate --protocol-seed N` drives the
// starts the reproduction of seed N evaluated on (with --seed N it drove others, and a
// researcher found 16.8 % where the report said 44.1 %).
TEST(Reproduce, EvaluateWithTheProtocolSeedGivesTheReportsFigure) {
  const fs::path out = quick(1, 2);
  const auto j = nlohmann::json::parse(slurp(out / "results.json"));
  const auto& sf = j["policies"]["SF_F"];
  const std::string json_out = (base() / ("eval" + std::to_string(::getpid()) + ".json")).string();
  ASSERT_EQ(run("evaluate " + (out / "session.json").string() + " --protocol-seed 1 --runs " +
                std::to_string(sf["runs"].get<int>()) + " --json > " + json_out),
            0);
  const auto e = nlohmann::json::parse(slurp(json_out));
  EXPECT_EQ(e["completion_mean"].get<double>(), sf["completion_mean"].get<double>()) << e.dump();
  EXPECT_EQ(e["speed_mean"].get<double>(), sf["speed_mean"].get<double>());
  EXPECT_EQ(run("evaluate " + (out / "session.json").string() + " --protocol-seed 1 --seed 1"), 2);
}

TEST(Reproduce, BadArgumentsExitTwo) {
  EXPECT_EQ(run("reproduce --quick --seed x --out " + (base() / "bad").string()), 2);
  EXPECT_EQ(run("reproduce --quick --track /nonexistent.json --out " + (base() / "bad").string()), 2);
  EXPECT_EQ(run("reproduce --quick --teacher patiense=3 --out " + (base() / "bad").string()), 2);
  EXPECT_NE(slurp(base() / ("stderr" + std::to_string(::getpid()))).find("no teacher setting \"patiense\""),
            std::string::npos);
  EXPECT_EQ(run("reproduce --quick --teacher window=0 --out " + (base() / "bad").string()), 2);
  EXPECT_FALSE(fs::exists(base() / "bad" / "results.json"));
}

// results.json says which teacher made it; --teacher changes one setting: with take_back=false
// no answer is taken back, in any development (the default quick run on seed 1 does take some
// back, so the check is not vacuous).
TEST(Reproduce, TeacherSettingsAreRecordedAndSetFromTheCommandLine) {
  const auto dflt = nlohmann::json::parse(slurp(quick(1, 2) / "results.json"));
  EXPECT_EQ(dflt["teacher_settings"]["take_back"], true);
  EXPECT_EQ(dflt["teacher_settings"]["patience"], 30);
  EXPECT_EQ(dflt["teacher_settings"].size(), sim::teacherSettings({}).size());  // every setting
  const fs::path out = base() / "no_take_back";
  // Repeatable, each name once (a name given twice is refused: tests/app/cli_common_test.cpp).
  ASSERT_EQ(run("reproduce --quick --seed 1 --jobs 2 --teacher take_back=false --teacher patience=30 --out " + out.string()),
            0)
      << slurp(base() / ("stderr" + std::to_string(::getpid())));
  const auto j = nlohmann::json::parse(slurp(out / "results.json"));
  EXPECT_EQ(j["teacher_settings"]["take_back"], false);
  EXPECT_EQ(j["teacher_settings"]["patience"], 30);
  EXPECT_NE(slurp(out / "report.md").find("Teacher: the scripted teacher (docs/teacher.md, with take_back = false)"),
            std::string::npos);
  EXPECT_NE(slurp(quick(1, 2) / "report.md").find("Teacher: the scripted teacher (docs/teacher.md); "), std::string::npos);
  int taken_back = 0, taken_back_default = 0;
  for (const auto& [name, d] : j["development"].items()) taken_back += d["teacher"]["taken_back"].get<int>();
  for (const auto& [name, d] : dflt["development"].items()) taken_back_default += d["teacher"]["taken_back"].get<int>();
  EXPECT_EQ(taken_back, 0);
  EXPECT_GT(taken_back_default, 0);
}

// The teacher watches a streak of one policy: a full-track practice run that counts toward it
// (complete, at the good fraction of the course's good speed) gets no feedback; the runs that
// do not count are answered. The quick protocol's robot is slow (its primitives had 8 runs
// each), so the good fraction is lowered to 0.2 for its complete runs to count; the test
// checks that some do (it is not vacuous).
TEST(Reproduce, RunsThatCountTowardTheStreakGetNoFeedback) {
  const sim::Track track = sim::Track::load(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json");
  sim::ProtocolConfig cfg = sim::ProtocolConfig::quickConfig(1);
  cfg.teacher.good_fraction = 0.2;
  cfg.eval_runs = 1;
  cfg.curve_runs = 1;
  cfg.jobs = 2;
  const sim::ProtocolResult r = sim::runProtocol(track, cfg);
  const sim::Teacher teacher(track, cfg.teacher);
  const double good = cfg.teacher.good_fraction * teacher.courseGoodSpeed(sim::courseFor(track, core::CourseId::full()));
  int good_runs = 0, answered = 0;
  for (const core::RunRecord& run : r.session.history) {
    if (run.kind != core::RunKind::Practice || run.phase != 2) continue;
    if (run.outcome == core::Outcome::Success && run.speed_mean >= good) {
      ++good_runs;
      EXPECT_TRUE(run.feedback.empty()) << "run " << run.id << " counted toward the streak and got feedback";
    } else {
      answered += !run.feedback.empty();
    }
  }
  EXPECT_GT(good_runs, 0);
  EXPECT_GT(answered, 0);
}
