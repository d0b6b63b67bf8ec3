#include "core/atomic_folder.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <sys/mount.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "core/atomic_file.h"

using namespace scaffold::core;
namespace fs = std::filesystem;

namespace {
fs::path testDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("scaffold_folder_" + name + "_" + std::to_string(::getpid()));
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
std::vector<std::string> names(const fs::path& d) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}
// One "run" writing a.txt and b.txt with the given tag.
void writeRun(const std::string& target, const std::string& tag) {
  StagedFolder f(target, {"a.txt", "b.txt"});
  writeFileAtomic(f.file("a.txt"), tag + " a");
  writeFileAtomic(f.file("b.txt"), tag + " b");
  f.commit();
}
}  // namespace

TEST(StagedFolder, NothingAppearsBeforeTheCommit) {
  const fs::path d = testDir("new");
  const std::string out = (d / "sub" / "out").string();  // parents are created
  {
    StagedFolder f(out);
    writeFileAtomic(f.file("a.txt"), "1");
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(fs::path(f.path()).filename().string().front(), '.');  // hidden staging folder
    f.commit();
  }
  EXPECT_EQ(names(out), (std::vector<std::string>{"a.txt"}));
  EXPECT_EQ(names(d / "sub"), (std::vector<std::string>{"out"}));
  {
    StagedFolder abandoned(out);  // never committed (an error in the run): out stays as it was
    writeFileAtomic(abandoned.file("a.txt"), "2");
  }
  EXPECT_EQ(slurp(fs::path(out) / "a.txt"), "1");
  EXPECT_EQ(names(d / "sub"), (std::vector<std::string>{"out"}));
  fs::remove_all(d);
}

TEST(StagedFolder, ReplacesAnEarlierOutputWhole) {
  const fs::path d = testDir("replace");
  const std::string out = (d / "out").string();
  writeRun(out, "first");
  writeRun(out, "second");
  EXPECT_EQ(slurp(d / "out" / "a.txt"), "second a");
  EXPECT_EQ(slurp(d / "out" / "b.txt"), "second b");
  EXPECT_EQ(names(d), (std::vector<std::string>{"out"}));
  fs::remove_all(d);
}

TEST(StagedFolder, AReplacedFileKeepsItsMode) {
  const fs::path d = testDir("modes");
  const std::string out = (d / "out").string();
  writeRun(out, "first");
  fs::permissions(d / "out" / "a.txt", fs::perms::owner_read | fs::perms::owner_write);  // 0600
  writeRun(out, "second");
  EXPECT_EQ(slurp(d / "out" / "a.txt"), "second a");
  EXPECT_EQ(fs::status(d / "out" / "a.txt").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  fs::remove_all(d);
}

TEST(StagedFolder, NeverDeletesWhatAPersonPutThere) {
  const fs::path d = testDir("foreign");
  fs::create_directories(d / "out");
  std::ofstream(d / "out" / "notes.txt") << "mine";
  try {
    StagedFolder f((d / "out").string(), {"a.txt", "b.txt"});
    FAIL() << "replaced a folder holding another file";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("holds \"notes.txt\", which this output does not write"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(slurp(d / "out" / "notes.txt"), "mine");
  std::ofstream(d / "file") << "x";
  EXPECT_THROW(StagedFolder((d / "file").string()), WriteError);
  fs::remove_all(d);
}

TEST(StagedFolder, FollowsASymlinkToAFolder) {
  const fs::path d = testDir("link");
  writeRun((d / "real").string(), "first");
  fs::create_directory_symlink("real", d / "out");
  writeRun((d / "out").string(), "second");
  EXPECT_TRUE(fs::is_symlink(d / "out"));
  EXPECT_EQ(slurp(d / "real" / "a.txt"), "second a");
  fs::remove_all(d);
}

// Runs killed at random moments: the folder is always one whole run's output, and the next
// run removes the staging folders the killed ones left.
TEST(StagedFolder, KilledRunsLeaveACompleteFolder) {
  const fs::path d = testDir("kill");
  const std::string out = (d / "out").string();
  writeRun(out, "run0");
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> delay_us(0, 20000);
  for (int round = 0; round < 20; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (int i = 1;; ++i) writeRun(out, "run" + std::to_string(i));
    }
    ::usleep(static_cast<useconds_t>(delay_us(rng)));
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    ASSERT_TRUE(fs::is_directory(out)) << "round " << round;
    const std::string a = slurp(fs::path(out) / "a.txt"), b = slurp(fs::path(out) / "b.txt");
    ASSERT_EQ(a.substr(0, a.size() - 2), b.substr(0, b.size() - 2)) << "a mix of two runs, round " << round;
  }
  writeRun(out, "last");
  EXPECT_EQ(names(d), (std::vector<std::string>{"out"}));
  fs::remove_all(d);
}

// "out/" and "." name the folder itself: its staging folder is made beside it, not inside it
// (inside, the check that the target holds only this output's files refused every such run).
TEST(StagedFolder, ATrailingSlashOrADotNamesTheFolderItself) {
  const fs::path d = testDir("slash");
  const std::string out = (d / "out").string();
  writeRun(out, "first");
  writeRun(out + "/", "second");
  EXPECT_EQ(slurp(d / "out" / "a.txt"), "second a");
  writeRun(out + "/./", "third");
  EXPECT_EQ(slurp(d / "out" / "a.txt"), "third a");
  EXPECT_EQ(names(d), (std::vector<std::string>{"out"}));
  const fs::path before = fs::current_path();
  fs::current_path(d / "out");
  writeRun(".", "fourth");
  fs::current_path(before);
  EXPECT_EQ(slurp(d / "out" / "a.txt"), "fourth a");
  EXPECT_EQ(names(d), (std::vector<std::string>{"out"}));
  fs::remove_all(d);
}

// Folders a person keeps beside the output under names like a moved-aside or staging folder's
// survive a run: only folders with exactly such a name (the tag, six characters) are a killed run's.
TEST(StagedFolder, KeepsFoldersThatOnlyLookLikeStagingFolders) {
  const fs::path d = testDir("lookalike");
  const std::string out = (d / "rep").string();
  for (const char* n : {".rep.old-backup", ".rep.tmp-backup", ".rep.scaffold-old-backup.d", ".rep.scaffold-tmp-Backup.d"}) {
    fs::create_directories(d / n);
    fs::permissions(d / n, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                               fs::perms::others_exec);  // 0755, whatever the umask
    std::ofstream(d / n / "notes.txt") << "precious";
  }
  fs::create_directories(d / ".rep.scaffold-tmp-killed");
  writeRun(out, "run");
  for (const char* n : {".rep.old-backup", ".rep.tmp-backup", ".rep.scaffold-old-backup.d", ".rep.scaffold-tmp-Backup.d"})
    EXPECT_EQ(slurp(d / n / "notes.txt"), "precious") << n;
  EXPECT_FALSE(fs::exists(d / ".rep.scaffold-tmp-killed"));
  fs::remove_all(d);
}

// A folder a person made inside the output under an output's name is not replaced with the
// output folder (which would delete what it holds): the run is refused.
TEST(StagedFolder, RefusesAFolderUnderAnOutputsName) {
  const fs::path d = testDir("typed");
  const std::string out = (d / "rep").string();
  writeRun(out, "first");
  fs::remove(d / "rep" / "b.txt");
  fs::create_directories(d / "rep" / "b.txt");
  std::ofstream(d / "rep" / "b.txt" / "thesis.txt") << "precious";
  EXPECT_THROW(writeRun(out, "second"), WriteError);
  EXPECT_EQ(slurp(d / "rep" / "b.txt" / "thesis.txt"), "precious");
  EXPECT_EQ(slurp(d / "rep" / "a.txt"), "first a");
  fs::remove_all(d);
}

// "lnk/../rep" is the rep beside the folder lnk points to, as the kernel resolves it (read as
// text, it was ./rep); a link whose text ends in "/" or "/." names its folder, so the staging
// folder goes beside it, not inside.
TEST(StagedFolder, PathsAreResolvedAsTheKernelDoes) {
  const fs::path d = testDir("kernel");
  fs::create_directories(d / "far" / "sub");
  fs::create_directories(d / "here");
  fs::create_symlink(d / "far" / "sub", d / "here" / "lnk");
  writeRun((d / "here" / "rep").string(), "near");
  writeRun((d / "here" / "lnk" / ".." / "rep").string(), "far");
  EXPECT_EQ(slurp(d / "far" / "rep" / "a.txt"), "far a");
  EXPECT_EQ(slurp(d / "here" / "rep" / "a.txt"), "near a");
  fs::create_directories(d / "target");
  fs::create_symlink((d / "target").string() + "/", d / "slash");
  fs::create_symlink("target/.", d / "dot");
  writeRun((d / "slash").string(), "slash");
  writeRun((d / "dot").string(), "dot");
  EXPECT_EQ(slurp(d / "target" / "a.txt"), "dot a");
  EXPECT_EQ(names(d / "target"), (std::vector<std::string>{"a.txt", "b.txt"}));
  EXPECT_TRUE(fs::is_symlink(d / "slash"));
  fs::remove_all(d);
}

// A commit refused at the end keeps the run's output where the message says it is.
TEST(StagedFolder, ARefusedCommitKeepsTheOutputItNames) {
  const fs::path d = testDir("kept");
  const std::string out = (d / "rep").string();
  std::string message;
  {
    StagedFolder f(out, {"a.txt"});
    writeFileAtomic(f.file("a.txt"), "the run's result");
    fs::create_directories(out);
    std::ofstream(d / "rep" / "extra.txt") << "put there during the run";
    try {
      f.commit();
    } catch (const WriteError& e) {
      message = e.what();
    }
    EXPECT_NE(message.find("kept in " + f.path()), std::string::npos) << message;
  }
  const std::string staging = message.substr(message.find("kept in ") + 8, message.find(" until") - message.find("kept in ") - 8);
  EXPECT_EQ(slurp(fs::path(staging) / "a.txt"), "the run's result");
  EXPECT_EQ(slurp(d / "rep" / "extra.txt"), "put there during the run");
  fs::remove_all(d);
}

// Runs for one target from several threads at once: none removes another's new staging
// folder between its creation and its lock.
TEST(StagedFolder, ConcurrentRunsForOneTargetAllSucceed) {
  const fs::path d = testDir("concurrent");
  const std::string out = (d / "rep").string();
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 100; ++i) {
        try {
          writeRun(out, "thread " + std::to_string(t));
        } catch (const WriteError& e) {
          if (++failures < 4) ADD_FAILURE() << e.what();
        }
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(names(d), (std::vector<std::string>{"rep"}));
  fs::remove_all(d);
}

// A write error that names a file in the hidden staging folder is told as the file's place in
// the target folder, or where the caller says it goes; other errors pass unchanged. A full disk
// had named ".rep.scaffold-tmp-E2RRr4/session.json", a folder that no longer exists.
TEST(StagedFolder, WriteErrorsNameWhereTheFileGoes) {
  const fs::path d = testDir("named");
  StagedFolder out((d / "rep").string());
  const auto message = [&](const std::string& thrown, const std::string& shown) {
    try {
      out.writeInto([&] { throw WriteError(thrown); }, shown);
    } catch (const WriteError& e) {
      return std::string(e.what());
    }
    return std::string("not thrown");
  };
  EXPECT_EQ(message(out.file("session.json") + ": cannot write: No space left on device", ""),
            out.target() + "/session.json: cannot write: No space left on device");
  EXPECT_EQ(message(out.file("sweep.json") + ": cannot write", d.string()), d.string() + "/sweep.json: cannot write");
  EXPECT_EQ(message("/elsewhere/x.json: cannot write", ""), "/elsewhere/x.json: cannot write");
  out.writeInto([&] { writeFileAtomic(out.file("a.txt"), "written"); });  // no error: nothing changes
  out.commit();
  EXPECT_EQ(slurp(d / "rep" / "a.txt"), "written");
  fs::remove_all(d);
}

// An input inside the output folder, by any path, is refused before anything is written: the
// folder is replaced whole (a reproduction's track saved as out/report.md was replaced by the
// report). One beside the folder, or in a folder whose name only starts like it, is not.
TEST(StagedFolder, AnInputInsideTheFolderIsRefused) {
  const fs::path d = testDir("inputs");
  fs::create_directories(d / "out" / "sub");
  std::ofstream(d / "out" / "report.md") << "the track";
  std::ofstream(d / "out" / "sub" / "t.json") << "{}";
  std::ofstream(d / "outside.json") << "{}";
  fs::create_directories(d / "out2");
  std::ofstream(d / "out2" / "t.json") << "{}";
  fs::create_symlink(d / "out", d / "link");
  const std::string out = (d / "out").string();
  const auto refusal = [&](const std::string& folder, const std::string& input) -> std::string {
    try {
      refuseInputsInside(folder, {(d / "outside.json").string(), input});
    } catch (const WriteError& e) {
      return e.what();
    }
    return "";
  };
  const std::string in = (d / "out" / "report.md").string();
  EXPECT_EQ(refusal(out, in), out + ": holds the input " + in + ", and the output folder is replaced whole, which would "
                                    "delete it; move the input elsewhere or choose another output folder; nothing was written");
  EXPECT_NE(refusal(out + "/", (d / "out" / "sub" / ".." / "sub" / "t.json").string()), "");
  EXPECT_NE(refusal((d / "link").string(), in), "");  // the folder through a link
  EXPECT_NE(refusal(out, (d / "link" / "report.md").string()), "");  // the input through one
  EXPECT_NE(refusal(out, (d / "out" / "new.json").string()), "");  // not there yet: still inside
  EXPECT_EQ(refusal(out, (d / "out2" / "t.json").string()), "");
  EXPECT_EQ(refusal(out, out), "");  // the folder itself is not a file in it
  EXPECT_EQ(refusal("", in), "");  // no folder named (its own check refuses that), not the working folder
  EXPECT_EQ(slurp(d / "out" / "report.md"), "the track");
  fs::remove_all(d);
}

// A mount point cannot be renamed over: refused when the folder is made, not at the commit after
// the whole run (a reproduction onto an empty tmpfs failed at its end with EBUSY).
TEST(StagedFolder, AMountPointIsRefusedUpFront) {
  const fs::path d = testDir("mount");
  fs::create_directories(d / "mnt");
  if (::mount("tmpfs", (d / "mnt").c_str(), "tmpfs", 0, "size=64k") != 0) GTEST_SKIP() << "cannot mount a tmpfs here (not root)";
  std::string what;
  try {
    StagedFolder f((d / "mnt").string(), {"a.txt"});
  } catch (const WriteError& e) {
    what = e.what();
  }
  ::umount((d / "mnt").c_str());
  EXPECT_EQ(what, (d / "mnt").string() + ": is a mount point, and the output folder is put in place by a rename, which "
                                           "cannot replace one; give a folder inside it");
  fs::remove_all(d);
}

// A folder that only looks like a killed run's staging folder by its name (it holds a file no
// output has) is a person's, and stays; one holding outputs and their temporaries goes.
TEST(StagedFolder, AFolderNamedLikeAStagingFolderIsKeptUnlessItHoldsOutputs) {
  const fs::path d = testDir("lookalike");
  const fs::path mine = d / ".out.scaffold-tmp-EEEEEE", left = d / ".out.scaffold-tmp-FFFFFF";
  fs::create_directories(mine);
  std::ofstream(mine / "mine.txt") << "mine";
  fs::create_directories(left);
  std::ofstream(left / "a.txt") << "half";
  std::ofstream(left / ".b.txt.scaffold-tmp-GGGGGG") << "partial";
  writeRun((d / "out").string(), "run");
  EXPECT_EQ(slurp(mine / "mine.txt"), "mine");
  EXPECT_FALSE(fs::exists(left));
  fs::remove_all(d);
}
