// What is shown of a run, and what Apply may act on: a selection belongs to one run (a new
// practice run, another session or a demonstration clears it); a second Return does nothing
// until the selection or the correction changes; the teacher's suggestions load into the
// palette and go through the same Apply and undo (which run they are for, and the teacher's
// advice to take feedback back: run_presenter_suggestions_test.cpp).
#include "ui/run_presenter.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QListWidget>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>

#include "core/session.h"
#include "sim/teaching.h"
#include <QDockWidget>
#include "ui/feedback_dock.h"
#include "ui/playback_dock.h"
#include "ui/recent_files.h"
#include "ui/speed_plot.h"
#include "ui/teaching_commands.h"
#include "ui/teleop_loop.h"
#include "ui/wording.h"
#include "ui/world_view.h"
#include "ui_test.h"

using namespace scaffold;

namespace {
using uitest::activate;
// Return as the X server delivers it: to the window, through the shortcut map; the button's
// shortcut clicks it from the event loop, so the loop runs a little after it.
void pressReturn(ui::MainWindow& w) {
  QTest::keyClick(w.windowHandle(), Qt::Key_Return);
  QTest::qWait(200);
}
std::size_t feedbackOnLatest(ui::MainWindow& w) { return w.teaching().history().latestPractice()->feedback.size(); }
const core::FeedbackItem& feedbackItem(ui::MainWindow& w, std::size_t i) {
  return w.teaching().history().latestPractice()->feedback.at(i).item;
}
}  // namespace

class RunPresenterTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  // Clicking a path step, or dragging a segment's end, shows the camera frame of that step;
  // the playback stays at the whole path, so the segment stays drawn.
  void theCameraShowsTheStepPointedAt() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    activate(w);
    w.dock("camera")->raise();
    const core::RunRecord& run = *w.teaching().history().latestPractice();
    QVERIFY(run.full_trace && run.trace.size() > 60);
    QVERIFY(w.showRunId(run.id));
    QTRY_VERIFY(w.dock("camera")->isVisible());
    auto shows = [&](int k) { return w.cameraPanel()->shownObservation() && *w.cameraPanel()->shownObservation() == run.trace[k].z; };
    w.presenter()->select(20, 20);  // a click
    QVERIFY(shows(20));
    w.presenter()->select(20, 45);  // dragged forward: the moving end
    QVERIFY(shows(45));
    w.presenter()->select(12, 20);  // dragged back past the anchor
    QVERIFY(shows(12));
    QCOMPARE(w.findChild<ui::PlaybackDock*>()->step(), static_cast<int>(run.trace.size()) - 1);
    w.presenter()->select(-1, -1);  // no segment: the playback step again
    QVERIFY(shows(static_cast<int>(run.trace.size()) - 1));
  }

  // A practice run on another course than the view is zoomed in on is brought into sight
  // (it used to leave the view on an empty stretch of track, Follow robot or not).
  void aNewPracticeRunIsBroughtIntoSight() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("left"));
    w.practice();
    for (int i = 0; i < 8; ++i) w.worldView()->zoomBy(1.5);
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    const auto& path = w.worldView()->scene().path;
    QVERIFY(!path.empty());
    for (const auto& p : path) QVERIFY(w.worldView()->inSight(p.x, p.y));
  }

  // In a 900x600 window a region's practice run is zoomed in on, to be dragged along; a
  // demonstration shown anew is not.
  void aShortPracticeRunIsZoomedInOnInASmallWindow() {
    ui::MainWindow w(uitest::taught(), {});
    w.resize(900, 600);
    activate(w);
    w.worldView()->fitView();
    const double whole = w.worldView()->transform().scale;
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    QVERIFY2(w.worldView()->transform().scale > 1.5 * whole,
             qPrintable(QString("%1 against %2 px/m").arg(w.worldView()->transform().scale).arg(whole)));
    for (const auto& p : w.worldView()->scene().path) QVERIFY(w.worldView()->inSight(p.x, p.y));
    w.worldView()->fitView();
    w.presenter()->show(&w.teaching().history().runs.front());  // a demonstration
    QCOMPARE(w.worldView()->transform().scale, whole);
    // A full-track run, however short, keeps the whole track in view (one that left the track
    // early was framed into a corner, the robot's camera cut off).
    w.setCourse(core::CourseId::full());
    w.practice();
    const core::RunRecord* full = w.teaching().history().latestPractice();
    QVERIFY(full && full->course.isFull());
    QCOMPARE(w.worldView()->transform().scale, whole);
  }

  void aNewPracticeRunClearsTheSelection() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("left"));
    w.practice();
    QVERIFY(!w.action(ui::Command::DemonstrateHere)->isEnabled());  // nothing to take over at yet
    // An operator alone is not yet a correction: Return does nothing and the line says why.
    w.feedbackDock()->setOperator(7);
    w.presenter()->select(90, 90);  // one step: when it was
    QVERIFY2(w.statusBar()->currentMessage().startsWith("Step 90 selected (at 3.0 s)"), qPrintable(w.statusBar()->currentMessage()));
    w.presenter()->select(3, 41);  // a stretch: how long
    QVERIFY2(w.statusBar()->currentMessage().startsWith("Steps 3–41 selected (1.3 s)"), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(!w.presenter()->applicableItem().has_value());
    QVERIFY(!w.feedbackDock()->applyEnabled());
    QCOMPARE(w.feedbackDock()->applyHint(), QString("Choose the operator's parameter."));
    w.feedbackDock()->setOperator(7, "tighten");
    QVERIFY(w.presenter()->applicableItem().has_value());
    QVERIFY(w.action(ui::Command::DemonstrateHere)->isEnabled());
    w.practice();
    QVERIFY(!w.action(ui::Command::DemonstrateHere)->isEnabled());
    QCOMPARE(w.presenter()->selection(), std::make_pair(-1, -1));
    QCOMPARE(w.worldView()->scene().sel_first, -1);
    QVERIFY(!w.presenter()->applicableItem().has_value());
    QVERIFY(!w.feedbackDock()->applyEnabled());
    pressReturn(w);
    w.waitIdle();
    QCOMPARE(feedbackOnLatest(w), std::size_t{0});
    // Nor is the correction kept: a segment selected on the new run is not applied by Return
    // with the last run's choice.
    QCOMPARE(w.feedbackDock()->operatorId(), ui::FeedbackDock::kNoChoice);
    w.presenter()->select(3, 41);
    QVERIFY(!w.presenter()->applicableItem().has_value());
    pressReturn(w);
    w.waitIdle();
    QCOMPARE(feedbackOnLatest(w), std::size_t{0});
  }

  // Esc in the world view, or a press off the path, lets go of the segment (the suggestions
  // stay listed); with a demonstration driven, Esc ends it and the selection is not touched.
  void escOrAPressOffThePathLetsTheSegmentGo() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::full());
    w.practice();
    w.presenter()->suggest();
    const int listed = w.feedbackDock()->suggestionCount();
    w.presenter()->select(3, 41);
    uitest::key(w.worldView(), Qt::Key_Escape);
    QCOMPARE(w.presenter()->selection(), std::make_pair(-1, -1));
    QCOMPARE(w.worldView()->scene().sel_first, -1);
    QCOMPARE(w.feedbackDock()->suggestionCount(), listed);
    QVERIFY2(w.statusBar()->currentMessage().startsWith("Selection cleared"), qPrintable(w.statusBar()->currentMessage()));
    w.presenter()->select(3, 41);
    w.worldView()->fitView();
    QTest::mouseClick(w.worldView(), Qt::LeftButton, {}, QPoint(2, 2));  // a corner: no step there
    QCOMPARE(w.presenter()->selection(), std::make_pair(-1, -1));
  }

  // A new practice run is shown whole, so its path can be selected at once; Home and End move
  // the playback to its first and last step; K replays it.
  void aNewPracticeRunIsShownWhole() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("left"));
    w.practice();
    auto* playback = w.findChild<ui::PlaybackDock*>();
    const core::RunRecord* r = w.teaching().history().latestPractice();
    QVERIFY(r && playback);
    const int last = static_cast<int>(r->trace.size()) - 1;
    QCOMPARE(playback->step(), last);
    QVERIFY(!playback->playing());
    QCOMPARE(w.worldView()->scene().path.size(), r->trace.size());
    QVERIFY(w.statusBar()->currentMessage().contains("replay it (K)"));
    QTest::keyClick(w.windowHandle(), Qt::Key_Home);
    QCOMPARE(playback->step(), 0);
    QCOMPARE(w.worldView()->scene().path.size(), std::size_t{1});
    QTest::keyClick(w.windowHandle(), Qt::Key_End);
    QCOMPARE(playback->step(), last);
    QCOMPARE(w.worldView()->scene().path.size(), r->trace.size());
    QTest::keyClick(w.windowHandle(), Qt::Key_K);
    QVERIFY(playback->playing());
  }

  void anotherSessionClearsTheSelection() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.practice();
    w.feedbackDock()->setOperator(-1);
    w.presenter()->select(3, 41);
    auto other = uitest::taught();
    other->practise(core::CourseId::region("left"), 5);
    const QString path = QDir::temp().filePath("scaffold_ui_presenter_other.json");
    core::saveSession(path.toStdString(), other->image());
    QVERIFY(w.openSession(path));
    QCOMPARE(w.presenter()->selection(), std::make_pair(-1, -1));
    QCOMPARE(w.worldView()->scene().sel_first, -1);
    pressReturn(w);
    w.waitIdle();
    QCOMPARE(feedbackOnLatest(w), std::size_t{0});
    // File > New (no run to show) does not keep a correction chosen before either.
    w.feedbackDock()->setOperator(7, "tighten");
    w.action(ui::Command::New)->trigger();
    QCOMPARE(w.teaching().history().runs.size(), std::size_t{0});
    QCOMPARE(w.feedbackDock()->operatorId(), ui::FeedbackDock::kNoChoice);
  }

  void aDemonstrationClearsTheSelection() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.practice();
    w.feedbackDock()->setOperator(-1);
    w.presenter()->select(3, 41);
    w.action(ui::Command::Demonstrate)->trigger();
    QCOMPARE(w.presenter()->selection(), std::make_pair(-1, -1));
    // Before the first key the v/ω plot says what will come, not that no run is shown.
    ui::SpeedPlot* plot = w.findChild<ui::PlaybackDock*>()->plot();
    QCOMPARE(plot->steps(), 0);
    QCOMPARE(plot->emptyText(), QString("v and ω appear here as the robot is driven"));
    uitest::key(w.worldView(), Qt::Key_Up);
    QTRY_VERIFY(w.teleop()->episode() && !w.teleop()->episode()->trace().empty());
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(w.commands()->demoPending());
    w.action(ui::Command::DiscardDemo)->trigger();
    QCOMPARE(plot->emptyText(), QString("no run shown"));
    // Back on the run shown before, with nothing selected: Return does nothing.
    QCOMPARE(w.presenter()->shownRun(), w.teaching().history().latestPractice());
    QCOMPARE(w.presenter()->selection(), std::make_pair(-1, -1));
    pressReturn(w);
    w.waitIdle();
    QCOMPARE(feedbackOnLatest(w), std::size_t{0});
  }

  // An Apply spends the chosen correction: a second Return applies nothing, on this segment or
  // the next, until one is chosen again.
  void anAppliedCorrectionIsSpent() {
    ui::MainWindow w(uitest::taught(), {});
    activate(w);
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    w.feedbackDock()->setOperator(3, "inc");
    w.presenter()->select(10, 29);
    QVERIFY(w.feedbackDock()->applyEnabled());
    pressReturn(w);
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    QCOMPARE(feedbackOnLatest(w), std::size_t{1});
    // One dataset: "added to the straight dataset" ("20 points (straight 20)" read as 20 left over,
    // "added to straight" as a direction).
    QVERIFY2(w.statusBar()->currentMessage().contains(" applied: 20 points added to the straight dataset"),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(!w.feedbackDock()->applyEnabled());
    // The choice is spent with the Apply: neither the same nor another segment gets it again
    // from a reflex Return.
    QCOMPARE(w.feedbackDock()->operatorId(), ui::FeedbackDock::kNoChoice);
    QVERIFY(w.feedbackDock()->applyHint().contains("Choose credit or an operator"));
    pressReturn(w);
    w.waitIdle();
    QCOMPARE(feedbackOnLatest(w), std::size_t{1});
    // The same correction chosen again for the same segment: already there.
    w.feedbackDock()->setOperator(3, "inc");
    QVERIFY(!w.feedbackDock()->applyEnabled());
    QVERIFY(w.feedbackDock()->applyHint().contains("Applied to this segment"));
    // A segment overlapping it: allowed, and the line under Apply says so first.
    w.presenter()->select(20, 39);
    QVERIFY(w.feedbackDock()->applyEnabled());
    QVERIFY2(w.feedbackDock()->applyHint().endsWith("It overlaps “" + ui::itemText(feedbackItem(w, 0)) + "” on steps 10–29."),
             qPrintable(w.feedbackDock()->applyHint()));
    // Another segment, with it chosen: Return applies.
    w.presenter()->select(30, 49);
    QVERIFY(w.feedbackDock()->applyEnabled());
    QVERIFY(!w.feedbackDock()->applyHint().contains("overlaps"));
    pressReturn(w);
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    QCOMPARE(feedbackOnLatest(w), std::size_t{2});
    // Undone, the item may be given again.
    w.undoStack().undo();
    QCOMPARE(feedbackOnLatest(w), std::size_t{1});
    w.feedbackDock()->setOperator(3, "inc");
    QVERIFY(w.feedbackDock()->applyEnabled());
  }

  // Played back from the start (Home), the path is drawn up to the playback's step, and the
  // selected segment stays in sight: its band is the run's own steps.
  void theSelectionStaysInSightAfterHome() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::activate(w);
    QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
    const core::RunRecord* r = w.presenter()->shownRun();
    QVERIFY(r && r->trace.size() > 60);
    w.presenter()->select(40, 59);
    w.action(ui::Command::PlaybackStart)->trigger();
    QApplication::processEvents();
    const ui::Scene& sc = w.worldView()->scene();
    QVERIFY(sc.path.size() < 40);
    QCOMPARE(sc.sel_first, 40);
    QCOMPARE(sc.sel_last, 59);
    QCOMPARE(sc.sel_poses.size(), std::size_t{20});
    QCOMPARE(sc.sel_poses.front().x, r->trace[40].x);
    QCOMPARE(sc.sel_poses.back().y, r->trace[59].y);
    w.presenter()->select(-1, -1);
    QVERIFY(w.worldView()->scene().sel_poses.empty());
  }

  // Selecting a segment says what it is for on the run shown: a correction on the latest
  // practice run, a take-over on an older run with its full trace, nothing on a run that keeps
  // only its path.
  void theSelectionMessageSaysWhatTheSegmentIsFor() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    activate(w);
    const core::History& h = w.teaching().history();
    const int latest = h.latestPractice()->id;
    w.presenter()->select(5, 40);
    QVERIFY2(w.statusBar()->currentMessage().endsWith("(1.2 s): choose a correction, then Apply (Return)."),
             qPrintable(w.statusBar()->currentMessage()));
    const auto full = std::find_if(h.runs.rbegin() + 1, h.runs.rend(), [](const auto& r) { return r.full_trace; });
    const auto path_only = std::find_if(h.runs.begin(), h.runs.end(), [](const auto& r) { return !r.full_trace; });
    QVERIFY(full != h.runs.rend() && path_only != h.runs.end());
    QVERIFY(w.showRunId(full->id, 0));
    w.presenter()->select(5, 40);
    QVERIFY2(w.statusBar()->currentMessage().endsWith(
                 QString(": Take over here (Ctrl+H) demonstrates it; feedback goes on the latest practice run (#%1).").arg(latest)),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.showRunId(path_only->id, 0));
    w.presenter()->select(5, 40);
    QVERIFY2(w.statusBar()->currentMessage().endsWith(
                 QString("Run #%1 keeps only its path: feedback and taking over need a recent run.").arg(path_only->id)),
             qPrintable(w.statusBar()->currentMessage()));
  }

  // At 900x600 the Feedback dock scrolls; left scrolled down to the suggestions, it comes back
  // to the segment's line and the palette when the person selects a segment.
  void selectingASegmentShowsThePalette() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    w.resize(900, 600);
    activate(w);
    QTest::keyClick(w.windowHandle(), Qt::Key_T, Qt::ControlModifier);  // suggestions fill the dock
    QTRY_VERIFY(w.feedbackDock()->suggestionCount() > 0);
    QTest::qWait(100);
    auto* scroll = w.feedbackDock()->findChild<QScrollArea*>();
    QVERIFY(scroll && scroll->verticalScrollBar()->maximum() > 0);
    scroll->verticalScrollBar()->setValue(scroll->verticalScrollBar()->maximum());
    QApplication::processEvents();
    auto* ops = w.feedbackDock()->findChild<QComboBox*>("OperatorBox");
    const auto inView = [&](QWidget* c) {
      const QRect r(c->mapTo(scroll->viewport(), QPoint(0, 0)), c->size());
      return scroll->viewport()->rect().contains(r);
    };
    QVERIFY(!inView(ops));
    w.presenter()->select(5, 40);
    QTRY_VERIFY(inView(ops));
    QVERIFY(inView(w.feedbackDock()->findChild<QLabel*>("SegmentText")));
    // The same when a demonstration begins: the dock's first line says the palette waits.
    w.presenter()->select(-1, -1);
    QTest::qWait(100);
    scroll->verticalScrollBar()->setValue(scroll->verticalScrollBar()->maximum());
    QApplication::processEvents();
    QVERIFY(!inView(w.feedbackDock()->findChild<QLabel*>("SegmentText")));
    w.action(ui::Command::Demonstrate)->trigger();
    QTRY_VERIFY(inView(w.feedbackDock()->findChild<QLabel*>("SegmentText")));
    QVERIFY2(w.feedbackDock()->segmentText().startsWith("Demonstrating"), qPrintable(w.feedbackDock()->segmentText()));
  }

  // The scripted teacher's suggestions on the example's last run: each with its reason,
  // loaded into the palette (segment, correction, preview) and applied by the same Return.
  void suggestionsAreAppliedLikeAnyFeedback() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    activate(w);
    const core::RunRecord* run = w.teaching().history().latestPractice();
    QCOMPARE(w.presenter()->shownRun(), run);
    QTest::keyClick(w.windowHandle(), Qt::Key_T, Qt::ControlModifier);  // Suggest feedback
    QApplication::processEvents();
    const auto suggestions = w.presenter()->suggestions();
    QVERIFY(w.statusBar()->currentMessage().contains("for run #" + QString::number(run->id)));
    QVERIFY(!suggestions.empty());
    QCOMPARE(w.feedbackDock()->suggestionCount(), static_cast<int>(suggestions.size()));
    const sim::Teacher teacher(w.teaching().arena().track());
    const auto items = teacher.critique(w.teaching().view(*run));
    QCOMPARE(suggestions.size(), items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      QVERIFY(suggestions[i].item == items[i]);
      QVERIFY(!suggestions[i].reason.empty());
    }
    // Ignored, nothing happens; loaded, it is the palette's item with its preview.
    QCOMPARE(feedbackOnLatest(w), std::size_t{0});
    // A person's click on the first suggestion, as the X server delivers it to the list.
    auto* list = w.feedbackDock()->findChild<QListWidget*>("SuggestionList");
    QVERIFY(list && list->isVisible());
    list->scrollToItem(list->item(0));
    QApplication::processEvents();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0)).center());
    QApplication::processEvents();
    QCOMPARE(w.presenter()->selection(), std::make_pair(items[0].first, items[0].last));
    QVERIFY(*w.presenter()->applicableItem() == items[0]);
    QVERIFY(w.statusBar()->currentMessage().startsWith("Loaded the suggestion"));
    QVERIFY(!w.worldView()->scene().ghost.empty());
    // Its segment and preview in sight, zoomed in on (a few pixels long in the whole track's view).
    const ui::ViewTransform& v = w.worldView()->transform();
    for (const sim::Vec2& g : w.worldView()->scene().ghost) QVERIFY(w.worldView()->inSight(g.x, g.y));
    const double framed = std::min((std::min(v.width, v.height) - 2 * ui::kFitMarginPx) / ui::WorldView::kSelectionSpanM,
                                   ui::WorldView::kSelectionPxPerM * w.worldView()->devicePixelRatio());
    QVERIFY2(v.scale >= framed - 1e-9, qPrintable(QString::number(v.scale)));
    pressReturn(w);
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    QCOMPARE(feedbackOnLatest(w), std::size_t{1});
    QVERIFY(w.teaching().history().latestPractice()->feedback[0].item == items[0]);
    // Recorded as the teacher's suggestion, taken as suggested, with the time it was given.
    QVERIFY(w.teaching().history().latestPractice()->feedback[0].suggested);
    QCOMPARE(core::utcTimeProblem(w.teaching().history().latestPractice()->feedback[0].given_at), std::string());
    // The message counts the points and says where a full-track run's points went.
    const QString applied = w.statusBar()->currentMessage();
    const int n = items[0].last - items[0].first + 1;
    QVERIFY2(applied.contains(QRegularExpression(QString(" applied: %1 points: [0-9]+ to [a-z]+").arg(n))) ||
                 applied.contains(QRegularExpression(QString(" applied: %1 points added to the [a-z ]+ dataset$").arg(n))),
             qPrintable(applied));
    QVERIFY2(applied.size() <= 130, qPrintable(applied));  // the status bar of a 900 px window
    // The choice is spent: the next segment needs a correction of its own.
    QCOMPARE(w.feedbackDock()->operatorId(), ui::FeedbackDock::kNoChoice);
    QVERIFY(!w.feedbackDock()->applyEnabled());  // not twice
    // Clicked again, it says so instead of asking for an Apply that cannot happen.
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0)).center());
    QApplication::processEvents();
    QVERIFY(w.statusBar()->currentMessage().contains("already applied"));
    QVERIFY(!w.feedbackDock()->applyEnabled());
    // Edited: the same segment with another correction is a new item, and the person's own.
    w.feedbackDock()->setOperator(-1);
    QVERIFY(w.feedbackDock()->applyEnabled());
    pressReturn(w);
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    QCOMPARE(feedbackOnLatest(w), std::size_t{2});
    QVERIFY(!w.teaching().history().latestPractice()->feedback[1].suggested);
    w.undoStack().undo();
    w.undoStack().undo();
    QCOMPARE(feedbackOnLatest(w), std::size_t{0});
  }

  // A suggestion clicked and not applied, then a segment the person drags: the suggestion's
  // correction does not carry over to it (one reflex Return would apply the teacher's
  // correction to other steps). A correction the person chose since is theirs, and stays.
  void aSegmentOfYourOwnLetsTheSuggestionGo() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    activate(w);
    w.presenter()->suggest();
    const auto suggestions = w.presenter()->suggestions();
    QVERIFY(!suggestions.empty());
    const core::FeedbackItem s = suggestions[0].item;
    auto* list = w.feedbackDock()->findChild<QListWidget*>("SuggestionList");
    const auto clickFirst = [&] {
      list->scrollToItem(list->item(0));
      QApplication::processEvents();
      QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0)).center());
      QApplication::processEvents();
    };
    clickFirst();
    QCOMPARE(w.feedbackDock()->markedSuggestion(), 0);
    QVERIFY(*w.presenter()->applicableItem() == s);
    // Another stretch of the same run, as a drag along the path reports it.
    const int n = static_cast<int>(w.presenter()->shownRun()->trace.size());
    const auto [a, b] = s.first >= 40 ? std::make_pair(5, 35) : std::make_pair(s.last + 5, std::min(n - 1, s.last + 35));
    emit w.worldView()->selectionChanged(a, b);
    QCOMPARE(w.presenter()->selection(), std::make_pair(a, b));
    QCOMPARE(w.feedbackDock()->operatorId(), ui::FeedbackDock::kNoChoice);
    QCOMPARE(w.feedbackDock()->markedSuggestion(), -1);
    QVERIFY(!w.feedbackDock()->applyEnabled());
    QVERIFY2(!w.feedbackDock()->applyHint().contains("Return applies"), qPrintable(w.feedbackDock()->applyHint()));
    pressReturn(w);
    w.waitIdle();
    QCOMPARE(feedbackOnLatest(w), std::size_t{0});
    // Loaded again and edited: the edited correction is the person's choice.
    clickFirst();
    QCOMPARE(w.presenter()->selection(), std::make_pair(s.first, s.last));
    const int own = s.credit ? 0 : -1;
    QVERIFY(w.feedbackDock()->setOperator(own, own == 0 ? "cw" : ""));
    emit w.worldView()->selectionChanged(a, b);
    QCOMPARE(w.feedbackDock()->operatorId(), own);
    QVERIFY(w.feedbackDock()->applyHint().contains(QString("Return applies it to steps %1–%2").arg(a).arg(b)));
  }
};

static uitest::Register<RunPresenterTest> registered_run_presenter("run_presenter");
#include "run_presenter_test.moc"
