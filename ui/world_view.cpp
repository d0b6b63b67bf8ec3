#include "ui/world_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>
#include <cmath>

namespace scaffold::ui {

WorldView::WorldView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(400, 300);
}

void WorldView::setTrack(const sim::Track* t) {
  scene_.track = t;
  fitted_ = false;
  fitView();
}

void WorldView::fitView() {
  user_moved_ = false;
  if (scene_.track && width() > 0) {
    view_ = ViewTransform::fit(*scene_.track, width() * devicePixelRatio(), height() * devicePixelRatio());
    fitted_ = true;
  }
  update();
}

void WorldView::setSelection(int first, int last) {
  scene_.sel_first = first, scene_.sel_last = last;
  update();
}

void WorldView::initializeGL() {
  QOpenGLContext* ctx = context();
  if (!renderer_.init([ctx](const char* name) { return reinterpret_cast<void*>(ctx->getProcAddress(name)); }))
    qWarning("world view: %s", renderer_.error().c_str());
}

void WorldView::resizeGL(int w, int h) {
  view_.width = w, view_.height = h;
  if (!fitted_ || !user_moved_) fitView();  // follow the window until the user pans or zooms
}

void WorldView::paintGL() {
  view_.width = width() * devicePixelRatio();
  view_.height = height() * devicePixelRatio();
  renderer_.draw(scene_, view_);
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

void WorldView::mousePressEvent(QMouseEvent* e) {
  last_ = e->position();
  if (e->button() == Qt::RightButton || e->button() == Qt::MiddleButton) {
    panning_ = true;
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  const int k = stepAt(e->position());
  if (k < 0) return;
  if ((e->modifiers() & Qt::ShiftModifier) && anchor_ >= 0) {
    setSelection(std::min(anchor_, k), std::max(anchor_, k));
  } else {
    anchor_ = k;
    setSelection(k, k);
    selecting_ = true;
  }
  emit selectionChanged(scene_.sel_first, scene_.sel_last);
}

void WorldView::mouseMoveEvent(QMouseEvent* e) {
  if (panning_) {
    const QPointF d = (e->position() - last_) * devicePixelRatio();
    view_.cx -= d.x() / view_.scale;
    view_.cy += d.y() / view_.scale;
    user_moved_ = true;
    last_ = e->position();
    update();
    return;
  }
  if (selecting_) {
    const int k = stepAt(e->position(), 40);
    if (k >= 0) {
      setSelection(std::min(anchor_, k), std::max(anchor_, k));
      emit selectionChanged(scene_.sel_first, scene_.sel_last);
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
  int a = k, b = k;
  while (a > 0 && same(a - 1)) --a;
  while (b + 1 < static_cast<int>(scene_.path.size()) && same(b + 1)) ++b;
  anchor_ = a;
  setSelection(a, b);
  emit selectionChanged(a, b);
}

void WorldView::wheelEvent(QWheelEvent* e) {
  const double dpr = devicePixelRatio();
  const sim::Vec2 before = view_.toWorld(e->position().x() * dpr, e->position().y() * dpr);
  view_.scale *= std::pow(1.0015, e->angleDelta().y());
  view_.scale = std::clamp(view_.scale, 1.0, 2000.0);
  const sim::Vec2 after = view_.toWorld(e->position().x() * dpr, e->position().y() * dpr);
  view_.cx += before.x - after.x;
  view_.cy += before.y - after.y;
  user_moved_ = true;
  update();
}

void WorldView::keyPressEvent(QKeyEvent* e) {
  switch (e->key()) {
    case Qt::Key_Up:
    case Qt::Key_Down:
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Space:
    case Qt::Key_Escape:
      emit teleopKey(e->key());
      return;
    default:
      QOpenGLWidget::keyPressEvent(e);
  }
}

}  // namespace scaffold::ui
