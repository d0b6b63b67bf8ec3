// scaffold study-summary: one CSV row per log, an --out that is one of the logs refused, and
// a file that is not a log named with its problem (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/test_files.h"

namespace fs = std::filesystem;

namespace {
const fs::path& summaryDir() {
  static const fs::path d = testfiles::freshDir("scaffold_study_summary_test");
  return d;
}
testfiles::Result summaryRun(const std::string& args) {
  return testfiles::run(SCAFFOLD_BINARY, summaryDir(), "study-summary " + args);
}
}  // namespace

TEST(CmdStudySummary, OneRowPerLogAndNothingReplaced) {
  const std::string opened =
      "{\"event\":\"log_opened\",\"at\":\"2026-12-24T10:00:00.000Z\",\"t\":0,\"format\":\"scaffold-study-log\",\"version\":1}\n";
  const fs::path a = summaryDir() / "P01.jsonl", b = summaryDir() / "P02.jsonl", bad = summaryDir() / "s.json";
  std::ofstream(a) << opened << "{\"event\":\"undo\",\"at\":\"2026-12-24T10:00:02.000Z\",\"t\":2.5,\"step\":\"x\"}\n";
  std::ofstream(b) << opened;
  std::ofstream(bad) << "{\"version\": 2}\n";
  testfiles::Result r = summaryRun(a.string() + " " + b.string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3) << r.out;
  EXPECT_NE(r.out.find("\n" + a.string() + ",2026-12-24T10:00:00.000Z,2026-12-24T10:00:02.000Z,2.500,0.000,1,"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n" + b.string() + ",2026-12-24T10:00:00.000Z,2026-12-24T10:00:00.000Z,0.000,"), std::string::npos)
      << r.out;
  const fs::path csv = summaryDir() / "all.csv";
  r = summaryRun(a.string() + " " + b.string() + " --out " + csv.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(testfiles::slurp(csv), summaryRun(a.string() + " " + b.string()).out);
  const std::string kept = testfiles::slurp(a);
  r = summaryRun(a.string() + " --out " + a.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("refusing to replace a file this command reads"), std::string::npos) << r.err;
  EXPECT_EQ(testfiles::slurp(a), kept);
  r = summaryRun(a.string() + " " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad.string() + ": line 1: not a Scaffold study log"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  r = summaryRun("");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("give one or more LOG.jsonl files"), std::string::npos) << r.err;
}

// One log given twice (here by a link) would be two rows of one participant.
TEST(CmdStudySummary, ALogGivenTwiceIsRefused) {
  const fs::path a = summaryDir() / "twice.jsonl";
  std::ofstream(a) << "{\"event\":\"log_opened\",\"at\":\"x\",\"t\":0,\"format\":\"scaffold-study-log\",\"version\":1}\n";
  fs::create_symlink(a, summaryDir() / "twice-link.jsonl");
  const testfiles::Result r = summaryRun(a.string() + " " + (summaryDir() / "twice-link.jsonl").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("twice-link.jsonl: is a log given already"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}
