#include "ui/world_view.h"

#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLWidget>
#include <QPainter>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "ui/drive_keys.h"
#include "ui/osmesa_render.h"

namespace scaffold::ui {

// The GL surface: fills the view, draws its scene, leaves input to the view.
class WorldView::GlCanvas : public QOpenGLWidget {
 public:
  explicit GlCanvas(WorldView* v) : QOpenGLWidget(v), v_(v) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setFocusPolicy(Qt::NoFocus);
  }

 protected:
  void initializeGL() override {
    QOpenGLContext* ctx = context();
    if (!renderer_.init([ctx](const char* name) { return reinterpret_cast<void*>(ctx->getProcAddress(name)); }))
      qWarning("world view: %s", renderer_.error().c_str());
  }
  void paintGL() override {
    ViewTransform t = v_->view_;
    t.width = static_cast<int>(width() * devicePixelRatio()), t.height = static_cast<int>(height() * devicePixelRatio());
    renderer_.draw(v_->scene_, t);
  }

 private:
  WorldView* v_;
  SceneRenderer renderer_;
};

WorldView::WorldView(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  const bool software = QGuiApplication::platformName() == "offscreen" || qEnvironmentVariableIntValue("SCAFFOLD_SOFTWARE_GL") == 1;
  if (!software) canvas_ = new GlCanvas(this);
}

WorldView::~WorldView() = default;

void WorldView::redraw() {
  if (following()) follow();
  if (canvas_) canvas_->update();
  else update();
}

void WorldView::setFollowEnabled(bool on) {
  const bool was = following();
  follow_on_ = on;
  if (was && !following()) view_ = before_follow_;
  if (!was && following()) startFollowing();
  redraw();
}

// A zoom the person chose while following is the following view's from then on, for every
// demonstration and playback after it: it had been reset at each Keep or Discard, and a
// newcomer who needed to zoom in to see the borders did so before every demonstration.
void WorldView::startFollowing() {
  before_follow_ = view_;
  follow_scale_ = person_follow_scale_;
  follow_zoomed_ = person_follow_scale_ > 0;
}

void WorldView::setFollowing(bool active) {
  const bool was = following();
  following_ = active;
  if (!was && following()) startFollowing();
  if (was && !following()) view_ = before_follow_;
  redraw();
}

void WorldView::follow() {
  if (!scene_.robot) return;
  // About 12 m across the smaller side of the view, or closer if the fitted view already is.
  const double span = 12.0;
  // A view the window framed (a suggestion's segment, a short run) is not the person's zoom:
  // following from it took over a segment 2.5 m across.
  const double chosen = framed_ ? 0.0 : before_follow_.scale;
  if (follow_scale_ <= 0) follow_scale_ = std::max(chosen, std::min(view_.width, view_.height) / span);
  view_.scale = follow_scale_;
  // The robot a little behind the centre, so that more of the view is where it is going: in a
  // low view (a 900x600 window, the demonstration bar above it) a centred robot had only a
  // few metres of track in sight ahead.
  const double ahead = kFollowLead * std::min(view_.width, view_.height) / view_.scale;  // m
  view_.cx = scene_.robot->x + ahead * std::cos(scene_.robot->theta);
  view_.cy = scene_.robot->y + ahead * std::sin(scene_.robot->theta);
}

void WorldView::reviewPath() {
  if (scene_.path.empty()) return;
  before_review_ = view_;
  frameReview();
  redraw();
}

namespace {
// World point (m) within transform t's view, at least margin_px from its edges.
bool inSightOf(const ViewTransform& t, double x, double y, double margin_px) {
  const double px = (x - t.cx) * t.scale + t.width / 2.0, py = t.height / 2.0 - (y - t.cy) * t.scale;
  return px >= margin_px && px <= t.width - margin_px && py >= margin_px && py <= t.height - margin_px;
}
}  // namespace

std::optional<std::array<double, 4>> WorldView::pathBounds() const {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  auto take = [&](double x, double y) { x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y); };
  for (const auto& p : scene_.path) take(p.x, p.y);
  if (scene_.robot) take(scene_.robot->x, scene_.robot->y);
  if (x0 > x1) return std::nullopt;
  return std::array<double, 4>{x0, y0, x1, y1};
}

void WorldView::frameReview() {
  const auto b = pathBounds();
  if (!b) return;
  const auto [x0, y0, x1, y1] = *b;
  const double m = 2 * kFitMarginPx;  // px: the robot's disc and the path's dots stay inside
  const double w = std::max(x1 - x0, kReviewSpanM), h = std::max(y1 - y0, kReviewSpanM);
  view_ = *before_review_;
  view_.cx = (x0 + x1) / 2, view_.cy = (y0 + y1) / 2;
  // Never farther out than the view was, unless the window framed that view (a suggestion's
  // segment 3 m across): a take-over ended there was judged from too close.
  view_.scale = std::max(framed_ ? 0.0 : before_review_->scale, std::min((view_.width - m) / w, (view_.height - m) / h));
}

bool WorldView::inSight(double x, double y, double margin_px) const { return inSightOf(view_, x, y, margin_px); }

void WorldView::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  if (!sight_when_shown_ && !frame_when_shown_) return;
  // Once the window's layout has given the view its size (the docks settle after the show).
  QTimer::singleShot(0, this, [this] {
    const bool frame = frame_when_shown_;
    sight_when_shown_ = frame_when_shown_ = false;
    bringPathIntoSight();
    if (frame) framePathIfSmall();
  });
}

void WorldView::bringPathIntoSight() {
  if (following()) return;  // the robot is being followed: it is in sight
  if (!isVisible()) {
    sight_when_shown_ = true;
    return;
  }
  const auto b = pathBounds();
  if (!b) return;
  // In sight with a margin (the robot's disc and cone, the dots inside): the view stays.
  const auto in = [&](double x, double y) { return inSight(x, y, kFitMarginPx); };
  if (std::all_of(scene_.path.begin(), scene_.path.end(), [&](const PathPoint& p) { return in(p.x, p.y); }) &&
      (!scene_.robot || in(scene_.robot->x, scene_.robot->y)))
    return;
  const auto [x0, y0, x1, y1] = *b;
  const double m = 2 * kFitMarginPx;  // px: the margin on both sides
  const double fit = std::min((view_.width - m) / std::max(x1 - x0, 1e-3), (view_.height - m) / std::max(y1 - y0, 1e-3));
  view_.cx = (x0 + x1) / 2, view_.cy = (y0 + y1) / 2;
  view_.scale = std::min(view_.scale, fit);  // as close as the view was, if the path fits there
  redraw();
}

// The scale (px/m) that frames bounds at least span_m across with the margins.
double WorldView::spanScale(const std::array<double, 4>& b, double span_m) const {
  const auto [x0, y0, x1, y1] = b;
  const double m = 2 * kFitMarginPx;
  return std::min((view_.width - m) / std::max(x1 - x0, span_m), (view_.height - m) / std::max(y1 - y0, span_m));
}

void WorldView::framePathIfSmall() {
  if (following()) return;
  if (!isVisible()) {
    frame_when_shown_ = true;
    return;
  }
  const auto b = pathBounds();
  if (!b) return;
  const auto [x0, y0, x1, y1] = *b;
  const double w = (x1 - x0) * view_.scale, h = (y1 - y0) * view_.scale;  // px
  if (w >= view_.width / 3.0 || h >= view_.height / 3.0) return;
  const double scale = spanScale(*b);
  if (scale <= view_.scale) return;
  view_.cx = (x0 + x1) / 2, view_.cy = (y0 + y1) / 2;
  view_.scale = std::min(scale, 2000.0);
  user_moved_ = framed_ = true;  // a view chosen for this run: a resize keeps it
  redraw();
}

void WorldView::frameSelection() {
  if (following()) return;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  auto take = [&](double x, double y) { x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y); };
  for (const sim::Pose& p : scene_.sel_poses) take(p.x, p.y);
  if (scene_.sel_poses.empty() && scene_.sel_first >= 0)
    for (int i = scene_.sel_first; i <= scene_.sel_last && i < static_cast<int>(scene_.path.size()); ++i)
      take(scene_.path[static_cast<std::size_t>(i)].x, scene_.path[static_cast<std::size_t>(i)].y);
  for (const sim::Vec2& g : scene_.ghost) take(g.x, g.y);
  if (x0 > x1) return;
  const std::array<double, 4> b{x0, y0, x1, y1};
  const bool small = (x1 - x0) * view_.scale < view_.width / 3.0 && (y1 - y0) * view_.scale < view_.height / 3.0;
  const bool seen = inSight(x0, y0, kFitMarginPx) && inSight(x1, y1, kFitMarginPx);
  if (seen && !small) return;
  const double m = 2 * kFitMarginPx;
  const double fit = std::min((view_.width - m) / std::max(x1 - x0, 1e-3), (view_.height - m) / std::max(y1 - y0, 1e-3));
  const double closer = std::min(spanScale(b, kSelectionSpanM), kSelectionPxPerM * devicePixelRatio());
  view_.scale = std::min({small ? std::max(view_.scale, closer) : view_.scale, fit, 2000.0});
  view_.cx = (x0 + x1) / 2, view_.cy = (y0 + y1) / 2;
  user_moved_ = framed_ = true;  // a view chosen for this segment: a resize keeps it
  redraw();
}

void WorldView::endReview(bool keep_in_sight) {
  if (!before_review_) return;
  const ViewTransform before = *before_review_;
  before_review_.reset();
  const auto inSight = [&](const PathPoint& p) { return inSightOf(before, p.x, p.y, 0); };
  if (keep_in_sight && !std::all_of(scene_.path.begin(), scene_.path.end(), inSight)) return;
  view_ = before;
  redraw();
}

void WorldView::resizeEvent(QResizeEvent* e) {
  if (canvas_) canvas_->setGeometry(rect());
  const double old_w = view_.width, old_h = view_.height;
  view_.width = static_cast<int>(width() * devicePixelRatio()), view_.height = static_cast<int>(height() * devicePixelRatio());
  // The following view's default zoom depends on the size; a zoom the user chose stays (the bar
  // above the view changing height when the first key starts a demonstration had undone it).
  if (following()) {
    before_follow_.width = view_.width, before_follow_.height = view_.height;
    if (!follow_zoomed_) follow_scale_ = 0;
  }
  if (!fitted_ || !user_moved_) return fitView();  // follow the window until the user pans or zooms
  if (framed_ && !following() && !before_review_ && old_w > 0 && old_h > 0 && e->oldSize().isValid()) {
    // A view the window framed (a run, a segment) shows no less when the view shrinks; a zoom
    // the person chose stays as it is, and a growing view keeps the zoom (no jumps when the
    // bar above the view changes height).
    const double k = std::min({1.0, view_.width / old_w, view_.height / old_h});
    if (k < 1) view_.scale *= k, redraw();
    return;
  }
  if (before_review_ && !following()) {
    // Reviewing a run just driven in a view the user had zoomed: framed again at the new size
    // (the bar above the view grows to two lines when a demonstration ends, and the robot at
    // the frame's top went under it), and the view to return to keeps its centre and scale.
    before_review_->width = view_.width, before_review_->height = view_.height;
    frameReview();
    redraw();
  }
}

void WorldView::paintEvent(QPaintEvent*) {
  if (canvas_) return;
  const int w = std::max(1, width()), h = std::max(1, height());
  QPainter painter(this);
  try {
    if (!soft_ || soft_->width() != w || soft_->height() != h) soft_ = std::make_unique<OffscreenRenderer>(w, h);
    ViewTransform t = view_;
    t.width = w, t.height = h;
    const cv::Mat bgr = soft_->render(scene_, t);
    painter.drawImage(0, 0, QImage(bgr.data, bgr.cols, bgr.rows, static_cast<int>(bgr.step), QImage::Format_BGR888));
  } catch (const std::exception& e) {
    painter.fillRect(rect(), Qt::lightGray);
    painter.drawText(rect(), Qt::AlignCenter, QString("No renderer: %1").arg(e.what()));
  }
}

void WorldView::setTrack(const sim::Track* t) {
  scene_.track = t;
  fitted_ = false;
  fitView();
}

void WorldView::fitView() {
  user_moved_ = framed_ = false;
  if (scene_.track && width() > 0) {
    const ViewTransform fit =
        ViewTransform::fit(*scene_.track, static_cast<int>(width() * devicePixelRatio()), static_cast<int>(height() * devicePixelRatio()));
    // While following or reviewing, the fit is where the view goes back to.
    (following() ? before_follow_ : before_review_ ? *before_review_ : view_) = fit;
    fitted_ = true;
    if (before_review_ && !following()) frameReview();
  }
  redraw();
}

void WorldView::setSelection(int first, int last) {
  scene_.sel_first = first, scene_.sel_last = last;
  scene_.sel_poses.clear();  // the band is the path's steps, until the presenter gives the run's
  if (first < 0 || first != own_first_ || last != own_last_) anchor_ = -1;
  redraw();
}

void WorldView::emitSelection() {
  own_first_ = scene_.sel_first, own_last_ = scene_.sel_last;
  emit selectionChanged(scene_.sel_first, scene_.sel_last);
}

int WorldView::stepAt(QPointF pos, double max_px) const {
  const double dpr = devicePixelRatio();
  const sim::Vec2 w = view_.toWorld(pos.x() * dpr, pos.y() * dpr);
  int best = -1;
  double bd = (max_px * dpr / view_.scale) * (max_px * dpr / view_.scale);
  for (std::size_t i = 0; i < scene_.path.size(); ++i) {
    const double dx = scene_.path[i].x - w.x, dy = scene_.path[i].y - w.y, d = dx * dx + dy * dy;
    if (d < bd) bd = d, best = static_cast<int>(i);
  }
  return best;
}

int WorldView::dragStepAt(QPointF pos, double max_px, int near) const {
  // The steps within max_px form stretches of consecutive indices; the drag's end moves to
  // the nearest step of the stretch nearest in index to where the end was. Where the path
  // passes close to itself (a hairpin, the start meeting the finish) the selection therefore
  // follows the stretch being dragged along instead of jumping to the other one and taking
  // in every step between.
  const double dpr = devicePixelRatio();
  const sim::Vec2 w = view_.toWorld(pos.x() * dpr, pos.y() * dpr);
  const double r = max_px * dpr / view_.scale, r2 = r * r;
  int best = -1, best_gap = 0;
  double best_d = 0;
  int run_start = -1;  // first index of the stretch being scanned, -1: outside any
  int run_best = -1;
  double run_d = 0;
  const int n = static_cast<int>(scene_.path.size());
  for (int i = 0; i <= n; ++i) {
    double d = r2;
    if (i < n) {
      const double dx = scene_.path[static_cast<std::size_t>(i)].x - w.x, dy = scene_.path[static_cast<std::size_t>(i)].y - w.y;
      d = dx * dx + dy * dy;
    }
    if (d < r2) {
      if (run_start < 0) run_start = i, run_best = i, run_d = d;
      else if (d < run_d) run_best = i, run_d = d;
      continue;
    }
    if (run_start < 0) continue;
    // The stretch run_start..i-1 ends here: its distance in index from `near`.
    const int gap = near < run_start ? run_start - near : near > i - 1 ? near - (i - 1) : 0;
    if (best < 0 || gap < best_gap || (gap == best_gap && run_d < best_d)) best = run_best, best_gap = gap, best_d = run_d;
    run_start = -1;
  }
  return best;
}

void WorldView::mousePressEvent(QMouseEvent* e) {
  last_ = e->position();
  if (e->button() == Qt::RightButton || e->button() == Qt::MiddleButton) {
    panning_ = true;
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  const int k = stepAt(e->position());
  if (k < 0) {
    if (!scene_.path.empty()) emit pressedOffPath();
    return;
  }
  const bool shift = e->modifiers() & Qt::ShiftModifier;
  // Shift+click on a selection made elsewhere keeps the end away from the click: a suggestion's
  // segment is extended back to where the fault began (the guide's advice before Take over),
  // not replaced by the step clicked.
  if (shift && anchor_ < 0 && scene_.sel_first >= 0) anchor_ = k > scene_.sel_last ? scene_.sel_first : scene_.sel_last;
  const int anchor = shift && anchor_ >= 0 ? anchor_ : k;
  own_first_ = std::min(anchor, k), own_last_ = std::max(anchor, k);
  setSelection(own_first_, own_last_);
  anchor_ = anchor;
  selecting_ = !shift || anchor == k;
  emitSelection();
}

void WorldView::mouseMoveEvent(QMouseEvent* e) {
  if (panning_) {
    const QPointF d = (e->position() - last_) * devicePixelRatio();
    view_.cx -= d.x() / view_.scale;
    view_.cy += d.y() / view_.scale;
    user_moved_ = user_moved_ || !following();  // following re-centres on the robot anyway
    last_ = e->position();
    redraw();
    return;
  }
  if (selecting_) {
    const int end = scene_.sel_first == anchor_ ? scene_.sel_last : scene_.sel_first;
    const int k = dragStepAt(e->position(), 40, end);
    if (k >= 0) {
      own_first_ = std::min(anchor_, k), own_last_ = std::max(anchor_, k);
      setSelection(own_first_, own_last_);
      emitSelection();
    }
  }
}

void WorldView::mouseReleaseEvent(QMouseEvent*) { panning_ = selecting_ = false; }

void WorldView::mouseDoubleClickEvent(QMouseEvent* e) {
  const int k = stepAt(e->position());
  if (k < 0) return;
  auto same = [&](int i) {
    const auto &a = scene_.path[static_cast<std::size_t>(i)].colour, &b = scene_.path[static_cast<std::size_t>(k)].colour;
    return a.r == b.r && a.g == b.g && a.b == b.b;
  };
  // The stretch of this colour, across interruptions of at most kColourGap steps: the support
  // colour flickers between neighbouring levels from step to step, and without them the
  // "stretch" was often 2 steps long.
  const int n = static_cast<int>(scene_.path.size());
  // From `end`, step by step in direction `dir`, to the last step of the colour reached with
  // no more than kColourGap others between.
  const auto extend = [&](int end, int dir) {
    for (int gap = 0, i = end + dir; i >= 0 && i < n && gap <= kColourGap; i += dir)
      if (same(i)) end = i, gap = 0;
      else ++gap;
    return end;
  };
  const int a = extend(k, -1), b = extend(k, +1);
  own_first_ = a, own_last_ = b;
  setSelection(a, b);
  anchor_ = a;
  emitSelection();
}

void WorldView::zoomAt(QPointF pos, double factor) {
  const double dpr = devicePixelRatio();
  const sim::Vec2 before = view_.toWorld(pos.x() * dpr, pos.y() * dpr);
  view_.scale = std::clamp(view_.scale * factor, 1.0, 2000.0);  // pixels per metre
  const sim::Vec2 after = view_.toWorld(pos.x() * dpr, pos.y() * dpr);
  view_.cx += before.x - after.x;  // the world point under pos stays there
  view_.cy += before.y - after.y;
  // While following, the zoom is the following view's; the view to go back to is untouched,
  // and still follows the window's size if it did (after a demonstration zoomed while it was
  // driven, the whole track came back drawn at the size the view had with the bar above it).
  if (following()) follow_scale_ = person_follow_scale_ = view_.scale, follow_zoomed_ = true;
  else user_moved_ = true, framed_ = false;
  redraw();
}

void WorldView::zoomBy(double factor) { zoomAt(QPointF(width() / 2.0, height() / 2.0), factor); }

void WorldView::wheelEvent(QWheelEvent* e) { zoomAt(e->position(), std::pow(1.0015, e->angleDelta().y())); }

void WorldView::keyPressEvent(QKeyEvent* e) {
  // The arrows, Space, Esc and T (live practice: take over / hand back). One static step per
  // press, as in the paper: a held key's repeats are not presses.
  if (!DriveKeys::isDrivingKey(e->key())) return QWidget::keyPressEvent(e);
  if (!e->isAutoRepeat()) emit teleopKey(e->key());
  e->accept();
}

}  // namespace scaffold::ui
