// The learning curve's x axis is the run's history number: its ticks are whole numbers, also
// for a session with few runs or none (a step of 0.2 under "%d" labels read 0 0 0 0 0 1 1 ...);
// a course taken up again after another course's runs starts a new line.
#include "ui/learning_curve_view.h"

#include <QChartView>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <cmath>

#include "core/history.h"
#include "ui_test.h"

using namespace scaffold;

class LearningCurveViewTest : public QObject {
  Q_OBJECT
 private slots:
  void theRunAxisTicksWholeNumbers() {
    ui::LearningCurveView view;
    view.resize(700, 220);
    std::vector<core::RunRecord> runs;
    for (int n : {0, 3, 7, 40}) {
      while (static_cast<int>(runs.size()) < n) {
        core::RunRecord r;
        r.id = static_cast<int>(runs.size()) + 1;
        r.kind = core::RunKind::Practice;
        r.course = core::CourseId::region("left");
        r.completion = 50;
        r.speed_mean = 1;
        runs.push_back(r);
      }
      view.setHistory(runs);
      QCOMPARE(view.pointCount(), n);
      const auto charts = view.findChildren<QChartView*>();
      QCOMPARE(charts.size(), 2);
      for (QChartView* cv : charts) {
        auto* x = qobject_cast<QValueAxis*>(cv->chart()->axes(Qt::Horizontal).value(0));
        QVERIFY(x);
        QVERIFY2(x->tickInterval() >= 1 && x->tickInterval() == std::floor(x->tickInterval()),
                 qPrintable(QString("%1 runs: tick interval %2").arg(n).arg(x->tickInterval())));
        QCOMPARE(x->max(), std::max(1, n) + 1.0);
      }
    }
  }

  // A dot per run up to kMaxDots runs; beyond, the lines alone, every run still on them (a
  // 60,000-run session spent seconds drawing the dots, which could no longer be told apart).
  void manyRunsAreDrawnAsLinesWithoutDots() {
    ui::LearningCurveView view;
    std::vector<core::RunRecord> runs;
    const auto dotsAndPoints = [&] {
      view.setHistory(runs);
      qsizetype dots = 0, points = 0;
      for (QChartView* cv : view.findChildren<QChartView*>())
        for (QAbstractSeries* se : cv->chart()->series()) {
          if (auto* d = qobject_cast<QScatterSeries*>(se)) dots += d->count();
          else if (auto* l = qobject_cast<QLineSeries*>(se)) points += l->count();
        }
      return std::make_pair(dots, points);
    };
    for (int i = 0; i < ui::LearningCurveView::kMaxDots; ++i) {
      core::RunRecord r;
      r.id = i + 1, r.kind = core::RunKind::Practice, r.course = core::CourseId::full(), r.completion = i % 100;
      runs.push_back(r);
    }
    QCOMPARE(dotsAndPoints(), std::make_pair(qsizetype{2} * ui::LearningCurveView::kMaxDots, qsizetype{2} * ui::LearningCurveView::kMaxDots));
    runs.push_back(runs.back());
    runs.back().id += 1;
    QCOMPARE(dotsAndPoints(), std::make_pair(qsizetype{0}, qsizetype{2} * (ui::LearningCurveView::kMaxDots + 1)));
    // A course's line of one run draws nothing: its dot stays, however many runs there are.
    runs.push_back(runs.back());
    runs.back().id += 1, runs.back().course = core::CourseId::region("left");
    QCOMPARE(dotsAndPoints(), std::make_pair(qsizetype{2}, qsizetype{2} * (ui::LearningCurveView::kMaxDots + 2)));
  }

  void pointsSitAtTheirHistoryNumbersAndACourseTakenUpAgainStartsANewLine() {
    ui::LearningCurveView view;
    view.resize(700, 220);
    // #1 a demonstration, #2-#3 left practice, #4 full track, #5 left again, #6 a demonstration.
    std::vector<core::RunRecord> runs;
    auto add = [&](core::RunKind kind, core::CourseId course, double completion) {
      core::RunRecord r;
      r.id = static_cast<int>(runs.size()) + 1;
      r.kind = kind;
      r.course = course;
      r.completion = completion;
      r.speed_mean = 1;
      runs.push_back(r);
    };
    const auto left = core::CourseId::region("left");
    add(core::RunKind::Demo, left, 100);
    add(core::RunKind::Practice, left, 20);
    add(core::RunKind::Practice, left, 30);
    add(core::RunKind::Practice, core::CourseId::full(), 40);
    add(core::RunKind::Practice, left, 50);
    add(core::RunKind::Demo, left, 100);
    view.setHistory(runs);
    view.show();  // a legend marker of a widget never shown reads invisible
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCOMPARE(view.pointCount(), 4);
    QCOMPARE(view.lastRun(), 5);
    QChartView* completion = view.findChildren<QChartView*>().value(0);
    QVERIFY(completion);
    // From just before the first practice run (#2) to just after the last (#5).
    const auto* x = qobject_cast<QValueAxis*>(completion->chart()->axes(Qt::Horizontal).value(0));
    QCOMPARE(x->min(), 1.0);
    QCOMPARE(x->max(), 6.0);
    std::vector<std::vector<QPointF>> left_lines, full_lines;
    std::vector<QPointF> left_dots;
    int left_entries = 0;
    for (QAbstractSeries* a : completion->chart()->series()) {
      auto* xy = static_cast<QXYSeries*>(a);
      const QList<QPointF> p = xy->points();
      const std::vector<QPointF> pts(p.begin(), p.end());
      if (qobject_cast<QScatterSeries*>(a)) {
        if (pts.size() == 3) left_dots = pts;
      } else {
        (xy->name() == "left" ? left_lines : full_lines).push_back(pts);
      }
    }
    // The legend (on the speed chart): one entry for left, however many lines it has.
    QChartView* speed = view.findChildren<QChartView*>().value(1);
    for (QLegendMarker* m : speed->chart()->legend()->markers())
      if (m->isVisible() && m->label() == "left") ++left_entries;
    // Left: #2-#3, then #5 alone (not joined across the full-track run #4), one legend entry.
    QCOMPARE(left_lines.size(), std::size_t{2});
    QCOMPARE(left_lines[0], (std::vector<QPointF>{{2, 20}, {3, 30}}));
    QCOMPARE(left_lines[1], (std::vector<QPointF>{{5, 50}}));
    QCOMPARE(full_lines.size(), std::size_t{1});
    QCOMPARE(full_lines[0], (std::vector<QPointF>{{4, 40}}));
    QCOMPARE(left_dots, (std::vector<QPointF>{{2, 20}, {3, 30}, {5, 50}}));
    QCOMPARE(left_entries, 1);
  }
};

static uitest::Register<LearningCurveViewTest> registered_learning_curve_view("learning_curve_view");
#include "learning_curve_view_test.moc"
