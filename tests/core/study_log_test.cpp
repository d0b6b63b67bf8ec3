#include "core/study_log.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "core/atomic_file.h"
#include "tests/test_files.h"

using namespace scaffold::core;
namespace fs = std::filesystem;
using testfiles::freshDir;
using testfiles::slurp;

namespace {
// A wall clock that reads the same text each time and a monotonic one that moves 0.25 s a call.
StudyLog::Clocks fixedClocks(double* now) {
  return {[] { return std::string("2026-12-24T10:00:00.000Z"); }, [now] { return *now += 0.25; }};
}

std::vector<nlohmann::json> lines(const fs::path& p) {
  std::vector<nlohmann::json> out;
  std::ifstream in(p);
  for (std::string l; std::getline(in, l);) out.push_back(nlohmann::json::parse(l, nullptr, false));
  return out;
}
}  // namespace

TEST(StudyLog, NewFileStartsWithItsOpeningAndKeepsEventsInOrder) {
  const fs::path p = freshDir("study_log_new") / "log.jsonl";
  double now = 100.0;
  {
    StudyLog log(p.string(), fixedClocks(&now), {{"session", "s.json"}});
    EXPECT_TRUE(log.record("key", {{"key", "Up"}, {"step", 12}}));
    EXPECT_TRUE(log.record("undo", {{"step", "Keep demonstration"}}));
    EXPECT_EQ(log.events(), 3);
  }
  const auto l = lines(p);
  ASSERT_EQ(l.size(), 3u);
  // The line's own members first, in this order; the opening's format and version before its fields.
  EXPECT_EQ(l[0].dump(), R"({"at":"2026-12-24T10:00:00.000Z","event":"log_opened","format":"scaffold-study-log","session":"s.json","t":0.0,"version":1})");
  const std::string head = R"({"event":"log_opened","at":"2026-12-24T10:00:00.000Z","t":0.0,"format")";
  EXPECT_EQ(slurp(p).substr(0, head.size()), head);
  // t counts from the opening: the clock was read at 100.25 when opened, then 100.5 and 100.75.
  EXPECT_EQ(l[1]["event"], "key");
  EXPECT_EQ(l[1]["key"], "Up");
  EXPECT_EQ(l[1]["step"], 12);
  EXPECT_DOUBLE_EQ(l[1]["t"].get<double>(), 0.25);
  EXPECT_EQ(l[2]["event"], "undo");
  EXPECT_DOUBLE_EQ(l[2]["t"].get<double>(), 0.5);
}

TEST(StudyLog, ReopeningAppendsAndEndsALineAPowerCutLeftUnfinished) {
  const fs::path p = freshDir("study_log_reopen") / "log.jsonl";
  double now = 0;
  { StudyLog log(p.string(), fixedClocks(&now)); log.record("a"); }
  { std::ofstream(p, std::ios::app) << R"({"event":"b","at":"2026)"; }  // cut mid-line
  { StudyLog log(p.string(), fixedClocks(&now)); log.record("c"); }
  const auto l = lines(p);
  ASSERT_EQ(l.size(), 5u);
  EXPECT_EQ(l[1]["event"], "a");
  EXPECT_TRUE(l[2].is_discarded());  // the unfinished line stands alone
  EXPECT_EQ(l[3]["event"], "log_opened");
  EXPECT_EQ(l[4]["event"], "c");
  EXPECT_DOUBLE_EQ(l[4]["t"].get<double>(), 0.25);  // from the second opening
}

TEST(StudyLog, RefusesWhatIsNotARegularFileWithoutBlocking) {
  const fs::path d = freshDir("study_log_special");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  double now = 0;
  for (const fs::path& p : {d / "fifo", fs::path("/dev/null"), d}) {
    try {
      StudyLog log(p.string(), fixedClocks(&now));
      ADD_FAILURE() << p << " was opened";
    } catch (const WriteError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(p.string() + ": ", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(StudyLog("", fixedClocks(&now)), WriteError);
  EXPECT_THROW(StudyLog((d / "no/such/folder/log.jsonl").string(), fixedClocks(&now)), WriteError);
}

TEST(StudyLog, RefusesAFileThatIsNotAStudyLogAndLeavesItsBytes) {
  const fs::path d = freshDir("study_log_foreign");
  double now = 0;
  const std::vector<std::pair<std::string, std::string>> files = {
      {"session.json", "{\"version\": 2, \"learner\": {}}\n"},
      {"other.jsonl", "{\"event\":\"log_opened\",\"format\":\"other\"}\n"},
      {"binary", std::string("\0\1\2", 3)},
      {"newer.jsonl", "{\"event\":\"log_opened\",\"format\":\"scaffold-study-log\",\"version\":2}\n"}};
  for (const auto& [name, bytes] : files) {
    { std::ofstream(d / name, std::ios::binary) << bytes; }
    try {
      StudyLog log((d / name).string(), fixedClocks(&now));
      ADD_FAILURE() << name << " was opened";
    } catch (const WriteError& e) {
      const std::string why = name == "newer.jsonl" ? "newer Scaffold" : "is not a Scaffold study log";
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(d / name), bytes) << name;
  }
}

TEST(StudyLog, OneWindowAtATime) {
  const fs::path p = freshDir("study_log_lock") / "log.jsonl";
  double now = 0;
  StudyLog first(p.string(), fixedClocks(&now));
  try {
    StudyLog second(p.string(), fixedClocks(&now));
    ADD_FAILURE() << "opened twice";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("another Scaffold window"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(first.record("still"));
  EXPECT_EQ(lines(p).size(), 2u);
}

TEST(StudyLog, NamesThatAreNotUtf8AreReplacedNotLost) {
  const fs::path p = freshDir("study_log_utf8") / "log.jsonl";
  double now = 0;
  StudyLog log(p.string(), fixedClocks(&now));
  EXPECT_TRUE(log.record("session_saved", {{"file", std::string("a\xff" "b.json")}}));
  const auto l = lines(p);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[1]["file"], "a\xEF\xBF\xBD" "b.json");  // U+FFFD
  EXPECT_THROW(log.record("x", {{"event", "clash"}}), std::logic_error);
}

// A full disk: a small tmpfs (root only). The failed line is cut back, the log stops, and the
// lines before are all there, whole.
TEST(StudyLog, AFullDiskStopsTheLogAtTheLastWholeLine) {
  const fs::path d = freshDir("study_log_full");
  if (::geteuid() != 0 || ::mount("tmpfs", d.c_str(), "tmpfs", 0, "size=16k") != 0) GTEST_SKIP() << "cannot mount a tmpfs";
  const fs::path p = d / "log.jsonl";
  double now = 0;
  {
    StudyLog log(p.string(), fixedClocks(&now));
    const std::string pad(200, 'x');
    int written = 1;
    while (log.record("key", {{"pad", pad}})) ++written;
    EXPECT_TRUE(log.stopped());
    EXPECT_NE(log.problem().find("No space left on device"), std::string::npos) << log.problem();
    EXPECT_NE(log.problem().find("before its event " + std::to_string(written + 1)), std::string::npos) << log.problem();
    EXPECT_FALSE(log.record("after"));
    const std::string bytes = slurp(p);
    EXPECT_EQ(bytes.back(), '\n');
    const auto l = lines(p);
    EXPECT_EQ(static_cast<int>(l.size()), written);
    for (const auto& j : l) EXPECT_FALSE(j.is_discarded());
  }
  ::umount(d.c_str());
}

// A save of the window (Save As, Save results...) onto the open log, by any name, would have
// replaced every line of it: refused while the log is open, and the log goes on.
TEST(StudyLog, NoSaveReplacesTheOpenLog) {
  const fs::path d = freshDir("study_log_save");
  const fs::path p = d / "log.jsonl";
  fs::create_symlink(p, d / "link.json");
  double now = 0;
  {
    StudyLog log(p.string(), fixedClocks(&now));
    for (const fs::path& to : {p, d / "link.json", d / "." / "log.jsonl"}) {
      try {
        writeFileAtomic(to.string(), "{\"a session\": 1}");
        ADD_FAILURE() << to << " was replaced";
      } catch (const WriteError& e) {
        EXPECT_NE(std::string(e.what()).find("is the study log this window is writing; it is not replaced"),
                  std::string::npos) << e.what();
      }
    }
    EXPECT_TRUE(log.record("after"));
    EXPECT_EQ(lines(p).size(), 2u);
  }
  writeFileAtomic(p.string(), "closed: any save may replace it");
  EXPECT_EQ(slurp(p), "closed: any save may replace it");
}

// Removed while open: the log is written again at its path, whole; replaced by another file:
// that file is kept, and the log goes on beside it.
TEST(StudyLog, ALogRemovedOrReplacedWhileOpenGoesOnInANewFile) {
  const fs::path d = freshDir("study_log_moved");
  const fs::path p = d / "log.jsonl";
  double now = 0;
  StudyLog log(p.string(), fixedClocks(&now));
  log.record("a");
  fs::remove(p);
  EXPECT_TRUE(log.record("b"));
  EXPECT_NE(log.takeNotice().find("what the study log held is in " + p.string()), std::string::npos);
  EXPECT_EQ(log.takeNotice(), "");
  auto names = [](const fs::path& f) {
    std::vector<std::string> out;
    for (const auto& j : lines(f)) out.push_back(j.at("event"));
    return out;
  };
  EXPECT_EQ(names(p), (std::vector<std::string>{"log_opened", "a", "b"}));
  { std::ofstream(d / "other") << "someone's file\n"; }
  fs::rename(d / "other", p);
  EXPECT_TRUE(log.record("c"));
  EXPECT_EQ(log.path(), p.string() + ".1");
  EXPECT_NE(log.takeNotice().find("is in " + p.string() + ".1"), std::string::npos);
  EXPECT_EQ(slurp(p), "someone's file\n");
  EXPECT_EQ(names(p.string() + ".1"), (std::vector<std::string>{"log_opened", "a", "b", "c"}));
}

TEST(StudyLog, RefusesASystemFileThatReadsBeyondItsSize) {
  double now = 0;
  try {
    StudyLog log("/proc/self/comm", fixedClocks(&now));
    ADD_FAILURE() << "opened";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a Scaffold study log"), std::string::npos) << e.what();
  }
}

// A link to a log not made yet, on a full disk: the opening fails, and removes the file it
// made, not the person's link.
TEST(StudyLog, AFailedFirstOpeningKeepsTheLinkToIt) {
  const fs::path d = freshDir("study_log_link_full");
  fs::create_directories(d / "small");
  if (::geteuid() != 0 || ::mount("tmpfs", (d / "small").c_str(), "tmpfs", 0, "size=8k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs";
  { std::ofstream(d / "small" / "fill") << std::string(8192, 'x'); }
  fs::create_symlink(d / "small" / "target.jsonl", d / "link.jsonl");
  double now = 0;
  EXPECT_THROW(StudyLog((d / "link.jsonl").string(), fixedClocks(&now)), WriteError);
  EXPECT_TRUE(fs::is_symlink(d / "link.jsonl"));
  EXPECT_FALSE(fs::exists(d / "small" / "target.jsonl"));
  ::umount((d / "small").c_str());
}

// Another process's save onto a log a window is writing would leave the window appending to a
// removed file: a file another open holds locked (flock) is not replaced.
TEST(StudyLog, ALogLockedElsewhereIsNotReplaced) {
  const fs::path p = freshDir("study_log_locked") / "log.jsonl";
  { std::ofstream(p) << "held\n"; }
  const int fd = ::open(p.c_str(), O_RDONLY);  // another open file description: as another process
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  try {
    writeFileAtomic(p.string(), "replaced");
    ADD_FAILURE() << "replaced";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("locked by another process"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(p), "held\n");
  ::close(fd);
  writeFileAtomic(p.string(), "replaced");
  EXPECT_EQ(slurp(p), "replaced");
}

// Moved away while open: the log goes on at its path, and the notice names the copy left.
TEST(StudyLog, AMovedLogNamesTheCopyLeftBehind) {
  const fs::path d = freshDir("study_log_mv");
  const fs::path p = d / "log.jsonl";
  double now = 0;
  StudyLog log(p.string(), fixedClocks(&now));
  fs::rename(p, d / "moved.jsonl");
  EXPECT_TRUE(log.record("a"));
  EXPECT_NE(log.takeNotice().find((d / "moved.jsonl").string() + " still holds its lines up to now"), std::string::npos);
  EXPECT_EQ(lines(p).size(), 2u);
}
