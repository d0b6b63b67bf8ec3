// The toolbars: teaching (the course to teach on — a primitive's region or the full track —,
// the demonstrate / practise / practise live / play actions, the course's phase and practice count) and
// view (the path colouring, following the robot, the support map with its speed). The
// window puts the view toolbar on a second row when one row cannot hold both.
#pragma once
#include <QToolBar>
#include <map>

#include "core/history.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace scaffold::ui {

class TeachingToolbar : public QToolBar {
  Q_OBJECT
 public:
  // `actions`: demonstrate, practise, practise live, play.
  TeachingToolbar(const QList<QAction*>& actions, QWidget* parent);
  core::CourseId course() const;
  void setCourse(const core::CourseId& c);
  // Off while a demonstration or live run is driven: the box had kept the arrow keys and
  // changed the course under a demonstration that went on on the course it began on.
  void setCourseEnabled(bool on);
  // The counter: the chosen course's phase (1 on a region, 2 on the full track: what its next
  // practice run and feedback will be) and the session's practice runs on it and in all;
  // it follows the course box.
  void showCounts(const core::History& h);
  QString counterText() const;

 signals:
  void courseChanged();
  void coursePicked();  // the person chose a course in the box (not the window setting it)
  void counterChanged();  // its text, and so the toolbar's width, changed

 private:
  QComboBox* course_ = nullptr;
  QLabel* counter_ = nullptr;
  std::map<core::CourseId, int> practice_;  // practice runs per course
  int practice_all_ = 0;
  void updateCounter();
};

class ViewToolbar : public QToolBar {
  Q_OBJECT
 public:
  // `follow`, `support`: the checkable follow-the-robot and support map actions.
  ViewToolbar(QAction* follow, QAction* support, QWidget* parent);
  void setColouring(bool by_selection);
  double supportSpeed() const;
  void setSupportSpeed(double v);  // without supportSpeedChanged

 signals:
  void colouringChanged(bool by_selection);
  void supportSpeedChanged(double speed);

 private:
  QComboBox* colouring_ = nullptr;
  QDoubleSpinBox* support_speed_ = nullptr;
};

}  // namespace scaffold::ui
