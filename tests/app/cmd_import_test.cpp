// `scaffold import`'s word on data the robot cannot drive: target actions beyond its limits are
// kept, and said with the file, the count and the first row.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/session.h"
#include "tests/test_files.h"

namespace fs = std::filesystem;

namespace {
const fs::path& importDir() {
  static const fs::path d = testfiles::freshDir("scaffold_cmd_import_test");
  return d;
}
testfiles::Result runImport(const std::string& args) { return testfiles::run(SCAFFOLD_BINARY, importDir(), args); }
}  // namespace

TEST(CmdImport, ActionsBeyondTheLimitsAreKeptAndSaid) {
  // Rows 2 and 4 ask for 9 m/s and -7 rad/s (the limits: v 0 to 3.5 m/s, omega -5 to 5 rad/s);
  // a comment line and a blank one do not count as rows.
  std::ofstream(importDir() / "over.csv") << "v,omega,a,b,c,d,target_v,target_omega\n"
                                    << "1,0,0,0,0,0,1.0,0.2\n"
                                    << "# a comment\n"
                                    << "1,0,0,0,0,0,9,0\n"
                                    << "\n"
                                    << "1,0,0,0,0,0,3.5,-5\n"
                                    << "1,0,0,0,0,0,1,-7\n";
  const fs::path out = importDir() / "over.json";
  testfiles::Result r = runImport("import --dataset left=" + (importDir() / "over.csv").string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("note: " + (importDir() / "over.csv").string() +
                       ": 2 rows ask for target actions beyond the robot's limits (target_v 0 to 3.5 m/s, "
                       "target_omega -5 to 5 rad/s), the first its data row 2: kept as given"),
            std::string::npos)
      << r.err;
  const scaffold::core::Session s = scaffold::core::loadSession(out.string());
  ASSERT_EQ(s.datasets[0].size(), 4u);
  EXPECT_EQ(s.datasets[0].points[1].a[0], 9.0);  // kept as given
  EXPECT_EQ(s.datasets[0].points[3].a[1], -7.0);
  // Within the limits (the ends included): no word.
  std::ofstream(importDir() / "within.csv") << "v,omega,a,b,c,d,target_v,target_omega\n1,0,0,0,0,0,0,5\n1,0,0,0,0,0,3.5,-5\n";
  r = runImport("import --dataset left=" + (importDir() / "within.csv").string() + " --out " + (importDir() / "within.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("beyond the robot's limits"), std::string::npos) << r.err;
}
