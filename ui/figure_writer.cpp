#include "ui/figure_writer.h"

#include <QApplication>
#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QBuffer>
#include <QEventLoop>
#include <QGraphicsScene>
#include <QImage>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QSvgGenerator>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <exception>

#include "core/atomic_file.h"
#include "ui/chart_axis.h"
#include "ui/scene_renderer.h"

namespace scaffold::ui {

namespace fig = app::figures;

namespace {

// The series colours of QtCharts' default (light) theme, in the order the workstation's charts
// get them; set explicitly so that a line, its dots and its error bars share one.
const QColor kPalette[] = {QColor(0x20, 0x9f, 0xdf), QColor(0x99, 0xca, 0x53), QColor(0xf6, 0xa6, 0x25),
                           QColor(0x6d, 0x5f, 0xd5), QColor(0xbf, 0x59, 0x3e)};
const QColor kInk(0x40, 0x40, 0x44);  // the theme's label colour: error and median bars

QColor palette(std::size_t i) { return kPalette[i % std::size(kPalette)]; }

QChart* newChart(const std::string& title) {
  auto* ch = new QChart;
  ch->setTitle(QString::fromStdString(title));
  QFont f = ch->titleFont();
  f.setPointSizeF(f.pointSizeF() * 1.25);
  f.setBold(true);
  ch->setTitleFont(f);
  ch->legend()->setAlignment(Qt::AlignBottom);
  ch->setMargins(QMargins(8, 8, 12, 8));
  ch->setBackgroundRoundness(0);
  return ch;
}

// Ticks of an axis whose data reach `data_max`, in at most `intervals` intervals.
Ticks ticksFor(const fig::Axis& a, double data_max, int intervals) {
  if (a.percent) return Ticks{0, 105, 20, 0};  // as the workstation: 100 % off the frame
  const double top = std::isnan(a.max) ? data_max : a.max;
  return roundTicks(a.min, top > a.min ? top : a.min + 1, intervals);
}

// Labels about every 90 px at most (the workstation's 1.5 label heights, and room for them).
int xIntervals(QSize s) { return std::clamp(s.width() / 90, 2, 10); }
int yIntervals(QSize s) { return std::clamp(s.height() / 90, 2, 8); }

QValueAxis* valueAxis(const fig::Axis& a, const Ticks& t) {
  auto* ax = new QValueAxis;
  ax->setTitleText(QString::fromStdString(a.title));
  applyTicks(ax, t);
  return ax;
}

void hideFromLegend(QChart* ch, QAbstractSeries* s) {
  for (QLegendMarker* m : ch->legend()->markers(s)) m->setVisible(false);
}

// A vertical error bar lo..hi at x with caps of half-width cap (x units), as one line series,
// kept inside the axes' ranges [x0, x1] x [y0, y1] (an SVG is not clipped to the plot area as
// the raster is): an end cut at the range has no cap, which shows that it goes on.
struct Range {
  double x0, x1, y0, y1;
};
void errorBar(QChart* ch, QAbstractAxis* x, QAbstractAxis* y, double xv, double lo, double hi, double cap, QColor c,
              const Range& r) {
  if (xv < r.x0 || xv > r.x1 || hi < r.y0 || lo > r.y1) return;
  const double a = std::max(r.x0, xv - cap), b = std::min(r.x1, xv + cap);
  auto* s = new QLineSeries;
  if (lo >= r.y0) s->append({{a, lo}, {b, lo}});
  s->append({{xv, std::max(lo, r.y0)}, {xv, std::min(hi, r.y1)}});
  if (hi <= r.y1) s->append({{a, hi}, {b, hi}});
  s->setPen(QPen(c, 1.3));
  ch->addSeries(s);
  s->attachAxis(x);
  s->attachAxis(y);
  hideFromLegend(ch, s);
}

double finiteOr(double v, double d) { return std::isfinite(v) ? v : d; }

}  // namespace

QChart* lineChart(const fig::LineChart& c, QSize size) {
  QChart* ch = newChart(c.title);
  double xmax = c.x.min, ymax = c.y.min;
  for (const auto& s : c.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      xmax = std::max(xmax, finiteOr(s.x[i], xmax));
      ymax = std::max(ymax, finiteOr(s.y[i] + (i < s.err.size() ? s.err[i] : 0.0), ymax));
    }
  const Ticks tx = ticksFor(c.x, xmax, xIntervals(size)), ty = ticksFor(c.y, ymax, yIntervals(size));
  QValueAxis* x = valueAxis(c.x, tx);
  QValueAxis* y = valueAxis(c.y, ty);
  ch->addAxis(x, Qt::AlignBottom);
  ch->addAxis(y, Qt::AlignLeft);
  const double cap = 5.0 * (tx.hi - tx.lo) / std::max(100, size.width() - 120);  // about 5 px
  bool named = false;
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const fig::Series& s = c.series[k];
    const QColor col = palette(k);
    auto* line = new QLineSeries;
    auto* dots = new QScatterSeries;
    line->setName(QString::fromStdString(s.name));
    line->setPen(QPen(col, 2));
    dots->setColor(col);
    dots->setBorderColor(col);
    dots->setMarkerSize(7);
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) line->append(s.x[i], s.y[i]), dots->append(s.x[i], s.y[i]);
    for (QXYSeries* xy : {static_cast<QXYSeries*>(line), static_cast<QXYSeries*>(dots)}) {
      ch->addSeries(xy);
      xy->attachAxis(x);
      xy->attachAxis(y);
    }
    hideFromLegend(ch, dots);
    if (s.name.empty()) hideFromLegend(ch, line);
    named = named || !s.name.empty();
    for (std::size_t i = 0; i < s.err.size() && i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.err[i]) && s.err[i] > 0 && std::isfinite(s.y[i]))
        errorBar(ch, x, y, s.x[i], s.y[i] - s.err[i], s.y[i] + s.err[i], cap, col.darker(140), {tx.lo, tx.hi, ty.lo, ty.hi});
  }
  ch->legend()->setVisible(named);
  return ch;
}

QChart* barChart(const fig::BarChart& c, QSize size) {
  QChart* ch = newChart(c.title);
  auto* series = new QBarSeries;
  constexpr double kWidth = 0.8;  // of a group, shared by its bars
  series->setBarWidth(kWidth);
  double ymax = c.y.min;
  for (std::size_t k = 0; k < c.sets.size(); ++k) {
    const fig::BarSet& s = c.sets[k];
    auto* set = new QBarSet(QString::fromStdString(s.name));
    set->setColor(palette(k));
    set->setBorderColor(palette(k));
    for (std::size_t g = 0; g < c.groups.size(); ++g) {
      const double v = g < s.value.size() ? s.value[g] : NAN;
      *set << finiteOr(v, 0.0);  // no bar: a bar of height 0
      ymax = std::max(ymax, finiteOr(v + (g < s.err.size() ? finiteOr(s.err[g], 0.0) : 0.0), ymax));
    }
    series->append(set);
  }
  ch->addSeries(series);
  auto* x = new QBarCategoryAxis;
  for (const auto& g : c.groups) x->append(QString::fromStdString(g));
  x->setTitleText(QString::fromStdString(c.x_title));
  const Ticks ty = ticksFor(c.y, ymax, yIntervals(size));
  QValueAxis* y = valueAxis(c.y, ty);
  ch->addAxis(x, Qt::AlignBottom);
  ch->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  // QBarSeries puts set k of n in group g over [g - w/2 + k w/n, g - w/2 + (k + 1) w/n].
  const double n = static_cast<double>(std::max<std::size_t>(1, c.sets.size())), bar = kWidth / n;
  for (std::size_t k = 0; k < c.sets.size(); ++k)
    for (std::size_t g = 0; g < c.groups.size(); ++g) {
      const auto& s = c.sets[k];
      if (g >= s.value.size() || g >= s.err.size() || !std::isfinite(s.value[g]) || !(s.err[g] > 0)) continue;
      const double xc = static_cast<double>(g) - kWidth / 2 + (static_cast<double>(k) + 0.5) * bar;
      errorBar(ch, x, y, xc, s.value[g] - s.err[g], s.value[g] + s.err[g], bar * 0.2, kInk,
               {-0.5, static_cast<double>(c.groups.size()) - 0.5, ty.lo, ty.hi});
    }
  ch->legend()->setVisible(c.sets.size() > 1 || (!c.sets.empty() && !c.sets[0].name.empty()));
  return ch;
}

QChart* stripChart(const fig::StripChart& c, QSize size) {
  QChart* ch = newChart(c.title);
  auto* x = new QBarCategoryAxis;
  double ymax = c.y.min;
  for (const auto& g : c.groups) {
    x->append(QString::fromStdString(g.name));
    for (double v : g.values) ymax = std::max(ymax, finiteOr(v, ymax));
  }
  // Many groups: names upright, so that long policy names get the chart's height, not a
  // group's width (QtCharts elides a label that does not fit).
  if (c.groups.size() > 6) {
    x->setLabelsAngle(-90);
    ch->setMargins(QMargins(8, 8, 12, 18));  // the layout leaves the longest name on the edge
  }
  QValueAxis* y = valueAxis(c.y, ticksFor(c.y, ymax, yIntervals(size)));
  ch->addAxis(x, Qt::AlignBottom);
  ch->addAxis(y, Qt::AlignLeft);
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    const std::vector<double>& all = c.groups[g].values;
    std::vector<double> v;
    for (double d : all)
      if (std::isfinite(d)) v.push_back(d);
    if (v.empty()) continue;
    const double xc = static_cast<double>(g);
    // Dots spread sideways by their index among all the group's values (a value left out as
    // not finite keeps its place empty), so that equal values stay visible and the i-th dot
    // of every column is the same seed.
    auto* dots = new QScatterSeries;
    dots->setColor(palette(g));
    dots->setBorderColor(palette(g).darker(120));
    dots->setMarkerSize(8);
    for (std::size_t i = 0; i < all.size(); ++i)
      if (std::isfinite(all[i]))
        dots->append(xc + (all.size() > 1 ? (static_cast<double>(i) / static_cast<double>(all.size() - 1) - 0.5) * 0.5 : 0.0),
                     all[i]);
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size() / 2;
    const double med = sorted.size() % 2 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
    auto* median = new QLineSeries;
    median->append({{xc - 0.35, med}, {xc + 0.35, med}});
    median->setPen(QPen(kInk, 2.5));
    for (QXYSeries* s : {static_cast<QXYSeries*>(median), static_cast<QXYSeries*>(dots)}) {
      ch->addSeries(s);
      s->attachAxis(x);
      s->attachAxis(y);
      hideFromLegend(ch, s);
    }
  }
  ch->legend()->setVisible(false);
  return ch;
}

void layOut(QGraphicsScene& scene, QChart* chart, QSize size) {
  scene.addItem(chart);
  scene.setSceneRect(0, 0, size.width(), size.height());
  chart->setGeometry(QRectF(0, 0, size.width(), size.height()));
  QCoreApplication::sendPostedEvents();  // the chart's layout requests: axes and plot area placed
}

Drawing draw(QSize size, const QString& title, const std::function<void(QPainter&)>& paint) {
  Drawing d;
  QImage img(size, QImage::Format_RGB32);
  img.fill(Qt::white);
  {
    QPainter p(&img);
    p.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    paint(p);
  }
  QBuffer pb(&d.png);
  pb.open(QIODevice::WriteOnly);
  if (!img.save(&pb, "PNG")) throw std::runtime_error("PNG encoding failed");
  QBuffer sb(&d.svg);
  sb.open(QIODevice::WriteOnly);
  QSvgGenerator g;
  g.setOutputDevice(&sb);
  g.setSize(size);
  g.setViewBox(QRect(QPoint(0, 0), size));
  g.setResolution(96);  // its size in mm is the PNG's at 96 dpi
  g.setTitle(title);
  g.setDescription("Drawn by Scaffold (QtCharts, QSvgGenerator)");
  {
    QPainter p(&g);
    p.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    p.fillRect(QRect(QPoint(0, 0), size), Qt::white);
    paint(p);
  }
  // The generator names the font Qt used ("Sans Serif", "DejaVu Sans"); a viewer without it
  // falls back to its default, often a serif: add the generic family.
  QString svg = QString::fromUtf8(d.svg);
  svg.replace(QRegularExpression("font-family=\"([^\"]*)\""), "font-family=\"\\1, sans-serif\"");
  d.svg = svg.toUtf8();
  return d;
}

Drawing drawChart(QChart* chart, QSize size) {
  QGraphicsScene scene;
  layOut(scene, chart, size);
  const QRectF r(0, 0, size.width(), size.height());
  return draw(size, chart->title(), [&](QPainter& p) { scene.render(&p, r, r); });
}

void writeDrawing(const Drawing& d, const std::string& stem) {
  core::writeFileAtomic(stem + ".png", std::string_view(d.png.constData(), static_cast<std::size_t>(d.png.size())));
  core::writeFileAtomic(stem + ".svg", std::string_view(d.svg.constData(), static_cast<std::size_t>(d.svg.size())));
}

// ---- Fig. 3: maps of the track --------------------------------------------------------------

namespace {
constexpr int kHead = 46;  // title and key lines above the panels, pixels

// The points of a polyline at least min_px apart (and its last): the borders are sampled every
// 5 cm, a quarter of a pixel in a panel, which would make the SVG ten times the size it needs.
QPolygonF thinned(const QPolygonF& in, double min_px) {
  QPolygonF out;
  for (int i = 0; i < in.size(); ++i)
    if (out.isEmpty() || i + 1 == in.size() || QLineF(out.back(), in[i]).length() >= min_px) out << in[i];
  return out;
}
}  // namespace

QSize selectionSize(const fig::SelectionPanels& c, int panel_px) {
  const int cols = std::max<int>(1, static_cast<int>(c.primitives.size()));
  return {panel_px * cols, kHead + panel_px * std::max<int>(1, static_cast<int>(c.runs.size()))};
}

void paintSelectionPanels(QPainter& p, const fig::SelectionPanels& c, int panel_px) {
  const QSize size = selectionSize(c, panel_px);
  p.fillRect(QRect(QPoint(0, 0), size), Qt::white);
  QFont title = p.font();
  title.setPointSizeF(title.pointSizeF() * 1.25);
  title.setBold(true);
  const QFont normal = p.font();
  p.setPen(kInk);
  p.setFont(title);
  p.drawText(QRectF(8, 2, size.width() - 16, 24), Qt::AlignCenter, QString::fromStdString(c.title));
  p.setFont(normal);
  p.drawText(QRectF(8, 24, size.width() - 16, 20), Qt::AlignCenter,
             "dark: the column's primitive dataset predicted the action; light: its feedback dataset; grey: any other");
  if (!c.track) return;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto* b : {&c.track->leftBorder(), &c.track->rightBorder()})
    for (const auto& q : *b) x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  const int n = static_cast<int>(c.primitives.size());
  for (std::size_t r = 0; r < c.runs.size(); ++r)
    for (int j = 0; j < n; ++j) {
      const QRectF cell(j * panel_px, kHead + static_cast<double>(r) * panel_px, panel_px, panel_px);
      const QRectF map = cell.adjusted(10, 24, -10, -8);
      const double sc = std::min(map.width() / (x1 - x0), map.height() / (y1 - y0));
      const double ox = map.center().x() - sc * (x0 + x1) / 2, oy = map.center().y() + sc * (y0 + y1) / 2;
      const auto at = [&](double x, double y) { return QPointF(ox + sc * x, oy - sc * y); };  // world y up
      p.setPen(QPen(QColor(225, 225, 225), 1));
      p.setBrush(Qt::NoBrush);
      p.drawRect(cell.adjusted(2, 2, -2, -2));
      p.setPen(QPen(QColor(90, 90, 90), 1.2));
      for (const auto* b : {&c.track->leftBorder(), &c.track->rightBorder()}) {
        QPolygonF line;
        for (const auto& q : *b) line << at(q.x, q.y);
        p.drawPolyline(thinned(line, 1.5));
      }
      // The whole path in grey, then over it each stretch of steps of dataset j (1) or of its
      // feedback dataset (2) in their colours, joined to the next step so no gap shows.
      const Rgba pc = selectionColour(j, n), fc = selectionColour(j + n, n);
      const QPen pens[] = {QPen(QColor(200, 200, 200), 1.5), QPen(QColor::fromRgbF(pc.r, pc.g, pc.b), 3.2),
                           QPen(QColor::fromRgbF(fc.r, fc.g, fc.b), 3.2)};
      const auto& run = c.runs[r];
      const auto kind = [&](const core::TraceStep& s) { return s.selected == j ? 1 : s.selected == j + n ? 2 : 0; };
      QPolygonF whole;
      for (const auto& s : run) whole << at(s.x, s.y);
      p.setPen(pens[0]);
      p.drawPolyline(whole);
      int counts[3] = {0, 0, 0};
      for (std::size_t i = 0; i < run.size();) {
        const int k = kind(run[i]);
        std::size_t e = i;
        while (e < run.size() && kind(run[e]) == k) ++e;
        counts[k] += static_cast<int>(e - i);
        if (k != 0) {
          p.setPen(pens[k]);
          p.drawPolyline(whole.data() + i, static_cast<int>(std::min(e + 1, run.size()) - i));
        }
        i = e;
      }
      p.setPen(kInk);
      const std::string name = r < c.run_names.size() ? c.run_names[r] + ": " : "";
      p.drawText(QRectF(cell.x() + 6, cell.y() + 4, cell.width() - 12, 18), Qt::AlignCenter,
                 QString("%1%2 (%3 steps; feedback %4)")
                     .arg(QString::fromStdString(name), QString::fromStdString(c.primitives[static_cast<std::size_t>(j)]))
                     .arg(counts[1])
                     .arg(counts[2]));
    }
}

// ---- ReportFigureWriter -----------------------------------------------------------------

namespace {
// f() on the QApplication's thread: directly when called there, otherwise queued to it and
// waited for (that thread runs serveUntil meanwhile). Its exception reaches the caller.
void onGuiThread(const std::function<void()>& f) {
  if (QThread::currentThread() == qApp->thread()) return f();
  std::exception_ptr err;
  QMetaObject::invokeMethod(
      qApp,
      [&] {
        try {
          f();
        } catch (...) {
          err = std::current_exception();
        }
      },
      Qt::BlockingQueuedConnection);
  if (err) std::rethrow_exception(err);
}
QSize qsize(fig::Size s) { return {s.width, s.height}; }
}  // namespace

void ReportFigureWriter::line(const fig::LineChart& c, const std::string& stem, fig::Size size) {
  onGuiThread([&] { writeDrawing(drawChart(lineChart(c, qsize(size)), qsize(size)), stem); });
}
void ReportFigureWriter::bars(const fig::BarChart& c, const std::string& stem, fig::Size size) {
  onGuiThread([&] { writeDrawing(drawChart(barChart(c, qsize(size)), qsize(size)), stem); });
}
void ReportFigureWriter::strips(const fig::StripChart& c, const std::string& stem, fig::Size size) {
  onGuiThread([&] { writeDrawing(drawChart(stripChart(c, qsize(size)), qsize(size)), stem); });
}
void ReportFigureWriter::selection(const fig::SelectionPanels& c, const std::string& stem, int panel_px) {
  onGuiThread([&] {
    writeDrawing(draw(selectionSize(c, panel_px), QString::fromStdString(c.title),
                      [&](QPainter& p) { paintSelectionPanels(p, c, panel_px); }),
                 stem);
  });
}

void ReportFigureWriter::serveUntil(const std::function<bool()>& done) {
  QEventLoop loop;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
    if (done()) loop.quit();
  });
  poll.start(20);
  if (!done()) loop.exec();
}

}  // namespace scaffold::ui
