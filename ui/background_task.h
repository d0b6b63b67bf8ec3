// One long job at a time on a worker thread, with progress and cancel, for every place the
// workstation does slow work: re-deriving policies after a teaching step, exporting a video,
// evaluating a policy. The job reads its Control: a cancel flag to poll (or to hand to
// core::TaskControl, which throws core::Cancelled) and a progress counter to advance. The
// finish callback runs on the GUI thread with how the job ended.
#pragma once
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <atomic>
#include <functional>

#include "core/tuning.h"

namespace scaffold::ui {

class BackgroundTask : public QObject {
  Q_OBJECT
 public:
  struct Control {
    const std::atomic<bool>* cancel;
    std::atomic<int>* done;  // units of work done (executions, frames)
    bool cancelled() const { return cancel->load(); }
    core::TaskControl task() const { return {0, cancel}; }
  };
  enum class Result { Done, Cancelled, Failed };
  using Job = std::function<void(const Control&)>;
  using Finish = std::function<void(Result, const QString& error)>;

  explicit BackgroundTask(QObject* parent = nullptr);
  ~BackgroundTask() override;  // cancels the job and waits for it

  // Starts `job` on a worker thread; false (and nothing started) while one is running.
  // A job that throws core::Cancelled, or throws anything after cancel(), was cancelled;
  // any other exception failed it (its message is the error).
  bool start(Job job, Finish finish);
  bool running() const { return running_; }
  void cancel() { cancel_ = true; }
  int done() const { return done_.load(); }
  // Blocks until the job has ended and its finish callback has run.
  void wait();

 signals:
  void runningChanged(bool running);
  void progress(int done);  // every 100 ms while running, and once at the end

 private:
  void finished();
  QFutureWatcher<void> watcher_;
  QTimer poll_;
  std::atomic<bool> cancel_{false};
  std::atomic<int> done_{0};
  bool running_ = false;
  Finish finish_;
  Result result_ = Result::Done;
  QString error_;
};

// A task's state for a status bar: a busy bar and a Cancel button, shown while it runs.
class TaskIndicator : public QWidget {
  Q_OBJECT
 public:
  TaskIndicator(BackgroundTask* task, QWidget* parent);
};

}  // namespace scaffold::ui
