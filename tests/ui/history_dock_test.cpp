// The run history: human words, counts in the singular, deleting only demonstrations.
#include "ui/history_dock.h"

#include <QListWidget>
#include <QPushButton>
#include <QScrollBar>
#include <QTextLayout>

#include <QStatusBar>
#include <QUndoStack>

#include "sim/teaching.h"
#include "ui/playback_dock.h"
#include "ui/run_presenter.h"
#include "ui/teaching_commands.h"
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
    // A take-over drove a stretch of another run: its line says which, and the stretch's end.
    core::RunRecord took = demo;
    took.id = 29, took.course = core::CourseId::full(), took.stretch_run = 28, took.stretch_step = 140;
    QCOMPARE(ui::HistoryDock::describe(took),
             QString("#29 take-over of #28 at step 140 · full track: reached the stretch's end · 0.95 m/s"));
    took.outcome = core::Outcome::OffTrack, took.completion = 36.2;
    QCOMPARE(ui::HistoryDock::describe(took),
             QString("#29 take-over of #28 at step 140 · full track: left the track at 36% of the stretch · 0.95 m/s"));
    off.feedback.push_back({});
    QVERIFY(ui::HistoryDock::describe(off).endsWith("· 2 feedback items"));
    // A live run taken over before it moved: the steps that stood are driven, not data.
    core::RunRecord live = off;
    live.feedback.clear();
    live.trace.resize(10);
    for (int i = 2; i < 10; ++i) live.trace[static_cast<std::size_t>(i)].mode = core::ActionMode::Intervention;
    for (int i = 6; i < 10; ++i) live.trace[static_cast<std::size_t>(i)].a = core::Act(0.1, 0.0);
    QVERIFY2(ui::HistoryDock::describe(live).endsWith("· 1 take-over, 8 steps driven (4 as data: the others stood)"),
             qPrintable(ui::HistoryDock::describe(live)));
    for (int i = 2; i < 6; ++i) live.trace[static_cast<std::size_t>(i)].a = core::Act(0.0, 0.25);
    QVERIFY(ui::HistoryDock::describe(live).endsWith("· 1 take-over, 8 steps driven"));
  }

  // However narrow the dock, a line never breaks a number from the word after it ("1 feedback
  // item", "0.80 m/s") or inside "m/s".
  void aSpeedAndItsUnitStayOnOneLine() {
    core::History h;
    core::RunRecord r;
    r.id = 27, r.kind = core::RunKind::Practice, r.course = core::CourseId::region("left");
    r.outcome = core::Outcome::OffTrack, r.completion = 85, r.speed_mean = 0.8;
    r.feedback.push_back({});
    h.runs.push_back(r);
    ui::HistoryDock dock;
    dock.refresh(h, 27);
    auto* list = dock.findChild<QListWidget*>();
    QVERIFY(list && list->count() == 1);
    const QString text = list->item(0)->text();
    for (int width = 60; width <= 320; width += 2) {
      QTextLayout layout(text, list->font());
      QTextOption wrap;
      wrap.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
      layout.setTextOption(wrap);
      layout.beginLayout();
      for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) line.setLineWidth(width);
      layout.endLayout();
      for (int i = 0; i + 1 < layout.lineCount(); ++i) {
        const QTextLine line = layout.lineAt(i);
        const QString head = text.left(line.textStart() + line.textLength()).trimmed(), tail = text.mid(line.textStart() + line.textLength());
        QVERIFY2(!head.endsWith("m/") && !head.back().isDigit(),
                 qPrintable(QString("at %1 px: \"%2\" | \"%3\"").arg(width).arg(head, tail)));
      }
    }
  }

  // After feedback or an undo (the same runs) the list stays where the person scrolled it,
  // even away from the shown run (it jumped to the bottom); a new run is brought into sight.
  void refreshKeepsTheScrollPosition() {
    core::History h;
    for (int i = 1; i <= 40; ++i) {
      core::RunRecord r;
      r.id = i, r.kind = core::RunKind::Practice, r.course = core::CourseId::full();
      h.runs.push_back(r);
    }
    ui::HistoryDock dock;
    dock.resize(260, 200);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    dock.refresh(h, 40);  // the latest run shown, at the bottom
    auto* list = dock.findChild<QListWidget*>();
    QVERIFY(list);
    QApplication::processEvents();
    list->scrollToItem(list->item(9), QAbstractItemView::PositionAtTop);  // scrolled up to #10
    QApplication::processEvents();
    const int before = list->verticalScrollBar()->value();
    QVERIFY(before > 0 && before < list->verticalScrollBar()->maximum());
    h.runs[39].feedback.push_back({});  // feedback on the shown run
    dock.refresh(h, 40);
    QApplication::processEvents();
    QCOMPARE(list->verticalScrollBar()->value(), before);
    QVERIFY(list->item(39)->text().replace(QChar(0x00A0), QChar(0x20)).endsWith("1 feedback item"));
    QCOMPARE(list->currentItem()->data(Qt::UserRole).toInt(), 40);
    core::RunRecord next;
    next.id = 41, next.kind = core::RunKind::Practice, next.course = core::CourseId::full();
    h.runs.push_back(next);
    dock.refresh(h, 41);  // a new run: shown, and in sight
    QApplication::processEvents();
    QCOMPARE(list->currentItem()->data(Qt::UserRole).toInt(), 41);
    QVERIFY(list->visualItemRect(list->item(40)).bottom() <= list->viewport()->height());
  }

  // A session opened in a large window and the window made small (900×600): the shown run,
  // the last, stays in sight (the list had stayed at its earlier rows); one the person had
  // scrolled away from stays out of sight. Nothing is deleted while a demonstration is driven.
  void theShownRunStaysInSightWhenTheDockShrinks() {
    core::History h;
    for (int i = 1; i <= 40; ++i) {
      core::RunRecord r;
      r.id = i, r.kind = i <= 3 ? core::RunKind::Demo : core::RunKind::Practice, r.course = core::CourseId::full();
      r.outcome = core::Outcome::OffTrack, r.completion = 36, r.speed_mean = 0.93;  // lines that wrap when narrow
      r.feedback.resize(2);
      h.runs.push_back(r);
    }
    ui::HistoryDock dock;
    dock.resize(260, 700);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    dock.refresh(h, 40);
    auto* list = dock.findChild<QListWidget*>();
    const auto inSight = [&](int row) { return list->viewport()->rect().intersects(list->visualItemRect(list->item(row))); };
    QTRY_VERIFY(inSight(39));
    QTest::qWait(50);  // whatever the refresh scheduled has run
    dock.resize(150, 300);  // narrower and shorter: every line wraps to more rows
    QTest::qWait(50);
    QVERIFY(inSight(39));
    list->scrollToItem(list->item(0), QAbstractItemView::PositionAtTop);  // the person looks at the first runs
    QApplication::processEvents();
    QVERIFY(!inSight(39));
    dock.resize(140, 280);
    QTest::qWait(50);
    QVERIFY(inSight(0));
    QVERIFY(!inSight(39));

    auto* del = dock.findChild<QPushButton*>("DeleteDemo");
    dock.select(2);
    QVERIFY(del->isEnabled());  // a demonstration chosen
    dock.setDeleteAllowed(false);
    QVERIFY(!del->isEnabled());
    dock.select(1);
    QVERIFY(!del->isEnabled());
    dock.setDeleteAllowed(true);
    QVERIFY(del->isEnabled());
  }

  // The shown run at the list's bottom, in sight, grows by a line when it gets feedback: the
  // list scrolls so that its new last line is in sight (it was left below the edge).
  void theShownRunStaysWholeInSightWhenItsLineGrows() {
    core::History h;
    for (int i = 1; i <= 40; ++i) {
      core::RunRecord r;
      r.id = i, r.kind = i == 40 ? core::RunKind::Demo : core::RunKind::Practice, r.course = core::CourseId::full();
      h.runs.push_back(r);
    }
    ui::HistoryDock dock;
    dock.resize(160, 200);  // narrow: the feedback count goes on a line of its own
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    auto* list = dock.findChild<QListWidget*>();
    dock.refresh(h, 39);  // the latest practice run shown, a demonstration after it
    QApplication::processEvents();
    // A viewport of two items and less than a line more: once scrolled to, the item ends there.
    const int item = list->visualItemRect(list->item(38)).height();
    list->setFixedHeight(list->height() - (list->viewport()->height() - 2 * item - 6));
    QApplication::processEvents();
    list->scrollToItem(list->item(38), QAbstractItemView::PositionAtBottom);
    QApplication::processEvents();
    const QRect before = list->visualItemRect(list->item(38));
    QVERIFY(before.bottom() <= list->viewport()->height() && before.top() >= 0);
    h.runs[38].feedback.push_back({});
    h.runs[38].feedback.push_back({});
    dock.refresh(h, 39);
    QTRY_VERIFY(list->visualItemRect(list->item(38)).height() > before.height());
    QTRY_VERIFY2(list->visualItemRect(list->item(38)).bottom() <= list->viewport()->height(),
                 qPrintable(QString("%1 > %2").arg(list->visualItemRect(list->item(38)).bottom()).arg(list->viewport()->height())));
  }

  // A practice run a person took over counts its take-overs and the steps they drove.
  void countsTakeovers() {
    core::RunRecord r;
    r.id = 7, r.kind = core::RunKind::Practice, r.course = core::CourseId::region("straight");
    r.outcome = core::Outcome::Success, r.completion = 100, r.speed_mean = 0.8;
    r.trace.resize(200);
    for (auto& s : r.trace) s.a = core::Act(0.5, 0.0);  // driving: every step commands a speed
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

  // Delete demonstration through the window: its points and its line go, in one step Undo
  // takes back; a practice run is refused with what to select.
  void aDemonstrationIsDeletedAsOneUndoableStep() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::activate(w);
    const sim::TeachingState before = w.teaching().state();
    const core::RunRecord& demo = w.teaching().history().runs.front();
    const int id = demo.id;
    const std::size_t points = demo.trace.size();
    w.commands()->deleteDemonstration(id);
    w.waitIdle();
    QCOMPARE(w.teaching().history().find(id), nullptr);
    QCOMPARE(w.teaching().learner().totalPoints(), before.learner.totalPoints() - points);
    QCOMPARE(w.statusBar()->currentMessage(), QString("Deleted demonstration #%1 (%2 points)").arg(id).arg(points));
    w.undoStack().undo();
    QVERIFY(w.teaching().history() == before.history);
    QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
    w.commands()->deleteDemonstration(w.teaching().history().latestPractice()->id);
    QCOMPARE(w.statusBar()->currentMessage(), QString("Select a demonstration in the history."));
    // While a demonstration is driven, and until it is kept or discarded, the button is off
    // (it had looked enabled and only said "finish first").
    auto* del = w.findChild<QPushButton*>("DeleteDemo");
    QVERIFY(w.showRunId(id, 0));
    QVERIFY(del->isEnabled());
    w.action(ui::Command::Demonstrate)->trigger();
    QVERIFY(w.commands()->demonstrating());
    QVERIFY(!del->isEnabled());
    QTest::keyClick(w.worldView(), Qt::Key_Up);  // driven a few steps
    QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= 3);
    QVERIFY(!del->isEnabled());
    QTest::keyClick(w.worldView(), Qt::Key_Escape);  // ended: it waits to be kept or discarded
    QTRY_VERIFY(w.commands()->demoPending());
    QVERIFY(!del->isEnabled());
    w.action(ui::Command::DiscardDemo)->trigger();
    QTRY_VERIFY(!w.commands()->demonstrating());
    QVERIFY(w.showRunId(id, 0));
    QVERIFY(del->isEnabled());
  }

  // Home and End in the focused list go to its first and last line, not to the playback's
  // first and last step (the window's shortcuts elsewhere).
  void homeAndEndInTheListMoveTheList() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::activate(w);
    QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
    auto* list = w.findChild<QListWidget*>("HistoryList");
    auto* playback = w.findChild<ui::PlaybackDock*>();
    QVERIFY(list && playback);
    const int last = list->count() - 1;
    QVERIFY(last >= 2);
    list->setCurrentRow(1);
    list->setFocus();
    QTRY_VERIFY(list->hasFocus());
    QTest::keyClick(list, Qt::Key_Home);
    QCOMPARE(list->currentRow(), 0);
    QCOMPARE(playback->step(), static_cast<int>(w.presenter()->shownRun()->trace.size()) - 1);  // the whole run
    QTest::keyClick(list, Qt::Key_End);
    QCOMPARE(list->currentRow(), last);
    // Elsewhere Home is still the playback's.
    w.worldView()->setFocus();
    QTRY_VERIFY(w.worldView()->hasFocus());
    QTest::keyClick(w.worldView(), Qt::Key_Home);
    QTRY_COMPARE(playback->step(), 0);
  }
};

static uitest::Register<HistoryDockTest> registered_history_dock("history_dock");
#include "history_dock_test.moc"
