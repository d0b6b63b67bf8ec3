// The teaching commands through the window: a demonstration (from its first key to the bar's
// Keep / Discard), the full track's question about an empty primitive, a stretch taken over
// where the robot was (kept, discarded), and undo and redo of each. Live practice runs:
// teaching_commands_live_test.cpp.
#include "ui/teaching_commands.h"

#include <QCheckBox>
#include <QDockWidget>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>

#include "ui/demo_bar.h"
#include "ui/feedback_dock.h"
#include "ui/run_presenter.h"
#include "ui/teaching_toolbar.h"
#include "ui/teleop_loop.h"
#include "ui/world_view.h"
#include "ui/speed_plot.h"
#include "ui_test.h"

using namespace scaffold;

namespace {
using uitest::activate;
// The run selected in the history dock (-1: none).
int historyRow(ui::MainWindow& w) {
  const QListWidgetItem* it = w.findChild<QListWidget*>("HistoryList")->currentItem();
  return it ? it->data(Qt::UserRole).toInt() : -1;
}
// Run `id` is on display as right after it was made: shown, selected in the history, its
// whole path drawn, and (a practice run) ready for feedback.
void verifyShown(ui::MainWindow& w, int id) {
  const core::RunRecord* r = w.presenter()->shownRun();
  QVERIFY(r);
  QCOMPARE(r->id, id);
  QCOMPARE(historyRow(w), id);
  QCOMPARE(w.worldView()->scene().path.size(), r->trace.size());
  if (r->kind == core::RunKind::Practice)
    QCOMPARE(w.feedbackDock()->applyHint(), QString("Select a segment of the path first (drag along it)."));
}
// The test stops at the first run not shown (the rest would only repeat it).
#define VERIFY_SHOWN(w, id)                \
  do {                                     \
    verifyShown(w, id);                    \
    if (QTest::currentTestFailed()) return; \
  } while (0)
// Answers the full-track question, with "Don't ask again" ticked or not (`check`: its text,
// empty if it has none); counts the questions.
void answerFullTrack(int& asked, bool anyway, bool tick, QString* check = nullptr) {
  uitest::answerDialog([&asked, anyway, tick, check](QWidget* top) {
    auto* box = qobject_cast<QMessageBox*>(top);
    if (!box || box->objectName() != "FullTrackQuestion") return false;
    ++asked;
    if (check) *check = box->checkBox() ? box->checkBox()->text() : QString();
    if (tick && box->checkBox()) box->checkBox()->setChecked(true);
    for (QAbstractButton* b : box->buttons())
      if (anyway ? b->text() == "Practise anyway" : box->standardButton(b) == QMessageBox::Cancel) b->click();
    return true;
  });
}
// Drives a demonstration of `steps` 30 Hz steps at 0.3 m/s, then Esc.
void drive(ui::MainWindow& w, std::size_t steps) {
  for (int i = 0; i < 3; ++i) uitest::key(w.worldView(), Qt::Key_Up);
  QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= steps);
  uitest::key(w.worldView(), Qt::Key_Escape);
}
}  // namespace

class TeachingCommandsTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  void aDemonstrationIsKeptFromTheBar() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    const std::size_t before = w.teaching().learner().dataset(1).size();
    const ui::ViewTransform whole = w.worldView()->transform();
    w.findChild<QDockWidget*>("CameraDock")->raise();  // the camera in view while driving
    QApplication::processEvents();
    w.action(ui::Command::Demonstrate)->trigger();
    QVERIFY(w.commands()->demonstrating());
    QVERIFY(w.demoBar()->isVisible());
    QVERIFY2(w.demoBar()->text().contains("press ↑ to start") && w.demoBar()->text().contains("up to 10° askew") && w.demoBar()->text().contains("Teach > Half-speed driving"), qPrintable(w.demoBar()->text()));
    QVERIFY(w.worldView()->hasFocus());  // the arrow keys go to the demonstration
    QVERIFY(!w.action(ui::Command::Practice)->isEnabled());
    drive(w, 18);
    QTRY_VERIFY(w.commands()->demoPending());
    QVERIFY(w.demoBar()->askingToKeep());
    // The v/ω plot followed the driving: one step per step driven.
    QCOMPARE(w.findChild<ui::SpeedPlot*>()->steps(), static_cast<int>(w.teleop()->episode()->trace().size()));
    QVERIFY2(w.demoBar()->text().contains("ended by you"), qPrintable(w.demoBar()->text()));
    // The camera showed what the robot saw as it was driven (not the previous run's replay).
    QVERIFY(w.teleop()->episode());
    QVERIFY(w.cameraPanel()->shownObservation().has_value());
    QVERIFY(*w.cameraPanel()->shownObservation() == w.teleop()->episode()->observation());
    // To judge it, the view frames what was driven, closer than the whole track.
    const ui::ViewTransform review = w.worldView()->transform();
    QVERIFY2(review.scale > 1.5 * whole.scale, qPrintable(QString("%1 vs %2 px/m, %3x%4").arg(review.scale).arg(whole.scale).arg(review.width).arg(review.height)));
    for (const auto& p : w.worldView()->scene().path) {
      const double px = (p.x - review.cx) * review.scale + review.width / 2.0, py = review.height / 2.0 - (p.y - review.cy) * review.scale;
      QVERIFY(px >= ui::kFitMarginPx && px <= review.width - ui::kFitMarginPx);
      QVERIFY(py >= ui::kFitMarginPx && py <= review.height - ui::kFitMarginPx);
    }
    // Another Esc, meant for the demonstration, does not discard it.
    uitest::key(w.worldView(), Qt::Key_Escape);
    QVERIFY(w.commands()->demoPending());
    // Nothing covers the track: the bar sits above the world view.
    QVERIFY(w.demoBar()->geometry().bottom() < w.worldView()->geometry().top());
    QPushButton* keep = nullptr;
    for (QPushButton* b : w.demoBar()->findChildren<QPushButton*>())
      if (b->text().startsWith("Keep")) keep = b;
    QVERIFY(keep);
    QTest::mouseClick(keep, Qt::LeftButton);
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    QVERIFY(!w.commands()->demonstrating());
    QVERIFY(!w.demoBar()->isVisible());
    QTRY_COMPARE(w.worldView()->transform().scale, whole.scale);  // kept: back to the whole track, once laid out
    QVERIFY(w.teaching().learner().dataset(1).size() > before);
    QVERIFY(w.teaching().history().runs.back().kind == core::RunKind::Demo);
    QVERIFY2(!w.statusBar()->currentMessage().contains("target v"), qPrintable(w.statusBar()->currentMessage()));
    // Undone like any step; the window then shows the latest run that is left, not an empty view.
    w.undoStack().undo();
    QCOMPARE(w.teaching().learner().dataset(1).size(), before);
    QCOMPARE(w.presenter()->shownRun(), &w.teaching().history().runs.back());
    QVERIFY(!w.worldView()->scene().path.empty());
  }

  // "Demonstrate here" on a selected segment: the robot starts where it was at the
  // segment's first step, moving as it was, the teleop target at its command there; kept, the
  // points go to the run's course.
  void aStretchIsDemonstratedFromWhereTheRobotWas() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    const core::RunRecord* run = w.teaching().history().latestPractice();
    QVERIFY(run && run->trace.size() > 45);
    const core::TraceStep at = run->trace[12];
    // Without a selection it says what is missing and starts nothing.
    w.action(ui::Command::DemonstrateHere)->trigger();
    QVERIFY(!w.commands()->demonstrating());
    QVERIFY2(w.statusBar()->currentMessage().contains("Select a segment"), qPrintable(w.statusBar()->currentMessage()));
    w.presenter()->select(12, 41);
    w.action(ui::Command::DemonstrateHere)->trigger();
    QVERIFY(w.commands()->demonstrating());
    const sim::Episode* e = w.teleop()->episode();
    QVERIFY(e);
    QCOMPARE(e->pose().x, at.x);
    QCOMPARE(e->pose().theta, at.theta);
    QCOMPARE(e->observation()[0], at.z[0]);  // its measured velocity
    // The 1 s selected is driven for at least 3 s at the speed there: time to take the keys.
    QVERIFY2(e->course().s_end - e->course().s_start >= 3.0 * std::max(1.0, at.z[0]) - 1e-9, qPrintable(QString::number(e->course().s_end - e->course().s_start)));
    QCOMPARE(w.teleop()->teleop().target()[0], at.a[0]);
    QCOMPARE(w.teleop()->teleop().target()[1], at.a[1]);
    QVERIFY2(w.demoBar()->text().contains(QString("Ready to take over at step 12 of run #%1 on the straight region for the next ").arg(run->id)),
             qPrintable(w.demoBar()->text()));
    // The status bar's words from before ("Select a segment ...") are gone: the bar says what to do.
    QVERIFY2(w.statusBar()->currentMessage().isEmpty(), qPrintable(w.statusBar()->currentMessage()));
    const std::size_t before = w.teaching().learner().dataset(1).size();
    uitest::key(w.worldView(), Qt::Key_Left);  // the first key takes over: one turn step from the command
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 10);
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(w.commands()->demoPending());
    // The end is told as a take-over of the stretch, not as a drive of the whole course.
    const QString took = QString("take-over at step 12 of run #%1").arg(run->id);
    QVERIFY2(w.demoBar()->text().startsWith("The " + took) && w.demoBar()->text().contains("% of the stretch"),
             qPrintable(w.demoBar()->text()));
    w.action(ui::Command::KeepDemo)->trigger();
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    QVERIFY2(w.statusBar()->currentMessage().startsWith("Kept the " + took) &&  // and where its points went
                 w.statusBar()->currentMessage().contains("points added to the straight dataset"),
             qPrintable(w.statusBar()->currentMessage()));
    const core::RunRecord& kept = w.teaching().history().runs.back();
    QVERIFY(kept.kind == core::RunKind::Demo);
    QVERIFY(kept.course == core::CourseId::region("straight"));
    QCOMPARE(kept.trace.front().x, at.x);
    QCOMPARE(kept.stretch_run, run->id);
    QCOMPARE(kept.stretch_step, 12);
    QCOMPARE(w.undoStack().undoText(), "Take-over " + took.mid(10));
    QCOMPARE(w.teaching().learner().dataset(1).size(), before + kept.trace.size());
  }

  void aDiscardedDemonstrationLeavesNoTrace() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    const std::size_t runs = w.teaching().history().runs.size();
    w.action(ui::Command::Demonstrate)->trigger();
    drive(w, 9);
    QTRY_VERIFY(w.commands()->demoPending());
    w.action(ui::Command::DiscardDemo)->trigger();
    QVERIFY(!w.commands()->demonstrating());
    QCOMPARE(w.teaching().history().runs.size(), runs);
    QVERIFY(w.undoStack().count() == 0);
    QVERIFY(w.action(ui::Command::Practice)->isEnabled());
  }

  // Driven toward the left border, the bar warns before the robot leaves, and says which side
  // it left by.
  void theBarWarnsNearAnEdgeAndNamesTheSideLeft() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    w.action(ui::Command::Demonstrate)->trigger();
    for (int i = 0; i < 8; ++i) uitest::key(w.worldView(), Qt::Key_Up);
    for (int i = 0; i < 3; ++i) uitest::key(w.worldView(), Qt::Key_Left);  // 0.75 rad/s: a tight left circle
    bool warned = false;
    for (int i = 0; i < 1000 && !w.commands()->demoPending(); ++i, QTest::qWait(10))
      warned = warned || w.demoBar()->text().contains("⚠ near the left edge");
    QVERIFY(w.commands()->demoPending());
    QVERIFY(warned);
    QVERIFY2(w.demoBar()->text().contains("left the track on its left"), qPrintable(w.demoBar()->text()));
    // Kept, it would teach leaving the track: the question says so (a newcomer kept one).
    QVERIFY2(w.demoBar()->text().endsWith("discarding it is usual. Keep it anyway?"), qPrintable(w.demoBar()->text()));
  }

  // The first full-track run's message starts with its outcome; the phase change comes after.
  void theFirstFullTrackRunSaysItsOutcomeFirst() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    QCOMPARE(w.teaching().history().phase, 1);
    w.setCourse(core::CourseId::full());
    w.practice();
    const QString said = w.statusBar()->currentMessage();
    QVERIFY2(said.startsWith("Practice run #") && said.endsWith("Phase 2 from here: feedback goes to each primitive or its feedback set."),
             qPrintable(said));
  }

  void escBeforeTheFirstKeyCancels() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.action(ui::Command::Demonstrate)->trigger();
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(!w.commands()->demonstrating());
    QVERIFY(!w.demoBar()->isVisible());
  }

  // A practice run of a primitive with no data says in the status bar what to do, in a
  // sentence; no dialog stops the person (it opened a modal box).
  void aPracticeRunWithNoDataSaysWhatToDo() {
    ui::MainWindow w(uitest::taught({"left", "straight"}), {});
    activate(w);
    w.setCourse(core::CourseId::region("right"));
    const std::size_t runs = w.teaching().history().runs.size();
    bool dialog = false;
    for (const auto c : {ui::Command::Practice, ui::Command::PractiseLive}) {
      // A modal box would block trigger(): close it, once, and remember it was there.
      QTimer::singleShot(300, &w, [&dialog] {
        if (QWidget* m = QApplication::activeModalWidget()) dialog = true, m->close();
      });
      w.action(c)->trigger();
      QTest::qWait(400);
      QCOMPARE(w.statusBar()->currentMessage(), QString("The right primitive has no data yet: demonstrate it first."));
    }
    QVERIFY(!dialog);
    QCOMPARE(w.teaching().history().runs.size(), runs);
    QVERIFY(!w.commands()->demonstrating());
  }

  // A new, empty session: the Feedback dock says to demonstrate first (pressing Practice run,
  // as it said, is refused without data).
  void anEmptySessionSaysToDemonstrateFirst() {
    ui::MainWindow w(sim::Teaching::onTrack(uitest::trackPath()), {});
    activate(w);
    QVERIFY2(w.feedbackDock()->applyHint().contains("demonstrate each primitive first"), qPrintable(w.feedbackDock()->applyHint()));
    // With demonstrations but no practice run yet, it says to practise.
    ui::MainWindow taught(uitest::taught(), {});
    QCOMPARE(taught.feedbackDock()->applyHint(), QString("Feedback goes on a practice run: press Practice run (Ctrl+P) first."));
  }

  // New (or Open, or Quit) while a demonstration is being driven: it is not in the session, so
  // a clean undo stack is no reason to drop it unasked; while the question is up the robot
  // is held (no key can steer it); Cancel goes on driving, Discard ends it.
  void aDemonstrationBeingDrivenIsNotDroppedUnasked() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    QVERIFY(!w.teaching().history().runs.empty());
    w.action(ui::Command::Demonstrate)->trigger();
    for (int i = 0; i < 3; ++i) uitest::key(w.worldView(), Qt::Key_Up);
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 5);
    const auto steps = [&] { return w.teleop()->episode()->trace().size(); };
    const std::size_t at_question = steps();
    QString asked;
    std::size_t while_asked = 0;
    uitest::answerDialog([&](QWidget* top) {
      auto* box = qobject_cast<QMessageBox*>(top);
      if (!box) return false;
      asked = box->text();
      while_asked = steps();  // 200 ms after the question came up
      box->button(QMessageBox::Cancel)->click();
      return true;
    });
    w.action(ui::Command::New)->trigger();
    QVERIFY2(asked.contains("is still being driven: if you start a new session now, it is lost"), qPrintable(asked));
    QCOMPARE(while_asked, at_question);
    QVERIFY(w.commands()->demonstrating());
    QTRY_VERIFY(steps() > at_question);  // driving again
    uitest::answerDialog([&](QWidget* top) {
      auto* box = qobject_cast<QMessageBox*>(top);
      if (!box) return false;
      box->button(QMessageBox::Discard)->click();
      return true;
    });
    w.action(ui::Command::New)->trigger();
    QVERIFY(!w.commands()->demonstrating());
    QCOMPARE(w.teaching().history().runs.size(), std::size_t{0});  // the new, empty session
    QVERIFY(w.toolbar()->course() == core::CourseId::region("left"));  // phase 1: a region, not the full track
    QVERIFY(w.statusBar()->currentMessage().isEmpty());
  }

  void theFullTrackWithAnEmptyPrimitiveAsksFirst() {
    ui::MainWindow w(uitest::taught({"left", "straight"}), {});
    activate(w);
    w.setCourse(core::CourseId::full());
    const std::size_t runs = w.teaching().history().runs.size();
    QString asked;
    uitest::answerDialog([&](QWidget* top) {
      auto* box = qobject_cast<QMessageBox*>(top);
      if (!box || box->objectName() != "FullTrackQuestion") return false;
      asked = box->text();
      box->button(QMessageBox::Cancel)->click();
      return true;
    });
    w.practice();
    QVERIFY2(asked.contains("The right primitive has no demonstrations yet"), qPrintable(asked));
    QCOMPARE(w.teaching().history().runs.size(), runs);
    QCOMPARE(w.teaching().history().phase, 1);
  }

  // "Don't ask again this session", ticked with Practise anyway: the next practice runs go
  // without the question while the primitive stays empty; ticked with Cancel (or Return, or
  // Esc, which cancel) it does not hold; a new session asks again.
  void theFullTrackQuestionCanBeAskedOnce() {
    ui::MainWindow w(uitest::taught({"left", "straight"}), {});
    activate(w);
    w.setCourse(core::CourseId::full());
    const std::size_t runs = w.teaching().history().runs.size();
    int asked = 0;
    QString check;
    answerFullTrack(asked, false, true, &check);  // ticked, but cancelled: not remembered
    w.practice();
    QCOMPARE(asked, 1);
    QCOMPARE(check, QString("Don't ask again this session"));
    QCOMPARE(w.teaching().history().runs.size(), runs);
    for (Qt::Key k : {Qt::Key_Return, Qt::Key_Escape}) {  // the keys stay safe with the box ticked
      uitest::answerDialog([&asked, k](QWidget* top) {
        auto* box = qobject_cast<QMessageBox*>(top);
        if (!box || box->objectName() != "FullTrackQuestion") return false;
        ++asked;
        if (box->checkBox()) box->checkBox()->setChecked(true);
        QTest::keyClick(box->focusWidget() ? box->focusWidget() : box, k);
        return true;
      });
      w.practice();
      QCOMPARE(w.teaching().history().runs.size(), runs);
    }
    QCOMPARE(asked, 3);
    answerFullTrack(asked, true, true);
    w.practice();
    QCOMPARE(asked, 4);
    QCOMPARE(w.teaching().history().runs.size(), runs + 1);
    bool dialog = false;
    for (int i = 0; i < 2; ++i) {
      // A question would block practice(): close it, and remember it was there.
      QTimer::singleShot(300, &w, [&dialog] {
        if (QWidget* m = QApplication::activeModalWidget()) dialog = true, m->close();
      });
      w.practice();
      QTest::qWait(400);
    }
    QVERIFY(!dialog);
    QCOMPARE(w.teaching().history().runs.size(), runs + 3);
    // Another session (opened, or new) asks afresh.
    QTemporaryDir dir;
    const QString path = dir.filePath("s.json");
    QVERIFY(w.saveSessionTo(path));
    QVERIFY(w.openSession(path));
    w.setCourse(core::CourseId::full());
    answerFullTrack(asked, false, false);
    w.practice();
    QCOMPARE(asked, 5);
    QCOMPARE(w.teaching().history().runs.size(), runs + 3);
  }

  // Undo and redo show the run shown on that side of the step: a redone practice run is shown
  // again as right after it was made (it stayed on the run before it), an undone one gives
  // back what was shown before it, a demonstration being shown first.
  void undoAndRedoShowTheirRun() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    const int a = w.teaching().history().runs.back().id;
    VERIFY_SHOWN(w, a);
    w.practice();
    const int b = w.teaching().history().runs.back().id;
    VERIFY_SHOWN(w, b);
    w.undoStack().undo();
    VERIFY_SHOWN(w, a);
    w.undoStack().redo();
    VERIFY_SHOWN(w, b);
    // Shown before the run: a demonstration, not the latest practice run.
    const int demo = w.teaching().history().runs.front().id;
    QVERIFY(w.showRunId(demo));
    w.practice();
    const int c = w.teaching().history().runs.back().id;
    VERIFY_SHOWN(w, c);
    w.action(ui::Command::Undo)->trigger();
    VERIFY_SHOWN(w, demo);
    w.action(ui::Command::Redo)->trigger();
    VERIFY_SHOWN(w, c);
    // A kept demonstration too.
    w.action(ui::Command::Demonstrate)->trigger();
    drive(w, 10);
    QTRY_VERIFY(w.commands()->demoPending());
    w.action(ui::Command::KeepDemo)->trigger();
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    const int kept = w.teaching().history().runs.back().id;
    VERIFY_SHOWN(w, kept);
    w.undoStack().undo();
    VERIFY_SHOWN(w, c);
    w.undoStack().redo();
    VERIFY_SHOWN(w, kept);
  }

  // A take-over of a loaded suggestion's segment, kept: the run it corrects is shown again with
  // its suggestions, to go on correcting it; the take-over is the history's newest line.
  void aKeptTakeOverShowsItsRunAgain() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    activate(w);
    const int run = w.teaching().history().latestPractice()->id;
    w.presenter()->suggest();
    QVERIFY(!w.presenter()->suggestions().empty());
    QVERIFY(w.presenter()->useSuggestion(0));
    w.action(ui::Command::DemonstrateHere)->trigger();
    QVERIFY(w.commands()->demonstrating());
    uitest::key(w.worldView(), Qt::Key_Up);
    QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= 5);
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(w.commands()->demoPending());
    w.action(ui::Command::KeepDemo)->trigger();
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    const core::RunRecord& kept = w.teaching().history().runs.back();
    QCOMPARE(kept.stretch_run, run);
    QCOMPARE(w.presenter()->shownRun()->id, run);
    QVERIFY(!w.presenter()->suggestions().empty());
    QVERIFY2(w.statusBar()->currentMessage().endsWith(QString("as run #%1. Run #%2 is shown again.").arg(kept.id).arg(run)),
             qPrintable(w.statusBar()->currentMessage()));
    // Chosen in the history later, the take-over's short stretch is zoomed in on, whole in sight.
    w.worldView()->fitView();
    w.presenter()->show(&kept);
    const ui::ViewTransform& v = w.worldView()->transform();
    QVERIFY2(v.scale >= (std::min(v.width, v.height) - 2 * ui::kFitMarginPx) / ui::WorldView::kReviewSpanM - 1e-9,
             qPrintable(QString::number(v.scale)));
    for (const auto& s : kept.trace) QVERIFY(w.worldView()->inSight(s.x, s.y));
  }

  // Discarded, or cancelled before its first key, a take-over leaves its run as it was: the
  // suggestions listed and the segment selected.
  void aDiscardedTakeOverLeavesItsRunAsItWas() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    activate(w);
    w.presenter()->suggest();
    const std::size_t listed = w.presenter()->suggestions().size();
    QVERIFY(listed > 0 && w.presenter()->useSuggestion(0));
    const auto segment = w.presenter()->selection();
    for (const bool drive : {true, false}) {
      w.action(ui::Command::DemonstrateHere)->trigger();
      QVERIFY(w.commands()->demonstrating());
      if (drive) {
        uitest::key(w.worldView(), Qt::Key_Up);
        QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= 3);
      }
      uitest::key(w.worldView(), Qt::Key_Escape);
      if (drive) {
        QTRY_VERIFY(w.commands()->demoPending());
        w.action(ui::Command::DiscardDemo)->trigger();
      }
      QTRY_VERIFY(!w.commands()->demonstrating());
      QCOMPARE(w.presenter()->selection(), segment);
      QCOMPARE(w.presenter()->suggestions().size(), listed);
      QVERIFY2(w.statusBar()->currentMessage().contains("its segment is selected again"),
               qPrintable(w.statusBar()->currentMessage()));
    }
  }
};

static uitest::Register<TeachingCommandsTest> registered_teaching_commands("teaching_commands");
#include "teaching_commands_test.moc"
