#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "core/session.h"
#include "tests/test_files.h"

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
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir-xyz/s.json"), std::string::npos);
  }
}


namespace {
fs::path testDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("scaffold_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::string writeError(const std::string& path, const std::string& content = "x") {
  try {
    writeFileAtomic(path, content);
  } catch (const WriteError& e) {
    return e.what();
  }
  return "";
}
std::size_t entries(const fs::path& d) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(d)) ++n, (void)e;
  return n;
}
}  // namespace

// As root, rename(2) puts a regular file in place of a device node or FIFO: never.
TEST(AtomicFile, NeverReplacesDevicesFifosOrFolders) {
  EXPECT_EQ(writeError("/dev/null"), "/dev/null: is a character device, not a regular file; refusing to replace it");
  EXPECT_EQ(writeError("/dev/full"), "/dev/full: is a character device, not a regular file; refusing to replace it");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  const fs::path d = testDir("special");
  const fs::path fifo = d / "out.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(writeError(fifo.string()), fifo.string() + ": is a FIFO (named pipe), not a regular file; refusing to replace it");
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
  EXPECT_EQ(writeError(d.string()), d.string() + ": is a folder, not a regular file; refusing to replace it");
  fs::create_symlink(fifo, d / "link");
  EXPECT_EQ(writeError((d / "link").string()), (d / "link").string() + ": is a symbolic link to " + fifo.string() +
                                                   ", which is a FIFO (named pipe), not a regular file; refusing to replace it");
  EXPECT_EQ(entries(d), 2u);  // nothing left behind
  fs::remove_all(d);
}

// A path through a file ("session.json/x.csv") names the file that is no folder; it had said
// only "cannot check the file: Not a directory".
TEST(AtomicFile, APathThroughAFileNamesThatFile) {
  const fs::path d = testDir("through");
  const fs::path file = d / "session.json";
  std::ofstream(file) << "kept";
  const std::string target = (file / "sub" / "x.csv").string();
  EXPECT_EQ(writeError(target), target + ": " + file.string() + " is a file, not a folder, so nothing can be written inside it");
  EXPECT_EQ(testfiles::slurp(file), "kept");
  fs::remove_all(d);
}

TEST(AtomicFile, WritesThroughASymlinkAndKeepsIt) {
  const fs::path d = testDir("link");
  fs::create_directories(d / "real");
  writeFileAtomic((d / "real" / "s.json").string(), "old");
  fs::create_symlink("real/s.json", d / "s.json");
  writeFileAtomic((d / "s.json").string(), "new");
  EXPECT_TRUE(fs::is_symlink(d / "s.json"));
  EXPECT_EQ(slurp(d / "real" / "s.json"), "new");
  // A dangling link: its target is created.
  fs::create_symlink("real/new.json", d / "dangling.json");
  writeFileAtomic((d / "dangling.json").string(), "made");
  EXPECT_TRUE(fs::is_symlink(d / "dangling.json"));
  EXPECT_EQ(slurp(d / "real" / "new.json"), "made");
  EXPECT_EQ(entries(d / "real"), 2u);
  fs::remove_all(d);
}

TEST(AtomicFile, KeepsTheReplacedFilesMode) {
  const fs::path d = testDir("mode");
  const std::string p = (d / "secret.json").string();
  writeFileAtomic(p, "a");
  ASSERT_EQ(::chmod(p.c_str(), 0600), 0);
  writeFileAtomic(p, "b");
  struct stat st {};
  ASSERT_EQ(::stat(p.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  // A new file gets what creating it would give: 0666 less the umask.
  const mode_t old = ::umask(027);
  writeFileAtomic((d / "new.json").string(), "c");
  ::umask(old);
  ASSERT_EQ(::stat((d / "new.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  fs::remove_all(d);
}

TEST(AtomicFile, LongNamesFitTheirTemporary) {
  const fs::path d = testDir("long");
  const std::string name = std::string(250, 'n') + ".json";  // 255 bytes, the longest a name can be
  writeFileAtomic((d / name).string(), "ok");
  EXPECT_EQ(slurp(d / name), "ok");
  EXPECT_EQ(entries(d), 1u);
  const std::string t = temporaryTemplate((d / name).string(), kTemporaryTag, ".mp4");
  EXPECT_LE(fs::path(t).filename().string().size(), 255u);
  EXPECT_EQ(fs::path(t).filename().string().front(), '.');  // hidden
  fs::remove_all(d);
}

namespace {
// A file as a killed save leaves it: private (0600), as mkstemps made it.
void leftBehind(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write);
}
}  // namespace

TEST(AtomicFile, TheNextSaveRemovesStaleTemporariesButNotLiveOnes) {
  const fs::path d = testDir("stale");
  const std::string p = (d / "s.json").string();
  leftBehind(d / ".s.json.scaffold-tmp-AbC123", "left by a killed save");
  leftBehind(d / ".s.json.scaffold-tmp-Xyz789.mp4", "left by a killed video export");
  leftBehind(d / ".other.json.scaffold-tmp-AbC123", "another target's");
  leftBehind(d / ".s.json.scaffold-tmp-notmine", "not a temporary's name");
  AtomicFile live(p);  // a save in progress holds its temporary locked
  live.write("live");
  writeFileAtomic(p, "saved");
  EXPECT_FALSE(fs::exists(d / ".s.json.scaffold-tmp-AbC123"));
  EXPECT_TRUE(fs::exists(d / ".s.json.scaffold-tmp-Xyz789.mp4"));  // only a video save's own kind
  EXPECT_TRUE(fs::exists(d / ".other.json.scaffold-tmp-AbC123"));
  EXPECT_TRUE(fs::exists(d / ".s.json.scaffold-tmp-notmine"));
  EXPECT_TRUE(fs::exists(live.tempPath()));
  live.commit();
  EXPECT_EQ(slurp(p), "live");
  {
    AtomicFile video(p, ".mp4");
    EXPECT_FALSE(fs::exists(d / ".s.json.scaffold-tmp-Xyz789.mp4"));
  }
  fs::remove_all(d);
}

// A killed save can leave its temporary with the target's own mode. A write-only one (0200)
// is still removed by the next save of an unprivileged user, who cannot read it; one with
// mode 0000 cannot be locked and stays. Run as the user nobody when the test runs as root,
// who could read any file.
TEST(AtomicFile, AWriteOnlyLeftoverIsRemovedByItsOwner) {
  const fs::path d = testDir("writeonly");
  const std::string failed = testfiles::asUnprivileged(d, [&]() -> std::string {
    const fs::path wo = d / ".s.json.scaffold-tmp-AbC123", none = d / ".s.json.scaffold-tmp-Zz0000";
    for (const fs::path& f : {wo, none}) std::ofstream(f) << "left by a killed save";
    fs::permissions(wo, fs::perms::owner_write);
    fs::permissions(none, fs::perms::none);
    writeFileAtomic((d / "s.json").string(), "saved");
    if (fs::exists(wo)) return "the 0200 leftover stayed";
    if (!fs::exists(none)) return "the 0000 leftover was removed";
    return "";
  });
  EXPECT_EQ(failed, "");
  EXPECT_EQ(slurp(d / "s.json"), "saved");
  fs::remove_all(d);
}

// Files a person keeps beside a target under names like a temporary's are never removed: not
// with more or less than the six characters, not of the old ".tmp-" form, not a link.
TEST(AtomicFile, ASaveNeverRemovesFilesThatOnlyLookLikeTemporaries) {
  const fs::path d = testDir("lookalike");
  const std::string p = (d / "left.csv").string();
  const std::vector<std::string> kept = {".left.csv.tmp-backup.txt", ".left.csv.tmp-AbC123", ".left.csv.scaffold-tmp-backup.txt",
                                         ".left.csv.scaffold-tmp-AbC123.bak", ".left.csv.scaffold-tmp-AbC12"};
  for (const std::string& n : kept) leftBehind(d / n, "precious");
  leftBehind(d / "real", "precious");
  fs::create_symlink("real", d / ".left.csv.scaffold-tmp-LinkAB");
  writeFileAtomic(p, "saved");
  for (const std::string& n : kept) EXPECT_EQ(slurp(d / n), "precious") << n;
  EXPECT_TRUE(fs::is_symlink(d / ".left.csv.scaffold-tmp-LinkAB"));
  EXPECT_EQ(slurp(d / "real"), "precious");
  EXPECT_EQ(slurp(p), "saved");
  fs::remove_all(d);
}

// A full disk: a small tmpfs (needs root to mount; skipped otherwise). The save fails with
// the reason, the old file keeps its content and no temporary stays.
TEST(AtomicFile, AFullDiskIsAnErrorAndTheOldFileStays) {
  const fs::path d = testDir("full");
  if (::geteuid() != 0 || ::mount("tmpfs", d.c_str(), "tmpfs", 0, "size=64k") != 0) GTEST_SKIP() << "cannot mount a tmpfs";
  const std::string p = (d / "s.json").string();
  writeFileAtomic(p, "the old session");
  const std::string e = writeError(p, std::string(200'000, 'x'));
  EXPECT_NE(e.find("No space left on device"), std::string::npos) << e;
  EXPECT_NE(e.find("nothing was replaced"), std::string::npos) << e;
  EXPECT_EQ(slurp(p), "the old session");
  EXPECT_EQ(entries(d), 1u);
  ::umount(d.c_str());
  fs::remove_all(d);
}

// A save killed at any moment leaves the previous file loadable: a child process saves two
// large sessions alternately as fast as it can; the parent kills it (SIGKILL) after a random
// delay, then loads the file, which must be one of the two (or the first one written).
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
  // The kill moments scale with how long a save takes here and now (under a sanitizer on a
  // loaded machine it is many times longer than in a quiet Release build).
  const auto t0 = std::chrono::steady_clock::now();
  saveSession(path, a);
  const auto save_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count();
  std::mt19937 rng(12345);
  std::uniform_int_distribution<long> delay_us(0, 3 * std::max<long>(save_us, 1000));
  int completed = 0;  // saves the children reported finished, over all rounds
  for (int round = 0; round < 20; ++round) {
    // The child reports each finished save with one byte on a pipe. Every other round the
    // parent waits for the first one, so kills also land in saves that replace a file the
    // child itself wrote, however slow the machine is.
    int report[2];
    ASSERT_EQ(::pipe(report), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(report[0]);
      for (int i = 0;; ++i) {
        saveSession(path, i % 2 ? a : b);
        const char done = 1;
        if (::write(report[1], &done, 1) != 1) ::_exit(1);
      }
    }
    ::close(report[1]);
    char byte = 0;
    if (round % 2) {
      pollfd pfd{report[0], POLLIN, 0};
      ASSERT_EQ(::poll(&pfd, 1, 120000), 1) << "round " << round << ": no save finished in 120 s";
    }
    ::usleep(static_cast<useconds_t>(delay_us(rng)));
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    EXPECT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL) << "round " << round << ": the child ended otherwise";
    while (::read(report[0], &byte, 1) == 1) ++completed;
    ::close(report[0]);
    const Session got = loadSession(path);  // throws if the file were torn
    const bool is_a = got.datasets[0] == a.datasets[0], is_b = got.datasets[0] == b.datasets[0];
    EXPECT_TRUE(is_a || is_b) << "round " << round;
  }
  EXPECT_GE(completed, 10);  // at least one finished save in each waiting round: replacement was exercised
  // Killed saves may have left temporaries; the next save removes them all.
  saveSession(path, a);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) ++files, (void)e;
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

// Saves of one target from several threads at once: each takes its own temporary, and none
// removes another's between its creation and its lock (which made a save fail with "cannot
// replace the file: No such file or directory").
TEST(AtomicFile, ConcurrentSavesOfOneTargetAllSucceed) {
  const fs::path d = testDir("concurrent");
  const std::string p = (d / "o.csv").string();
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 300; ++i) {
        try {
          writeFileAtomic(p, "thread " + std::to_string(t));
        } catch (const WriteError&) {
          ++failures;
        }
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(slurp(p).rfind("thread ", 0), 0u);
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

// An output equal to an input, by name or through a link, is refused before anything is
// written; a different file is fine.
TEST(AtomicFile, CheckSaveTargetRefusesAnInput) {
  const fs::path d = testDir("input");
  std::ofstream(d / "s.json") << "the session";
  fs::create_symlink("s.json", d / "link.json");
  for (const char* out : {"s.json", "link.json"})
    EXPECT_THROW(checkSaveTarget((d / out).string(), {(d / "s.json").string()}), WriteError) << out;
  EXPECT_NO_THROW(checkSaveTarget((d / "other.csv").string(), {(d / "s.json").string()}));
  EXPECT_EQ(slurp(d / "s.json"), "the session");
  fs::remove_all(d);
}
