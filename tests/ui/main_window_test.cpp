// The main window on a real X display: teaching steps with routing and exact undo, the layout
// at small and usual sizes (widget geometry: nothing overlaps, nothing is elided or hidden
// behind an extension button) and as it was left, the analysis views. Session files and the
// example: main_window_files_test.cpp.
#include <QScreen>
#include <QAbstractButton>
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QTimer>
#include <QScrollArea>
#include <QStatusBar>
#include <QTableWidget>
#include <QTabBar>
#include <QToolBar>
#include <QtCharts/QChartView>
#include <fstream>
#include <opencv2/videoio.hpp>

#include <QScrollArea>
#include <QScrollBar>

#include "core/session.h"
#include "sim/evaluation.h"
#include "sim/support_map.h"
#include "ui/camera_panel.h"
#include "ui/evaluate_view.h"
#include "ui/feedback_dock.h"
#include "ui/learning_curve_view.h"
#include "ui/playback_dock.h"
#include "ui/recent_files.h"
#include "ui/run_presenter.h"
#include "ui/selection_view.h"
#include "ui/world_view.h"
#include "ui/teleop_loop.h"
#include "ui/teaching_commands.h"
#include "ui_test.h"

using namespace scaffold;
using uitest::taught;
using uitest::trackPath;

namespace {
QRect inWindow(const QWidget* w, const QWidget* win) { return QRect(w->mapTo(win, QPoint(0, 0)), w->size()); }

// Problems of the window's layout as it is now: overlapping docks, toolbars and centre;
// labels, buttons and combo boxes smaller than their text; dock titles or tabs cut off;
// toolbar items behind the extension button.
// A widget the person can see: shown, and not a tab behind another (Qt moves those out of the
// window rather than hiding them).
bool onScreen(const QWidget* w) { return w->isVisible() && !w->visibleRegion().isEmpty(); }

QStringList layoutProblems(QMainWindow& win, bool docks_may_scroll) {
  QStringList bad;
  std::vector<std::pair<QString, QRect>> areas{{"centre", inWindow(win.centralWidget(), &win)}};
  for (QDockWidget* d : win.findChildren<QDockWidget*>())
    if (onScreen(d) && !d->isFloating()) areas.push_back({d->objectName(), inWindow(d, &win)});
  for (QToolBar* t : win.findChildren<QToolBar*>())
    if (t->isVisible()) areas.push_back({t->objectName(), inWindow(t, &win)});
  for (std::size_t i = 0; i < areas.size(); ++i) {
    if (!win.rect().contains(areas[i].second)) bad << areas[i].first + " outside the window";
    for (std::size_t j = i + 1; j < areas.size(); ++j)
      if (areas[i].second.intersects(areas[j].second)) bad << areas[i].first + " overlaps " + areas[j].first;
  }
  for (QToolBar* t : win.findChildren<QToolBar*>())
    for (QWidget* ext : t->findChildren<QWidget*>("qt_toolbar_ext_button"))
      if (ext->isVisible()) bad << t->objectName() + " hides items behind its extension button";
  for (QDockWidget* d : win.findChildren<QDockWidget*>()) {
    if (!onScreen(d) || d->isFloating()) continue;
    const int title = d->fontMetrics().horizontalAdvance(d->windowTitle());
    if (d->width() < title + 40) bad << d->objectName() + " is too narrow for its title";
  }
  for (QTabBar* tabs : win.findChildren<QTabBar*>()) {
    if (!tabs->isVisible()) continue;
    int sum = 0;
    for (int i = 0; i < tabs->count(); ++i) {
      sum += tabs->tabRect(i).width();
      if (tabs->tabRect(i).width() < tabs->fontMetrics().horizontalAdvance(tabs->tabText(i)))
        bad << "tab " + tabs->tabText(i) + " is cut";
    }
    if (sum > tabs->width()) bad << "the tabs " + tabs->tabText(0) + "... do not all fit";
  }
  const auto visibleInWindow = [&](QWidget* w) { return onScreen(w) && w->window() == &win; };
  for (QLabel* l : win.findChildren<QLabel*>()) {
    if (!visibleInWindow(l) || l->text().isEmpty() || l->pixmap().cacheKey() != 0) continue;
    const bool cut = l->wordWrap() ? l->height() < l->heightForWidth(l->width()) : l->width() < l->minimumSizeHint().width();
    if (cut) bad << "label \"" + l->text().left(40) + "\" is cut (" + QString("%1x%2").arg(l->width()).arg(l->height()) + ")";
  }
  for (QAbstractButton* b : win.findChildren<QAbstractButton*>()) {
    if (!visibleInWindow(b) || b->text().isEmpty()) continue;
    if (b->width() < b->sizeHint().width()) bad << "button \"" + b->text() + "\" is cut";
  }
  for (QComboBox* c : win.findChildren<QComboBox*>())
    if (visibleInWindow(c) && c->width() < c->minimumSizeHint().width()) bad << "combo box " + c->objectName() + " is cut";
  // A dock whose content does not fit shows a scroll bar: part of it is out of sight.
  for (QScrollArea* a : win.findChildren<QScrollArea*>()) {
    if (!visibleInWindow(a) || !a->widget()) continue;
    const int over = a->widget()->height() - a->viewport()->height();
    if (!docks_may_scroll && a->verticalScrollBar()->isVisible() && over > 0)
      bad << QString("%1 scrolls (%2 px out of sight)").arg(a->parentWidget()->objectName()).arg(over);
  }
  return bad;
}

// The chart texts QtCharts shortened with "..." (or "…") because they did not fit.
QStringList elidedChartTexts(QWidget* view) {
  QStringList out;
  for (QChartView* cv : view->findChildren<QChartView*>())  // a chart hidden in a narrow dock is not read
    for (QGraphicsItem* it : cv->scene()->items())
      if (auto* t = dynamic_cast<QGraphicsTextItem*>(it); cv->isVisible() && t && t->isVisible() && (t->toPlainText().contains("...") || t->toPlainText().contains(QChar(0x2026))))
        out << t->toPlainText();
  return out;
}
}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  void startsShowsTrackAndQuits() {
    ui::MainWindow w(sim::Teaching::onTrack(trackPath()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.worldView()->scene().track != nullptr);
    QCOMPARE(w.teaching().learner().datasetCount(), 6);
    QVERIFY(w.windowTitle().startsWith("Scaffold"));
    // The first words point a newcomer to the example.
    QVERIFY2(w.statusBar()->currentMessage().contains("Open example"), qPrintable(w.statusBar()->currentMessage()));
    w.action(ui::Command::Quit)->trigger();
    QVERIFY(!w.isVisible());
  }

  void feedbackIsRoutedAndUndoRestoresExactly() {
    ui::MainWindow w(taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    std::vector<core::Dataset> before;
    for (int j = 0; j < 6; ++j) before.push_back(w.teaching().learner().dataset(j));
    const core::Obs probe = core::Obs::Constant(0.3);
    const core::Act predicted = w.teaching().learner().predict(0, probe).a;
    w.setCourse(core::CourseId::region("left"));
    w.practice();
    const core::RunRecord* run = w.teaching().history().latestPractice();
    QVERIFY(run);
    QCOMPARE(run->policy, std::string("left"));
    w.applyFeedback({0, 19, false, 7, 1});
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    QCOMPARE(w.teaching().learner().dataset(0).size(), before[0].size() + 20);
    QCOMPARE(w.teaching().learner().dataset(0).points.back().origin.op, 7);
    QVERIFY(w.isWindowModified());
    // Undo twice (feedback, practice run) from the menu: datasets and predictions as before,
    // and the status bar says what was undone.
    w.action(ui::Command::Undo)->trigger();
    QVERIFY2(w.statusBar()->currentMessage().contains("Undone: 7 Adjust turn"), qPrintable(w.statusBar()->currentMessage()));
    w.action(ui::Command::Undo)->trigger();
    QVERIFY(w.statusBar()->currentMessage().contains("Undone: Practice run"));
    for (int j = 0; j < 6; ++j) QVERIFY(w.teaching().learner().dataset(j) == before[static_cast<std::size_t>(j)]);
    QVERIFY(w.teaching().learner().predict(0, probe).a == predicted);
    w.action(ui::Command::Redo)->trigger();
    QVERIFY(w.statusBar()->currentMessage().contains("Redone: Practice run"));
    w.undoStack().redo();
    QCOMPARE(w.teaching().learner().dataset(0).size(), before[0].size() + 20);
    // Save, and a bad file keeps the current session.
    const QString path = QDir::temp().filePath("scaffold_ui_test_session.json");
    QVERIFY(w.saveSessionTo(path));
    QVERIFY(!w.isWindowModified());
    QCOMPARE(core::loadSession(path.toStdString()).datasets[0].size(), before[0].size() + 20);
    std::ofstream(QDir::temp().filePath("scaffold_ui_bad.json").toStdString()) << "{\"format\": 1}";
    uitest::answerDialog([](QWidget* top) {
      auto* box = qobject_cast<QMessageBox*>(top);
      if (box) box->accept();
      return box != nullptr;
    });
    QVERIFY(!w.openSession(QDir::temp().filePath("scaffold_ui_bad.json")));
    QCOMPARE(w.teaching().learner().dataset(0).size(), before[0].size() + 20);
    // With unsaved work, opening (File > Open, a recent file) asks about it only once the
    // file has opened: a broken file is reported, and nothing is asked.
    w.practice();
    QVERIFY(w.isWindowModified());
    QStringList seen;
    uitest::answerDialog([&seen](QWidget* top) {
      auto* box = qobject_cast<QMessageBox*>(top);
      if (box) seen << box->windowTitle(), box->accept();
      return box != nullptr;
    });
    QVERIFY(!w.openSession(QDir::temp().filePath("scaffold_ui_bad.json"), true));
    QCOMPARE(seen, QStringList{"Cannot open session"});
    QVERIFY(w.isWindowModified());
  }

  // A take-over's Keep / Discard bar fits the world view's column as it is: the side docks,
  // widened by the person, keep their widths while it asks and after it has gone.
  void theTakeOverBarLeavesTheSideDocksTheirWidth() {
    ui::MainWindow w(taught(), {});
    uitest::showAt(w, 900, 600);
    uitest::activate(w);
    auto* h = w.findChild<QDockWidget*>("HistoryDock");
    w.resizeDocks({h}, {300}, Qt::Horizontal);
    QTest::qWait(50);
    const int history = h->width(), feedback = w.feedbackDock()->width();
    QVERIFY2(history >= 290, qPrintable(QString::number(history)));
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    w.presenter()->select(12, 41);
    w.action(ui::Command::DemonstrateHere)->trigger();
    uitest::key(w.worldView(), Qt::Key_Left);
    QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= 10);
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(w.commands()->demoPending());
    QTest::qWait(50);
    QCOMPARE(h->width(), history);
    QCOMPARE(w.feedbackDock()->width(), feedback);
    w.action(ui::Command::DiscardDemo)->trigger();
    QTest::qWait(50);
    QCOMPARE(h->width(), history);
    // Discarded, the take-over leaves its segment selected, to try again or to correct it.
    QCOMPARE(w.presenter()->selection(), std::make_pair(12, 41));
  }

  // The layout is kept per screen size: one arranged on another screen is not restored here.
  // The docks come back at the sizes they were left at, and the window inside the screen.
  // Restored before the window was shown, the sizes were lost: the docks got Qt's defaults
  // (the world view squeezed to a strip), and so on every later start.
  void theDocksComeBackAtTheirSizes() {
    QSize history, feedback, playback;
    {
      ui::MainWindow w(taught(), {});
      // The whole screen, at its top: without a window manager, Qt put such a window back 20 px
      // lower, its bottom off the screen.
      const QRect avail = w.screen()->availableGeometry();
      w.move(avail.topLeft());
      uitest::showAt(w, avail.width(), avail.height());
      QTest::qWait(100);
      auto* h = w.findChild<QDockWidget*>("HistoryDock");
      auto* p = w.findChild<QDockWidget*>("PlaybackDock");
      w.resizeDocks({h}, {190}, Qt::Horizontal);
      w.resizeDocks({p}, {170}, Qt::Vertical);
      QTest::qWait(100);
      history = h->size(), feedback = w.findChild<QDockWidget*>("FeedbackDock")->size(), playback = p->size();
      QVERIFY(w.close());
    }
    ui::MainWindow w(taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTest::qWait(100);
    QTRY_COMPARE(w.findChild<QDockWidget*>("HistoryDock")->size(), history);
    QCOMPARE(w.findChild<QDockWidget*>("FeedbackDock")->size(), feedback);
    QCOMPARE(w.findChild<QDockWidget*>("PlaybackDock")->size(), playback);
    QVERIFY2(w.screen()->availableGeometry().contains(w.frameGeometry()),
             qPrintable(QString("frame at %1,%2 %3x%4").arg(w.frameGeometry().x()).arg(w.frameGeometry().y())
                            .arg(w.frameGeometry().width()).arg(w.frameGeometry().height())));
  }

  void theLayoutIsKeptPerScreenSize() {
    QSize avail;
    {
      ui::MainWindow w(taught(), {});
      uitest::showAt(w, 700, 500);
      avail = w.screen()->availableGeometry().size();
      QVERIFY(w.close());
    }
    QSettings s;
    const QString here = QString("window/%1x%2/").arg(avail.width()).arg(avail.height());
    QVERIFY(s.contains(here + "geometry") && s.contains(here + "state"));
    // Moved to another screen size's key: a new window starts with the default layout.
    s.setValue("window/640x480/geometry", s.value(here + "geometry"));
    s.remove(here + "geometry");
    ui::MainWindow w(taught(), {});
    QCOMPARE(w.size(), QSize(std::min(1280, avail.width()), std::min(820, avail.height())));
    s.setValue(here + "geometry", s.value("window/640x480/geometry"));
    ui::MainWindow again(taught(), {});
    QCOMPARE(again.size(), QSize(700, 500));
  }

  // Below 1280x800 a dock may scroll rather than shrink its charts below readability
  // (docs/workstation.md); at 1280x800 every dock shows all of its content.
  // At 1280x800 the Feedback dock with the example's suggestions shows all of it unscrolled.
  // Its content had been as tall as its wrapped texts at the dock's minimum width, 23 px more
  // than the dock, and 80 px more than the content at the dock's width: it scrolled, with
  // blank space under the suggestions.
  void theFeedbackDockFitsTheExamplesSuggestionsAt1280x800() {
    ui::MainWindow w(scaffold::sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    uitest::showAt(w, 1280, 800);
    w.presenter()->suggest();
    QTest::qWait(100);
    QApplication::processEvents();
    QVERIFY(w.feedbackDock()->suggestionCount() > 0);
    auto* scroll = w.feedbackDock()->findChild<QScrollArea*>();
    QVERIFY(scroll);
    QCOMPARE(scroll->verticalScrollBar()->maximum(), 0);
    // Nor is the content taller than what it holds: the suggestions' hint is its last line.
    QLabel* hint = nullptr;
    for (QLabel* l : scroll->widget()->findChildren<QLabel*>())
      if (l->text().startsWith("Click one to load it")) hint = l;
    QVERIFY(hint && hint->isVisible());
    QVERIFY2(scroll->widget()->minimumSizeHint().height() <= hint->geometry().bottom() + 40,
             qPrintable(QString("%1 for %2").arg(scroll->widget()->minimumSizeHint().height()).arg(hint->geometry().bottom())));
  }

  void layoutFitsAt900x600() { checkLayout(900, 600, true); }
  void layoutFitsAt1280x800() { checkLayout(1280, 800, false); }
  // Docked below the world view, the camera shows its whole image (the ground and the
  // borders are in its lower part), not a wide top slice of it with a scroll bar.
  void cameraImageIsWholeWhenDocked() {
    for (const QSize size : {QSize(900, 600), QSize(1280, 800)}) {
      ui::MainWindow w(taught(), {});
      uitest::showAt(w, size.width(), size.height());
      w.setCourse(core::CourseId::full());
      w.practice();
      w.findChild<QDockWidget*>("CameraDock")->raise();
      QTest::qWait(50);
      w.cameraPanel()->setStep(30);
      QApplication::processEvents();
      const QRect img = w.cameraPanel()->imageRect();
      const QRect seen = w.cameraPanel()->visibleRegion().boundingRect();
      QVERIFY2(!img.isEmpty() && seen.contains(img),
               qPrintable(QString("%1x%2: image %3,%4 %5x%6 seen %7,%8 %9x%10").arg(size.width()).arg(size.height())
                              .arg(img.x()).arg(img.y()).arg(img.width()).arg(img.height())
                              .arg(seen.x()).arg(seen.y()).arg(seen.width()).arg(seen.height())));
      QVERIFY2(img.height() >= 0.8 * seen.height(), qPrintable(QString("image %1 px high of %2").arg(img.height()).arg(seen.height())));
    }
  }

  // The charts of Evaluate and Learning curve, docked at their default size, show whole
  // axis labels and titles.
  void chartsAreReadableDocked() {
    for (const QSize size : {QSize(1280, 820), QSize(900, 600)}) {
      uitest::freshSettings();
      ui::MainWindow w(taught(), {});
      uitest::showAt(w, size.width(), size.height());
      for (const char* r : {"left", "straight"}) {
        w.setCourse(core::CourseId::region(r));
        w.practice();
      }
      for (int i : {0, 1}) {
        QVERIFY(w.evaluateView()->start(i, 2, 1));
        w.evaluateView()->waitIdle();
      }
      QTRY_COMPARE(w.evaluateView()->rows().size(), std::size_t{2});
      for (const char* v : {"evaluate", "learning"}) {
        w.dock(v)->raise();
        QTest::qWait(200);
        QApplication::processEvents();
        QWidget* view = QString(v) == "evaluate" ? static_cast<QWidget*>(w.evaluateView()) : w.learningCurveView();
        const QStringList cut = elidedChartTexts(view);
        QVERIFY2(cut.isEmpty(), qPrintable(QString("%1 at %2x%3: %4").arg(v).arg(size.width()).arg(size.height()).arg(cut.join(" | "))));
        // Each Evaluate chart keeps a plot tall enough for its bars and at least two labelled
        // ticks (a legend below the speed chart once left it a strip with one label).
        if (QString(v) == "evaluate")
          for (QChartView* cv : view->findChildren<QChartView*>())
            if (cv->isVisible()) QTRY_VERIFY2(cv->chart()->plotArea().height() >= 60,  // laid out once the dock is in front
                     qPrintable(QString("%1 at %2x%3: plot %4 px tall").arg(cv->chart()->title()).arg(size.width())
                                    .arg(size.height()).arg(cv->chart()->plotArea().height())));
      }
    }
  }

  void analysisViews() {
    ui::MainWindow w(taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setCourse(core::CourseId::region("left"));
    w.practice();
    const core::RunRecord run = *w.teaching().history().latestPractice();
    const sim::Track& track = w.teaching().arena().track();
    ui::EvaluateView* ev = w.evaluateView();
    QVERIFY(ev->targets()[0].policy == core::PolicyId::dataset(0));
    QVERIFY(ev->start(0, 3, 5));
    ev->waitIdle();
    QTRY_VERIFY(!ev->running());
    QCOMPARE(ev->rows().size(), std::size_t{1});
    const sim::Summary direct = sim::summarize(sim::evaluatePolicy(track, w.teaching().learner(), core::PolicyId::dataset(0),
                                                                   sim::courseFor(track, core::CourseId::region("left")), 3, 5, 1));
    QCOMPARE(ev->rows()[0].summary.completion_mean, direct.completion_mean);
    QCOMPARE(ev->rows()[0].summary.speed_mean, direct.speed_mean);
    QVERIFY(ev->start(3, 400, 1));
    ev->cancel();
    ev->waitIdle();
    QTRY_VERIFY(!ev->running());
    QCOMPARE(ev->rows().size(), std::size_t{1});
    const int other = ev->addTrackTarget(QString::fromStdString(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/tight.json"));
    QVERIFY(other >= 0);
    QCOMPARE(ev->addTrackTarget(QDir::temp().filePath("scaffold_no_such_track.json")), -1);
    QCOMPARE(w.learningCurveView()->pointCount(), 1);
    int left = 0;
    for (const auto& s : run.trace) left += s.selected == 0;
    QCOMPARE(w.selectionView()->count(0), left);
    QVERIFY(w.selectionView()->legend().startsWith("dark: steps that selected"));
    // A demonstration: no policy selected anything, and the view says so (it showed "0 steps").
    QVERIFY(w.showRunId(w.teaching().history().runs.front().id, 0));
    QCOMPARE(w.selectionView()->legend(), QString("no policy drove this run (a person did): no step selected a primitive"));
    QVERIFY(w.showRunId(run.id, 0));
    // Each panel's title fits its third of the view at the view's minimum width (at 900x600
    // the titles ran into each other).
    const int third = w.selectionView()->minimumWidth() / 3;
    for (int j = 0; j < 3; ++j)
      for (const QString& line : w.selectionView()->title(j).split('\n'))
        QVERIFY2(w.selectionView()->fontMetrics().horizontalAdvance(line) <= third - 8, qPrintable(line));
    QVERIFY(w.showRunId(run.id, 30));
    w.cameraPanel()->setStep(30);
    QVERIFY(w.cameraPanel()->shownObservation().has_value());
    QVERIFY(*w.cameraPanel()->shownObservation() == run.trace[30].z);
    w.setSupportMap(true, 1.0);
    const auto m = sim::supportMap(track, w.teaching().arena().camera(), w.teaching().learner(), sim::courseFor(track, core::CourseId::full()), {});
    QVERIFY(!m.empty());
    QCOMPARE(w.worldView()->scene().support_map.size(), m.size());
    w.setSupportMap(false, 1.0);
    QVERIFY(w.worldView()->scene().support_map.empty());
    const QString video = QDir::temp().filePath("scaffold_ui_test_run.avi");
    QFile::remove(video);
    QVERIFY(w.exportVideo(video));
    cv::VideoCapture cap(video.toStdString());
    QVERIFY(cap.isOpened());
    QCOMPARE(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT)), static_cast<int>(run.trace.size()));
  }

 private:
  void checkLayout(int width, int height, bool docks_may_scroll) {
    ui::MainWindow w(taught(), {});
    uitest::showAt(w, width, height);
    QCOMPARE(w.size(), QSize(width, height));
    // With a run, a selection, its preview and the teacher's suggestions: the dock at its fullest.
    w.setCourse(core::CourseId::full());
    w.practice();
    const core::RunRecord* r = w.teaching().history().latestPractice();
    w.presenter()->select(10, 40);
    w.feedbackDock()->setOperator(7, "tighten");
    w.presenter()->suggest();
    // And an evaluation's results in the Evaluate dock, its outcome in the status bar.
    QVERIFY(w.evaluateView()->start(0, 3, 1));
    w.evaluateView()->waitIdle();
    QTRY_COMPARE(w.evaluateView()->rows().size(), std::size_t{1});
    QVERIFY2(w.statusBar()->currentMessage().contains("3 executions done: "), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.statusBar()->currentMessage().contains("complete, completion"));
    QTest::qWait(100);
    QApplication::processEvents();
    QVERIFY(r);
    // Each tab of the bottom group in front in turn (a tab behind another is not checked).
    QStringList bad;
    QDockWidget* playback = w.findChild<QDockWidget*>("PlaybackDock");
    QVERIFY(playback);
    std::vector<QDockWidget*> tabs{playback};
    for (QDockWidget* d : w.tabifiedDockWidgets(playback)) tabs.push_back(d);
    QVERIFY(tabs.size() >= 6);
    for (QDockWidget* d : tabs) {
      d->raise();
      QTest::qWait(50);
      QApplication::processEvents();
      // The evaluation's name, runs, success and completion (at 1280 px every column) in sight
      // without scrolling the table sideways.
      if (d->objectName() == "EvaluateDock") {
        auto* table = w.evaluateView()->findChild<QTableWidget*>();
        QVERIFY(table);
        // At 900 px the speed chart gives way, so the mean speed is in sight too.
        const int shown = width >= 1280 ? table->columnCount() : 5;
        if (width >= 1280 && table->horizontalScrollBar()->isVisible()) bad << "the Evaluate table scrolls sideways";
        const auto charts = w.evaluateView()->findChildren<QChartView*>();
        if (std::count_if(charts.begin(), charts.end(), [](QChartView* c) { return c->isVisible(); }) != (width >= 1280 ? 2 : 1)) bad << "Evaluate charts";
        for (int c = 0; c < shown; ++c)
          if (table->columnViewportPosition(c) + table->columnWidth(c) > table->viewport()->width())
            bad << QString("Evaluate column %1 out of sight").arg(table->horizontalHeaderItem(c)->text());
      }
      for (const QString& p : layoutProblems(w, docks_may_scroll))
        if (!bad.contains(p)) bad << p + " (" + d->objectName() + " in front)";
    }
    playback->raise();
    QVERIFY2(bad.isEmpty(), qPrintable(QString("%1x%2: %3").arg(width).arg(height).arg(bad.join("; "))));
    // The world view keeps a usable share of the window.
    QVERIFY2(w.worldView()->width() >= width * 0.35 && w.worldView()->height() >= height * 0.35,
             qPrintable(QString("world view %1x%2").arg(w.worldView()->width()).arg(w.worldView()->height())));
  }
};

static uitest::Register<MainWindowTest> registered_main_window("main_window");
#include "main_window_test.moc"
