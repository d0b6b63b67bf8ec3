#include "ui/selection_view.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>

#include "ui/scene_renderer.h"

namespace scaffold::ui {

SelectionView::SelectionView(QWidget* parent) : QWidget(parent) { setMinimumSize(480, 200); }

void SelectionView::setRun(const sim::Track* track, const core::RunRecord* run, std::vector<std::string> primitives) {
  track_ = track;
  trace_ = run ? run->trace : std::vector<core::TraceStep>{};
  run_id_ = run ? run->id : -1;
  primitives_ = std::move(primitives);
  update();
}

QString SelectionView::title(int j) const {
  const QString name = QString::fromStdString(primitives_.at(static_cast<std::size_t>(j)));
  const int n = static_cast<int>(primitives_.size());
  return tr("%1: %2 steps\nits feedback set: %3").arg(name).arg(count(j)).arg(count(j + n));
}

QString SelectionView::legend() const {
  const bool driven = std::any_of(trace_.begin(), trace_.end(), [](const core::TraceStep& s) { return s.selected >= 0; });
  return driven ? tr("dark: steps that selected the primitive; light: its feedback set")
                : tr("no policy drove this run (a person did): no step selected a primitive");
}

int SelectionView::count(int dataset) const {
  int n = 0;
  for (const auto& s : trace_) n += s.selected == dataset;
  return n;
}

void SelectionView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(250, 250, 247));
  p.setRenderHint(QPainter::Antialiasing);
  const int n = static_cast<int>(primitives_.size());
  if (!track_ || n == 0 || trace_.empty()) {
    p.drawText(rect(), Qt::AlignCenter, tr("No run to show: practise, or pick a run in the history."));
    return;
  }
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto* b : {&track_->leftBorder(), &track_->rightBorder()})
    for (const auto& q : *b) x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  const double pw = static_cast<double>(width()) / n, line = fontMetrics().height(), title_h = 2 * line + 6;
  for (int j = 0; j < n; ++j) {
    const QRectF cell(j * pw + 6, title_h, pw - 12, height() - title_h - line - 6);
    const double sc = std::min(cell.width() / (x1 - x0), cell.height() / (y1 - y0));
    const double ox = cell.center().x() - sc * (x0 + x1) / 2, oy = cell.center().y() + sc * (y0 + y1) / 2;
    auto map = [&](double x, double y) { return QPointF(ox + sc * x, oy - sc * y); };  // world y up
    for (const auto* b : {&track_->leftBorder(), &track_->rightBorder()}) {
      QPainterPath path;
      for (std::size_t i = 0; i < b->size(); ++i) {
        const QPointF q = map((*b)[i].x, (*b)[i].y);
        if (i == 0) path.moveTo(q);
        else path.lineTo(q);
      }
      p.setPen(QPen(QColor(90, 90, 90), 1.2));
      p.setBrush(Qt::NoBrush);
      p.drawPath(path);
    }
    const Rgba prim = selectionColour(j, n), fb = selectionColour(j + n, n);
    const QColor cp = QColor::fromRgbF(prim.r, prim.g, prim.b), cf = QColor::fromRgbF(fb.r, fb.g, fb.b);
    p.setPen(Qt::NoPen);
    for (const auto& s : trace_) {
      const bool mine = s.selected == j, mine_fb = s.selected == j + n;
      p.setBrush(mine ? cp : mine_fb ? cf : QColor(205, 205, 205));
      const double r = mine || mine_fb ? 2.6 : 1.4;
      p.drawEllipse(map(s.x, s.y), r, r);
    }
    p.setPen(Qt::black);
    // Two short lines that fit a third of a 480-px view; what dark and light mean is said once,
    // under the panels.
    p.drawText(QRectF(j * pw, 2, pw, title_h - 4), Qt::AlignCenter, title(j));
  }
  p.setPen(QColor(120, 120, 120));
  p.drawText(rect().adjusted(6, 0, -6, -2), Qt::AlignBottom | Qt::AlignLeft, legend());
  p.drawText(rect().adjusted(6, 0, -6, -2), Qt::AlignBottom | Qt::AlignRight, tr("run #%1").arg(run_id_));
}

}  // namespace scaffold::ui
