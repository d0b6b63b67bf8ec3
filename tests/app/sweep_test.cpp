// Integration test of `scaffold sweep`: the in-process sweep, the same seeds run by GNU parallel
// and collected, and the Slurm array script's body run locally give the same bytes.
#include <cmath>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/figures.h"
#include "app/report_methods.h"
#include "app/sweep.h"
#include "core/atomic_file.h"
#include "tests/figure_files.h"
#include "tests/test_files.h"

namespace fs = std::filesystem;

namespace {
using testfiles::slurp;
int sh(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
const std::string kBin = SCAFFOLD_BINARY;
fs::path base() {
  static const fs::path d = testfiles::freshDir("scaffold_sweep_test");
  return d;
}
}  // namespace

TEST(Sweep, ParallelAndSlurmRunsCollectToTheSameBytes) {
  const fs::path a = base() / "inprocess", b = base() / "parallel", c = base() / "slurm";
  ASSERT_EQ(sh(kBin + " sweep --seeds 1-2 --quick --jobs 2 --out " + a.string() + " 2>" + (base() / "a.err").string()), 0)
      << slurp(base() / "a.err");
  for (const char* f : {"sweep.json", "sweep.md", "seed-1/results.json", "seed-2/report.md"})
    EXPECT_TRUE(fs::exists(a / f)) << f;
#ifdef SCAFFOLD_HAS_UI
  // The spread figure (drawn on the main thread while the seeds ran on two others): one label
  // per policy, completion at round percent ticks; sweep.md embeds its SVG.
  const svgtest::Svg spread = figtest::checkFigure(a / "sweep_spread", 1100, 560);
  for (const char* name : {"SF_F", "SD_F", "PD_I.left", "SF_F@shuffle"}) EXPECT_TRUE(spread.hasText(name)) << name;
  EXPECT_EQ(figtest::axisLabels(spread, false, 1100, 560), (std::vector<double>{0, 20, 40, 60, 80, 100}));
  EXPECT_NE(slurp(a / "sweep.md").find("](sweep_spread.svg)"), std::string::npos);
  // and each seed's report figures, drawn the same way
  figtest::checkFigure(a / "seed-2" / "fig7_completion_scaffolded", 900, 520);
#else
  EXPECT_NE(slurp(a / "sweep.md").find("figures not drawn: this build has no UI"), std::string::npos);
  EXPECT_FALSE(fs::exists(a / "sweep_spread.png"));
#endif
  // GNU parallel, one process per seed, then --collect.
  ASSERT_EQ(sh("parallel --will-cite -j2 " + kBin + " reproduce --quick --seed {} --out " + b.string() + "/seed-{} ::: 1 2 2>" +
               (base() / "b.err").string()),
            0)
      << slurp(base() / "b.err");
  ASSERT_EQ(sh(kBin + " sweep --collect " + b.string() + " 2>/dev/null"), 0);
  EXPECT_EQ(slurp(a / "sweep.json"), slurp(b / "sweep.json"));
  EXPECT_EQ(slurp(a / "sweep.md"), slurp(b / "sweep.md"));
  for (const char* s : {"seed-1", "seed-2"}) EXPECT_EQ(slurp(a / s / "results.json"), slurp(b / s / "results.json")) << s;
  // The sbatch script's body with the variables Slurm would set.
  ASSERT_EQ(sh("cd " SCAFFOLD_SOURCE_DIR " && SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=2 SCAFFOLD=" + kBin +
               " bash tools/sweep.sbatch " + c.string() + " --quick 2>" + (base() / "c.err").string()),
            0)
      << slurp(base() / "c.err");
  EXPECT_EQ(slurp(a / "seed-2" / "results.json"), slurp(c / "seed-2" / "results.json"));
  // The summary's numbers agree with the seeds' own results.
  const auto sm = nlohmann::json::parse(slurp(a / "sweep.json"));
  const auto r1 = nlohmann::json::parse(slurp(a / "seed-1/results.json"));
  const auto r2 = nlohmann::json::parse(slurp(a / "seed-2/results.json"));
  const double c1 = r1["policies"]["SF_F"]["completion_mean"], c2 = r2["policies"]["SF_F"]["completion_mean"];
  EXPECT_DOUBLE_EQ(sm["policies"]["SF_F"]["completion"]["median"].get<double>(), (c1 + c2) / 2);
  EXPECT_EQ(sm["policies"]["SF_F"]["success"]["complete"].get<int>(),
            r1["policies"]["SF_F"]["complete"].get<int>() + r2["policies"]["SF_F"]["complete"].get<int>());
  fs::remove_all(base());
}

TEST(Sweep, BadSeedListsAreRefused) {
  // A seed folder holding something else is refused before any seed runs (it was refused only
  // when its turn came, after the seeds before it had run), and --jobs 0 makes no folder.
  const fs::path mine = base() / "mine";
  fs::create_directories(mine / "seed-2");
  std::ofstream(mine / "seed-2" / "notes.txt") << "mine\n";
  EXPECT_EQ(sh(kBin + " sweep --seeds 1-2 --quick --out " + mine.string() + " 2>" + (base() / "mine.err").string()), 2);
  EXPECT_NE(slurp(base() / "mine.err").find("notes.txt"), std::string::npos) << slurp(base() / "mine.err");
  EXPECT_FALSE(fs::exists(mine / "seed-1"));
  EXPECT_EQ(slurp(mine / "seed-2" / "notes.txt"), "mine\n");
  EXPECT_EQ(sh(kBin + " sweep --seeds 1 --jobs 0 --out " + (base() / "jobs0").string() + " 2>/dev/null"), 2);
  EXPECT_FALSE(fs::exists(base() / "jobs0"));
  EXPECT_EQ(sh(kBin + " sweep --seeds 3-1 --out " + (base() / "x").string() + " 2>/dev/null"), 2);
  EXPECT_EQ(sh(kBin + " sweep --seeds 1, --out " + (base() / "x").string() + " 2>/dev/null"), 2);  // read as "1"
  EXPECT_EQ(sh(kBin + " sweep --seeds a --out " + (base() / "x").string() + " 2>/dev/null"), 2);
  EXPECT_EQ(sh(kBin + " sweep --collect " + (base() / "nothing").string() + " 2>/dev/null"), 2);
}

namespace {
// One seed's results.json with the policies' completions and FPS's phase-2 development.
nlohmann::json seedResult(double sf, double sd, double sf_star, double sd_star, int runs, int points) {
  nlohmann::json r;
  r["track"] = "paper";
  r["quick"] = false;
  const auto pol = [](double c) {
    return nlohmann::json{{"completion_mean", c}, {"speed_mean", 2.0}, {"complete", c == 100 ? 10 : 0}, {"runs", 10},
                          {"course", "full"}};
  };
  r["policies"] = {{"SF_F", pol(sf)}, {"SD_F", pol(sd)}, {"SF_STAR", pol(sf_star)}, {"SD_STAR", pol(sd_star)}};
  r["policies"]["SF_F"]["max_curvature"] = 1 / 2.5;  // 1/m
  r["policies"]["SF_F@gentle"] = pol(sf);
  r["policies"]["SF_F@gentle"]["max_curvature"] = 1 / 3.0;
  r["policies"]["SF_F@tight"] = pol(20);
  r["policies"]["SF_F@tight"]["max_curvature"] = 1 / 2.0;
  r["development"] = {{"SF_F", {{"practice_runs", runs}, {"datapoints", points}, {"stop_reason", "satisfied"}}}};
  return r;
}
}  // namespace

TEST(Sweep, GoalsAreJudgedOverEverySeed) {
  const nlohmann::json sm = scaffold::app::sweepSummary(
      {{1, seedResult(100, 40, 90, 95, 50, 2000)}, {2, seedResult(96, 60, 80, 70, 170, 3000)}, {3, seedResult(98, 50, 85, 60, 60, 1000)}});
  EXPECT_EQ(sm["policies"]["SF_F"]["completion"]["median"].get<double>(), 98.0);
  EXPECT_EQ(sm["policies"]["SF_F"]["success"]["complete"].get<int>(), 10);
  const std::string md = scaffold::app::sweepMarkdown(sm);
  EXPECT_NE(md.find("full protocol, 3 seeds (1, 2, 3)."), std::string::npos) << md;
  EXPECT_NE(scaffold::app::sweepMarkdown(scaffold::app::sweepSummary({{7, seedResult(100, 40, 90, 95, 50, 2000)}}))
                .find("full protocol, 1 seed (7)."),
            std::string::npos);  // it said "1 seeds"
  // The sd over seeds: sample sd (n − 1) of 100, 96, 98 is 2; over one seed there is none
  // (it was written as 0).
  EXPECT_DOUBLE_EQ(sm["policies"]["SF_F"]["completion"]["sd"].get<double>(), 2.0);
  // The mean's 95 % interval over the seeds: 98 ± t(0.975, 2) · 2 / √3, t = 4.302652730
  // (published tables): [93.03172, 102.96828], held within 100 %.
  EXPECT_NEAR(sm["policies"]["SF_F"]["completion"]["ci95"][0].get<double>(), 98 - 4.302652730 * 2 / std::sqrt(3.0), 1e-7);
  EXPECT_EQ(sm["policies"]["SF_F"]["completion"]["ci95"][1].get<double>(), 100.0);
  EXPECT_NE(md.find("| SF_F | full | 98.0 [96.0, 100.0] | 98.0 ± 2.0 [93.0, 100.0] |"), std::string::npos) << md;
  const nlohmann::json one = scaffold::app::sweepSummary({{7, seedResult(100, 40, 90, 95, 50, 2000)}});
  EXPECT_TRUE(one["policies"]["SF_F"]["completion"]["sd"].is_null());
  EXPECT_TRUE(one["policies"]["SF_F"]["completion"]["ci95"].is_null());
  EXPECT_TRUE(one["development"]["SF_F"]["datapoints"]["sd"].is_null());
  EXPECT_NE(scaffold::app::sweepMarkdown(one).find("| SF_F | full | 100.0 [100.0, 100.0] | 100.0 (one seed) |"),
            std::string::npos)
      << scaffold::app::sweepMarkdown(one);
  EXPECT_NE(md.find("- met: SF_F completion median 98.0 % (goal >= 97.5 %)"), std::string::npos) << md;
  EXPECT_NE(md.find("- met: SF_F completion on every seed >= 90 % (lowest 96.0 %)"), std::string::npos);
  EXPECT_NE(md.find("- **not met**: SF_F mean speed median 2.00 m/s"), std::string::npos);
  EXPECT_NE(md.find("- **not met**: phase-2 practice runs <= 159 on every seed (most 170; median 60"), std::string::npos);
  EXPECT_NE(md.find("- met: phase-2 datapoints <= 4,503 on every seed (most 3000"), std::string::npos);
  EXPECT_NE(md.find("- met: SD_F < SF_F in completion on every seed (3 of 3 seeds)"), std::string::npos);
  EXPECT_NE(md.find("- **not met**: SD_STAR < SF_STAR in completion on every seed (2 of 3 seeds)"), std::string::npos);
  // Generalisation: a goal on a track within the training track's curvatures, none beyond them.
  EXPECT_EQ(sm["policies"]["SF_F@tight"]["max_curvature"].get<double>(), 0.5);
  EXPECT_NE(md.find("- met: SF_F@gentle completion median 98.0 % (goal >= 90 %"), std::string::npos) << md;
  EXPECT_NE(md.find("- reported: SF_F@tight completion median 20.0 %: no goal, its sharpest turn (radius 2.00 m) is sharper "
                    "than the training track's (radius 2.50 m)"),
            std::string::npos)
      << md;
}

// sweep.md says which teacher made the seeds: the defaults, the settings changed, or that the
// seeds' settings differ; nothing for results that did not record them.
TEST(Sweep, TheTeacherOfTheSeedsIsNamed) {
  using scaffold::app::sweepMarkdown;
  using scaffold::app::sweepSummary;
  auto with = [](nlohmann::json r, const scaffold::sim::TeacherConfig& c) {
    r["teacher_settings"] = scaffold::app::teacherSettingsJson(c);
    return r;
  };
  scaffold::sim::TeacherConfig changed;
  changed.take_back = false;
  const auto r = seedResult(100, 40, 90, 95, 50, 2000);
  EXPECT_EQ(sweepMarkdown(sweepSummary({{1, r}})).find("Teacher:"), std::string::npos);
  EXPECT_NE(sweepMarkdown(sweepSummary({{1, with(r, {})}, {2, with(r, {})}}))
                .find("Teacher: the scripted teacher with the defaults of docs/teacher.md."),
            std::string::npos);
  const nlohmann::json sm = sweepSummary({{1, with(r, changed)}, {2, with(r, changed)}});
  EXPECT_EQ(sm["teacher_settings"]["take_back"], false);
  EXPECT_NE(sweepMarkdown(sm).find("docs/teacher.md with **take_back = false**"), std::string::npos) << sweepMarkdown(sm);
  const nlohmann::json mixed = sweepSummary({{1, with(r, changed)}, {2, with(r, {})}});
  EXPECT_TRUE(mixed["teacher_settings"].is_null());
  EXPECT_NE(sweepMarkdown(mixed).find("the seeds' teacher settings differ"), std::string::npos);
}

TEST(Sweep, SuccessCountsBeyondAnIntAreShownWhole) {
  // 3 seeds of 1e9 runs each (what the reader accepts per policy and seed): 3e9 in all.
  std::vector<std::pair<std::uint64_t, nlohmann::json>> seeds;
  for (std::uint64_t s = 1; s <= 3; ++s) {
    nlohmann::json r = seedResult(100, 40, 90, 95, 50, 2000);
    r["policies"]["SF_F"]["complete"] = 1'000'000'000;
    r["policies"]["SF_F"]["runs"] = 1'000'000'000;
    seeds.emplace_back(s, r);
  }
  const std::string md = scaffold::app::sweepMarkdown(scaffold::app::sweepSummary(seeds));
  EXPECT_NE(md.find("| 3000000000/3000000000 |"), std::string::npos) << md;
}

namespace {
// Draws nothing and fails as a full disk would, on the spread figure (the summary's last).
struct FailingFigureWriter : scaffold::app::figures::FigureWriter {
  void line(const scaffold::app::figures::LineChart&, const std::string&, scaffold::app::figures::Size) override {}
  void bars(const scaffold::app::figures::BarChart&, const std::string&, scaffold::app::figures::Size) override {}
  void strips(const scaffold::app::figures::StripChart&, const std::string& stem, scaffold::app::figures::Size) override {
    throw scaffold::core::WriteError(stem + ".png: cannot write: No space left on device");
  }
  void selection(const scaffold::app::figures::SelectionPanels&, const std::string&, int) override {}
  void serveUntil(const std::function<bool()>&) override {}
};
}  // namespace

TEST(Sweep, AFailedFigureLeavesThePreviousSummaryInPlace) {
  const fs::path d = base() / "failing_figure";
  fs::create_directories(d / "seed-1");
  std::ofstream(d / "seed-1" / "results.json") << seedResult(100, 40, 90, 95, 50, 2000).dump();
  std::ofstream(d / "sweep.json") << "previous";
  std::ofstream(d / "sweep.md") << "previous";
  FailingFigureWriter failing;
  scaffold::app::figures::FigureWriter* const before = scaffold::app::figures::writer();
  scaffold::app::figures::setWriter(&failing);
  EXPECT_THROW(scaffold::app::writeSweepSummary(d.string()), scaffold::core::WriteError);
  scaffold::app::figures::setWriter(before);
  EXPECT_EQ(slurp(d / "sweep.json"), "previous");
  EXPECT_EQ(slurp(d / "sweep.md"), "previous");
  std::vector<std::string> left;  // the staging folder is gone
  for (const auto& e : fs::directory_iterator(d)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"seed-1", "sweep.json", "sweep.md"}));
  // and once figures can be written, the whole summary is replaced
  scaffold::app::writeSweepSummary(d.string());
  EXPECT_NE(slurp(d / "sweep.json"), "previous");
}

// A summary file that is a link to another file system cannot be put in place by a rename: it
// is refused before any of the summary's files is replaced (it was refused after seven).
TEST(Sweep, ALinkToAnotherFileSystemIsRefusedBeforeAnythingMoves) {
  const fs::path d = base() / "cross_device";
  fs::create_directories(d / "seed-1");
  std::ofstream(d / "seed-1" / "results.json") << seedResult(100, 40, 90, 95, 50, 2000).dump();
  const fs::path elsewhere = fs::path("/dev/shm") / ("scaffold_sweep_" + std::to_string(::getpid()) + ".json");
  struct stat a {}, b {};
  if (::stat("/dev/shm", &a) != 0 || ::stat(d.c_str(), &b) != 0 || a.st_dev == b.st_dev)
    GTEST_SKIP() << "no second file system at /dev/shm";
  std::ofstream(elsewhere) << "previous";
  std::ofstream(d / "sweep.md") << "previous";
  fs::remove(d / "sweep.json");
  fs::create_symlink(elsewhere, d / "sweep.json");
  try {
    scaffold::app::writeSweepSummary(d.string());
    ADD_FAILURE() << "not refused";
  } catch (const scaffold::core::WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("another file system"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(d / "sweep.md"), "previous");
  EXPECT_EQ(slurp(elsewhere), "previous");
  fs::remove(elsewhere);
}

// A summary file that leads to one of the seeds' results (a symbolic or a hard link) is refused
// before anything moves: it had replaced that seed's results.json with the summary.
TEST(Sweep, ASummaryFileThatIsASeedsResultsIsRefused) {
  for (const bool hard : {false, true}) {
    const fs::path d = base() / (hard ? "input_hard" : "input_link");
    fs::remove_all(d);
    fs::create_directories(d / "seed-1");
    fs::create_directories(d / "seed-2");
    const std::string r1 = seedResult(100, 40, 90, 95, 50, 2000).dump(), r2 = seedResult(90, 35, 80, 90, 60, 2500).dump();
    std::ofstream(d / "seed-1" / "results.json") << r1;
    std::ofstream(d / "seed-2" / "results.json") << r2;
    std::ofstream(d / "sweep.md") << "previous";
    if (hard) fs::create_hard_link(d / "seed-2" / "results.json", d / "sweep.json");
    else fs::create_symlink("seed-2/results.json", d / "sweep.json");
    try {
      scaffold::app::writeSweepSummary(d.string());
      ADD_FAILURE() << "not refused";
    } catch (const scaffold::core::WriteError& e) {
      EXPECT_NE(std::string(e.what()).find("is the input " + (d / "seed-2" / "results.json").string()), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(slurp(d / "seed-1" / "results.json"), r1);
    EXPECT_EQ(slurp(d / "seed-2" / "results.json"), r2);
    EXPECT_EQ(slurp(d / "sweep.md"), "previous");
  }
}
