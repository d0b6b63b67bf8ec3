// A live practice run through the window: taken over with T, kept (Keep) and recorded with its
// take-over steps as data, undone; one taken over and discarded leaves nothing; one nobody took
// over is recorded at once and adds no data.
#include <QPushButton>
#include <QStatusBar>

#include "ui/demo_bar.h"
#include "ui/feedback_dock.h"
#include "ui/run_presenter.h"
#include "ui/teaching_commands.h"
#include "ui/teleop_loop.h"
#include "ui/world_view.h"
#include "ui_test.h"

using namespace scaffold;
using uitest::activate;

class TeachingCommandsLiveTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  void aLivePracticeRunIsTakenOverRecordedAndUndone() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    const sim::TeachingState before = w.teaching().state();
    const int id = w.teaching().history().next_id;
    QVERIFY(w.action(ui::Command::PractiseLive)->isEnabled());
    w.action(ui::Command::PractiseLive)->trigger();
    QVERIFY(w.commands()->practisingLive());
    QVERIFY(w.worldView()->hasFocus());
    QVERIFY(!w.action(ui::Command::Practice)->isEnabled());
    QVERIFY(!w.action(ui::Command::PractiseLive)->isEnabled());
    QVERIFY2(w.demoBar()->text().contains("T takes over"), qPrintable(w.demoBar()->text()));
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 15);
    uitest::key(w.worldView(), Qt::Key_T);
    QVERIFY2(w.statusBar()->currentMessage().startsWith("You have control"), qPrintable(w.statusBar()->currentMessage()));
    // Suggest feedback waits for the run (greyed); Apply's line says what to do first.
    QVERIFY(!w.action(ui::Command::SuggestFeedback)->isEnabled());
    QCOMPARE(w.feedbackDock()->applyHint(), QString("Finish the live practice run first (Esc ends it)."));
    QVERIFY2(w.demoBar()->text().contains("You are driving"), qPrintable(w.demoBar()->text()));
    uitest::key(w.worldView(), Qt::Key_Up);
    const std::size_t taken = w.teleop()->episode()->trace().size();
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= taken + 12);
    uitest::key(w.worldView(), Qt::Key_T);
    QVERIFY2(w.statusBar()->currentMessage().startsWith("Handed back to the robot"), qPrintable(w.statusBar()->currentMessage()));
    const std::size_t back = w.teleop()->episode()->trace().size();
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= back + 5);
    uitest::key(w.worldView(), Qt::Key_Escape);
    // Steps the person drove wait for Keep or Discard, as a demonstration: nothing is recorded yet.
    QTRY_VERIFY(w.commands()->demoPending());
    QVERIFY2(w.demoBar()->text().contains("driven by you. Keep the run"), qPrintable(w.demoBar()->text()));
    QStringList buttons;
    for (auto* b : w.demoBar()->findChildren<QPushButton*>()) buttons << b->text();
    QVERIFY2(buttons.contains("Keep run (Ctrl+K)") && buttons.contains("Discard run (Ctrl+Del)"), qPrintable(buttons.join(", ")));
    QCOMPARE(w.action(ui::Command::KeepDemo)->text(), QString("&Keep run"));  // the menu says the same
    // The Feedback dock says the same as the bar: the run has ended and waits (it had said to
    // finish the run, and that feedback comes once it has ended), once, under Apply.
    QVERIFY(!w.action(ui::Command::SuggestFeedback)->isEnabled());
    QCOMPARE(w.feedbackDock()->applyHint(), QString("Keep or discard the live practice run first."));
    QCOMPARE(w.feedbackDock()->suggestionStatus(), QString());
    QCOMPARE(w.feedbackDock()->segmentText(), QString("Live practice: feedback on the run once it is kept."));
    QVERIFY(w.teaching().history() == before.history);
    QVERIFY(w.teaching().learner().dataset(1) == before.learner.dataset(1));
    QVERIFY(w.action(ui::Command::KeepDemo)->isEnabled());
    w.action(ui::Command::KeepDemo)->trigger();
    QTRY_VERIFY(!w.commands()->demonstrating());
    QCOMPARE(w.action(ui::Command::KeepDemo)->text(), QString("&Keep demonstration"));
    w.waitIdle();
    QTRY_VERIFY(!w.busy());

    // Kept: recorded as the latest practice run, shown, its driven steps as data.
    const core::RunRecord* r = w.teaching().history().latestPractice();
    QVERIFY(r);
    QCOMPARE(r->id, id);
    QVERIFY(r->outcome == core::Outcome::Aborted);
    QCOMPARE(w.presenter()->shownRun(), r);
    std::vector<std::size_t> driven;
    for (std::size_t i = 0; i < r->trace.size(); ++i)
      if (r->trace[i].mode == core::ActionMode::Intervention) driven.push_back(i);
    QCOMPARE(driven.size(), back - taken);
    QCOMPARE(driven.front(), taken);
    const core::Dataset& straight = w.teaching().learner().dataset(1);
    const core::Dataset& was = before.learner.dataset(1);
    QCOMPARE(straight.size(), was.size() + driven.size());
    for (std::size_t k = 0; k < driven.size(); ++k) {
      const core::DataPoint& p = straight.points[was.size() + k];
      QVERIFY(p.origin.kind == core::OriginKind::Intervention);
      QCOMPARE(p.origin.run, id);
      QVERIFY(p.z == r->trace[driven[k]].z);
      QVERIFY(p.a == r->trace[driven[k]].a);
    }
    for (int j = 0; j < w.teaching().learner().datasetCount(); ++j)
      if (j != 1) QVERIFY(w.teaching().learner().dataset(j) == before.learner.dataset(j));
    QVERIFY2(w.statusBar()->currentMessage().contains("1 take-over"), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.action(ui::Command::Undo)->isEnabled());

    // Undone: the datasets and the runs exactly as before the run; its id is not handed out again.
    w.undoStack().undo();
    for (int j = 0; j < w.teaching().learner().datasetCount(); ++j)
      QVERIFY(w.teaching().learner().dataset(j) == before.learner.dataset(j));
    core::History expected = before.history;
    expected.next_id = id + 1;  // the undone run's id is not handed out again
    QVERIFY(w.teaching().history() == expected);
    w.undoStack().redo();
    QCOMPARE(w.teaching().learner().dataset(1).size(), was.size() + driven.size());
    QCOMPARE(w.teaching().history().runs.back().id, id);

    // Credit over five robot steps and the first five the person drove adds the robot's five,
    // and says why the others add nothing.
    w.applyFeedback(core::FeedbackItem{static_cast<int>(taken) - 5, static_cast<int>(taken) + 4, true, -1, 0});
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    QCOMPARE(w.teaching().learner().dataset(1).size(), was.size() + driven.size() + 5);
    const QString said = w.statusBar()->currentMessage();
    QVERIFY2(said.contains("5 points") && said.endsWith("; the 5 steps you drove are in the data already"), qPrintable(said));
  }

  // Discarded: neither the run nor the steps the person drove are kept, and there is nothing to undo.
  void aTakenOverLiveRunCanBeDiscarded() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    const sim::TeachingState before = w.teaching().state();
    const int undo_steps = w.undoStack().count();
    w.action(ui::Command::PractiseLive)->trigger();
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 10);
    uitest::key(w.worldView(), Qt::Key_T);
    uitest::key(w.worldView(), Qt::Key_Down);  // a bad take-over
    const std::size_t taken = w.teleop()->episode()->trace().size();
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= taken + 10);
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(w.commands()->demoPending());
    QVERIFY(!w.action(ui::Command::Practice)->isEnabled());  // first keep or discard
    w.action(ui::Command::DiscardDemo)->trigger();
    QVERIFY(!w.commands()->demonstrating());
    QVERIFY(!w.busy());
    QVERIFY(w.teaching().history() == before.history);
    for (int j = 0; j < w.teaching().learner().datasetCount(); ++j)
      QVERIFY(w.teaching().learner().dataset(j) == before.learner.dataset(j));
    QCOMPARE(w.undoStack().count(), undo_steps);
    QVERIFY2(w.statusBar()->currentMessage().startsWith("Live practice run discarded"), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.action(ui::Command::Practice)->isEnabled());
  }

  void aLivePracticeRunNobodyTookOverAddsNoData() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("left"));
    const sim::TeachingState before = w.teaching().state();
    w.action(ui::Command::PractiseLive)->trigger();
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 10);
    uitest::key(w.worldView(), Qt::Key_Right);  // the robot drives: not a take-over
    QVERIFY2(w.statusBar()->currentMessage().contains("press T to take over"), qPrintable(w.statusBar()->currentMessage()));
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(!w.commands()->demonstrating());
    QVERIFY(!w.busy());  // nothing to re-derive
    for (int j = 0; j < w.teaching().learner().datasetCount(); ++j)
      QVERIFY(w.teaching().learner().dataset(j) == before.learner.dataset(j));
    const core::RunRecord& r = w.teaching().history().runs.back();
    QVERIFY(r.kind == core::RunKind::Practice);
    QVERIFY(std::all_of(r.trace.begin(), r.trace.end(), [](const auto& s) { return s.mode == core::ActionMode::Robot; }));
    QCOMPARE(w.undoStack().count(), 1);
    w.undoStack().undo();
    core::History expected = before.history;
    expected.next_id = before.history.next_id + 1;  // the undone run's id is not handed out again
    QVERIFY(w.teaching().history() == expected);
  }

  // With correcting keys on (COACH), an arrow key while the policy drives is a correction of
  // the step shown 0.2 s (6 steps) before it, not a take-over; in a pause, of the step shown.
  // The run is recorded at once, the corrections as one-step operators on it, one undo step.
  void correctingKeysAreOneStepOperatorsOnTheLiveRun() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    const sim::TeachingState before = w.teaching().state();
    QAction* coach = w.action(ui::Command::CoachKeys);
    QVERIFY(coach->isCheckable() && !coach->isChecked());
    coach->setChecked(true);
    QVERIFY2(w.statusBar()->currentMessage().startsWith("Correcting keys on"), qPrintable(w.statusBar()->currentMessage()));
    w.action(ui::Command::PractiseLive)->trigger();
    QVERIFY2(w.demoBar()->text().contains("↑/↓ faster/slower, ←/→ more left/right correct it (0 corrections so far)"),
             qPrintable(w.demoBar()->text()));
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 20);
    const int left_at = static_cast<int>(w.teleop()->episode()->trace().size()) - 1 - 6;
    uitest::key(w.worldView(), Qt::Key_Left);
    QVERIFY(!w.teleop()->livePractice()->personDriving());
    QVERIFY2(w.statusBar()->currentMessage().startsWith(QString("Correction 1: more left at step %1 (ω +0.25 rad/s)").arg(left_at)),
             qPrintable(w.statusBar()->currentMessage()));
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 30);
    uitest::key(w.worldView(), Qt::Key_Space);
    const int up_at = static_cast<int>(w.teleop()->episode()->trace().size()) - 1;
    uitest::key(w.worldView(), Qt::Key_Up);
    QVERIFY(w.teleop()->state() == ui::TeleopLoop::State::Paused);  // a correction does not drive on
    QVERIFY2(w.demoBar()->text().startsWith("Paused: ↑/↓ faster/slower, ←/→ more left/right correct the step shown "
                                            "(2 corrections so far)"),
             qPrintable(w.demoBar()->text()));
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(!w.commands()->demonstrating());
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    const core::RunRecord* r = w.teaching().history().latestPractice();
    QVERIFY(r && r->id == before.history.next_id);
    QCOMPARE(r->feedback.size(), std::size_t(2));
    QVERIFY(r->feedback[0].item == (core::FeedbackItem{left_at, left_at, false, 0, core::parameterIndex(0, "ccw")}));
    QVERIFY(r->feedback[1].item == (core::FeedbackItem{up_at, up_at, false, 1, core::parameterIndex(1, "inc")}));
    std::size_t grew = 0;
    for (int j = 0; j < w.teaching().learner().datasetCount(); ++j)
      grew += w.teaching().learner().dataset(j).size() - before.learner.dataset(j).size();
    QCOMPARE(grew, std::size_t(2));
    QVERIFY2(w.statusBar()->currentMessage().contains("2 corrections: 2 points added"), qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(w.undoStack().count(), 1);
    w.undoStack().undo();
    for (int j = 0; j < w.teaching().learner().datasetCount(); ++j)
      QVERIFY(w.teaching().learner().dataset(j) == before.learner.dataset(j));
  }

  // A run the person also drove waits for Keep or Discard with its corrections, and the bar
  // and the messages say so; Discard drops them with it. Just after handing back (the step
  // shown is the person's) a key corrects nothing, and says so.
  void correctionsWaitWithATakenOverRunAndAreDiscardedWithIt() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    const sim::TeachingState before = w.teaching().state();
    w.action(ui::Command::CoachKeys)->setChecked(true);
    w.action(ui::Command::PractiseLive)->trigger();
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= 12);
    uitest::key(w.worldView(), Qt::Key_Left);
    uitest::key(w.worldView(), Qt::Key_T);
    const std::size_t taken = w.teleop()->episode()->trace().size();
    QTRY_VERIFY(w.teleop()->episode()->trace().size() >= taken + 8);
    uitest::key(w.worldView(), Qt::Key_T);
    uitest::key(w.worldView(), Qt::Key_Right);  // the step shown is the person's
    QVERIFY2(w.statusBar()->currentMessage().startsWith("No correction: the step shown is one you drove"),
             qPrintable(w.statusBar()->currentMessage()));
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(w.commands()->demoPending());
    QVERIFY2(w.demoBar()->text().contains("driven by you, 1 correction. Keep the run, with the steps you drove and your "
                                          "corrections as data? Discard drops all of them."),
             qPrintable(w.demoBar()->text()));
    w.action(ui::Command::DiscardDemo)->trigger();
    QVERIFY2(w.statusBar()->currentMessage() == "Live practice run discarded, with the steps you drove and 1 correction.",
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.teaching().history() == before.history);
    for (int j = 0; j < w.teaching().learner().datasetCount(); ++j)
      QVERIFY(w.teaching().learner().dataset(j) == before.learner.dataset(j));
  }
};

static uitest::Register<TeachingCommandsLiveTest> registered_teaching_commands_live("teaching_commands_live");
#include "teaching_commands_live_test.moc"
