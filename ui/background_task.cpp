#include "ui/background_task.h"

#include <QHBoxLayout>
#include <QProgressBar>
#include <QPushButton>
#include <QtConcurrent/QtConcurrent>

namespace scaffold::ui {

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent) {
  poll_.setInterval(100);
  connect(&poll_, &QTimer::timeout, this, [this] { emit progress(done_.load()); });
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &BackgroundTask::finished);
}

BackgroundTask::~BackgroundTask() {
  cancel_ = true;
  watcher_.waitForFinished();
}

bool BackgroundTask::start(Job job, Finish finish) {
  if (running_) return false;
  running_ = true;
  cancel_ = false;
  done_ = 0;
  result_ = Result::Done;
  error_.clear();
  finish_ = std::move(finish);
  poll_.start();
  emit runningChanged(true);
  watcher_.setFuture(QtConcurrent::run([this, job = std::move(job)] {
    const Control control{&cancel_, &done_};
    try {
      job(control);
    } catch (const core::Cancelled&) {
      result_ = Result::Cancelled;
    } catch (const std::exception& e) {
      result_ = cancel_.load() ? Result::Cancelled : Result::Failed;
      error_ = QString::fromStdString(e.what());
    }
  }));
  return true;
}

void BackgroundTask::finished() {
  if (!running_) return;
  running_ = false;
  poll_.stop();
  emit progress(done_.load());
  emit runningChanged(false);
  if (finish_) std::exchange(finish_, nullptr)(result_, error_);
}

// No event is processed while waiting: a click or key queued behind the job would act in the
// middle of whatever waits (a save, an end from outside). The watcher's own signal, delivered
// later, finds the job finished.
void BackgroundTask::wait() {
  watcher_.waitForFinished();
  finished();
}

TaskIndicator::TaskIndicator(BackgroundTask* task, QWidget* parent) : QWidget(parent) {
  auto* l = new QHBoxLayout(this);
  l->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QProgressBar(this);
  bar->setRange(0, 0);  // busy: the re-derivation has no count to show
  bar->setMaximumWidth(160);
  auto* cancel = new QPushButton(tr("Cancel"), this);
  l->addWidget(bar);
  l->addWidget(cancel);
  connect(cancel, &QPushButton::clicked, task, &BackgroundTask::cancel);
  connect(task, &BackgroundTask::runningChanged, this, &QWidget::setVisible);
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  hide();
}

}  // namespace scaffold::ui
