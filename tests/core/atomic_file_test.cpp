#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace scaffold::core;
namespace fs = std::filesystem;

TEST(AtomicFile, ReplacesContentAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "scaffold_atomic_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "s.json").string();
  writeFileAtomic(path, "first");
  writeFileAtomic(path, "second");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "second");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) ++files, (void)e;
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, FailureNamesThePathAndKeepsTheTarget) {
  try {
    writeFileAtomic("/nonexistent-dir-xyz/s.json", "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir-xyz/s.json"), std::string::npos);
  }
}

// A save killed at any moment leaves the previous file loadable: a child process saves two
// large sessions alternately as fast as it can; the parent kills it (SIGKILL) after a random
// delay, then loads the file, which must be one of the two (or the first one written).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <random>

#include "core/session.h"

namespace {
Session bigSession(double value) {
  const Session defaults;
  Learner l(defaults.primitives, defaults.config);
  Dataset d;
  for (int i = 0; i < 8000; ++i) {
    DataPoint p;
    p.z = Obs::Constant(value + i * 1e-3);
    p.a = Act(value, -value);
    d.points.push_back(p);
  }
  l.setDataset(0, d);
  return sessionImage(l, {}, {{"format", "scaffold-track"}}, "");  // no derivation needed to save
}
}  // namespace

TEST(AtomicFile, KilledSavesLeaveALoadableSession) {
  const fs::path dir = fs::temp_directory_path() / ("scaffold_kill_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "s.json").string();
  const Session a = bigSession(1.0), b = bigSession(2.0);
  saveSession(path, a);
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> delay_us(0, 250000);  // a save takes tens of ms (fsync)
  int saw_b = 0;
  for (int round = 0; round < 20; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (int i = 0;; ++i) saveSession(path, i % 2 ? a : b);
    }
    ::usleep(static_cast<useconds_t>(delay_us(rng)));
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    const Session got = loadSession(path);  // throws if the file were torn
    const bool is_a = got.datasets[0] == a.datasets[0], is_b = got.datasets[0] == b.datasets[0];
    EXPECT_TRUE(is_a || is_b) << "round " << round;
    saw_b += is_b;
  }
  EXPECT_GT(saw_b, 0);  // the child did complete saves: the test exercised replacement
  fs::remove_all(dir);
}
