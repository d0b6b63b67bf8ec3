// Value axes with ticks at round numbers, shared by the QtCharts views and the report's figures.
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

// The ticks of an axis over [lo, hi]: the smallest step of 1, 2 or 5 times a power of ten that
// covers the range in at most `intervals` whole steps, and the range widened to those steps
// (0..22 in at most 5 intervals: step 5, axis 0..25, labels 0, 5, ..., 25). decimals: the
// digits after the point a label needs (step 0.5: 1).
struct Ticks {
  double lo = 0, hi = 1, step = 1;
  int decimals = 0;
  int intervals() const { return static_cast<int>(std::lround((hi - lo) / step)); }
};

inline double nextNiceStep(double step) {
  const double p = std::pow(10.0, std::floor(std::log10(step) + 1e-9)), m = step / p;
  return (m < 1.5 ? 2.0 : m < 3.5 ? 5.0 : 10.0) * p;
}

inline Ticks roundTicks(double lo, double hi, int intervals) {
  intervals = std::max(1, intervals);
  if (!(hi > lo)) hi = lo + 1;
  Ticks t;
  t.step = niceStep(hi - lo, intervals);
  for (;;) {
    // The tolerance keeps a bound that is a whole step (20.000000001 from arithmetic) from
    // gaining an interval.
    t.lo = std::floor(lo / t.step + 1e-9) * t.step;
    t.hi = std::ceil(hi / t.step - 1e-9) * t.step;
    if (t.intervals() <= intervals) break;
    t.step = nextNiceStep(t.step);
  }
  t.decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(t.step) - 1e-9)));
  return t;
}

// An axis showing exactly the ticks t, labelled with t.decimals digits.
inline void applyTicks(QValueAxis* a, const Ticks& t) {
  a->setRange(t.lo, t.hi);
  a->setTickType(QValueAxis::TicksDynamic);
  a->setTickAnchor(t.lo);
  a->setTickInterval(t.step);
  a->setLabelFormat(QString("%.%1f").arg(t.decimals));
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
