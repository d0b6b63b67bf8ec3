// The learning curve (paper Fig. 6) from the session's history: for every practice run, at its
// history number, the completion (% of its course) and the mean translational speed, one
// colour per course (each primitive's region and the full track), the two charts side by side.
#pragma once
#include <QWidget>

#include "core/history.h"

class QChartView;

namespace scaffold::ui {

class LearningCurveView : public QWidget {
  Q_OBJECT
 public:
  explicit LearningCurveView(QWidget* parent = nullptr);
  void setHistory(const std::vector<core::RunRecord>& history);
  int pointCount() const { return points_; }  // practice runs plotted
  static constexpr int kMaxDots = 2000;        // beyond this many runs, the lines without a dot each
  int lastRun() const { return last_id_; }     // the highest history number plotted (0: none)

 private:
  QChartView *completion_ = nullptr, *speed_ = nullptr;
  int points_ = 0;
  int last_id_ = 0;
};

}  // namespace scaffold::ui
