#include "ui/speed_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "sim/world.h"

namespace scaffold::ui {

SpeedPlot::SpeedPlot(QWidget* parent) : QWidget(parent), empty_text_(tr("no run shown")) { setMinimumHeight(110); }

void SpeedPlot::setEmptyText(const QString& text) {
  empty_text_ = text;
  update();
}

void SpeedPlot::setSeries(std::vector<double> v, std::vector<double> w) {
  v_ = std::move(v), w_ = std::move(w);
  pv_.clear(), pw_.clear(), pfirst_ = -1;
  update();
}
void SpeedPlot::setPreview(int first, std::vector<double> v, std::vector<double> w) {
  pfirst_ = first, pv_ = std::move(v), pw_ = std::move(w);
  update();
}
void SpeedPlot::append(double v, double w) {
  v_.push_back(v), w_.push_back(w);
  update();
}

void SpeedPlot::setCursor(int step) { cursor_ = step, update(); }
void SpeedPlot::setSelection(int a, int b) { sel0_ = a, sel1_ = b, update(); }

QRectF SpeedPlot::plotRect() const { return QRectF(rect()).adjusted(kMarginPx, 8, -kMarginPx, -16); }
QColor SpeedPlot::vColour() { return {30, 90, 200}; }
QColor SpeedPlot::omegaColour() { return {200, 90, 30}; }

int SpeedPlot::stepAt(double x) const {
  const QRectF r = plotRect();
  const int n = static_cast<int>(v_.size());
  if (n < 2) return -1;
  return std::clamp(static_cast<int>(std::lround((x - r.left()) / r.width() * (n - 1))), 0, n - 1);
}

void SpeedPlot::mousePressEvent(QMouseEvent* e) {
  anchor_ = stepAt(e->position().x());
  if (anchor_ >= 0) emit rangeSelected(anchor_, anchor_);
}

void SpeedPlot::mouseMoveEvent(QMouseEvent* e) {
  const int k = stepAt(e->position().x());
  if (anchor_ >= 0 && k >= 0 && (e->buttons() & Qt::LeftButton)) emit rangeSelected(std::min(anchor_, k), std::max(anchor_, k));
}

// The ω scale: ±1, ±2 or ±5 rad/s, the smallest that holds the run and its preview. At a
// fixed ±5 a 0.25 rad/s correction's dashed line moved a few pixels from the run's.
double SpeedPlot::omegaScale() const {
  double m = 0;
  for (const auto* s : {&w_, &pw_})
    for (double w : *s) m = std::max(m, std::abs(w));
  for (double scale : {1.0, 2.0}) if (m <= scale) return scale;
  return 5.0;
}

double SpeedPlot::timeTick(double seconds, double width_px) {
  for (double tick : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0})
    if (seconds <= 0 || width_px * tick / seconds >= 50) return tick;
  return 60.0;
}

void SpeedPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(252, 252, 250));
  const QRectF r = plotRect();
  const int n = static_cast<int>(v_.size());
  // Two scales over the same height: v's on the left in its curve's colour, ω's on the right in
  // its own (v from 0 at the bottom to 3.5 m/s at the top; ω within ±1, ±2 or ±5 rad/s (omegaScale), 0 mid-height).
  const QRectF left(0, 0, kMarginPx - 3, height()), right(r.right() + 3, 0, kMarginPx - 3, height());
  auto label = [&](const QRectF& side, double y, const QString& t, Qt::Alignment a) {
    p.drawText(QRectF(side.left(), y - 8, side.width(), 16), a | Qt::AlignVCenter, t);
  };
  p.setPen(vColour());
  label(left, r.top() + 4, "3.5", Qt::AlignRight);
  label(left, r.center().y(), "v", Qt::AlignRight);
  label(left, r.bottom() - 4, "0", Qt::AlignRight);
  const double wmax = omegaScale();
  p.setPen(omegaColour());
  label(right, r.top() + 4, QString("+%1").arg(wmax), Qt::AlignLeft);
  label(right, r.center().y(), "ω 0", Qt::AlignLeft);
  label(right, r.bottom() - 4, QString("−%1").arg(wmax), Qt::AlignLeft);
  p.setPen(QColor(120, 120, 120));
  if (n < 2) {
    p.drawText(r, Qt::AlignCenter, empty_text_);
    return;
  }
  auto X = [&](double i) { return r.left() + r.width() * i / (n - 1); };
  auto Yv = [&](double v) { return r.bottom() - r.height() * std::clamp(v / 3.5, 0.0, 1.0); };
  auto Yw = [&](double w) { return r.center().y() - r.height() / 2 * std::clamp(w / wmax, -1.0, 1.0); };
  if (sel0_ >= 0 && sel1_ >= sel0_) p.fillRect(QRectF(X(sel0_), r.top(), std::max(2.0, X(sel1_) - X(sel0_)), r.height()), QColor(40, 100, 255, 40));
  p.setPen(QColor(220, 220, 220));
  p.drawLine(QPointF(r.left(), Yw(0)), QPointF(r.right(), Yw(0)));
  // The time since the run's start (s), so a moment can be read off: the curves fill the
  // width whether the run lasted 1 s or 30 s.
  const double dt = sim::WorldConfig{}.dt, span = (n - 1) * dt, tick = timeTick(span, r.width());
  QFont small = p.font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  p.setFont(small);
  for (int k = 1; k * tick <= span; ++k) {
    const double x = X(k * tick / dt);
    p.setPen(QColor(232, 232, 232));
    p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
    // A label that would run past the plot's edge into the ω scale ("+1") is left out.
    const QString text = QString::number(k * tick) + " s";
    if (x + 2 + p.fontMetrics().horizontalAdvance(text) > r.right() - 2) continue;
    p.setPen(QColor(150, 150, 150));
    p.drawText(QPointF(x + 2, r.top() + 10), text);
  }
  p.setFont(font());
  auto curve = [&](const std::vector<double>& s, int off, auto Y, QColor c, Qt::PenStyle st) {
    if (s.empty()) return;
    QPainterPath path;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const QPointF q(X(static_cast<double>(off) + static_cast<double>(i)), Y(s[i]));
      i ? path.lineTo(q) : path.moveTo(q);
    }
    p.setPen(QPen(c, 1.5, st));
    p.drawPath(path);
  };
  curve(v_, 0, Yv, vColour(), Qt::SolidLine);
  curve(w_, 0, Yw, omegaColour(), Qt::SolidLine);
  if (pfirst_ >= 0) {
    curve(pv_, pfirst_, Yv, vColour(), Qt::DashLine);
    curve(pw_, pfirst_, Yw, omegaColour(), Qt::DashLine);
  }
  if (cursor_ >= 0) {
    p.setPen(QPen(QColor(0, 0, 0), 1));
    p.drawLine(QPointF(X(cursor_), r.top()), QPointF(X(cursor_), r.bottom()));
  }
  p.setPen(QColor(90, 90, 90));
  p.drawText(QPointF(r.left(), r.bottom() + 13), legend());
}

QString SpeedPlot::legend() const {
  const QString colours = tr("blue: v (m/s, left scale)   orange: ω (rad/s, right scale)");
  return pfirst_ >= 0 && !pv_.empty() ? colours + tr("   dashed: corrected") : colours;
}

}  // namespace scaffold::ui
