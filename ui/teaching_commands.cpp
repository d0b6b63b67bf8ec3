#include "ui/teaching_commands.h"

#include <QMessageBox>
#include <numeric>

#include "ui/background_task.h"
#include "ui/feedback_dock.h"
#include "ui/run_presenter.h"
#include "ui/teaching_toolbar.h"
#include "ui/teleop_loop.h"

namespace scaffold::ui {

namespace {
class StepCommand : public QUndoCommand {
 public:
  StepCommand(sim::Teaching& t, const QString& text, sim::TeachingState before, sim::TeachingState after)
      : QUndoCommand(text), t_(t), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { t_.restore(before_); }
  void redo() override {
    if (first_) first_ = false;  // already applied when pushed
    else t_.restore(after_);
  }

 private:
  sim::Teaching& t_;
  sim::TeachingState before_, after_;
  bool first_ = true;
};
}  // namespace

TeachingCommands::TeachingCommands(Parts p, QObject* parent) : QObject(parent), p_(p) {
  connect(p_.teleop, &TeleopLoop::finished, this, &TeachingCommands::finishDemo);
}

bool TeachingCommands::busy() const { return p_.task->running(); }

void TeachingCommands::demonstrate() {
  if (busy() || p_.teleop->active()) return;
  const core::CourseId c = p_.toolbar->course();
  p_.teleop->start(t_->arena(), c, t_->nextSeed(core::RunKind::Demo));
  p_.shown->beginDemo(c);
  emit message(tr("Demonstrating: arrow keys change target speeds, Space stops, Esc ends."), 0);
}

void TeachingCommands::finishDemo() {
  const sim::Episode& e = *p_.teleop->episode();
  const auto b = QMessageBox::question(p_.window, tr("Demonstration ended"),
                                       tr("The demonstration ended (%1, %2 steps). Keep it in the dataset?")
                                           .arg(QString::fromStdString(core::outcomeName(e.outcome())))
                                           .arg(e.trace().size()),
                                       QMessageBox::Yes | QMessageBox::No);
  if (b != QMessageBox::Yes) {
    p_.teleop->discard();
    return emit message(tr("Demonstration discarded."), 4000);
  }
  p_.task->wait();  // (nothing else starts while demonstrating; this is a guard)
  sim::TeachingState before = t_->state();
  core::RouteCounts added;
  const core::CourseId c = p_.teleop->course();
  const std::uint64_t seed = p_.teleop->seed();
  t_->keepDemonstration(c, seed, p_.teleop->take(), &added);
  const std::size_t n = std::accumulate(added.begin(), added.end(), std::size_t{0});
  rederive(tr("Demonstration"), std::move(before), [n] { return tr("Kept the demonstration: %1 points.").arg(n); });
}

void TeachingCommands::practice() {
  if (busy() || p_.teleop->active()) return;
  sim::TeachingState before = t_->state();
  try {
    t_->practise(p_.toolbar->course(), t_->nextSeed(core::RunKind::Practice));
  } catch (const std::exception& e) {
    QMessageBox::information(p_.window, tr("Practice run"), QString::fromStdString(e.what()));
    return;
  }
  done(tr("Practice run"), std::move(before));
  const core::RunRecord& r = t_->history().runs.back();
  p_.shown->show(&r, 0);
  p_.shown->play();
  emit message(tr("Practice run #%1: %2, %3% of the course at %4 m/s. Select a segment to give feedback.")
                   .arg(r.id)
                   .arg(QString::fromStdString(core::outcomeName(r.outcome)))
                   .arg(r.completion, 0, 'f', 1)
                   .arg(r.speed_mean, 0, 'f', 2),
               0);
}

void TeachingCommands::applyFeedback(const core::FeedbackItem& item) {
  if (busy() || p_.teleop->active()) return;
  const core::RunRecord* r = t_->history().latestPractice();
  if (!r || r != p_.shown->shownRun())
    return emit message(tr("Feedback goes on the latest practice run: select it in the history."), 5000);
  sim::TeachingState before = t_->state();
  core::RouteCounts added;
  try {
    added = t_->giveFeedback(item);
  } catch (const std::exception& e) {
    QMessageBox::warning(p_.window, tr("Feedback"), QString::fromStdString(e.what()));
    return;
  }
  QStringList parts;
  for (std::size_t j = 0; j < added.size(); ++j)
    if (added[j]) parts << QString("%1 → %2").arg(added[j]).arg(QString::fromStdString(t_->learner().dataset(static_cast<int>(j)).name));
  const QString what = FeedbackDock::describe(item);
  rederive(what, std::move(before), [what, parts] { return tr("%1 applied: %2").arg(what, parts.join(", ")); });
}

void TeachingCommands::deleteDemonstration(int id) {
  if (busy() || p_.teleop->active()) return;
  sim::TeachingState before = t_->state();
  std::size_t n = 0;
  try {
    n = t_->deleteDemonstration(id);
  } catch (const std::invalid_argument&) {
    return emit message(tr("Select a demonstration in the history."), 4000);
  }
  rederive(tr("Delete demonstration #%1").arg(id), std::move(before),
           [id, n] { return tr("Deleted demonstration #%1 (%2 points)").arg(id).arg(n); });
}

void TeachingCommands::done(const QString& text, sim::TeachingState before) {
  p_.undo->push(new StepCommand(*t_, text, std::move(before), t_->state()));
}

void TeachingCommands::rederive(const QString& text, sim::TeachingState before, std::function<QString()> message) {
  emit this->message(tr("%1: re-deriving the policies...").arg(text), 0);
  sim::Teaching* t = t_;
  p_.task->start([t](const BackgroundTask::Control& c) { t->update(c.task()); },
                 [=, this, before = std::move(before)](BackgroundTask::Result r, const QString& error) mutable {
                   if (r == BackgroundTask::Result::Done) {
                     done(text, std::move(before));
                     return emit this->message(message(), 6000);
                   }
                   t->restore(std::move(before));
                   emit restored();
                   emit this->message(r == BackgroundTask::Result::Cancelled
                                          ? tr("Cancelled: the session is as it was before.")
                                          : tr("Failed (%1): the session is as it was before.").arg(error),
                                      5000);
                 });
}

}  // namespace scaffold::ui
