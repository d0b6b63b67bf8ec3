// The run history: human words, counts in the singular, deleting only demonstrations.
#include "ui/history_dock.h"

#include <QListWidget>
#include <QPushButton>

#include "ui_test.h"

using namespace scaffold;

class HistoryDockTest : public QObject {
  Q_OBJECT
 private slots:
  void linesInWordsNotCodes() {
    core::RunRecord off;
    off.id = 12, off.kind = core::RunKind::Practice, off.course = core::CourseId::full();
    off.outcome = core::Outcome::OffTrack, off.completion = 66.4, off.speed_mean = 1.2;
    off.feedback.push_back({});
    QCOMPARE(ui::HistoryDock::describe(off), QString("#12 practice · full track: left the track at 66% · 1.20 m/s · 1 feedback item"));
    core::RunRecord demo;
    demo.id = 3, demo.kind = core::RunKind::Demo, demo.course = core::CourseId::region("left");
    demo.outcome = core::Outcome::Success, demo.completion = 100, demo.speed_mean = 0.95;
    QCOMPARE(ui::HistoryDock::describe(demo), QString("#3 demo · left turn region: reached the finish · 0.95 m/s"));
    off.feedback.push_back({});
    QVERIFY(ui::HistoryDock::describe(off).endsWith("· 2 feedback items"));
  }

  // A practice run a person took over counts its take-overs and the steps they drove.
  void countsTakeovers() {
    core::RunRecord r;
    r.id = 7, r.kind = core::RunKind::Practice, r.course = core::CourseId::region("straight");
    r.outcome = core::Outcome::Success, r.completion = 100, r.speed_mean = 0.8;
    r.trace.resize(200);
    QCOMPARE(ui::HistoryDock::describe(r), QString("#7 practice · straight region: reached the finish · 0.80 m/s"));
    // Steps 20..49 and 100..114: two take-overs, 30 + 15 steps.
    for (int i = 20; i < 50; ++i) r.trace[static_cast<std::size_t>(i)].mode = core::ActionMode::Intervention;
    for (int i = 100; i < 115; ++i) r.trace[static_cast<std::size_t>(i)].mode = core::ActionMode::Intervention;
    r.feedback.push_back({});
    QCOMPARE(ui::HistoryDock::describe(r),
             QString("#7 practice · straight region: reached the finish · 0.80 m/s · 2 take-overs, 45 steps driven · 1 feedback item"));
    r.trace.resize(40);  // one take-over, 20 steps
    QVERIFY(ui::HistoryDock::describe(r).contains("· 1 take-over, 20 steps driven ·"));
  }

  void onlyADemonstrationCanBeDeleted() {
    ui::HistoryDock dock;
    core::History h;
    core::RunRecord demo, practice;
    demo.id = 1, demo.kind = core::RunKind::Demo;
    practice.id = 2, practice.kind = core::RunKind::Practice;
    h.runs = {demo, practice};
    dock.refresh(h, 2);
    auto* del = dock.findChild<QPushButton*>("DeleteDemo");
    QVERIFY(del);
    QVERIFY(!del->isEnabled());
    dock.select(1);
    QVERIFY(del->isEnabled());
    QVERIFY(dock.findChild<QListWidget*>("HistoryList")->wordWrap());
  }
};

static uitest::Register<HistoryDockTest> reg("history_dock");
#include "history_dock_test.moc"
