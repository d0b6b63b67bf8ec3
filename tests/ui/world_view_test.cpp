// The world view: a held key's auto-repeat is not a press, the view follows the robot (when
// following is on) and goes back to where it was afterwards, and a drag's selection follows
// the stretch of path being dragged along.
#include "ui/world_view.h"

#include <cmath>

#include <QMouseEvent>
#include <QSignalSpy>

#include "sim/track.h"
#include "ui_test.h"

using namespace scaffold;

namespace {
// A 600 x 400 view of `track`, shown and fitted to it.
bool showFitted(ui::WorldView& view, const sim::Track& track) {
  view.resize(600, 400);
  view.show();
  if (!QTest::qWaitForWindowExposed(&view)) return false;
  view.setTrack(&track);
  view.fitView();
  return true;
}
// Fitted at 490 x 265 (the world view of a 900 x 600 window), the track's centreline as the
// shown path, one point per track sample.
bool showCentreline(ui::WorldView& view, const sim::Track& track) {
  if (!showFitted(view, track)) return false;
  view.resize(490, 265);
  if (!QTest::qWaitFor([&] { return view.transform().width == static_cast<int>(490 * view.devicePixelRatio()); })) return false;
  for (const auto& t : track.samples())
    view.scene().path.push_back({static_cast<float>(t.p.x), static_cast<float>(t.p.y), 0.f, {}, false});
  return true;
}
// Fitted, then about 11 times closer, on the track's middle.
bool showZoomedIn(ui::WorldView& view, const sim::Track& track) {
  if (!showFitted(view, track)) return false;
  for (int i = 0; i < 6; ++i) view.zoomBy(1.5);
  return true;
}
}  // namespace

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
    QVERIFY(showFitted(view, track));
    const ui::ViewTransform fitted = view.transform();
    view.scene().robot = sim::Pose{track.samples()[40].p.x, track.samples()[40].p.y, 0};
    view.setFollowing(true);
    QVERIFY(view.following());
    view.redraw();
    // Zoomed in to about 12 m across the view's smaller side (400 px), never out.
    const double scale = view.transform().scale;
    QVERIFY(scale >= std::max(fitted.scale, 400 / 12.0) - 1e-9);
    // The robot (heading along +x) 0.2 of the smaller side behind the centre: 80 px, in metres.
    QCOMPARE(view.transform().cx, view.scene().robot->x + 0.2 * 400 / scale);
    QCOMPARE(view.transform().cy, view.scene().robot->y);
    // Heading along +y: the lead turns with it.
    view.scene().robot->theta = M_PI / 2;
    view.redraw();
    QVERIFY(std::abs(view.transform().cx - view.scene().robot->x) < 1e-9);
    QVERIFY(std::abs(view.transform().cy - (view.scene().robot->y + 0.2 * 400 / scale)) < 1e-9);
    // The user's zoom while following survives a resize (the demonstration bar above the view
    // changes height at the first key); without one, the default zoom follows the size.
    view.zoomBy(2.0);
    const double zoomed = view.transform().scale;
    QCOMPARE(zoomed, 2.0 * scale);
    view.resize(view.width(), view.height() - 30);
    QApplication::processEvents();
    view.redraw();
    QCOMPARE(view.transform().scale, zoomed);
    view.resize(view.width(), view.height() + 30);
    QApplication::processEvents();
    view.setFollowing(false);
    QCOMPARE(view.transform().cx, fitted.cx);
    QCOMPARE(view.transform().scale, fitted.scale);
    // The zoom was the following view's: the view gone back to still follows the window's
    // size (a fitted whole track came back at the size it had before a resize).
    view.resize(600, 460);
    QTRY_COMPARE(view.transform().height, static_cast<int>(460 * view.devicePixelRatio()));
    QVERIFY(view.transform().scale > fitted.scale);  // fitted anew to the taller view
    view.resize(600, 400);
    QTRY_COMPARE(view.transform().height, static_cast<int>(400 * view.devicePixelRatio()));
    QCOMPARE(view.transform().scale, fitted.scale);
    // Following again (the next demonstration) starts from the zoom the person chose while
    // following, not the default: it had to be chosen again before every demonstration.
    view.setFollowing(true);
    view.redraw();
    QCOMPARE(view.transform().scale, zoomed);
    view.setFollowing(false);
    // Following off (View > Follow robot): a demonstration leaves the view where it is.
    view.setFollowEnabled(false);
    view.setFollowing(true);
    QVERIFY(!view.following());
    view.redraw();
    QCOMPARE(view.transform().cx, fitted.cx);
  }

  // After reviewing a demonstration, the view goes back to where it was; a kept one that would
  // then be out of sight (the view was zoomed in elsewhere) stays framed.
  void aKeptPathOutOfSightStaysFramedAfterItsReview() {
    const sim::Track track = sim::Track::load(uitest::trackPath());
    ui::WorldView view;
    QVERIFY(showZoomedIn(view, track));
    const ui::ViewTransform zoomed = view.transform();
    const auto& far = track.samples()[10].p;  // near the start, far outside the zoomed view
    const auto inSight = [&view](double x, double y) { return view.inSight(x, y); };
    QVERIFY(!inSight(far.x, far.y));
    for (bool keep : {false, true}) {
      view.scene().path = {{static_cast<float>(far.x), static_cast<float>(far.y), 0.f, {}, false}};
      view.reviewPath();
      QVERIFY(inSight(far.x, far.y));
      view.endReview(keep);
      if (keep) {
        QVERIFY(inSight(far.x, far.y));
      } else {
        QCOMPARE(view.transform().cx, zoomed.cx);
        QCOMPARE(view.transform().scale, zoomed.scale);
      }
    }
    // A kept path already in sight of the view before: the view goes back.
    view.fitView();
    const ui::ViewTransform fitted = view.transform();
    view.reviewPath();
    view.endReview(true);
    QCOMPARE(view.transform().cx, fitted.cx);
    QCOMPARE(view.transform().scale, fitted.scale);
  }

  // A review (the run just driven, framed) is framed again when the view gets lower, also in a
  // view the user had zoomed (the Keep/Discard bar above it grows; the path's top went under it).
  void aReviewIsFramedAgainWhenTheViewShrinks() {
    const sim::Track track = sim::Track::load(uitest::trackPath());
    ui::WorldView view;
    QVERIFY(showFitted(view, track));
    view.zoomBy(1.5);  // the user's own zoom: the view no longer follows the window's size
    // The first straight, 4 m along x: the review frames it (at least 6 m across) in 600 px.
    for (const auto& t : track.samples())
      if (t.s <= 4.0) view.scene().path.push_back({static_cast<float>(t.p.x), static_cast<float>(t.p.y), 0.f, {}, false});
    view.reviewPath();
    for (const auto& p : view.scene().path) QVERIFY(view.inSight(p.x, p.y));
    view.resize(200, 400);
    QTRY_COMPARE(view.transform().width, static_cast<int>(200 * view.devicePixelRatio()));
    for (const auto& p : view.scene().path) QVERIFY(view.inSight(p.x, p.y));
  }

  // A path out of sight is brought into it: at the same zoom if it fits there, else zoomed out
  // just enough; a path in sight leaves the view as it is.
  void aPathOutOfSightIsBroughtIntoSight() {
    const sim::Track track = sim::Track::load(uitest::trackPath());
    ui::WorldView view;
    QVERIFY(showZoomedIn(view, track));
    const ui::ViewTransform zoomed = view.transform();
    const auto& sm = track.samples();
    const auto at = [&](std::size_t i) { return ui::PathPoint{static_cast<float>(sm[i].p.x), static_cast<float>(sm[i].p.y), 0.f, {}, false}; };
    // Two steps close together near the start: they fit at this zoom, so only the centre moves.
    view.scene().path = {at(10), at(12)};
    QVERIFY(!view.inSight(sm[10].p.x, sm[10].p.y));
    view.bringPathIntoSight();
    QVERIFY(view.inSight(sm[10].p.x, sm[10].p.y) && view.inSight(sm[12].p.x, sm[12].p.y));
    QCOMPARE(view.transform().scale, zoomed.scale);
    // Already in sight: nothing moves.
    const ui::ViewTransform now = view.transform();
    view.bringPathIntoSight();
    QCOMPARE(view.transform().cx, now.cx);
    QCOMPARE(view.transform().cy, now.cy);
    // In sight but 3 px from the edge (the robot's disc and cone were cut there): moved in.
    {
      const ui::ViewTransform& t = view.transform();
      const float x = static_cast<float>(t.cx + (3 - t.width / 2.0) / t.scale), y = static_cast<float>(t.cy);
      view.scene().path = {{x, y, 0.f, {}, false}, {static_cast<float>(t.cx), y, 0.f, {}, false}};
      QVERIFY(view.inSight(x, y) && !view.inSight(x, y, ui::kFitMarginPx));
      view.bringPathIntoSight();
      QVERIFY(view.inSight(x, y, ui::kFitMarginPx - 1e-6));
    }
    // From the start to the finish: zoomed out until both ends are in sight.
    view.scene().path = {at(0), at(sm.size() / 2), at(sm.size() - 1)};
    view.bringPathIntoSight();
    // ... with the margin round them (the robot's disc and cone were cut at the edge).
    for (std::size_t i : {std::size_t{0}, sm.size() / 2, sm.size() - 1})
      QVERIFY(view.inSight(sm[i].p.x, sm[i].p.y, ui::kFitMarginPx - 1e-6));
    QVERIFY(view.transform().scale < zoomed.scale);
  }

  // A short run in the whole-track view (a region's practice run in a small window) is zoomed
  // in on, so that a segment can be dragged along it; a long one, or one already large, is not.
  void aShortPathIsZoomedInOn() {
    const sim::Track track = sim::Track::load(uitest::trackPath());
    ui::WorldView view;
    QVERIFY(showFitted(view, track));
    view.resize(490, 265);  // the world view of a 900x600 window
    QTRY_COMPARE(view.transform().width, static_cast<int>(490 * view.devicePixelRatio()));
    const ui::ViewTransform fitted = view.transform();
    for (const auto& t : track.samples())
      if (t.s <= 4.0) view.scene().path.push_back({static_cast<float>(t.p.x), static_cast<float>(t.p.y), 0.f, {}, false});
    // 4 m of straight: under a third of the view at the fit's scale.
    QVERIFY(4.0 * fitted.scale < fitted.width / 3.0);
    view.framePathIfSmall();
    const ui::ViewTransform framed = view.transform();
    // At least 6 m across the view's smaller side, less the margins: 265 px / 6 m.
    QCOMPARE(framed.scale, (framed.height - 2 * ui::kFitMarginPx) / ui::WorldView::kReviewSpanM);
    QVERIFY(framed.scale > 2 * fitted.scale);
    for (const auto& p : view.scene().path) QVERIFY(view.inSight(p.x, p.y, ui::kFitMarginPx - 1e-6));
    // Framed, it is no longer small: nothing moves; nor does a resize undo it.
    view.framePathIfSmall();
    QCOMPARE(view.transform().scale, framed.scale);
    view.resize(500, 265);
    QTRY_COMPARE(view.transform().width, static_cast<int>(500 * view.devicePixelRatio()));
    QCOMPARE(view.transform().scale, framed.scale);
    // The whole track's run in the fitted view is not zoomed in on.
    view.fitView();
    view.scene().path.clear();
    for (const auto& t : track.samples())
      view.scene().path.push_back({static_cast<float>(t.p.x), static_cast<float>(t.p.y), 0.f, {}, false});
    const double whole = view.transform().scale;
    view.framePathIfSmall();
    QCOMPARE(view.transform().scale, whole);
  }

  // Asked for before the view is shown (a session opened with a region's run shown), the
  // framing waits for the view's size: done at the size before the window's layout, its zoom
  // was kept as the view grew, centred on the run, and the track's end was cut off.
  void framingAskedBeforeTheViewIsShownWaitsForItsSize() {
    const sim::Track track = sim::Track::load(uitest::trackPath());
    ui::WorldView view;
    view.resize(100, 60);  // as laid out before the window is shown
    view.setTrack(&track);
    for (const auto& t : track.samples())
      if (t.s <= 4.0) view.scene().path.push_back({static_cast<float>(t.p.x), static_cast<float>(t.p.y), 0.f, {}, false});
    view.bringPathIntoSight();
    view.framePathIfSmall();
    view.resize(490, 265);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTRY_COMPARE(view.transform().width, static_cast<int>(490 * view.devicePixelRatio()));
    // Framed at 490 x 265 as aShortPathIsZoomedInOn frames it there: 6 m across the height.
    const ui::ViewTransform framed = view.transform();
    QTRY_COMPARE(view.transform().scale, (framed.height - 2 * ui::kFitMarginPx) / ui::WorldView::kReviewSpanM);
    for (const auto& p : view.scene().path) QVERIFY(view.inSight(p.x, p.y, ui::kFitMarginPx - 1e-6));
  }

  // A loaded suggestion's 1 s segment in the whole-track view of a 900x600 window is a few
  // pixels long: framed, it is at least 3 m across the view, its ghost in sight too. A
  // segment already large in sight leaves the view as it is.
  void aSmallSelectionIsFramed() {
    const sim::Track track = sim::Track::load(uitest::trackPath());
    ui::WorldView view;
    QVERIFY(showCentreline(view, track));
    const int n = static_cast<int>(view.scene().path.size());
    const int first = n / 3;  // about 1 m of the track, a third of the way along
    int last = first;
    const auto& samples = track.samples();
    for (int i = first; i < n; ++i)
      if (samples[static_cast<std::size_t>(i)].s - samples[static_cast<std::size_t>(first)].s <= 1.0) last = i;
    view.setSelection(first, last);
    const auto& g = samples[static_cast<std::size_t>(last)].p;
    view.scene().ghost = {{g.x, g.y}, {g.x + 0.5, g.y + 0.3}};
    const double fitted = view.transform().scale;
    view.frameSelection();
    const ui::ViewTransform framed = view.transform();
    QCOMPARE(framed.scale, (framed.height - 2 * ui::kFitMarginPx) / ui::WorldView::kSelectionSpanM);
    QVERIFY(framed.scale > 2 * fitted);
    for (int i = first; i <= last; ++i)
      QVERIFY(view.inSight(view.scene().path[static_cast<std::size_t>(i)].x, view.scene().path[static_cast<std::size_t>(i)].y, ui::kFitMarginPx));
    QVERIFY(view.inSight(g.x + 0.5, g.y + 0.3, ui::kFitMarginPx));
    // In a large view it is drawn no closer than 80 px/m: the track around it stays in sight.
    {
      ui::WorldView big;
      QVERIFY(showFitted(big, track));
      big.resize(1200, 800);
      QTRY_COMPARE(big.transform().width, static_cast<int>(1200 * big.devicePixelRatio()));
      big.scene().path = view.scene().path;
      big.setSelection(first, last);
      big.frameSelection();
      QCOMPARE(big.transform().scale, ui::WorldView::kSelectionPxPerM * big.devicePixelRatio());
    }
    // In sight and no longer small: it stays.
    view.frameSelection();
    QCOMPARE(view.transform().scale, framed.scale);
    QCOMPARE(view.transform().cx, framed.cx);
    // A take-over from there follows the robot at the usual 12 m across, not the framing's
    // 3 m, and its review at the end frames at least 6 m; then the framed view is back.
    view.scene().robot = sim::Pose{g.x, g.y, 0};
    view.setFollowing(true);
    view.redraw();
    QCOMPARE(view.transform().scale, std::min(framed.width, framed.height) / 12.0);
    view.setFollowing(false);
    QCOMPARE(view.transform().scale, framed.scale);
    const std::vector<ui::PathPoint> whole_path = view.scene().path;
    view.scene().path.assign(whole_path.begin() + first, whole_path.begin() + last + 1);  // the take-over's 1 m
    view.reviewPath();
    QCOMPARE(view.transform().scale, (framed.height - 2 * ui::kFitMarginPx) / ui::WorldView::kReviewSpanM);
    view.endReview();
    QCOMPARE(view.transform().scale, framed.scale);
    view.scene().path = whole_path;
    // Zoomed by the person, it is theirs: following keeps at least that zoom.
    view.zoomBy(1.25);
    const double chosen = view.transform().scale;
    view.setFollowing(true);
    view.redraw();
    QCOMPARE(view.transform().scale, chosen);
    view.setFollowing(false);
    view.scene().robot.reset();
    // The whole run selected, in the fitted view: nothing moves.
    view.fitView();
    view.scene().ghost.clear();
    view.setSelection(0, n - 1);
    const ui::ViewTransform whole = view.transform();
    view.frameSelection();
    QCOMPARE(view.transform().scale, whole.scale);
    QCOMPARE(view.transform().cx, whole.cx);
  }

  // A view the window framed shows no less when the view shrinks (the window made smaller:
  // the framed stretch had been cut at the view's edge); growing, it keeps its zoom; a zoom the
  // person chose stays as it is.
  void aFramedViewShowsNoLessWhenTheViewShrinks() {
    const sim::Track track = sim::Track::load(uitest::trackPath());
    ui::WorldView view;
    QVERIFY(showCentreline(view, track));
    const int first = static_cast<int>(view.scene().path.size()) / 3, last = first + 40;  // about 4 m
    view.setSelection(first, last);
    view.frameSelection();
    const double framed = view.transform().scale;
    const auto seen = [&](ui::WorldView& v) {
      for (int i = first; i <= last; ++i) {
        const auto& p = v.scene().path[static_cast<std::size_t>(i)];
        if (!v.inSight(p.x, p.y, ui::kFitMarginPx * 0.5)) return false;
      }
      return true;
    };
    QVERIFY(seen(view));
    view.resize(245, 200);
    QTRY_COMPARE(view.transform().width, static_cast<int>(245 * view.devicePixelRatio()));
    QVERIFY(seen(view));
    QCOMPARE(view.transform().scale, framed * std::min(245.0 / 490, 200.0 / 265));
    const double smaller = view.transform().scale;
    view.resize(490, 265);
    QTRY_COMPARE(view.transform().width, static_cast<int>(490 * view.devicePixelRatio()));
    QCOMPARE(view.transform().scale, smaller);
    view.zoomBy(1.25);  // the person's zoom from here on
    const double chosen = view.transform().scale;
    view.resize(245, 200);
    QTRY_COMPARE(view.transform().width, static_cast<int>(245 * view.devicePixelRatio()));
    QCOMPARE(view.transform().scale, chosen);
  }

  void zoomKeepsTheCentreAndStaysWithinLimits() {
    const sim::Track track = sim::Track::load(uitest::trackPath());
    ui::WorldView view;
    QVERIFY(showFitted(view, track));
    const ui::ViewTransform fitted = view.transform();
    view.zoomBy(2.0);
    QCOMPARE(view.transform().scale, 2 * fitted.scale);
    QVERIFY(std::abs(view.transform().cx - fitted.cx) < 1e-9 && std::abs(view.transform().cy - fitted.cy) < 1e-9);
    for (int i = 0; i < 40; ++i) view.zoomBy(2.0);
    QCOMPARE(view.transform().scale, 2000.0);  // px per metre: the wheel's limit
    for (int i = 0; i < 40; ++i) view.zoomBy(0.5);
    QCOMPARE(view.transform().scale, 1.0);
    // Zoomed by hand: a resize no longer refits the track.
    view.resize(500, 400);
    QTRY_COMPARE(view.transform().width, static_cast<int>(500 * view.devicePixelRatio()));
    QCOMPARE(view.transform().scale, 1.0);
  }

  void aDragFollowsTheStretchItIsOnWhereThePathPassesCloseToItself() {
    // A hairpin: steps 0..399 east along y = 0, steps 400..799 back west along y = 0.4 m.
    ui::WorldView view;
    view.resize(600, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    for (int i = 0; i < 800; ++i) {
      const float x = i < 400 ? 0.05f * static_cast<float>(i) : 0.05f * static_cast<float>(799 - i);
      view.scene().path.push_back({x, i < 400 ? 0.0f : 0.4f, 0.0f, {0.5f, 0.5f, 0.5f, 1.0f}, false});
    }
    view.redraw();
    const ui::ViewTransform t = view.transform();
    const double dpr = view.devicePixelRatio();
    auto at = [&](double x, double y) {  // widget position of a world point (the inverse of toWorld)
      return QPointF(((x - t.cx) * t.scale + t.width / 2.0) / dpr, ((t.cy - y) * t.scale + t.height / 2.0) / dpr);
    };
    auto send = [&](QEvent::Type type, QPointF p, Qt::MouseButtons buttons) {
      QMouseEvent e(type, p, view.mapToGlobal(p), Qt::LeftButton, buttons, Qt::NoModifier);
      QApplication::sendEvent(&view, &e);
    };
    QSignalSpy sel(&view, &ui::WorldView::selectionChanged);
    send(QEvent::MouseButtonPress, at(0.5, 0), Qt::LeftButton);  // step 10
    for (int i = 12; i <= 60; i += 2) send(QEvent::MouseMove, at(0.05 * i, 0), Qt::LeftButton);
    QCOMPARE(sel.last().at(1).toInt(), 60);
    // Slipping off toward the returning leg, now nearer than the leg being dragged along (0.1 m
    // against 0.3 m, both within the drag's reach): the selection stays on the first leg instead
    // of taking in the 680 steps up to the other.
    send(QEvent::MouseMove, at(3.05, 0.3), Qt::LeftButton);
    QCOMPARE(sel.last().at(0).toInt(), 10);
    QCOMPARE(sel.last().at(1).toInt(), 61);
    send(QEvent::MouseButtonRelease, at(3.05, 0.3), Qt::NoButton);
  }

  // Shift+click on a selection made elsewhere (a suggestion loaded from the list) extends it
  // from its far end, so that a take-over can start where the fault began; an anchor of an
  // earlier selection of the view's own is not used for it. Without one, a plain step.
  void aShiftClickExtendsASelectionMadeElsewhere() {
    ui::WorldView view;
    view.resize(600, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    for (int i = 0; i < 100; ++i) view.scene().path.push_back({0.05f * static_cast<float>(i), 0.0f, 0.0f, {}, false});
    view.redraw();
    const ui::ViewTransform t = view.transform();
    const double dpr = view.devicePixelRatio();
    auto click = [&](int step, Qt::KeyboardModifiers mods) {
      const QPointF p(((0.05 * step - t.cx) * t.scale + t.width / 2.0) / dpr, (t.cy * t.scale + t.height / 2.0) / dpr);
      QMouseEvent press(QEvent::MouseButtonPress, p, view.mapToGlobal(p), Qt::LeftButton, Qt::LeftButton, mods);
      QApplication::sendEvent(&view, &press);
      QMouseEvent release(QEvent::MouseButtonRelease, p, view.mapToGlobal(p), Qt::LeftButton, Qt::NoButton, mods);
      QApplication::sendEvent(&view, &release);
    };
    QSignalSpy sel(&view, &ui::WorldView::selectionChanged);
    click(20, Qt::NoModifier);  // the view's own selection, anchored at 20
    view.setSelection(60, 80);  // then a suggestion's segment
    click(40, Qt::ShiftModifier);
    QCOMPARE(sel.last().at(0).toInt(), 40);
    QCOMPARE(sel.last().at(1).toInt(), 80);
    click(90, Qt::ShiftModifier);  // the anchor is now the view's: 80
    QCOMPARE(sel.last().at(0).toInt(), 80);
    QCOMPARE(sel.last().at(1).toInt(), 90);
    view.setSelection(60, 80);
    click(95, Qt::ShiftModifier);  // beyond the end: from the start
    QCOMPARE(sel.last().at(0).toInt(), 60);
    QCOMPARE(sel.last().at(1).toInt(), 95);
    view.setSelection(-1, -1);
    click(30, Qt::ShiftModifier);
    QCOMPARE(sel.last().at(0).toInt(), 30);
    QCOMPARE(sel.last().at(1).toInt(), 30);
  }

  // A double-click takes the stretch of its colour across short interruptions (the support
  // colour flickers from step to step), and stops at a longer one.
  void aDoubleClickTakesTheColourStretchAcrossFlicker() {
    ui::WorldView view;
    view.resize(600, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const ui::Rgba green{0, 1, 0, 1}, yellow{1, 1, 0, 1};
    // Steps 0..99 along y = 0: green, with yellow flicker at 30-33 and 50 (4 and 1 steps), then
    // yellow 70..79 (10 steps, longer than the gap), then green 80..99.
    for (int i = 0; i < 100; ++i) {
      const bool y = (i >= 30 && i <= 33) || i == 50 || (i >= 70 && i <= 79);
      view.scene().path.push_back({0.05f * static_cast<float>(i), 0.0f, 0.0f, y ? yellow : green, false});
    }
    view.redraw();
    const ui::ViewTransform t = view.transform();
    const double dpr = view.devicePixelRatio();
    const QPointF p(((0.05 * 40 - t.cx) * t.scale + t.width / 2.0) / dpr, (t.cy * t.scale + t.height / 2.0) / dpr);
    QSignalSpy sel(&view, &ui::WorldView::selectionChanged);
    QMouseEvent e(QEvent::MouseButtonDblClick, p, view.mapToGlobal(p), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &e);
    QVERIFY(!sel.isEmpty());
    QCOMPARE(sel.last().at(0).toInt(), 0);
    QCOMPARE(sel.last().at(1).toInt(), 69);
  }
};

static uitest::Register<WorldViewTest> registered_world_view("world_view");
#include "world_view_test.moc"
