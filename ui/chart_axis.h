// Value axes with ticks at round numbers, shared by the QtCharts views.
#pragma once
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

}  // namespace scaffold::ui
