// The world view: a held key's auto-repeat is not a press, and the view follows the robot
// (when following is on) and goes back to where it was afterwards.
#include "ui/world_view.h"

#include <QSignalSpy>

#include "sim/track.h"
#include "ui_test.h"

using namespace scaffold;

class WorldViewTest : public QObject {
  Q_OBJECT
 private slots:
  void autoRepeatIsNotAPress() {
    ui::WorldView view;
    QSignalSpy keys(&view, &ui::WorldView::teleopKey);
    uitest::key(&view, Qt::Key_Up);
    for (int i = 0; i < 10; ++i) uitest::key(&view, Qt::Key_Up, true);  // a held key's repeats
    uitest::key(&view, Qt::Key_Space);
    QCOMPARE(keys.count(), 2);
    QCOMPARE(keys.at(0).at(0).toInt(), static_cast<int>(Qt::Key_Up));
    QCOMPARE(keys.at(1).at(0).toInt(), static_cast<int>(Qt::Key_Space));
  }

  void followsTheRobotAndReturns() {
    const sim::Track track = sim::Track::load(uitest::trackPath());
    ui::WorldView view;
    view.resize(600, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setTrack(&track);
    view.fitView();
    const ui::ViewTransform fitted = view.transform();
    view.scene().robot = sim::Pose{track.samples()[40].p.x, track.samples()[40].p.y, 0};
    view.setFollowing(true);
    QVERIFY(view.following());
    view.redraw();
    QCOMPARE(view.transform().cx, view.scene().robot->x);
    QCOMPARE(view.transform().cy, view.scene().robot->y);
    // Zoomed in to about 12 m across the view's smaller side (400 px), never out.
    QVERIFY(view.transform().scale >= std::max(fitted.scale, 400 / 12.0) - 1e-9);
    view.setFollowing(false);
    QCOMPARE(view.transform().cx, fitted.cx);
    QCOMPARE(view.transform().scale, fitted.scale);
    // Following off (View > Follow robot): a demonstration leaves the view where it is.
    view.setFollowEnabled(false);
    view.setFollowing(true);
    QVERIFY(!view.following());
    view.redraw();
    QCOMPARE(view.transform().cx, fitted.cx);
  }
};

static uitest::Register<WorldViewTest> reg("world_view");
#include "world_view_test.moc"
