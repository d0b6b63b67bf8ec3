// The F3MRP world view: the track, the robot with its camera's field of view, and the
// path of the current execution, drawn by SceneRenderer in a QOpenGLWidget. Right or
// middle drag pans, the wheel zooms; on the path, left drag selects a segment, a click
// selects a step, shift-click extends the selection, a double-click selects the stretch of
// the same colour. While following (a live demonstration, a playback), the view centres on
// the robot, zoomed in enough to see it; when that ends it goes back to where it was.
//
// Drawn by OpenGL in a child QOpenGLWidget, or, where Qt has no OpenGL (the offscreen
// platform of `scaffold screenshot`, or SCAFFOLD_SOFTWARE_GL=1), by the same renderer in an
// OSMesa context whose frame is painted as an image: the picture is the same either way.
#pragma once
#include <QWidget>
#include <array>
#include <memory>
#include <optional>

#include "ui/scene_renderer.h"

namespace scaffold::ui {

class OffscreenRenderer;

class WorldView : public QWidget {
  Q_OBJECT
 public:
  explicit WorldView(QWidget* parent = nullptr);
  ~WorldView() override;
  bool softwareRendering() const { return canvas_ == nullptr; }
  // Schedules a repaint of the scene (use instead of update(): the GL canvas is a child).
  void redraw();
  void setTrack(const sim::Track* t);
  Scene& scene() { return scene_; }
  // Shows steps first..last as selected (-1: none). A selection other than the one the view
  // itself last made forgets the shift-click anchor: Shift+click then extends it from its far end.
  void setSelection(int first, int last);
  void fitView();
  // Zooms by `factor` (> 1: in) about the view's centre, within the wheel's limits.
  void zoomBy(double factor);
  // Follow the robot while `active` (a demonstration or playback runs) if following is on.
  void setFollowEnabled(bool on);
  bool followEnabled() const { return follow_on_; }
  void setFollowing(bool active);
  bool following() const { return follow_on_ && following_; }
  const ViewTransform& transform() const { return view_; }
  // Frames the scene's path and robot (at least kReviewSpanM across, never farther out than
  // the view was), to judge a demonstration that just ended; endReview() goes back to the view
  // before, unless `keep_in_sight` and some of the path would then be out of sight (a kept
  // demonstration driven outside the part of the track the view was zoomed in on).
  void reviewPath();
  void endReview(bool keep_in_sight = false);
  // If some of the path or the robot is out of sight, or within kFitMarginPx of the edge (the
  // view zoomed in elsewhere), centres the view on them, zoomed out just enough for all of them
  // to fit with that margin; else leaves it as it is.
  void bringPathIntoSight();
  // If the path (and the robot) spans less than a third of the view both ways, as a region's
  // practice run does in the whole-track view of a small window, zooms in on it (at least
  // kReviewSpanM across, with the margin), so that a segment can be dragged along it; never
  // zooms out. The view then stays there (F fits the track again).
  void framePathIfSmall();
  // The selected segment and its preview (the ghost path) in sight: if they span less than a
  // third of the view both ways, zoomed in on (at least kSelectionSpanM across, at most
  // kSelectionPxPerM, never zoomed out), and centred if some of them is out of sight. For a
  // suggestion loaded from the list: in the whole-track view its 1 s segment is a few pixels
  // under the robot's disc.
  void frameSelection();
  // World point (m) within the view, at least margin_px from its edges.
  bool inSight(double x, double y, double margin_px = 0) const;
  static constexpr double kReviewSpanM = 6.0;
  // A framed selection spans at least this (m): a 1 s segment is then several robot discs long;
  // and it is drawn at most kSelectionPxPerM px/m, so that a large view keeps the track around it.
  static constexpr double kSelectionSpanM = 3.0;
  static constexpr double kSelectionPxPerM = 80.0;
  // While following, the view's centre is this fraction of its smaller side ahead of the robot.
  static constexpr double kFollowLead = 0.2;
  // A double-click selects the stretch of the clicked step's colour, across interruptions by
  // other colours of at most this many steps (0.2 s).
  static constexpr int kColourGap = 6;
  // Step of the path nearest to a widget position, within `max_px` pixels; -1 if none.
  int stepAt(QPointF pos, double max_px = 14) const;
  // The step a drag's end moves to: within `max_px`, on the stretch of the path nearest in
  // index to `near` (the end's step before this move); -1 if none is within reach.
  int dragStepAt(QPointF pos, double max_px, int near) const;

 signals:
  void selectionChanged(int first, int last);
  void pressedOffPath();  // a left press too far from the shown path to select a step
  void teleopKey(int key);  // Qt::Key_* pressed (not auto-repeated) while the view has focus

 protected:
  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  class GlCanvas;
  friend class GlCanvas;
  GlCanvas* canvas_ = nullptr;                 // GL mode
  std::unique_ptr<OffscreenRenderer> soft_;     // software mode
  Scene scene_;
  ViewTransform view_;
  void follow();  // the transform centred on the robot
  void zoomAt(QPointF pos, double factor);  // pos: widget pixels, kept on the same world point
  void frameReview();
  double spanScale(const std::array<double, 4>& bounds, double span_m = kReviewSpanM) const;  // view_ framing the path, from before_review_'s size
  std::optional<std::array<double, 4>> pathBounds() const;  // x0, y0, x1, y1 (m) of the path and robot
  bool fitted_ = false, panning_ = false, selecting_ = false, user_moved_ = false;
  bool follow_on_ = true, following_ = false;
  ViewTransform before_follow_;
  std::optional<ViewTransform> before_review_;
  double follow_scale_ = 0;  // pixels per metre while following (the wheel changes it)
  bool follow_zoomed_ = false;  // the user zoomed while following: a resize keeps that scale
  double person_follow_scale_ = 0;  // the last zoom the user chose while following; 0: none yet
  void startFollowing();
  bool framed_ = false;  // the view is one the window framed (frameSelection, framePathIfSmall), not the person's
  // Asked for before the view was shown (a session opened with a region's run shown): done once
  // it has its size. Framed at the size before the window's layout, the view kept that zoom as
  // it grew, centred on the run, and the track was cut off.
  bool sight_when_shown_ = false, frame_when_shown_ = false;
  QPointF last_;
  int anchor_ = -1;
  // The selection the view last made itself (and signalled): one set from outside that is not
  // this echo (a suggestion loaded) has no anchor of the view's.
  int own_first_ = -1, own_last_ = -1;
  void emitSelection();
};

}  // namespace scaffold::ui
