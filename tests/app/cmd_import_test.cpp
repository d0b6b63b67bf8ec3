// `scaffold import`'s word on data the robot cannot drive: target actions beyond its limits are
// kept, and said with the file, the count and the first row.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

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

// A session exported dataset by dataset comes back predicting as it did, the scaffolded policy
// included, when every dataset's and the selection metric's inverse bandwidth is given (from
// `inspect --json`); tuned afresh, selection differs. One --inv-bandwidth for all had made
// the whole session's round trip impossible.
TEST(CmdImport, NamedBandwidthsRoundTripTheWholeSession) {
  const std::string example =
      (fs::path(SCAFFOLD_BINARY).parent_path().parent_path() / "resources/sessions/example.json").string();
  const testfiles::Result inspected = runImport("inspect --json " + example);
  ASSERT_EQ(inspected.code, 0) << inspected.err;
  const nlohmann::json j = nlohmann::json::parse(inspected.out);
  const auto diagonal = [](const nlohmann::json& a) {
    std::string out;
    for (const auto& x : a) {
      if (!out.empty()) out += ',';
      out += x.dump();  // nlohmann's dump round-trips a double
    }
    return out;
  };
  std::string datasets, bandwidths;
  for (const auto& d : j.at("datasets")) {
    const std::string name = d.at("name"), csv = (importDir() / (name + ".csv")).string();
    ASSERT_EQ(runImport("export " + example + " --dataset " + name + " --out " + csv).code, 0);
    datasets += " --dataset " + name + "=" + csv;
    bandwidths += " --inv-bandwidth " + name + "=" + diagonal(d.at("inv_bandwidth"));
  }
  bandwidths += " --inv-bandwidth selection=" + diagonal(j.at("selection_inv_bandwidth"));
  const fs::path kept = importDir() / "kept.json", tuned = importDir() / "tuned.json";
  ASSERT_EQ(runImport("import" + datasets + bandwidths + " --out " + kept.string()).code, 0);
  ASSERT_EQ(runImport("import" + datasets + " --out " + tuned.string()).code, 0);
  // Observations along the example's last run, every 10th step.
  const testfiles::Result steps = runImport("export " + example + " --format csv-runs");
  ASSERT_EQ(steps.code, 0);
  std::istringstream in(steps.out);
  std::string line, queries = "v,omega,a,b,c,d\n";
  std::getline(in, line);
  for (int i = 0; std::getline(in, line); ++i) {
    if (i % 10) continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    queries += cells[9] + "," + cells[10] + "," + cells[11] + "," + cells[12] + "," + cells[13] + "," + cells[14] + "\n";
  }
  const auto predict = [&](const std::string& session) {
    const testfiles::Result r = testfiles::run(SCAFFOLD_BINARY, importDir(), "predict " + session + " --policy scaffold", queries);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.out;
  };
  const std::string original = predict(example);
  EXPECT_GT(std::count(original.begin(), original.end(), '\n'), 100);
  EXPECT_EQ(predict(kept.string()), original);
  EXPECT_NE(predict(tuned.string()), original);
  // Each name once, and a name the session has.
  const testfiles::Result twice =
      runImport("import" + datasets + bandwidths + " --inv-bandwidth selection=1,1,1,1,1,1 --out " + (importDir() / "x.json").string());
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("--inv-bandwidth selection= is given twice"), std::string::npos) << twice.err;
  const testfiles::Result unknown =
      runImport("import" + datasets + " --inv-bandwidth middle=1,1,1,1,1,1 --out " + (importDir() / "x.json").string());
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown dataset \"middle\""), std::string::npos) << unknown.err;
}
