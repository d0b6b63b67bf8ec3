// The workstation's teaching commands: demonstrate, practise, apply feedback, delete a
// demonstration. Each does its quick part with sim::Teaching on the GUI thread; re-deriving
// the stale policies runs on the background task, so the window stays responsive. A completed
// step goes onto the undo stack with the states before and after it (derived policies
// included: undo and redo re-derive nothing); a cancelled or failed step brings the state
// before it back.
#pragma once
#include <QObject>
#include <QUndoStack>
#include <functional>

#include "sim/teaching.h"

class QWidget;

namespace scaffold::ui {

class BackgroundTask;
class RunPresenter;
class TeachingToolbar;
class TeleopLoop;

class TeachingCommands : public QObject {
  Q_OBJECT
 public:
  struct Parts {
    QWidget* window;  // parent of the dialogs
    QUndoStack* undo;
    BackgroundTask* task;
    RunPresenter* shown;
    TeleopLoop* teleop;
    TeachingToolbar* toolbar;  // the chosen course
  };
  TeachingCommands(Parts p, QObject* parent);
  void setTeaching(sim::Teaching* t) { t_ = t; }
  bool busy() const;

  void demonstrate();  // starts teleoperation on the chosen course; finished: asks to keep it
  void practice();     // a practice run of the chosen course's policy
  void applyFeedback(const core::FeedbackItem& item);  // on the latest practice run, which must be shown
  void deleteDemonstration(int id);

 signals:
  void message(const QString& text, int timeout_ms);
  void restored();  // a step was abandoned: the state before it is back

 private:
  void finishDemo();
  void done(const QString& text, sim::TeachingState before);
  // The step's policies are re-derived on the background task; message() when done.
  void rederive(const QString& text, sim::TeachingState before, std::function<QString()> message);
  Parts p_;
  sim::Teaching* t_ = nullptr;
};

}  // namespace scaffold::ui
