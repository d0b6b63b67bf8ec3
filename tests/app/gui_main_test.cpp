// The workstation's command line (app/gui_main.cpp): `scaffold [--study-log LOG] [SESSION]`.
// A study log that cannot be written is refused before any window opens (exit 2, the file and
// the problem, nothing written); one that can is opened with the session it was started on.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/test_files.h"

namespace fs = std::filesystem;

#ifdef SCAFFOLD_HAS_UI
namespace {
const fs::path& guiDir() {
  static const fs::path d = testfiles::freshDir("scaffold_gui_main_test");
  return d;
}
// The workstation on Qt's offscreen platform, ended after `seconds` if it has not ended itself
// (exit 124): a refused command line ends at once.
testfiles::Result workstation(const std::string& args, int seconds = 20) {
  return testfiles::run("env -u XDG_RUNTIME_DIR QT_QPA_PLATFORM=offscreen HOME=" + guiDir().string() + " timeout " +
                            std::to_string(seconds) + " " + SCAFFOLD_BINARY,
                        guiDir(), args);
}
// The example session the build makes beside the binary's folder.
std::string builtExampleSession() {
  return (fs::path(SCAFFOLD_BINARY).parent_path().parent_path() / "resources/sessions/example.json").string();
}
}  // namespace

TEST(GuiMain, AStudyLogThatCannotBeWrittenIsRefusedBeforeAnyWindow) {
  const fs::path fifo = guiDir() / "log.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path session = guiDir() / "session.json";
  const std::string bytes = testfiles::slurp(builtExampleSession());
  ASSERT_GT(bytes.size(), 1000u);
  std::ofstream(session) << bytes;
  struct Case {
    std::string args, said;
  };
  for (const Case& c : std::vector<Case>{
           {"--study-log " + fifo.string(), fifo.string() + ": is a FIFO (named pipe), not a regular file"},
           {"--study-log " + session.string(), session.string() + ": is not a Scaffold study log"},
           {"--study-log " + guiDir().string(), guiDir().string() + ": is a folder, not a regular file"},
           {"--study-log", "--study-log needs a file"},
           {"--study-log=a.jsonl --study-log b.jsonl", "--study-log is given twice"},
           {"--study-log a.jsonl --log b", "unknown option \"--log\""},
           {"--study-log --help", "--study-log needs a file (LOG.jsonl), not the option \"--help\""},
           {"--study-log a.jsonl one.json two.json", "give one session file"}}) {
    const testfiles::Result r = workstation(c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find("scaffold: " + c.said), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_EQ(testfiles::slurp(session), bytes);
  EXPECT_FALSE(fs::exists(guiDir() / "a.jsonl"));
}

TEST(GuiMain, AStudyLogIsOpenedWithTheSessionItWasStartedOn) {
  const fs::path log = guiDir() / "study.jsonl";
  const std::string session = builtExampleSession();
  const testfiles::Result r = workstation("--study-log=" + log.string() + " " + session, 6);
  EXPECT_EQ(r.code, 124) << r.err;  // ran until ended from outside
  // Qt's warning about XDG_RUNTIME_DIR (unset here), noise in the person's terminal, is not passed on.
  EXPECT_EQ(r.err.find("XDG_RUNTIME_DIR"), std::string::npos) << r.err;
  std::ifstream in(log);
  std::string first;
  ASSERT_TRUE(std::getline(in, first));
  const nlohmann::json j = nlohmann::json::parse(first);
  EXPECT_EQ(j.at("event"), "log_opened");
  EXPECT_EQ(j.at("format"), "scaffold-study-log");
  EXPECT_EQ(j.at("session"), session);
  EXPECT_EQ(j.at("scaffold").get<std::string>().empty(), false);
}
// Ended from outside (SIGTERM: a logout, a shutdown, `kill`), the workstation closes its study
// log with a line that says so, once (`timeout` sends the signal twice), and ends as a shell
// reports a signal's end, 128 + 15. It had died without a closing line.
TEST(GuiMain, ATerminationSignalClosesTheStudyLogAndEnds143) {
  const fs::path log = guiDir() / "ended.jsonl";
  const testfiles::Result r = testfiles::run("env QT_QPA_PLATFORM=offscreen HOME=" + guiDir().string() +
                                                 " timeout --preserve-status -s TERM 6 " + SCAFFOLD_BINARY,
                                             guiDir(), "--study-log " + log.string() + " " + builtExampleSession());
  EXPECT_EQ(r.code, 143) << r.err;
  std::ifstream in(log);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_GE(lines.size(), 3u);
  const nlohmann::json& ended = lines[lines.size() - 2];
  EXPECT_EQ(ended.at("event"), "window_ended");
  EXPECT_EQ(ended.at("signal"), "SIGTERM");
  EXPECT_EQ(ended.at("unsaved_kept_for_recovery"), false);  // the example, as opened
  EXPECT_EQ(lines.back().at("event"), "log_closed");
  EXPECT_EQ(std::count_if(lines.begin(), lines.end(), [](const nlohmann::json& j) { return j.at("event") == "window_ended"; }), 1);
}

// Its work kept and its log closed, the workstation ends by the signal itself: a caller that
// asks how it ended (a shell loop that stops on Ctrl+C only when its child died of SIGINT) sees
// the signal, not an exit status of 130. Perl gives the wait status as it is; a shell or
// `timeout` would report 128 + N either way.
TEST(GuiMain, ASignalThatEndedTheWorkstationIsHowItEnds) {
  for (const char* sig : {"INT", "TERM"}) {
    const testfiles::Result r = testfiles::run(
        std::string("perl -e 'my $p = fork(); if (!$p) { exec @ARGV; exit 99 } sleep 4; kill \"") + sig +
            "\", $p; waitpid($p, 0); print(($? & 127) . \" \" . ($? >> 8))' env QT_QPA_PLATFORM=offscreen HOME=" +
            guiDir().string() + " " + SCAFFOLD_BINARY,
        guiDir(), builtExampleSession());
    EXPECT_EQ(r.out, std::string(sig) == "INT" ? "2 0" : "15 0") << sig << ": " << r.err;
  }
}

// A signal the workstation was started ignoring stays ignored: under `nohup` a SIGHUP (the
// terminal closed) had ended it. It survives the HUP and is killed 2 s later (128 + 9).
TEST(GuiMain, AnIgnoredSignalStaysIgnored) {
  const testfiles::Result r = testfiles::run("timeout -k 2 -s HUP 4 nohup env QT_QPA_PLATFORM=offscreen HOME=" +
                                                 guiDir().string() + " " + SCAFFOLD_BINARY,
                                             guiDir(), "");
  EXPECT_EQ(r.code, 137) << r.err;
}

// Ended while the recovery question is up: nothing is decided (the file is not set aside as
// declined, it is offered again), and the study log gets its closing lines. It had been killed
// there, its log left without them.
TEST(GuiMain, ATerminationSignalDuringTheRecoveryQuestionDecidesNothing) {
  const fs::path home = guiDir() / "asked";
  const fs::path data = home / ".local/share/Scaffold/scaffold";
  fs::create_directories(data);
  const fs::path rec = data / "recovery.json";
  fs::copy_file(builtExampleSession(), rec, fs::copy_options::overwrite_existing);
  const std::string bytes = testfiles::slurp(rec);
  const fs::path log = guiDir() / "asked.jsonl";
  const testfiles::Result r = testfiles::run("env QT_QPA_PLATFORM=offscreen HOME=" + home.string() +
                                                 " timeout --preserve-status -s TERM 5 " + SCAFFOLD_BINARY,
                                             guiDir(), "--study-log " + log.string());
  EXPECT_EQ(r.code, 143) << r.err;
  EXPECT_EQ(testfiles::slurp(rec), bytes);
  EXPECT_FALSE(fs::exists(data / "recovery.declined.json"));
  std::ifstream in(log);
  std::vector<std::string> events;
  for (std::string line; std::getline(in, line);) events.push_back(nlohmann::json::parse(line).at("event"));
  EXPECT_EQ(events, (std::vector<std::string>{"log_opened", "window_ended", "log_closed"}));
}

// A log that cannot be written stops the start before the question about a recovery file: the
// question came first, and its answer (No set the file aside) was lost with the refusal.
TEST(GuiMain, ARefusedStudyLogAsksNothingAndLeavesTheRecoveryFile) {
  const fs::path data = guiDir() / ".local/share/Scaffold/scaffold";
  fs::create_directories(data);
  const fs::path rec = data / "recovery.json";
  fs::copy_file(builtExampleSession(), rec, fs::copy_options::overwrite_existing);
  const fs::path fifo = guiDir() / "log2.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const testfiles::Result r = workstation("--study-log " + fifo.string(), 10);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(fs::exists(rec));
  EXPECT_FALSE(fs::exists(data / "recovery.declined.json"));
  fs::remove(rec);
}

// Names that are not UTF-8 are the files they name: two participants' logs were one file.
TEST(GuiMain, StudyLogNamesThatAreNotUtf8AreTheirOwnFiles) {
  const fs::path d = guiDir() / "bytes";
  fs::create_directories(d);
  for (const char* name : {"P\xe9.jsonl", "P\xe8.jsonl"}) {
    const testfiles::Result r = workstation("--study-log " + (d / name).string(), 4);
    EXPECT_EQ(r.code, 124) << r.err;
  }
  std::vector<std::string> made;
  for (const auto& e : fs::directory_iterator(d)) made.push_back(e.path().filename().string());
  std::sort(made.begin(), made.end());
  EXPECT_EQ(made, (std::vector<std::string>{"P\xe8.jsonl", "P\xe9.jsonl"}));
}

// A file-size limit made the first write kill the workstation (SIGXFSZ, exit 153) and cut a
// line: now the write fails as on a full disk, said, and the log keeps its whole lines.
TEST(GuiMain, AFileSizeLimitIsAnErrorNotAKill) {
  const fs::path log = guiDir() / "limited.jsonl";
  const std::string line = "{\"event\":\"log_opened\",\"format\":\"scaffold-study-log\",\"version\":1,\"pad\":\"" +
                           std::string(990, 'x') + "\"}\n";
  std::ofstream(log) << line;
  const testfiles::Result r = testfiles::run("bash -c 'ulimit -f 1; exec env QT_QPA_PLATFORM=offscreen HOME=" +
                                                 guiDir().string() + " timeout 20 " + SCAFFOLD_BINARY + " \"$@\"' _",
                                             guiDir(), "--study-log " + log.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(log.string() + ": the study log stopped before its event 1: cannot write: File too large"),
            std::string::npos) << r.err;
  EXPECT_EQ(testfiles::slurp(log), line);
}
#endif
