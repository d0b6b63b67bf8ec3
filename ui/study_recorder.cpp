#include "ui/study_recorder.h"

#include <QAction>
#include <QDateTime>
#include <QElapsedTimer>
#include <QKeySequence>
#include <QUndoStack>

#include "core/evaluation_record.h"
#include "ui/evaluate_view.h"
#include "ui/feedback_dock.h"
#include "ui/history_dock.h"
#include "ui/main_window.h"
#include "ui/run_presenter.h"
#include "ui/teaching_toolbar.h"
#include "ui/teleop_loop.h"
#include "ui/wording.h"

namespace scaffold::ui {

using Fields = core::StudyLog::Fields;

Fields feedbackFields(const core::FeedbackItem& item) {
  return {{"first", item.first}, {"last", item.last},           {"credit", item.credit},
          {"op", item.op},       {"param", item.param},         {"text", itemText(item).toStdString()}};
}

std::string utcNow() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString(); }

std::unique_ptr<core::StudyLog> StudyRecorder::open(const QString& path, const Fields& opened) {
  auto clock = std::make_shared<QElapsedTimer>();
  clock->start();
  return std::make_unique<core::StudyLog>(
      path.toStdString(),
      core::StudyLog::Clocks{utcNow, [clock] { return static_cast<double>(clock->nsecsElapsed()) * 1e-9; }}, opened);
}

StudyRecorder::StudyRecorder(std::unique_ptr<core::StudyLog> log, QObject* parent)
    : QObject(parent), log_(std::move(log)) {
  settle_.setSingleShot(true);
  settle_.setInterval(kSettleMs);
  connect(&settle_, &QTimer::timeout, this, &StudyRecorder::noteSelection);
}

StudyRecorder::~StudyRecorder() {
  noteSelection();
  log_->record("log_closed", {{"events", log_->events() + 1}});
  log_->sync();
}

std::string StudyRecorder::keyName(int k) {
  switch (k) {
    case Qt::Key_Up: return "Up";
    case Qt::Key_Down: return "Down";
    case Qt::Key_Left: return "Left";
    case Qt::Key_Right: return "Right";
    case Qt::Key_Space: return "Space";
    case Qt::Key_Escape: return "Escape";
    case Qt::Key_T: return "T";
    default: return QKeySequence(k).toString(QKeySequence::PortableText).toStdString();
  }
}

void StudyRecorder::note(const std::string& event, const Fields& fields) {
  noteSelection();  // a segment still settling came first
  const bool was = log_->stopped();
  log_->record(event, fields);
  if (!was && log_->stopped()) emit stopped(QString::fromStdString(log_->problem()));
}

void StudyRecorder::noteSelection() {
  settle_.stop();
  if (pending_.first < 0 || (pending_ == noted_ && pending_run_ == noted_run_)) return;
  noted_ = pending_;
  noted_run_ = pending_run_;
  pending_ = {-1, -1};
  const bool was = log_->stopped();
  log_->record("segment_selected", {{"run", noted_run_}, {"first", noted_.first}, {"last", noted_.second}});
  if (!was && log_->stopped()) emit stopped(QString::fromStdString(log_->problem()));
}

void StudyRecorder::watch(MainWindow& w) {
  w_ = &w;
  QUndoStack& undo = w.undoStack();
  // The Undo and Redo actions run after the stack has moved: the step undone is the one at
  // the index, the step redone the one before it.
  connect(w.action(Command::Undo), &QAction::triggered, this, [this, &undo] {
    if (const QUndoCommand* c = undo.command(undo.index())) note("undo", {{"step", c->text().toStdString()}});
  });
  connect(w.action(Command::Redo), &QAction::triggered, this, [this, &undo] {
    if (const QUndoCommand* c = undo.command(undo.index() - 1)) note("redo", {{"step", c->text().toStdString()}});
  });
  TeleopLoop* teleop = w.teleop();
  connect(teleop, &TeleopLoop::keyPressed, this, [this, teleop](int k) {
    Fields f = {{"key", keyName(k)}, {"step", teleop->episode() ? teleop->episode()->stepIndex() : 0}};
    if (const sim::LivePractice* live = teleop->livePractice()) f["control"] = live->personDriving() ? "person" : "policy";
    else f["state"] = teleop->state() == TeleopLoop::State::Waiting ? "waiting"
                      : teleop->state() == TeleopLoop::State::Paused ? "paused" : "driving";
    note("key", f);
  });
  // A segment selected is held until it settles; one let go of by the person is noted, one
  // gone because another run is shown (practice, undo, the history) is not a choice of theirs.
  connect(w.presenter(), &RunPresenter::selectionChanged, this, [this] {
    const RunPresenter* shown = w_->presenter();
    if (shown->selection().first < 0) return noteSelection();  // what was pending came first
    pending_ = shown->selection();
    pending_run_ = shown->shownRun() ? shown->shownRun()->id : -1;
    settle_.start();
  });
  connect(w.presenter(), &RunPresenter::selectionLetGo, this, [this] {
    const core::RunRecord* r = w_->presenter()->shownRun();
    note("segment_cleared", {{"run", r ? r->id : -1}});
    noted_ = {-1, -1};
  });
  connect(w.historyDock(), &HistoryDock::runChosen, this, [this](int id) { note("run_shown", {{"run", id}}); });
  connect(w.action(Command::SuggestFeedback), &QAction::triggered, this, [this] {
    const core::RunRecord* r = w_->presenter()->shownRun();
    note("suggestions_asked", {{"run", r ? r->id : -1}});
  });
  connect(w.feedbackDock(), &FeedbackDock::suggestionChosen, this, [this](int i) {
    // The segment it selected is the suggestion's: noted with it, not on its own.
    settle_.stop();
    noted_ = pending_;
    noted_run_ = pending_run_;
    pending_ = {-1, -1};
    const auto& all = w_->presenter()->suggestions();
    Fields f = {{"index", i}};
    if (i >= 0 && i < static_cast<int>(all.size())) {
      const sim::Suggestion& chosen = all[static_cast<std::size_t>(i)];
      const Fields item = feedbackFields(chosen.item);  // lives through the loop
      for (const auto& [k, v] : item.items()) f[k] = v;
      f["reason"] = chosen.reason;
    }
    note("suggestion_chosen", f);
  });
  connect(w.toolbar(), &TeachingToolbar::courseChanged, this,
          [this] { note("course_chosen", {{"course", w_->toolbar()->course().name()}}); });
  EvaluateView* eval = w.evaluateView();
  connect(eval, &EvaluateView::evaluationStarted, this, [this, eval](const QString& label) {
    rows_at_start_ = eval->rows().size();
    note("evaluation_started", {{"label", label.toStdString()}});
  });
  connect(eval, &EvaluateView::evaluationFinished, this, [this, eval] {
    if (eval->rows().size() <= rows_at_start_) return note("evaluation_ended", {{"result", "none"}});
    const core::EvaluationRecord& row = eval->rows().back();
    note("evaluation_ended", {{"result", "row"}, {"label", row.label}, {"summary", Fields(core::evalSummaryJson(row.summary))}});
  });
  // A row added comes with evaluation_ended; the rows all gone is Clear.
  connect(eval, &EvaluateView::resultsChanged, this, [this, eval] {
    if (eval->rows().empty()) note("evaluations_cleared");
  });
}

}  // namespace scaffold::ui
