// The window's layout: the docks as its size changes (ui/main_window_layout.cpp; Qt gives a
// change of the window's size to the central world view alone, so the window shares it out
// itself), and the world view of the course chosen.
#include <QDockWidget>
#include <QTest>

#include "ui/feedback_dock.h"
#include "sim/teaching.h"
#include "ui/world_view.h"
#include "ui_test.h"

using namespace scaffold;

class MainWindowLayoutTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  // Made small and then large again, the window gives the Feedback dock back a usable width
  // (Qt squeezes side docks and gives the regained room to the central widget only).
  void sideDocksRegainTheirWidthWhenTheWindowGrowsAgain() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::showAt(w, 900, 600);
    const int start = w.feedbackDock()->width();
    QVERIFY2(start >= 240, qPrintable(QString::number(start)));
    w.resize(400, 300);
    QTest::qWait(100);
    QVERIFY(w.feedbackDock()->width() < 200);  // squeezed
    w.resize(900, 600);
    QTRY_VERIFY2(w.feedbackDock()->width() >= 240, qPrintable(QString::number(w.feedbackDock()->width())));
    QTRY_VERIFY(w.findChild<QDockWidget*>("HistoryDock")->width() >= 150);
  }

  // Started at 1280 x 800 and made 900 x 600, the docks shrink as a first start at 900 x 600
  // would have made them (Feedback 27 % of the width, at least 240 px; Run history 17 %, at
  // least 150 px; the bottom docks 31 % of the height, at least 150 px), and the world view
  // keeps its share; they had kept their widths and left the view 325 px wide.
  void docksShrinkWithTheWindow() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::showAt(w, 1280, 800);
    auto* history = w.findChild<QDockWidget*>("HistoryDock");
    QTRY_VERIFY2(w.feedbackDock()->width() >= 330, qPrintable(QString::number(w.feedbackDock()->width())));
    QVERIFY2(history->width() >= 210, qPrintable(QString::number(history->width())));
    w.resize(900, 600);
    QTRY_VERIFY2(w.feedbackDock()->width() <= 250, qPrintable(QString::number(w.feedbackDock()->width())));
    QTRY_VERIFY2(history->width() <= 160, qPrintable(QString::number(history->width())));
    auto* playback = w.findChild<QDockWidget*>("PlaybackDock");
    QTRY_VERIFY2(playback->height() <= 200, qPrintable(QString::number(playback->height())));
    QVERIFY2(w.worldView()->width() >= 450, qPrintable(QString::number(w.worldView()->width())));
    // Grown again, the side docks get a first start's widths back, and the bottom ones grow.
    const int low = playback->height();
    w.resize(1280, 800);
    QTRY_VERIFY2(playback->height() > low + 10, qPrintable(QString::number(playback->height())));
    QTRY_VERIFY2(w.feedbackDock()->width() >= 330, qPrintable(QString::number(w.feedbackDock()->width())));
    w.resize(900, 600);
    QTRY_VERIFY(w.feedbackDock()->width() <= 250);
    // A dock the person widened keeps its share of the window, not the first start's width.
    w.resize(1280, 800);
    w.resizeDocks({history}, {400}, Qt::Horizontal);
    QTRY_VERIFY(history->width() >= 390);
    const int widened = history->width();
    w.resize(900, 600);
    QTRY_VERIFY2(history->width() <= widened * 900 / 1280 + 5, qPrintable(QString::number(history->width())));
    QVERIFY2(history->width() >= 240, qPrintable(QString::number(history->width())));  // the first start's: 153
  }

  // Choosing a course brings it into sight when the view was zoomed elsewhere; one in sight
  // leaves the view as it is.
  void theChosenCourseComesIntoSight() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::showAt(w, 1280, 800);
    ui::WorldView* view = w.worldView();
    const sim::Track& track = w.teaching().arena().track();
    const sim::Region* right = track.region("right");
    QVERIFY(right);
    const sim::Pose end = track.poseAt(right->to);
    w.setCourse(core::CourseId::full());
    for (int i = 0; i < 12; ++i) view->zoomBy(1.25);  // close in on the centre of the track
    QVERIFY(!view->inSight(end.x, end.y));
    w.setCourse(core::CourseId::region("right"));
    QVERIFY(view->inSight(end.x, end.y));
    // The whole track is in sight now: choosing another region moves nothing.
    const ui::ViewTransform fitted = view->transform();
    w.setCourse(core::CourseId::region("left"));
    QCOMPARE(view->transform().scale, fitted.scale);
    QCOMPARE(view->transform().cx, fitted.cx);
  }
};

static uitest::Register<MainWindowLayoutTest> registered_main_window_layout("main_window_layout");
#include "main_window_layout_test.moc"
