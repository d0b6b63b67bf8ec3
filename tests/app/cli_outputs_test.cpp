// Outputs never destroy inputs: two outputs of one command that are one file, and inputs inside
// an output folder that is replaced whole, are refused before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <vector>

#include "tests/test_files.h"

namespace fs = std::filesystem;

namespace {
const fs::path& outputsDir() {
  static const fs::path d = testfiles::freshDir("scaffold_cli_outputs_test");
  return d;
}
testfiles::Result outputsRun(const std::string& args) { return testfiles::run(SCAFFOLD_BINARY, outputsDir(), args, ""); }
std::string paperTrack() { return std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json"; }
}  // namespace

TEST(CliOutputs, AnOutputIsNeverAnotherOutputOrHoldsAnInput) {
  using testfiles::slurp;
  auto oneLine = [](const testfiles::Result& r) { return std::count(r.err.begin(), r.err.end(), '\n') == 1; };
  const fs::path csv = outputsDir() / "soak_kept.csv";
  std::ofstream(csv) << "the old one";
  testfiles::Result r;
  // Two outputs of one command that are one file: the second save would replace the first.
  r = outputsRun("soak --runs 1 --out " + csv.string() + " --session " + (outputsDir() / "." / "soak_kept.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is the file --out writes"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(csv), "the old one");
  // An input inside the output folder, which is replaced whole: refused before the run.
  const fs::path rep = outputsDir() / "rep_with_input";
  fs::create_directories(rep);
  fs::copy_file(paperTrack(), rep / "report.md", fs::copy_options::overwrite_existing);
  const std::string track = slurp(rep / "report.md");
  fs::create_directories(rep / "seed-1");
  fs::copy_file(paperTrack(), rep / "seed-1" / "report.md", fs::copy_options::overwrite_existing);
  fs::copy_file(paperTrack(), rep / "sweep.md", fs::copy_options::overwrite_existing);
  // A sweep replaces its seed folders and its summary files (sweep*), not the folder itself.
  for (const auto& [cmd, input, said] : std::vector<std::tuple<std::string, fs::path, std::string>>{
           {"reproduce --quick --generalise none --out " + rep.string(), rep / "report.md", "holds the input"},
           {"sweep --quick --seeds 1 --generalise none --out " + rep.string(), rep / "seed-1" / "report.md", "holds the input"},
           {"sweep --quick --seeds 1 --generalise none --out " + rep.string(), rep / "sweep.md",
            "under a name the sweep's summary uses"}}) {
    r = outputsRun(cmd + " --track " + input.string());
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_NE(r.err.find(said), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(input.string()), std::string::npos) << r.err;
    EXPECT_TRUE(oneLine(r)) << r.err;
    EXPECT_EQ(slurp(input), track);
  }
}
