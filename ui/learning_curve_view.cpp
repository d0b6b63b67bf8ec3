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
  completion_->chart()->setTitle(tr("Completion % by practice run #"));
  speed_->chart()->setTitle(tr("Mean speed m/s by practice run #"));
}

void LearningCurveView::setHistory(const std::vector<core::RunRecord>& history) {
  // Per course, stretches of practice runs with no other course's practice run between them;
  // x = the run's number in the history (#N), so a point can be found there. A course taken up
  // again after another course's runs starts a new line: feedback in between may have changed
  // its policy, so the join would claim a continuity that was not there.
  std::map<core::CourseId, std::vector<std::vector<QPointF>>> comp, speed;
  points_ = 0;
  last_id_ = 0;
  int first_id = 0;
  const core::CourseId* previous = nullptr;
  for (const auto& r : history) {
    if (r.kind != core::RunKind::Practice) continue;
    if (++points_ == 1) first_id = r.id;
    first_id = std::min(first_id, r.id);
    last_id_ = std::max(last_id_, r.id);
    if (!previous || !(*previous == r.course)) comp[r.course].emplace_back(), speed[r.course].emplace_back();
    previous = &r.course;
    comp[r.course].back().push_back({static_cast<double>(r.id), r.completion});
    speed[r.course].back().push_back({static_cast<double>(r.id), r.speed_mean});
  }
  using Lines = std::map<core::CourseId, std::vector<std::vector<QPointF>>>;
  auto fill = [&](QChartView* view, const Lines& data, double ymax) {
    QChart* ch = view->chart();
    ch->removeAllSeries();
    for (QAbstractAxis* a : ch->axes()) ch->removeAxis(a), delete a;
    auto* x = new QValueAxis;
    // From just before the first practice run (the demonstrations before it would leave the
    // left of the chart empty) to just after the last.
    x->setRange(std::max(0, first_id - 1), std::max({1, first_id, last_id_}) + 1);
    x->setLabelFormat("%d");
    auto* y = new QValueAxis;
    double top = 0;
    for (const auto& [course, lines] : data)
      for (const auto& pts : lines)
        for (const auto& p : pts) top = std::max(top, p.y() * 1.1);
    roundAxisFitted(ch, y, top > 0 ? top : 1, 5, ymax > 0);
    x->setTickType(QValueAxis::TicksDynamic);
    x->setTickAnchor(0);
    // Whole run numbers only (with fewer than 8 runs a finer step labelled "0 0 0 0 0 1 1 ..."),
    // the range staying [0, last run + 1].
    x->setTickInterval(std::max(1.0, niceStep(x->max() - x->min(), 8)));
    ch->addAxis(x, Qt::AlignBottom);
    ch->addAxis(y, Qt::AlignLeft);
    // A dot per run while they can be told apart; beyond kMaxDots (more runs than the chart has
    // pixels across) the lines alone: QtCharts draws each marker as an item of its own, and a
    // 60,000-run session took seconds to show, 100,000 most of a minute.
    const bool with_dots = points_ <= kMaxDots;
    for (const auto& [course, lines] : data) {
      auto* dots = new QScatterSeries;
      dots->setColor(courseColour(course));
      dots->setMarkerSize(6);
      QList<QPointF> all;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        auto* line = new QLineSeries;
        line->setName(course.isFull() ? tr("full track") : QString::fromStdString(course.region()));
        line->setColor(courseColour(course));
        const QList<QPointF> pts(lines[i].begin(), lines[i].end());
        line->replace(pts);  // one update, not one per point
        // A line of one run draws nothing: its dot shows it, however many runs there are.
        if (with_dots || pts.size() == 1) all += pts;
        ch->addSeries(line);
        line->attachAxis(x), line->attachAxis(y);
        // One legend entry per course: its first line's.
        if (i > 0 && !ch->legend()->markers(line).isEmpty()) ch->legend()->markers(line).front()->setVisible(false);
      }
      dots->replace(all);
      ch->addSeries(dots);
      dots->attachAxis(x), dots->attachAxis(y);
      if (!ch->legend()->markers(dots).isEmpty()) ch->legend()->markers(dots).front()->setVisible(false);
    }
  };
  fill(completion_, comp, 100);
  fill(speed_, speed, 0);
}

}  // namespace scaffold::ui
