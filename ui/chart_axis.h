// Value axes with ticks at round numbers, shared by the QtCharts views.
#pragma once
#include <QChart>
#include <QFontMetrics>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace scaffold::ui {

// A step of 1, 2 or 5 times a power of ten giving at most `ticks` intervals over [0, span].
inline double niceStep(double span, int ticks) {
  const double raw = std::max(span, 1e-9) / ticks, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

// [0, top] with ticks every niceStep(top, ticks) from 0; a percent axis runs to 105 (so that
// 100 % is not drawn on the frame) with ticks every 20.
inline void roundAxis(QValueAxis* a, double top, int ticks, bool percent = false) {
  a->setRange(0, percent ? 105.0 : std::max(top, 1e-9));
  a->setTickType(QValueAxis::TicksDynamic);
  a->setTickAnchor(0);
  a->setTickInterval(percent ? 20.0 : niceStep(top, ticks));
}

// The interval for an axis of `a` over `span` drawn `px` pixels long: at most `ticks`
// intervals, and labels at least 1.5 label heights apart (closer, QtCharts elides them to
// "..."); a percent axis steps by 20, 25, 50 or 100.
inline double readableStep(const QValueAxis* a, double span, int ticks, double px, bool percent) {
  const double label = QFontMetrics(a->labelsFont()).height() * 1.5;
  const int fit = std::max(1, std::min(ticks, static_cast<int>(px / label)));
  if (!percent) return niceStep(span, fit);
  for (const double step : {20.0, 25.0, 50.0})
    if (100.0 / step <= fit) return step;
  return 100.0;
}

// roundAxis for a vertical axis of `chart` whose tick interval follows the plot area's height.
inline void roundAxisFitted(QChart* chart, QValueAxis* a, double top, int ticks, bool percent = false) {
  roundAxis(a, top, ticks, percent);
  const double span = percent ? 100.0 : std::max(top, 1e-9);
  const auto fit = [chart, a, span, ticks, percent] {
    const double h = chart->plotArea().height();
    if (h > 0) a->setTickInterval(readableStep(a, span, ticks, h, percent));
  };
  fit();
  QObject::connect(chart, &QChart::plotAreaChanged, a, fit);  // disconnected when the axis goes
}

}  // namespace scaffold::ui
