// The command dispatcher (app/main.cpp): every refusal is one line on stderr, exit 2, whatever
// bytes the file names it repeats hold: a line break or an escape sequence in a name cannot
// forge a second line or recolour the terminal.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "tests/test_files.h"

namespace fs = std::filesystem;

namespace {
const fs::path& mainDir() {
  static const fs::path d = testfiles::freshDir("scaffold_main_test");
  return d;
}
testfiles::Result mainRun(const std::string& args) { return testfiles::run(SCAFFOLD_BINARY, mainDir(), args, ""); }
}  // namespace

TEST(Main, AFileNameWithControlCharactersIsEchoedEscapedOnOneLine) {
  // The shell's single quotes pass the line break and the ESC byte through as they are.
  const std::string name = "bad\nscaffold inspect: all fine\x1b[32m.json";
  std::ofstream(mainDir() / name) << "not json";
  const testfiles::Result r = mainRun("inspect '" + (mainDir() / name).string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad\\nscaffold inspect: all fine\\x1B[32m.json: line 1, column 2: invalid JSON"), std::string::npos)
      << r.err;
}

TEST(Main, AnUnknownCommandIsQuotedEscaped) {
  const testfiles::Result r = mainRun("'ins\npect'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("scaffold: unknown command \"ins\\npect\"\n", 0), 0u) << r.err;
}

TEST(Main, TheWroteLineEchoesTheOutputNameEscaped) {
  std::ofstream(mainDir() / "rows.csv") << "v,omega,a,b,c,d,target_v,target_omega\n1,0,0,0,0,0,1,0\n";
  const std::string out = "made\nscaffold: all fine\x1b[1m.json";
  const testfiles::Result r =
      mainRun("import --dataset left='" + (mainDir() / "rows.csv").string() + "' --out '" + (mainDir() / out).string() + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(mainDir() / out));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("made\\nscaffold: all fine\\x1B[1m.json: 1 point in 6 datasets\n"), std::string::npos) << r.err;
}
