// The teaching toolbar: the course to teach on (a primitive's region or the full track), the
// demonstrate / practise / play actions, the path colouring, the support map with its speed,
// and the session's phase and practice count.
#pragma once
#include <QToolBar>

#include "core/history.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace scaffold::ui {

class TeachingToolbar : public QToolBar {
  Q_OBJECT
 public:
  // `actions`: demonstrate, practise, play; `support`: the (checkable) support map action.
  TeachingToolbar(const QList<QAction*>& actions, QAction* support, QWidget* parent);
  core::CourseId course() const;
  void setCourse(const core::CourseId& c);
  void setColouring(bool by_selection);
  double supportSpeed() const;
  void setSupportSpeed(double v);  // without supportSpeedChanged
  void showCounts(int phase, int practice_runs);

 signals:
  void colouringChanged(bool by_selection);
  void supportSpeedChanged(double speed);

 private:
  QComboBox *course_ = nullptr, *colouring_ = nullptr;
  QDoubleSpinBox* support_speed_ = nullptr;
  QLabel* counter_ = nullptr;
};

}  // namespace scaffold::ui
