// Integration tests of the scaffold binary's headless subcommands.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/csv.h"
#include "core/learner.h"
#include "core/operators.h"
#include "core/session.h"
#include "tests/test_files.h"
#include "sim/demonstrator.h"

using namespace scaffold;
namespace fs = std::filesystem;

namespace {
using testfiles::Result;
using testfiles::slurp;

const fs::path& dir() {
  static const fs::path d = testfiles::freshDir("scaffold_cli_test");
  return d;
}

Result run(const std::string& args, const std::string& stdin_text = "") {
  return testfiles::run(SCAFFOLD_BINARY, dir(), args, stdin_text);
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
  // origins.operators is indexed by operator id; the names are there to read it by.
  ASSERT_EQ(j["operator_names"].size(), 9u);
  EXPECT_EQ(j["operator_names"][7], core::operatorTable()[7].name);
  const Result text = run("inspect " + session().string());
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("straight.feedback"), std::string::npos);
  // The origins, which the help promised and the text left out: every point of the imported
  // left dataset counts as demonstrated; the empty feedback datasets say so.
  EXPECT_NE(text.out.find("left                 demonstrated " + std::to_string(j["datasets"][0]["size"].get<int>()) + "\n"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("left.feedback        (empty)\n"), std::string::npos) << text.out;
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
  // The values read back as the learner's own doubles (10 digits had left 5e-10 between them
  // and the exported targets they were compared with).
  core::Learner l = core::learnerOf(core::loadSession(session().string()));
  l.update();
  core::PolicyId right = core::PolicyId::scaffold();
  ASSERT_TRUE(l.policyNamed("right", right));
  const core::PolicyOutput o = l.predict(right, (core::Obs() << 1, 0, 0, -0.2, 0, -0.75).finished());
  double v = 0, w = 0, d = 0;
  ASSERT_EQ(std::sscanf(one.out.substr(one.out.find('\n') + 1).c_str(), "%lf,%lf,%lf", &v, &w, &d), 3) << one.out;
  EXPECT_TRUE(v == o.a[0] && w == o.a[1] && d == o.nn_distance) << one.out;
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
  // An empty file, or a header alone, adds no point: refused when every file is so, said when
  // one is (an exported empty feedback dataset); the same file twice would add its points
  // twice (all three imported with exit 0 and no word before).
  std::ofstream(dir() / "empty.csv") << "";
  std::ofstream(dir() / "header.csv") << "v,omega,a,b,c,d,target_v,target_omega\n";
  for (const char* f : {"empty.csv", "header.csv"}) {
    r = run("import --dataset left=" + (dir() / f).string() + " --out " + (dir() / "x.json").string());
    EXPECT_EQ(r.code, 2) << f;
    EXPECT_NE(r.err.find(std::string(f) + ": no data rows in any file given"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir() / "x.json"));
  }
  std::ofstream(dir() / "one.csv") << "v,omega,a,b,c,d,target_v,target_omega\n1,2,3,4,5,6,7,8\n";
  r = run("import --dataset left=" + (dir() / "one.csv").string() + " --dataset left.feedback=" +
          (dir() / "header.csv").string() + " --out " + (dir() / "x.json").string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("note: " + (dir() / "header.csv").string() + " has no data rows"), std::string::npos) << r.err;
  fs::remove(dir() / "x.json");
  r = run("import --dataset left=" + (dir() / "one.csv").string() + " --dataset right=" + (dir() / "one.csv").string() +
          " --out " + (dir() / "x.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("one.csv: given twice"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "x.json"));
  r = run("inspect " + (dir() / "missing.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing.json: cannot open file: No such file or directory"), std::string::npos) << r.err;
  std::ofstream(dir() / "broken.json") << "{\"format\": \"scaffold-session\", \"version\": 1}";
  r = run("evaluate " + (dir() / "broken.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("broken.json: missing required field"), std::string::npos) << r.err;
  r = run("predict " + session().string() + " --policy nope", "");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown dataset \"nope\""), std::string::npos);
  r = run("predict " + session().string() + " --policy Left", "");
  EXPECT_NE(r.err.find("unknown dataset \"Left\" (names are case-sensitive: did you mean left?)"), std::string::npos) << r.err;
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
  // The usage names the command as it is typed, not the binary's path.
  EXPECT_EQ(r.out.rfind("Usage: scaffold export [options]", 0), 0u) << r.out.substr(0, 80);
  // The commands that draw figures start Qt's offscreen platform: without XDG_RUNTIME_DIR (a
  // batch job) Qt's warning about it was on stderr of every reproduction and sweep.
  r = testfiles::run("env -u XDG_RUNTIME_DIR " SCAFFOLD_BINARY, dir(), "sweep --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "");
}

// ---- nothing hangs, nothing is lost --------------------------------------------------

namespace {
bool isCharDevice(const char* p) {
  struct stat st {};
  return ::stat(p, &st) == 0 && S_ISCHR(st.st_mode);
}
}  // namespace

TEST(Cli, UnwritableOutputsExitTwoAndReplaceNothing) {
  const std::string s = session().string();
  for (const char* dev : {"/dev/null", "/dev/full"}) {
    const Result r = run("export " + s + " --dataset left --out " + dev);
    EXPECT_EQ(r.code, 2) << dev;
    std::string words = dev;  // (appended: GCC 12 warns falsely about the one-line form)
    words.append(": is a character device, not a regular file; refusing to replace it");
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_TRUE(isCharDevice(dev));
  }
  const fs::path fifo = dir() / "out.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Result r = run("export " + s + " --dataset left --out " + fifo.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is a FIFO (named pipe)"), std::string::npos) << r.err;
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
  r = run("render " + s + " --out " + fifo.string());
  EXPECT_EQ(r.code, 2) << r.err;
  r = run("import --dataset left=" + (dir() / "left.csv").string() + " --out " + dir().string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
  r = run("export " + s + " --dataset left --out /nonexistent-folder/x.csv");
  EXPECT_EQ(r.code, 2) << r.err;
  // Through a link to a 0600 file: the file is replaced, the link stays, the mode is kept.
  const fs::path real = dir() / "real.csv", link = dir() / "link.csv";
  std::ofstream(real) << "old";
  ::chmod(real.c_str(), 0600);
  fs::remove(link);
  fs::create_symlink(real, link);
  r = run("export " + s + " --dataset left --out " + link.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(real), slurp(dir() / "left.csv"));
  EXPECT_EQ(fs::status(real).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
}

TEST(Cli, StandardOutputThatCannotBeWrittenExitsTwo) {
  // A full disk behind stdout, or a closed stdout, is an unwritable output like any other.
  const std::string s = session().string();
  const fs::path err = dir() / "stdout_err.txt";
  const auto code = [&](const std::string& args, const char* redirect) {
    const std::string cmd = std::string(SCAFFOLD_BINARY) + " " + args + " </dev/null " + redirect + " 2>" + err.string();
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  for (const std::string& args : {"export " + s + " --dataset left", "inspect " + s, std::string("--help")}) {
    EXPECT_EQ(code(args, ">/dev/full"), 2) << args;
    EXPECT_NE(slurp(err).find("cannot write to standard output: No space left on device"), std::string::npos)
        << slurp(err);
    EXPECT_EQ(code(args, ">&-"), 2) << args;
    EXPECT_NE(slurp(err).find("cannot write to standard output"), std::string::npos) << slurp(err);
  }
  // Written in full, the same commands succeed.
  EXPECT_EQ(code("inspect " + s, ">/dev/null"), 0);
  // --out /dev/stdout is refused whatever it is: into a pipe (whose link text, pipe:[N], names
  // no file) and appended to a file (which a rename would replace, dropping what it held).
  const fs::path rc = dir() / "pipe_rc.txt";
  const std::string piped = "(" + std::string(SCAFFOLD_BINARY) + " export " + s + " --dataset left --out /dev/stdout 2>" +
                            err.string() + "; echo $? >" + rc.string() + ") | cat >/dev/null";
  ASSERT_EQ(std::system(piped.c_str()), 0);
  EXPECT_EQ(slurp(rc), "2\n");
  EXPECT_NE(slurp(err).find("/dev/stdout: names an open stream (/dev/stdout)"), std::string::npos) << slurp(err);
  const fs::path log = dir() / "appended.log";
  std::ofstream(log) << "L1\nL2\n";
  EXPECT_EQ(code("export " + s + " --dataset left --out /dev/stdout", (">>" + log.string()).c_str()), 2);
  EXPECT_EQ(slurp(log), "L1\nL2\n");
}

TEST(Cli, SpecialInputFilesAreRefusedWithoutBlocking) {
  const fs::path fifo = dir() / "in.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string out = " --out " + (dir() / "never.json").string();
  Result r = run("import --dataset left=" + fifo.string() + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(fifo.string() + ": is a FIFO (named pipe), not a regular file"), std::string::npos) << r.err;
  r = run("import --dataset left=/dev/zero" + out);  // read 2.2 GB before the line limit
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/dev/zero: is a character device"), std::string::npos) << r.err;
  r = run("import --track " + fifo.string() + " --dataset left=" + (dir() / "left.csv").string() + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is a FIFO"), std::string::npos) << r.err;
  r = run("inspect " + fifo.string());
  EXPECT_EQ(r.code, 2);
  r = run("inspect " + dir().string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(dir().string() + ": is a folder, not a file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "never.json"));
}

TEST(Cli, ValuesThatCannotRoundTripAreRefusedWithTheirLine) {
  std::ofstream(dir() / "huge.csv") << "1,2,3,4,5,6,7,8\n1,1e160,3,4,5,6,7,8\n";
  Result r = run("import --dataset left=" + (dir() / "huge.csv").string() + " --out " + (dir() / "huge.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("huge.csv:2: column 2: value 1e160 is outside the accepted range"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "huge.json"));
  r = run("predict " + session().string(), "1,0,0,0,0,0\n1e154,0,0,0,0,0\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("stdin:2: column 1: value 1e154 is outside the accepted range"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // nothing printed for a refused input
  // At the edge of the range the predictions are finite.
  r = run("predict " + session().string(), "1e6,-1e6,1e6,-1e6,1e6,-1e6\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
}

TEST(Cli, FileNamesInAnyEncodingAndOfAnyLength) {
  session();
  const std::string latin1 = (dir() / "caf\xe9.csv").string();  // not UTF-8
  fs::copy_file(dir() / "left.csv", latin1, fs::copy_options::overwrite_existing);
  const std::string longOut = (dir() / (std::string(245, 'o') + ".json")).string();
  const Result r = run("import --dataset left=" + latin1 + " --out " + longOut);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(longOut));
  std::ofstream(dir() / "bom.csv") << "\xEF\xBB\xBFv,omega,a,b,c,d,target_v,target_omega\n1,0,0,0,0,0,1,0\n";
  EXPECT_EQ(run("import --dataset left=" + (dir() / "bom.csv").string() + " --out " + (dir() / "bom.json").string()).code, 0);
}

TEST(Cli, ErrorsInTheEmbeddedTrackNameTheSessionAndTheFullPointer) {
  nlohmann::json j = nlohmann::json::parse(slurp(session()));
  j["track"]["width"] = -1;
  const fs::path bad = dir() / "badtrack.json";
  std::ofstream(bad) << j.dump();
  const Result r = run("render " + bad.string() + " --out " + (dir() / "t.png").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad.string() + ": /track/width: value -1 is outside"), std::string::npos) << r.err;
}

// predict and export never drive the track, but a session with a broken track is a broken
// session: they refuse it as inspect and render do (they used to answer from it).
TEST(Cli, EveryCommandRefusesASessionWhoseTrackIsBroken) {
  nlohmann::json j = nlohmann::json::parse(slurp(session()));
  j["track"]["width"] = -1;
  const fs::path bad = dir() / "badtrack_all.json";
  std::ofstream(bad) << j.dump();
  const std::string where = bad.string() + ": /track/width: value -1 is outside";
  const fs::path out = dir() / "badtrack_out.csv";
  for (const std::string& cmd : {"predict " + bad.string(), "export " + bad.string() + " --out " + out.string(),
                                 "inspect " + bad.string(), "evaluate " + bad.string() + " --runs 1"}) {
    const Result r = run(cmd, "0,0,0,0,0,0\n");
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_NE(r.err.find(where), std::string::npos) << cmd << ": " << r.err;
    EXPECT_EQ(r.out, "") << cmd;
  }
  EXPECT_FALSE(fs::exists(out));
}

#ifdef SCAFFOLD_HAS_UI
TEST(Cli, TheWorkstationWithoutADisplaySaysSoAndExitsTwo) {
  const std::string bin = std::string(SCAFFOLD_BINARY) + " " + session().string() + " 2>" + (dir() / "ws.txt").string();
  int st = std::system(("env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " + bin).c_str());
  EXPECT_EQ(WIFEXITED(st) ? WEXITSTATUS(st) : -1, 2);
  EXPECT_NE(slurp(dir() / "ws.txt").find("the workstation needs a display"), std::string::npos) << slurp(dir() / "ws.txt");
  // A display that cannot be opened: Qt's abort becomes the same exit code.
  st = std::system(("env -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM DISPLAY=:97 " + bin).c_str());
  EXPECT_EQ(WIFEXITED(st) ? WEXITSTATUS(st) : -1, 2);
  EXPECT_NE(slurp(dir() / "ws.txt").find("the workstation cannot start"), std::string::npos) << slurp(dir() / "ws.txt");
}
#endif

// 150,000 identical rows (a robot standing still) never finished importing (quadratic 1-NN
// support). Guarded by the TIMEOUT; the speed is in BM_ImportIdentical/150000.
TEST(Cli, LinearTimeImportOfIdenticalRows) {
  {
    std::ofstream o(dir() / "still.csv");
    o << "v,omega,a,b,c,d,target_v,target_omega\n";
    for (int i = 0; i < 150'000; ++i) o << "0.5,0.1,0.01,0.2,-0.3,-0.75,0.5,0.1\n";
  }
  const fs::path out = dir() / "still.json";
  Result r = run("import --dataset left=" + (dir() / "still.csv").string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("inspect " + out.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["datasets"][0]["size"], 150000);
}

// Every tuning setting at its limit, 16 primitives, no bandwidths (so all 33 are tuned when
// the session is opened): the limits keep this within seconds (60 s and more before).
TEST(Cli, LinearTimeLoadWithEveryTuningSettingAtItsLimit) {
  core::Session s;
  s.track = nlohmann::json::parse(slurp(trackFile()));
  s.primitives.clear();
  for (int i = 0; i < 16; ++i) s.primitives.push_back(std::string(1, static_cast<char>('a' + i)));
  s.config.tuning.max_points = 1000;
  s.config.tuning.global_grid.clear();
  for (int i = 0; i < 28; ++i) s.config.tuning.global_grid.push_back(std::pow(2.0, i - 8));
  s.config.tuning.dim_factors = {4, 2, 1.4142135623730951};
  s.config.tuning.sweeps = 10;  // 28 + 3 * 10 * 14 = 448 candidates, the limit
  s.config.tuning.folds = 100;
  s.config.k_select = 16;
  for (int j = 0; j < 32; ++j) {
    core::Dataset d;
    d.name = s.primitives[static_cast<std::size_t>(j % 16)];
    if (j >= 16) d.name.append(".feedback");
    for (int i = 0; i < 1000; ++i) {
      core::DataPoint p;
      for (int k = 0; k < core::kObsDim; ++k) p.z[k] = std::sin(0.37 * i * (k + 1) + j);
      p.a = core::Act(std::cos(0.1 * i), std::sin(0.2 * i + j));
      d.points.push_back(p);
    }
    s.datasets.push_back(d);
    s.bandwidths.push_back({});
  }
  const fs::path p = dir() / "limits.json";
  core::saveSession(p.string(), s);
  const Result r = run("inspect " + p.string());
  EXPECT_EQ(r.code, 0) << r.err;
}

// Outputs are checked before the work, and a command with two outputs replaces neither when
// one cannot be written. The error is the only line: no run was made before it.
TEST(Cli, OutputsAreCheckedBeforeTheWork) {
  auto oneLine = [](const Result& r) { return std::count(r.err.begin(), r.err.end(), '\n') == 1; };
  Result r = run("example --out /dev/null");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/dev/null: is a character device"), std::string::npos) << r.err;
  EXPECT_TRUE(oneLine(r)) << r.err;
  r = run("reference --runs 2 --out /dev/null");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(oneLine(r)) << r.err;
  EXPECT_EQ(r.out, "");
  r = run("soak --runs 2 --out /dev/null");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(oneLine(r)) << r.err;
  const fs::path csv = dir() / "soak_kept.csv";
  std::ofstream(csv) << "the old one";
  r = run("soak --runs 2 --out " + csv.string() + " --session /nonexistent-folder/s.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent-folder/s.json"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(csv), "the old one");
  r = run("export " + session().string() + " --dataset left --out /nonexistent-folder/x.csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(oneLine(r)) << r.err;
  const std::string before = slurp(session());
  r = run("export " + session().string() + " --dataset left --out " + session().string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(session()), before);
  r = run("import --dataset left=" + (dir() / "left.csv").string() + " --out " + (dir() / "left.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
  r = run("export " + session().string() + " --dataset left --out \"\"");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("the output's path is empty"), std::string::npos) << r.err;
}

// A track without the primitives' regions is bad input naming the track file (exit 2), not an
// internal error naming the track's "name" field.
TEST(Cli, ExampleOnATrackWithoutRegionsNamesTheFile) {
  auto j = nlohmann::json::parse(slurp(trackFile()));
  j["regions"] = nlohmann::json::object();
  const fs::path t = dir() / "no_regions.json";
  std::ofstream(t) << j.dump();
  const Result r = run("example --track " + t.string() + " --out " + (dir() / "e.json").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(t.string() + ": the protocol needs a region named \"left\""), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "e.json"));
}
