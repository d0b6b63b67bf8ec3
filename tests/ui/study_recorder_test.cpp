// The window's study log (ui/study_recorder.cpp): what a person does, in order, with the
// driving keys, undo and redo; a drag's segment noted once; a log that stops is said and
// teaching goes on.
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/mount.h>
#include <unistd.h>

#include "core/history.h"
#include "core/session.h"
#include "ui/feedback_dock.h"
#include "ui/run_presenter.h"
#include "ui/study_recorder.h"
#include "ui/teaching_commands.h"
#include "ui/teaching_toolbar.h"
#include "ui/teleop_loop.h"
#include "ui/world_view.h"
#include "ui_test.h"

using namespace scaffold;

namespace {
std::vector<nlohmann::json> logLines(const QString& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path.toStdString());
  for (std::string l; std::getline(in, l);) out.push_back(nlohmann::json::parse(l));
  return out;
}

// The line has member `k` equal to `v` (nlohmann's == ; QCOMPARE cannot print a json).
#define EXPECT_MEMBER(line, k, v) QVERIFY2((line).at(k) == (v), qPrintable(QString::fromStdString((line).dump())))

// Accepts the next message box within `ms`, keeping its text in `said` (and counting it).
void acceptNextBox(QString* said, int* count = nullptr, int ms = 200) {
  uitest::answerDialog(
      [said, count](QWidget* top) {
        auto* box = qobject_cast<QMessageBox*>(top);
        if (!box) return false;
        *said = box->text();
        if (count) ++*count;
        box->accept();
        return true;
      },
      ms);
}

// The person picks course `name` in the toolbar's box (as a click on an entry does).
void pickCourse(ui::MainWindow& w, const char* name) {
  auto* box = w.toolbar()->findChild<QComboBox*>();
  const int i = box->findData(QString(name));
  box->setCurrentIndex(i);
  emit box->activated(i);
}

QStringList eventNames(const std::vector<nlohmann::json>& lines) {
  QStringList out;
  for (const auto& l : lines) out << QString::fromStdString(l.at("event").get<std::string>());
  return out;
}
}  // namespace

class StudyRecorderTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  void whatIsDoneIsNotedInOrder() {
    QTemporaryDir dir;
    const QString log = dir.filePath("study.jsonl");
    {
      ui::MainWindow w(uitest::taught(), {});
      w.setStudyLog(ui::StudyRecorder::open(log.toStdString(), {{"participant", "P1"}}));
      uitest::activate(w);
      auto* line = w.findChild<QLabel*>("StudyLogLine");
      QVERIFY(line);
      QCOMPARE(line->text(), QString("● Study log: study.jsonl"));
      w.setCourse(core::CourseId::region("right"));  // the window's own choice: not the person's
      pickCourse(w, "straight");
      w.action(ui::Command::Demonstrate)->trigger();
      uitest::key(w.worldView(), Qt::Key_Up);
      QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 10);
      uitest::key(w.worldView(), Qt::Key_Escape);
      QTRY_VERIFY(w.commands()->demoPending());
      w.action(ui::Command::KeepDemo)->trigger();
      w.waitIdle();
      QTRY_VERIFY(!w.busy());
      QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
      w.applyFeedback(core::FeedbackItem{0, 9, true, -1, -1});
      w.waitIdle();
      QTRY_VERIFY(!w.busy());
      w.action(ui::Command::Undo)->trigger();
      w.action(ui::Command::Redo)->trigger();
      w.action(ui::Command::Undo)->trigger();  // the feedback
      w.action(ui::Command::Undo)->trigger();  // the practice run
      QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
      QVERIFY(w.saveSessionTo(dir.filePath("s.json")));
    }
    const auto lines = logLines(log);
    QCOMPARE(eventNames(lines),
             QStringList({"log_opened", "session_shown", "course_chosen", "demonstration_started", "key", "key",
                          "demonstration_ended", "demonstration_kept", "step_done", "practice_run", "step_done", "feedback",
                          "step_done", "undo", "redo", "undo", "undo", "practice_run", "step_done", "session_saved",
                          "log_closed"}));
    EXPECT_MEMBER(lines[0], "participant", "P1");
    EXPECT_MEMBER(lines[0], "format", "scaffold-study-log");
    EXPECT_MEMBER(lines[1], "file", "");
    EXPECT_MEMBER(lines[1], "course", "left");  // where a new session starts
    EXPECT_MEMBER(lines[2], "course", "straight");
    // The first key starts the demonstration; Esc comes before the end it makes.
    EXPECT_MEMBER(lines[4], "key", "Up");
    EXPECT_MEMBER(lines[4], "state", "waiting");
    EXPECT_MEMBER(lines[4], "step", 0);
    EXPECT_MEMBER(lines[5], "key", "Escape");
    QVERIFY(lines[5].at("step").get<int>() >= 10);
    EXPECT_MEMBER(lines[6], "steps", lines[5].at("step"));
    EXPECT_MEMBER(lines[6], "take_over", false);
    EXPECT_MEMBER(lines[7], "points", lines[6].at("steps"));
    EXPECT_MEMBER(lines[7], "course", "straight");
    EXPECT_MEMBER(lines[8], "step", "Demonstration");
    EXPECT_MEMBER(lines[8], "step_no", 1);
    const nlohmann::json run = lines[9].at("run");
    EXPECT_MEMBER(lines[9], "course", "straight");
    EXPECT_MEMBER(lines[10], "step_no", 2);
    EXPECT_MEMBER(lines[11], "run", run);
    EXPECT_MEMBER(lines[11], "credit", true);
    EXPECT_MEMBER(lines[11], "first", 0);
    EXPECT_MEMBER(lines[11], "last", 9);
    EXPECT_MEMBER(lines[11], "suggested", false);
    EXPECT_MEMBER(lines[12], "step_no", 3);
    // Undo and redo name the step by its number: the feedback, again, then the practice run.
    for (int i : {13, 14, 15}) EXPECT_MEMBER(lines[i], "step_no", 3);
    EXPECT_MEMBER(lines[13], "step", lines[12].at("step"));
    EXPECT_MEMBER(lines[16], "step_no", 2);
    EXPECT_MEMBER(lines[16], "step", "Practice run");
    // The run undone keeps its id: the next run has another, so the log's ids name one run each.
    QVERIFY2(lines[17].at("run") != run, qPrintable(QString::fromStdString(lines[17].dump())));
    EXPECT_MEMBER(lines[18], "step_no", 4);
    EXPECT_MEMBER(lines[19], "file", dir.filePath("s.json").toStdString());
    EXPECT_MEMBER(lines[20], "events", 21);
    double t = 0;
    for (const auto& l : lines) {
      QCOMPARE(QString::fromStdString(core::utcTimeProblem(l.at("at").get<std::string>())), QString());
      QVERIFY(l.at("t").get<double>() >= t);
      t = l.at("t").get<double>();
    }
  }

  // A drag selects a segment at every mouse move: it is noted once it holds still, and a
  // pending one is noted before anything else; letting go of one is noted, a segment gone
  // because another run is shown (here by Undo) is not.
  void aDraggedSegmentIsNotedOnce() {
    QTemporaryDir dir;
    const QString log = dir.filePath("study.jsonl");
    {
      ui::MainWindow w(uitest::taught(), {});
      w.setStudyLog(ui::StudyRecorder::open(log.toStdString(), {}));
      uitest::activate(w);
      QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
      for (int last = 5; last <= 40; last += 5) w.presenter()->select(2, last);
      QTest::qWait(600);
      w.presenter()->deselect();  // Esc in the world view
      w.presenter()->select(3, 12);
      w.presenter()->select(3, 14);
      w.action(ui::Command::Undo)->trigger();  // before the timer: the segment comes first
    }
    const auto lines = logLines(log);
    QStringList names = eventNames(lines);
    QCOMPARE(names.mid(names.indexOf("practice_run")),
             QStringList({"practice_run", "step_done", "segment_selected", "segment_cleared", "segment_selected", "undo",
                          "log_closed"}));
    const int i = static_cast<int>(names.indexOf("segment_selected"));
    EXPECT_MEMBER(lines[i], "first", 2);
    EXPECT_MEMBER(lines[i], "last", 40);
    EXPECT_MEMBER(lines[i + 2], "first", 3);
    EXPECT_MEMBER(lines[i + 2], "last", 14);  // the undo that let go of it came after
  }

  // The suggestions as shown, which one was loaded, and the item applied from it; then listed
  // again by the window (not asked), and Half-speed driving turned on.
  void suggestionsAreNotedAsShownAndChosen() {
    QTemporaryDir dir;
    const QString log = dir.filePath("study.jsonl");
    std::size_t shown = 0;
    {
      ui::MainWindow w(uitest::taught(), {});
      w.setStudyLog(ui::StudyRecorder::open(log.toStdString(), {}));
      uitest::activate(w);
      QVERIFY(uitest::practiseOn(w, core::CourseId::region("left")));
      w.action(ui::Command::SuggestFeedback)->trigger();
      shown = w.presenter()->suggestions().size();
      QVERIFY(shown > 0);
      emit w.feedbackDock()->suggestionChosen(0);
      emit w.feedbackDock()->applyRequested();
      w.waitIdle();
      QTRY_VERIFY(!w.busy());
      w.presenter()->suggest();
      w.action(ui::Command::HalfSpeed)->toggle();
    }
    const auto lines = logLines(log);
    QStringList names = eventNames(lines);
    names = names.mid(names.indexOf("practice_run"));
    QCOMPARE(names, QStringList({"practice_run", "step_done", "suggestions_shown", "suggestion_chosen", "feedback",
                                 "step_done", "suggestions_shown", "half_speed", "log_closed"}));
    const int i = static_cast<int>(eventNames(lines).indexOf("suggestions_shown"));
    const nlohmann::json& listed = lines[i];
    EXPECT_MEMBER(listed, "asked", true);
    QCOMPARE(listed.at("suggestions").size(), shown);
    const nlohmann::json& first = listed.at("suggestions")[0];
    EXPECT_MEMBER(lines[i + 1], "index", 0);
    EXPECT_MEMBER(lines[i + 1], "first", first.at("first"));
    EXPECT_MEMBER(lines[i + 1], "run", listed.at("run"));
    EXPECT_MEMBER(lines[i + 2], "suggested", true);
    EXPECT_MEMBER(lines[i + 2], "suggestion", 0);
    EXPECT_MEMBER(lines[i + 2], "first", first.at("first"));
    EXPECT_MEMBER(lines[i + 2], "op", first.at("op"));
    EXPECT_MEMBER(lines[i + 4], "asked", false);
    EXPECT_MEMBER(lines[i + 5], "on", true);  // fresh settings: it was off
  }

  // A live run's keys: Space pauses it (not ignored), an arrow while the policy drives is.
  void aLiveRunsKeysSayWhetherTheyActed() {
    QTemporaryDir dir;
    const QString log = dir.filePath("study.jsonl");
    {
      ui::MainWindow w(uitest::taught(), {});
      w.setStudyLog(ui::StudyRecorder::open(log.toStdString(), {}));
      uitest::activate(w);
      w.setCourse(core::CourseId::region("straight"));
      w.action(ui::Command::PractiseLive)->trigger();
      QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= 3);
      for (const int k : {Qt::Key_Left, Qt::Key_Space, Qt::Key_Space, Qt::Key_Escape}) uitest::key(w.worldView(), k);
      QTRY_VERIFY(!w.commands()->demonstrating());
    }
    std::vector<nlohmann::json> keys;
    for (const auto& l : logLines(log))
      if (l.at("event") == "key") keys.push_back(l);
    QCOMPARE(keys.size(), std::size_t(4));
    EXPECT_MEMBER(keys[0], "ignored", true);  // an arrow while the policy drives
    for (std::size_t i = 1; i < 4; ++i) QVERIFY2(!keys[i].contains("ignored"), qPrintable(QString::fromStdString(keys[i].dump())));
    EXPECT_MEMBER(keys[1], "state", "driving");  // as it was when pressed
    EXPECT_MEMBER(keys[2], "state", "paused");
    EXPECT_MEMBER(keys[1], "control", "policy");
  }

  // With correcting keys on, the same arrow acts: the key line says so and a correction_key
  // line follows with the step and the operator; the recorded run counts its corrections.
  void aCorrectingKeyIsNotedWithItsOperator() {
    QTemporaryDir dir;
    const QString log = dir.filePath("study.jsonl");
    int step = -1;
    {
      ui::MainWindow w(uitest::taught(), {});
      w.setStudyLog(ui::StudyRecorder::open(log.toStdString(), {}));
      uitest::activate(w);
      w.setCourse(core::CourseId::region("straight"));
      w.action(ui::Command::CoachKeys)->setChecked(true);
      w.action(ui::Command::PractiseLive)->trigger();
      QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= 10);
      step = static_cast<int>(w.teleop()->episode()->trace().size()) - 1 - 6;
      uitest::key(w.worldView(), Qt::Key_Down);
      uitest::key(w.worldView(), Qt::Key_Escape);
      QTRY_VERIFY(!w.commands()->demonstrating());
      w.waitIdle();
    }
    const std::vector<nlohmann::json> lines = logLines(log);
    std::size_t k = 0;
    while (k < lines.size() && lines[k].at("event") != "key") ++k;
    QVERIFY(k + 1 < lines.size());
    QVERIFY2(!lines[k].contains("ignored"), qPrintable(QString::fromStdString(lines[k].dump())));
    EXPECT_MEMBER(lines[k + 1], "event", "correction_key");
    EXPECT_MEMBER(lines[k + 1], "step", step);
    EXPECT_MEMBER(lines[k + 1], "op", 1);
    EXPECT_MEMBER(lines[k + 1], "param", "dec");
    bool recorded = false;
    for (const auto& l : lines) {
      if (l.at("event") != "live_practice_recorded") continue;
      recorded = true;
      EXPECT_MEMBER(l, "corrections", 1);
    }
    QVERIFY(recorded);
  }

  // Ended from outside: the closing line says whether the recovery file holds the unsaved work.
  // Where it cannot be written (a folder in its place) it says no: it had said yes after an
  // earlier autosave, of older work.
  void anEndFromOutsideSaysWhetherTheWorkWasKept() {
    for (const bool writable : {true, false}) {
      QTemporaryDir dir;
      const QString log = dir.filePath("study.jsonl"), rec = ui::MainWindow::recoveryPath();
      QFile::remove(rec);
      ui::MainWindow w(uitest::taught(), {});
      w.setStudyLog(ui::StudyRecorder::open(log.toStdString(), {}));
      QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
      QVERIFY(w.autosave());  // an earlier autosave, then more work
      QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
      if (!writable) QVERIFY(QFile::remove(rec) && QDir().mkpath(rec));
      w.endFromOutside("SIGHUP");
      const auto lines = logLines(log);
      QVERIFY(lines.size() >= 2);
      const nlohmann::json& ended = lines.back();
      EXPECT_MEMBER(ended, "event", "window_ended");
      EXPECT_MEMBER(ended, "signal", "SIGHUP");
      EXPECT_MEMBER(ended, "unsaved_kept_for_recovery", writable);
      if (writable) QCOMPARE(core::loadSession(rec.toStdString()).history, w.teaching().history().runs);
      else QVERIFY(QDir(rec).removeRecursively());
      QFile::remove(rec);
    }
  }

  // The log removed while a demonstration is driven: it goes on at its path, and the warning
  // waits until the demonstration is discarded (a dialog had taken the driving keys).
  void aWarningWaitsUntilNoRunIsDriven() {
    QTemporaryDir dir;
    const QString log = dir.filePath("study.jsonl");
    ui::MainWindow w(uitest::taught(), {});
    w.setStudyLog(ui::StudyRecorder::open(log.toStdString(), {}));
    uitest::activate(w);
    w.action(ui::Command::Demonstrate)->trigger();
    QVERIFY(QFile::remove(log));
    uitest::key(w.worldView(), Qt::Key_Up);
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 5);
    QTest::qWait(100);
    QVERIFY(!QApplication::activeModalWidget());  // nothing over the track while it is driven
    QVERIFY(QFile::exists(log));                  // written again at its path
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(w.commands()->demoPending());
    QTest::qWait(100);
    QVERIFY(!QApplication::activeModalWidget());  // Keep or Discard first
    QString said;
    acceptNextBox(&said, nullptr, 3000);
    w.action(ui::Command::DiscardDemo)->trigger();
    QTRY_VERIFY(!said.isEmpty());
    QVERIFY2(said.contains("what the study log held is in " + log), qPrintable(said));
    QCOMPARE(eventNames(logLines(log)).mid(0, 4), QStringList({"log_opened", "session_shown", "demonstration_started", "key"}));
  }

  // Save As onto the open log would have replaced every line of it: refused, and it goes on.
  void noSaveReplacesTheOpenLog() {
    QTemporaryDir dir;
    const QString log = dir.filePath("study.jsonl");
    {
      ui::MainWindow w(uitest::taught(), {});
      w.setStudyLog(ui::StudyRecorder::open(log.toStdString(), {}));
      uitest::activate(w);
      QString said;
      acceptNextBox(&said);
      QVERIFY(!w.saveSessionTo(log));
      QVERIFY2(said.contains("is the study log this window is writing; it is not replaced"), qPrintable(said));
      pickCourse(w, "right");
    }
    QCOMPARE(eventNames(logLines(log)), QStringList({"log_opened", "session_shown", "course_chosen", "log_closed"}));
  }

  // A full disk (a tmpfs; root only): the line says so, a warning once, teaching goes on.
  void aLogThatStopsIsSaidOnce() {
    QTemporaryDir dir;
    const QByteArray mount = dir.filePath("small").toLocal8Bit();
    QVERIFY(QDir().mkpath(dir.filePath("small")));
    if (::geteuid() != 0 || ::mount("tmpfs", mount.constData(), "tmpfs", 0, "size=4k") != 0)
      QSKIP("cannot mount a tmpfs");
    {
      ui::MainWindow w(uitest::taught(), {});
      w.setStudyLog(ui::StudyRecorder::open(dir.filePath("small/study.jsonl").toStdString(), {}));
      uitest::activate(w);
      int warnings = 0;
      QString said;
      acceptNextBox(&said, &warnings, 5000);
      // Each course chosen is a line; a 4 KiB disk is full after some tens of them.
      for (int i = 0; i < 200; ++i) pickCourse(w, i % 2 ? "straight" : "left");
      QTRY_COMPARE(warnings, 1);
      QVERIFY2(said.contains("No space left on device") && said.contains("Teaching goes on"), qPrintable(said));
      QCOMPARE(w.findChild<QLabel*>("StudyLogLine")->text(), QString("⚠ Study log stopped"));
      QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));  // teaching goes on
      QTest::qWait(100);
      QCOMPARE(warnings, 1);
    }
    ::umount(mount.constData());
  }
};

static uitest::Register<StudyRecorderTest> reg("study_recorder");
#include "study_recorder_test.moc"
