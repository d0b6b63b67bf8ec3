// `scaffold export`: the formats (csv, csv-runs, robomimic) and the outputs it refuses. The
// robomimic file's content is read back with h5py by tests/app/export_h5py_test.py.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/csv.h"
#include "core/session.h"
#include "tests/test_files.h"

using namespace scaffold;
namespace fs = std::filesystem;

namespace {

using testfiles::Result;
using testfiles::slurp;

const fs::path& exportDir() {
  static const fs::path d = testfiles::freshDir("scaffold_export_test");
  return d;
}

Result exportRun(const std::string& args) { return testfiles::run(SCAFFOLD_BINARY, exportDir(), args); }

// A small session of the scripted teacher: demonstrations, practice with feedback, and (with
// the default keep_full_traces of 5) older runs that keep only their path.
const fs::path& exportSession() {
  static const fs::path s = [] {
    const fs::path p = exportDir() / "s.json";
    const Result r = exportRun("example --seed 2 --demos 1 --region-runs 1 --full-runs 2 --out " + p.string());
    EXPECT_EQ(r.code, 0) << r.err;
    return p;
  }();
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

bool noTemporaries() {
  for (const auto& e : fs::directory_iterator(exportDir()))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return false;
  return true;
}

}  // namespace

TEST(Export, CsvOfOneDatasetIsTheDefault) {
  const core::Session s = core::loadSession(exportSession().string());
  const Result r = exportRun("export " + exportSession().string() + " --dataset left");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, core::datasetToCsv(s.datasets.at(0)));
  const Result none = exportRun("export " + exportSession().string());
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("--dataset"), std::string::npos) << none.err;
}

TEST(Export, CsvRunsHasOneRowPerStepOfEveryFullTraceRun) {
  const core::Session s = core::loadSession(exportSession().string());
  const fs::path out = exportDir() / "runs.csv";
  const Result r = exportRun("export " + exportSession().string() + " --format csv-runs --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(slurp(out));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "run_id,kind,course,policy,step,t,x,y,theta,z0,z1,z2,z3,z4,z5,v,omega,action_mode,feedback_operator,credit,"
            "corrected_v,corrected_omega,stretch_run,stretch_step");
  std::size_t full = 0, rows = 0;
  for (const core::RunRecord& run : s.history) {
    if (!run.full_trace) continue;
    ++full;
    for (std::size_t i = 0; i < run.trace.size(); ++i, ++rows) {
      ASSERT_TRUE(std::getline(in, line)) << "row " << rows;
      const std::vector<std::string> f = split(line);
      ASSERT_EQ(f.size(), 24u) << line;
      const core::TraceStep& st = run.trace[i];
      EXPECT_EQ(std::stoi(f[0]), run.id);
      EXPECT_EQ(f[1], core::runKindName(run.kind));
      EXPECT_EQ(f[2], run.course.name());
      EXPECT_EQ(f[3], run.policy);
      EXPECT_EQ(std::stoul(f[4]), i);
      // 17 significant digits: the doubles come back exactly.
      EXPECT_EQ(std::strtod(f[6].c_str(), nullptr), st.x);
      EXPECT_EQ(std::strtod(f[14].c_str(), nullptr), st.z[5]);
      EXPECT_EQ(std::strtod(f[16].c_str(), nullptr), st.a[1]);
      EXPECT_EQ(std::stoi(f[17]), static_cast<int>(st.mode));
      if (run.kind == core::RunKind::Demo) {
        EXPECT_EQ(f[18], "-1");  // teleoperated: no feedback
      }
    }
  }
  EXPECT_FALSE(std::getline(in, line)) << "rows beyond the full-trace runs' steps: " << line;
  EXPECT_GE(full, 3u);
  EXPECT_LT(full, s.history.size());  // some runs kept only their path and are not there
  // ... and the export says so (it left them out without a word).
  EXPECT_NE(r.err.find("note: " + std::to_string(s.history.size() - full) + " of " + std::to_string(s.history.size()) +
                       " runs keep only their path and were left out"),
            std::string::npos)
      << r.err;
}

// A stretch's demonstration (a take-over, the baseline's answer) names the run and step it took
// over at in its rows; every other run has -1, -1. The session: the example's, with the latest
// full-trace practice run driven again as a take-over of itself from step 7.
TEST(Export, CsvRunsNamesAStretchsRunAndStep) {
  core::Session s = core::loadSession(exportSession().string());
  const core::RunRecord* from = nullptr;
  for (const core::RunRecord& r : s.history)
    if (r.full_trace && r.kind == core::RunKind::Practice) from = &r;
  ASSERT_NE(from, nullptr);
  core::RunRecord took = *from;
  took.id = s.next_id++, took.kind = core::RunKind::Demo, took.stretch_run = from->id, took.stretch_step = 7;
  took.feedback.clear();
  for (auto& st : took.trace) st.mode = core::ActionMode::Teleop;
  s.history.push_back(took);
  const fs::path session = exportDir() / "stretch.json", out = exportDir() / "stretch.csv";
  core::saveSession(session.string(), s);
  const Result r = exportRun("export " + session.string() + " --format csv-runs --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(slurp(out));
  std::string line;
  std::getline(in, line);
  std::size_t stretch_rows = 0, other_rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    ASSERT_EQ(f.size(), 24u) << line;
    if (std::stoi(f[0]) == took.id) {
      EXPECT_EQ(f[22], std::to_string(from->id));
      EXPECT_EQ(f[23], "7");
      ++stretch_rows;
    } else {
      EXPECT_EQ(f[22], "-1");
      EXPECT_EQ(f[23], "-1");
      ++other_rows;
    }
  }
  EXPECT_EQ(stretch_rows, took.trace.size());
  EXPECT_GT(other_rows, 0u);
}

TEST(Export, RobomimicIsTheSameBytesEachTimeAndLeavesNoTemporary) {
  const fs::path a = exportDir() / "a.hdf5", b = exportDir() / "b.hdf5";
  const Result ra = exportRun("export " + exportSession().string() + " --format robomimic --out " + a.string());
  ASSERT_EQ(ra.code, 0) << ra.err;
  EXPECT_NE(ra.err.find("left out"), std::string::npos) << ra.err;  // names the runs without a full trace
  const Result rb = exportRun("export " + exportSession().string() + " --format robomimic --out " + b.string());
  ASSERT_EQ(rb.code, 0) << rb.err;
  const std::string bytes = slurp(a);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89HDF\r\n\x1a\n", 8));  // the HDF5 signature
  EXPECT_EQ(bytes, slurp(b));
  // Replacing an existing file keeps its permission bits.
  ::chmod(a.c_str(), 0640);
  ASSERT_EQ(exportRun("export " + exportSession().string() + " --format robomimic --out " + a.string()).code, 0);
  struct stat st {};
  ASSERT_EQ(::stat(a.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(slurp(a), bytes);
  EXPECT_TRUE(noTemporaries());
}

TEST(Export, RefusesOutputsThatAreNotRegularFiles) {
  const fs::path fifo = exportDir() / "fifo", folder = exportDir() / "folder", link = exportDir() / "null-link";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(folder);
  fs::create_symlink("/dev/null", link);
  for (const std::string format : {"robomimic", "csv-runs"}) {
    const Result f =
        exportRun("export " + exportSession().string() + " --format " + format + " --out " + fifo.string());
    EXPECT_EQ(f.code, 2) << f.err;
    EXPECT_NE(f.err.find(fifo.string() + ": is a FIFO"), std::string::npos) << f.err;
    const Result d =
        exportRun("export " + exportSession().string() + " --format " + format + " --out " + folder.string());
    EXPECT_EQ(d.code, 2) << d.err;
    EXPECT_NE(d.err.find(folder.string() + ": is a folder"), std::string::npos) << d.err;
    const Result l =
        exportRun("export " + exportSession().string() + " --format " + format + " --out " + link.string());
    EXPECT_EQ(l.code, 2) << l.err;
    EXPECT_NE(l.err.find("symbolic link to /dev/null, which is a character device"), std::string::npos) << l.err;
  }
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));  // still the device
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_empty(folder));
  const Result missing = exportRun("export " + exportSession().string() + " --format robomimic --out " +
                             (exportDir() / "no-such-folder" / "x.hdf5").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("cannot create a temporary file"), std::string::npos) << missing.err;
  EXPECT_TRUE(noTemporaries());
}

TEST(Export, RefusesUnknownFormatsAndMisplacedOptions) {
  const Result f = exportRun("export " + exportSession().string() + " --format parquet --out x");
  EXPECT_EQ(f.code, 2);
  EXPECT_NE(f.err.find("unknown --format \"parquet\""), std::string::npos) << f.err;
  const Result out = exportRun("export " + exportSession().string() + " --format robomimic");
  EXPECT_EQ(out.code, 2);
  EXPECT_NE(out.err.find("--out"), std::string::npos) << out.err;
  const Result ds = exportRun("export " + exportSession().string() + " --format robomimic --dataset left --out x.hdf5");
  EXPECT_EQ(ds.code, 2);
  EXPECT_NE(ds.err.find("--dataset is for --format csv"), std::string::npos) << ds.err;
  EXPECT_FALSE(fs::exists("x.hdf5"));
}
