#include "ui/learning_curve_view.h"

#include <QChart>
#include <QChartView>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <QHBoxLayout>
#include <algorithm>
#include <map>

#include "ui/chart_axis.h"
#include "ui/scene_renderer.h"

namespace scaffold::ui {

namespace {
// The primitives' colours of the selection view for their regions, dark grey for the full track.
QColor courseColour(const core::CourseId& c) {
  const std::string& r = c.region();
  const Rgba col = r == "left" ? selectionColour(0, 3) : r == "straight" ? selectionColour(1, 3)
                   : r == "right" ? selectionColour(2, 3) : Rgba{0.2f, 0.2f, 0.2f, 1};
  return QColor::fromRgbF(col.r, col.g, col.b);
}
}  // namespace

LearningCurveView::LearningCurveView(QWidget* parent) : QWidget(parent) {
  // Side by side, so that a low dock gives each chart its full height; one legend for both.
  auto* l = new QHBoxLayout(this);
  for (QChartView** v : {&completion_, &speed_}) {
    *v = new QChartView(new QChart(), this);
    (*v)->setRenderHint(QPainter::Antialiasing);
    // Below this the title, legend and axes leave no plot; the dock scrolls instead (the value
    // axis thins its ticks to the plot's height, chart_axis.h).
    (*v)->setMinimumSize(280, 150);
    (*v)->chart()->setMargins(QMargins(4, 4, 4, 4));
    l->addWidget(*v);
  }
  completion_->chart()->legend()->hide();
  speed_->chart()->legend()->setAlignment(Qt::AlignRight);
  completion_->chart()->setTitle(tr("Completion % per practice run"));
  speed_->chart()->setTitle(tr("Mean speed m/s per practice run"));
}

void LearningCurveView::setHistory(const std::vector<core::RunRecord>& history) {
  // Series per course, x = the practice run's number in the session (1, 2, ...).
  std::map<core::CourseId, std::vector<QPointF>> comp, speed;
  points_ = 0;
  for (const auto& r : history) {
    if (r.kind != core::RunKind::Practice) continue;
    ++points_;
    comp[r.course].push_back({static_cast<double>(points_), r.completion});
    speed[r.course].push_back({static_cast<double>(points_), r.speed_mean});
  }
  auto fill = [&](QChartView* view, const std::map<core::CourseId, std::vector<QPointF>>& data, double ymax) {
    QChart* ch = view->chart();
    ch->removeAllSeries();
    for (QAbstractAxis* a : ch->axes()) ch->removeAxis(a), delete a;
    auto* x = new QValueAxis;
    x->setRange(0, std::max(1, points_) + 1);
    x->setLabelFormat("%d");
    // (the x axis is the practice run's number: the titles say so)
    auto* y = new QValueAxis;
    double top = 0;
    for (const auto& [course, pts] : data)
      for (const auto& p : pts) top = std::max(top, p.y() * 1.1);
    roundAxisFitted(ch, y, top > 0 ? top : 1, 5, ymax > 0);
    x->setTickType(QValueAxis::TicksDynamic);
    x->setTickAnchor(0);
    // Whole run numbers only (with fewer than 8 runs a finer step labelled "0 0 0 0 0 1 1 ..."),
    // the range staying [0, runs + 1].
    x->setTickInterval(std::max(1.0, niceStep(points_ + 1, 8)));
    ch->addAxis(x, Qt::AlignBottom);
    ch->addAxis(y, Qt::AlignLeft);
    for (const auto& [course, pts] : data) {
      auto* line = new QLineSeries;
      auto* dots = new QScatterSeries;
      line->setName(course.isFull() ? tr("full track") : QString::fromStdString(course.region()));
      line->setColor(courseColour(course));
      dots->setColor(courseColour(course));
      dots->setMarkerSize(6);
      for (const auto& p : pts) line->append(p), dots->append(p);
      ch->addSeries(line);
      ch->addSeries(dots);
      for (auto* s : {static_cast<QXYSeries*>(line), static_cast<QXYSeries*>(dots)}) s->attachAxis(x), s->attachAxis(y);
      if (!ch->legend()->markers(dots).isEmpty()) ch->legend()->markers(dots).front()->setVisible(false);
    }
  };
  fill(completion_, comp, 100);
  fill(speed_, speed, 0);
}

}  // namespace scaffold::ui
