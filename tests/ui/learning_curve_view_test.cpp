// The learning curve's x axis is the practice run's number: its ticks are whole numbers, also
// for a session with few runs or none (a step of 0.2 under "%d" labels read 0 0 0 0 0 1 1 ...).
#include "ui/learning_curve_view.h"

#include <QChartView>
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
};

static uitest::Register<LearningCurveViewTest> registered_learning_curve_view("learning_curve_view");
#include "learning_curve_view_test.moc"
