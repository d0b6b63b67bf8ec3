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
  return {{"first", item.first}, {"last", item.last}, {"credit", item.credit},
          {"op", item.op},       {"param", item.param}, {"text", itemText(item).toStdString()}};
}

std::string utcNow() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString(); }

std::unique_ptr<core::StudyLog> StudyRecorder::open(const std::string& path, const Fields& opened) {
  auto clock = std::make_shared<QElapsedTimer>();
  clock->start();
  return std::make_unique<core::StudyLog>(
      path,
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
  record("log_closed", {{"events", log_->events() + 1}});
  log_->sync();
}

void StudyRecorder::sync() {
  const bool was = log_->stopped();
  if (!log_->sync() && !was && log_->stopped()) emit stopped(QString::fromStdString(log_->problem()));
}

// Every line goes through here: a log that stops, or goes on in another file, is said once.
void StudyRecorder::record(const std::string& event, const Fields& fields) {
  const bool was = log_->stopped();
  log_->record(event, fields);
  if (!was && log_->stopped()) emit stopped(QString::fromStdString(log_->problem()));
  if (const std::string n = log_->takeNotice(); !n.empty()) emit moved(QString::fromStdString(n));
}

long long StudyRecorder::stepNo(const QUndoCommand* c) const {
  const auto it = step_no_.find(c);
  return it == step_no_.end() ? 0 : it->second;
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
  Fields f = fields;
  // Steps are numbered as they are done, so an undo or redo says which step it was (their
  // texts repeat: "Practice run"). A step_done is noted just after its push.
  if (w_ && event == "step_done") {
    f["step_no"] = ++steps_;
    if (const QUndoCommand* c = w_->undoStack().command(w_->undoStack().index() - 1)) step_no_[c] = steps_;
  }
  record(event, f);
}

void StudyRecorder::noteSelection() {
  settle_.stop();
  if (pending_.first < 0 || (pending_ == noted_ && pending_run_ == noted_run_)) return;
  noted_ = pending_;
  noted_run_ = pending_run_;
  pending_ = {-1, -1};
  record("segment_selected", {{"run", noted_run_}, {"first", noted_.first}, {"last", noted_.second}});
}

void StudyRecorder::watch(MainWindow& w) {
  w_ = &w;
  QUndoStack& undo = w.undoStack();
  // The Undo and Redo actions run after the stack has moved: the step undone is the one at
  // the index, the step redone the one before it.
  connect(w.action(Command::Undo), &QAction::triggered, this, [this, &undo] {
    if (const QUndoCommand* c = undo.command(undo.index())) note("undo", {{"step", c->text().toStdString()}, {"step_no", stepNo(c)}});
  });
  connect(w.action(Command::Redo), &QAction::triggered, this, [this, &undo] {
    if (const QUndoCommand* c = undo.command(undo.index() - 1)) note("redo", {{"step", c->text().toStdString()}, {"step_no", stepNo(c)}});
  });
  TeleopLoop* teleop = w.teleop();
  connect(teleop, &TeleopLoop::keyPressed, this, [this, teleop](int k) {
    Fields f = {{"key", keyName(k)}, {"step", teleop->episode() ? teleop->episode()->stepIndex() : 0}};
    if (const sim::LivePractice* live = teleop->livePractice()) {
      f["control"] = live->personDriving() ? "person" : "policy";
      // While the policy drives an arrow does nothing, unless it corrects (correction_key follows).
      const bool acts = k == Qt::Key_T || k == Qt::Key_Escape || k == Qt::Key_Space || live->personDriving() ||
                        teleop->correctionStep() >= 0;
      if (!acts) f["ignored"] = true;
      f["state"] = teleop->state() == TeleopLoop::State::Paused ? "paused" : "driving";
    } else f["state"] = teleop->state() == TeleopLoop::State::Waiting ? "waiting"
                      : teleop->state() == TeleopLoop::State::Paused ? "paused" : "driving";
    note("key", f);
  });
  // A segment selected is held until it settles; one let go of by the person is noted, one
  // gone because another run is shown (practice, undo, the history) is not a choice of theirs.
  connect(w.presenter(), &RunPresenter::selectionChanged, this, [this] {
    const RunPresenter* shown = w_->presenter();
    if (shown->selection().first < 0) {
      noteSelection();  // what was pending came first
      noted_ = {-1, -1};  // the same segment selected again is a choice again
      return;
    }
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
  // What the person was shown, asked for or listed again: each suggestion as suggestion_chosen
  // names it, by index; with none, why (the dock's line).
  connect(w.presenter(), &RunPresenter::suggestionsShown, this, [this](bool asked) {
    const RunPresenter* shown = w_->presenter();
    Fields list = Fields::array();
    for (const sim::Suggestion& s : shown->suggestions()) {
      Fields one = feedbackFields(s.item);
      one["reason"] = s.reason;
      list.push_back(one);
    }
    note("suggestions_shown", {{"run", shown->shownRun() ? shown->shownRun()->id : -1},
                               {"asked", asked},
                               {"suggestions", list},
                               {"take_back_run", shown->takeBackRun()},
                               {"status", w_->feedbackDock()->suggestionStatus().toStdString()}});
  });
  connect(w.action(Command::HalfSpeed), &QAction::toggled, this, [this](bool on) { note("half_speed", {{"on", on}}); });
  connect(w.action(Command::CoachKeys), &QAction::toggled, this, [this](bool on) { note("coach_keys", {{"on", on}}); });
  connect(w.feedbackDock(), &FeedbackDock::suggestionChosen, this, [this](int i) {
    // The segment it selected is the suggestion's: noted with it, not on its own.
    settle_.stop();
    noted_ = pending_;
    noted_run_ = pending_run_;
    pending_ = {-1, -1};
    const auto& all = w_->presenter()->suggestions();
    const core::RunRecord* r = w_->presenter()->shownRun();
    Fields f = {{"run", r ? r->id : -1}, {"index", i}};
    if (i >= 0 && i < static_cast<int>(all.size())) {
      const sim::Suggestion& chosen = all[static_cast<std::size_t>(i)];
      const Fields item = feedbackFields(chosen.item);  // lives through the loop
      for (const auto& [k, v] : item.items()) f[k] = v;
      f["reason"] = chosen.reason;
    }
    note("suggestion_chosen", f);
  });
  connect(w.toolbar(), &TeachingToolbar::coursePicked, this,
          [this] { note("course_chosen", {{"course", w_->toolbar()->course().name()}}); });
  EvaluateView* eval = w.evaluateView();
  connect(eval, &EvaluateView::evaluationStarted, this, [this](const core::EvaluationRecord& row, int runs) {
    note("evaluation_started", {{"label", row.label},
                                {"policy", row.policy},
                                {"course", row.region.empty() ? std::string("full") : row.region},
                                {"track_file", row.track_file},
                                {"runs", runs},
                                {"seed", row.seed},
                                {"after_run", row.after_run}});
  });
  connect(eval, &EvaluateView::evaluationFinished, this, [this, eval](bool added) {
    if (!added) return note("evaluation_ended", {{"result", "none"}});
    const core::EvaluationRecord& row = eval->rows().back();
    note("evaluation_ended", {{"result", "row"}, {"label", row.label}, {"summary", Fields(core::evalSummaryJson(row.summary))}});
  });
  // A row added comes with evaluation_ended; the rows all gone is Clear.
  connect(eval, &EvaluateView::resultsChanged, this, [this, eval] {
    if (eval->rows().empty()) note("evaluations_cleared");
  });
}

}  // namespace scaffold::ui
