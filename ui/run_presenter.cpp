#include "ui/run_presenter.h"

#include <QDockWidget>
#include <QTimer>
#include <algorithm>

#include "core/operators.h"
#include "sim/support_map.h"
#include "sim/world.h"
#include "ui/camera_panel.h"
#include "ui/feedback_dock.h"
#include "ui/history_dock.h"
#include "ui/playback_dock.h"
#include "ui/selection_view.h"
#include "ui/speed_plot.h"
#include "ui/wording.h"
#include "ui/world_view.h"

namespace scaffold::ui {

RunPresenter::RunPresenter(Widgets w, QObject* parent) : QObject(parent), w_(w) {
  connect(w_.view, &WorldView::selectionChanged, this, &RunPresenter::select);
  // A press off the path lets go of the selected segment (which covers the path and its
  // feedback halo there), and says how to select one.
  connect(w_.view, &WorldView::pressedOffPath, this, [this] {
    if (!shownRun() || demo_) return;
    const bool had = first_ >= 0;
    if (had) select(-1, -1), emit selectionLetGo();
    emit message((had ? tr("Selection cleared. ") : QString()) +
                     tr("Press on the run's path to select: drag along the coloured line, or double-click a colour stretch (+ or the wheel zooms in)."),
                 5000);
  });
  connect(w_.playback, &PlaybackDock::rangeSelected, this, &RunPresenter::select);
  connect(w_.playback, &PlaybackDock::stepChanged, this, [this](int k) {
    updatePath();
    if (w_.camera_dock->isVisible()) w_.camera->setStep(k);
  });
  connect(w_.playback, &PlaybackDock::playingChanged, w_.view, &WorldView::setFollowing);
  connect(w_.camera_dock, &QDockWidget::visibilityChanged, this, [this](bool on) {
    if (on) w_.camera->setStep(w_.playback->step());
  });
  connect(w_.feedback, &FeedbackDock::choiceChanged, this, &RunPresenter::updatePreview);
  connect(w_.feedback, &FeedbackDock::suggestionChosen, this, &RunPresenter::useSuggestion);
  connect(w_.feedback, &FeedbackDock::takeBackRequested, this, [this] {
    if (take_back_run_ >= 0) emit takeBackRequested(take_back_run_);
  });
}

void RunPresenter::setTeaching(const sim::Teaching* t) {
  t_ = t;
  shown_ = before_demo_ = -1;
  demo_ = false;
  w_.feedback->setAmounts(t_->learner().config().operators);
  w_.view->setTrack(&t_->arena().track());
  w_.view->scene().path.clear();
  w_.view->scene().given.clear();
  w_.view->scene().robot.reset();
  clearSelection();
  w_.feedback->setOperator(FeedbackDock::kNoChoice);  // a correction chosen in the other session
}

const core::RunRecord* RunPresenter::shownRun() const { return t_ ? t_->history().find(shown_) : nullptr; }

void RunPresenter::deselect() {
  if (first_ < 0 || demo_) return;
  select(-1, -1);
  emit selectionLetGo();
  emit message(tr("Selection cleared."), 3000);
}

void RunPresenter::clearSelection() {
  first_ = last_ = -1;
  w_.view->setSelection(-1, -1);
  w_.playback->plot()->setSelection(-1, -1);
  suggestions_.clear();
  suggestions_run_ = -1;
  loaded_ = -1;
  w_.feedback->clearSuggestions();
  updatePreview();
  emit selectionChanged();
}

std::optional<core::FeedbackItem> RunPresenter::applicableItem(QString* why) const {
  auto no = [why](const QString& w) {
    if (why) *why = w;
    return std::nullopt;
  };
  if (!t_) return no({});
  if (demo_) return no(waitText());
  const core::RunRecord* r = shownRun();
  const core::RunRecord* latest = t_->history().latestPractice();
  if (!latest)  // nothing to correct yet; with no data, a practice run cannot be made either
    return no(t_->learner().totalPoints() == 0
                  ? tr("Feedback goes on a practice run: demonstrate each primitive first (Ctrl+D), then press Practice run (Ctrl+P).")
                  : tr("Feedback goes on a practice run: press Practice run (Ctrl+P) first."));
  if (r != latest) return no(tr("Feedback goes on the latest practice run (#%1): choose it in the history.").arg(latest->id));
  if (first_ < 0) return no(tr("Select a segment of the path first (drag along it)."));
  const auto item = w_.feedback->item(first_, last_);
  if (!item)
    return no(w_.feedback->operatorId() >= 0 ? tr("Choose the operator's parameter.")
                                             : tr("Choose credit or an operator for the segment."));
  for (const auto& f : r->feedback)
    if (f.item == *item)
      return no(tr("Applied to this segment. Select another segment, or choose another correction, to give more."));
  if (busy_) return no(tr("Re-deriving the policies..."));
  if (why) {
    *why = tr("Return applies it to steps %1–%2.").arg(first_).arg(last_);
    // Steps already corrected get both corrections' points: say so before it happens.
    for (const auto& f : r->feedback)
      if (f.item.first <= last_ && first_ <= f.item.last) {
        *why += tr(" It overlaps “%1” on steps %2–%3.").arg(itemText(f.item)).arg(f.item.first).arg(f.item.last);
        break;
      }
  }
  return item;
}

void RunPresenter::updateApply() {
  QString why;
  const bool ok = applicableItem(&why).has_value();
  w_.feedback->setApply(ok, why);
}

void RunPresenter::setBusy(bool busy) {
  busy_ = busy;
  updateApply();
}

void RunPresenter::show(const core::RunRecord* r, std::optional<int> step) {
  if (!r) return;
  const bool other = r->id != shown_;
  if (other) {
    // Another run: nothing chosen for it yet, neither segment nor correction (a correction
    // left from the last run would go to the next segment selected with one Return).
    clearSelection();
    w_.feedback->setOperator(FeedbackDock::kNoChoice);
    if (!step) step = -1;  // another run: its whole path
  }
  shown_ = r->id;
  w_.history->select(r->id);
  w_.playback->setRun(*r, step);
  w_.view->scene().highlight_region = r->course.region();
  w_.selection->setRun(&t_->arena().track(), r, t_->learner().primitives());
  w_.camera->setRun(&t_->arena().track(), &t_->arena().camera(), r);
  if (w_.camera_dock->isVisible()) w_.camera->setStep(w_.playback->step());
  if (last_ >= static_cast<int>(r->trace.size())) clearSelection();
  updatePath();
  // Another run, e.g. a practice run on another course than the view was zoomed in on: in sight.
  // A region's practice run, short in the whole-track view of a small window, is zoomed in on,
  // so that a segment can be dragged along it. Not a full-track run: one that left the track
  // early was framed into a corner of the view with the robot's camera cut off, and the track
  // it had yet to drive out of sight. Not a demonstration of a course: it takes no feedback,
  // and after one is kept the view goes back to where it was; but a take-over's stretch, a
  // metre or two, is zoomed in on (it was drawn under the robot's disc).
  if (other) w_.view->bringPathIntoSight();
  const bool stretch = r->kind == core::RunKind::Demo && r->stretch_run >= 0;
  if (other && ((r->kind == core::RunKind::Practice && !r->course.isFull()) || stretch)) w_.view->framePathIfSmall();
  updatePreview();
  updateSuggestions();
}

void RunPresenter::refresh() {
  if (support_on_) updateSupportMap();
  if (demo_) return updateApply();
  if (const core::RunRecord* r = shownRun()) return show(r);
  // The shown run is gone (a deleted or undone demonstration, an undone practice run): the
  // latest practice run instead, or else the latest run, as after opening a session.
  const core::History& h = t_->history();
  const core::RunRecord* next = h.latestPractice();
  if (!next && !h.runs.empty()) next = &h.runs.back();
  if (next) return show(next);
  shown_ = -1;
  w_.playback->setRun(core::RunRecord{});
  w_.view->scene().path.clear();
  w_.view->scene().given.clear();
  w_.view->scene().robot.reset();
  // The analysis views let go of the run too (after File > New they showed the old session's).
  w_.selection->setRun(&t_->arena().track(), nullptr, t_->learner().primitives());
  w_.camera->setRun(&t_->arena().track(), &t_->arena().camera(), nullptr);
  clearSelection();
}

void RunPresenter::play() { w_.playback->playFromStart(); }

void RunPresenter::setColouring(bool by_selection) {
  by_selection_ = by_selection;
  w_.playback->setLegend(by_selection);
  updatePath();
}

void RunPresenter::select(int first, int last) {
  if (!shownRun() || demo_) first = last = -1;
  const int was_first = first_;
  first_ = first, last_ = last;
  // The camera shows what the robot saw at the step pointed at: the step clicked, or the end
  // of the segment being dragged (the end that moved); with no segment, the playback step.
  // The playback itself stays, so that the whole path, and the segment on it, stays drawn.
  if (w_.camera_dock->isVisible()) w_.camera->setStep(first < 0 ? w_.playback->step() : first != was_first ? first : last);
  if (loaded_ >= 0 && loaded_ < static_cast<int>(suggestions_.size())) {
    // A segment of the person's own is not the suggestion's: its correction, left in the
    // palette, would go to these steps with one reflex Return. The palette goes back to no
    // choice, as after Apply, unless the person has chosen another correction since.
    const core::FeedbackItem& s = suggestions_[static_cast<std::size_t>(loaded_)].item;
    if (first != s.first || last != s.last) {
      loaded_ = -1;
      w_.feedback->markSuggestion(-1);
      const auto chosen = w_.feedback->item(s.first, s.last);
      const QSignalBlocker b(w_.feedback);  // the preview is redone below
      if (chosen && *chosen == s) w_.feedback->setOperator(FeedbackDock::kNoChoice);
    }
  }
  w_.view->setSelection(first, last);
  setBand();
  w_.playback->plot()->setSelection(first, last);
  updatePreview();
  // A short Feedback dock left scrolled down (to the suggestions) shows the segment's line and
  // the palette the selection is for.
  if (first >= 0) w_.feedback->showPalette();
  // Replaces what the status bar said before (e.g. the practice run's outcome), which no
  // longer describes what the user is doing.
  // What the segment can be used for on this run: feedback on the latest practice run, a
  // take-over on any run with its full trace, nothing on a run that keeps only its path.
  if (first >= 0) {
    const core::RunRecord* r = shownRun();
    const core::RunRecord* latest = t_ ? t_->history().latestPractice() : nullptr;
    const QString next = !r || r == latest ? tr(": choose a correction, then Apply (Return).")
                         : !r->full_trace
                             ? tr(". Run #%1 keeps only its path: feedback and taking over need a recent run.").arg(r->id)
                         : latest ? tr(": Take over here (Ctrl+H) demonstrates it; feedback goes on the latest practice run "
                                       "(#%1).").arg(latest->id)
                                  : tr(": Take over here (Ctrl+H) demonstrates it.");
    // One step: when it was, since the run's start ("0.0 s" long had said nothing); a stretch:
    // how long it lasts.
    const double dt = sim::WorldConfig{}.dt;
    emit message((first == last ? tr("Step %1 selected (at %2 s)").arg(first).arg(first * dt, 0, 'f', 1)
                                : tr("Steps %1–%2 selected (%3 s)").arg(first).arg(last).arg((last - first + 1) * dt, 0, 'f', 1)) +
                     next,
                 8000);  // not kept: it would outlive the selection (another run shown)
  }
  emit selectionChanged();
}

void RunPresenter::updatePath() {
  const core::RunRecord* r = shownRun();
  Scene& sc = w_.view->scene();
  if (demo_) return w_.view->redraw();  // the demonstration's own path
  sc.path.clear();
  sc.given.clear();
  if (!r) return w_.view->redraw();
  const int n_levels = static_cast<int>(t_->learner().config().support.kappas.size());
  const int shown = std::min<int>(w_.playback->step() + 1, static_cast<int>(r->trace.size()));
  setRunPath(sc, *r, by_selection_, t_->learner().primitiveCount(), n_levels, shown - 1);
  sc.sel_first = first_, sc.sel_last = last_;
  setBand();
  w_.view->redraw();
}

// The selected steps' poses from the whole run: the band shows before the playback has drawn
// the path there (after Home, the segment stays in sight).
void RunPresenter::setBand() {
  std::vector<sim::Pose>& band = w_.view->scene().sel_poses;
  band.clear();
  const core::RunRecord* r = shownRun();
  if (demo_ || !r || first_ < 0 || last_ < first_ || last_ >= static_cast<int>(r->trace.size())) return;
  for (int i = first_; i <= last_; ++i) {
    const core::TraceStep& s = r->trace[static_cast<std::size_t>(i)];
    band.push_back({s.x, s.y, s.theta});
  }
}

void RunPresenter::updatePreview() {
  const core::RunRecord* r = shownRun();
  w_.view->scene().ghost.clear();
  w_.playback->plot()->setPreview(-1, {}, {});
  if (!r || first_ < 0 || last_ >= static_cast<int>(r->trace.size())) {
    w_.feedback->showNoSelection(live_ && ended_ ? tr("Live practice: feedback on the run once it is kept.")
                                 : live_         ? tr("Live practice: feedback on the run once it has ended.")
                                 : demo_         ? tr("Demonstrating: the palette is for practice runs.")
                                                 : QString());
    updateApply();
    return w_.view->redraw();
  }
  std::vector<QString> names;
  for (int j : sim::segmentPolicies(*r, first_, last_))
    names.push_back(j < 0 ? tr("teleoperation") : datasetText(t_->learner(), j));
  std::optional<sim::CorrectionPreview> p;
  const auto item = w_.feedback->item(first_, last_);
  if (r->full_trace && item) p = t_->preview(*r, *item);
  w_.feedback->showSegment(*r, first_, last_, p ? &*p : nullptr, names);
  if (p) {
    w_.view->scene().ghost = p->ghost;
    std::vector<double> v, w;
    for (const auto& a : p->corrected) v.push_back(a[0]), w.push_back(a[1]);
    w_.playback->plot()->setPreview(first_, v, w);
  }
  updateApply();
  w_.view->redraw();
}

void RunPresenter::makeSuggestions() {
  const core::RunRecord* r = shownRun();
  const core::RunRecord* latest = t_ ? t_->history().latestPractice() : nullptr;
  suggestions_.clear();
  suggestions_run_ = -1;
  // Greyed while a demonstration is on; Apply's line says what to do first.
  if (demo_) return w_.feedback->clearSuggestions();
  if (!latest) return w_.feedback->showSuggestions({}, tr("The teacher comments on practice runs: press Practice run (Ctrl+P) first."));
  if (r != latest)
    return w_.feedback->showSuggestions(
        {}, tr("The teacher comments on the latest practice run (#%1), where feedback goes: choose it in the history.").arg(latest->id));
  const sim::Teacher teacher(t_->arena().track());
  suggestions_ = sim::suggestFeedback(teacher, t_->arena().track(), t_->view(*r));
  suggestions_run_ = r->id;
  // The teacher's own check of the last answer (docs/teacher.md): a run that failed where the
  // feedback before it was given, and earlier than the runs before that one got.
  const core::RunRecord* p = sim::feedbackToTakeBack(teacher, t_->arena().course(r->course), t_->history(), *r);
  take_back_run_ = p ? p->id : -1;
  updateSuggestions();
  emit message(suggestions_.empty() ? tr("The teacher would give no feedback on run #%1.").arg(r->id)
                                    : tr("%1 for run #%2 in the Feedback dock: click one to load it.")
                                          .arg(suggestions_.size() == 1 ? tr("1 suggestion") : tr("%1 suggestions").arg(suggestions_.size()))
                                          .arg(r->id),
               8000);
}

void RunPresenter::clearSuggestions() {
  suggestions_.clear();
  suggestions_run_ = take_back_run_ = loaded_ = -1;
  w_.feedback->clearSuggestions();
}

void RunPresenter::updateSuggestions() {
  const core::RunRecord* r = shownRun();
  if (!r || r->id != suggestions_run_) return;
  std::vector<FeedbackDock::SuggestionRow> rows;
  for (const auto& s : suggestions_) {
    const bool applied = std::any_of(r->feedback.begin(), r->feedback.end(), [&](const auto& f) { return f.item == s.item; });
    // The teacher judges the run as driven, not the feedback on it: a suggestion on steps the
    // person has answered already says so (a credit suggested over a credit just given read
    // as if the teacher had not seen it).
    QString overlap;
    if (!applied)
      for (const auto& f : r->feedback)
        if (f.item.first <= s.item.last && s.item.first <= f.item.last) {
          overlap = tr("(steps\u00a0%1–\u2060%2 already have: %3)").arg(f.item.first).arg(f.item.last).arg(itemText(f.item));
          break;
        }
    rows.push_back({s.item, QString::fromStdString(s.reason), applied, overlap});
  }
  const QString status = rows.empty() ? tr("The scripted teacher would give no feedback on this run.")
                                      : tr("Suggestions for run #%1, most important first:").arg(r->id);
  const core::RunRecord* p = t_->history().find(take_back_run_);
  if (!p || p->feedback.empty()) return w_.feedback->showSuggestions(rows, status);  // none, or already taken back
  w_.feedback->showSuggestions(
      rows, status,
      tr("⚠ The feedback on run #%1 may have broken what worked: this run failed where it was given, earlier than "
         "each of the %2 runs before #%1 got. A careful teacher takes it back.")
          .arg(p->id)
          .arg(sim::TeacherConfig{}.take_back_runs),  // the teacher of suggest()
      tr("Take back the feedback on #%1").arg(p->id));
}

bool RunPresenter::useSuggestion(int i) {
  if (i < 0 || i >= static_cast<int>(suggestions_.size()) || suggestions_run_ != shown_) return false;
  const core::FeedbackItem it = suggestions_[static_cast<std::size_t>(i)].item;
  w_.playback->stop();
  w_.playback->setStep(-1);  // the whole path, so the segment shows
  const QSignalBlocker b(w_.feedback);  // one preview, after both are set
  if (it.credit) w_.feedback->setOperator(-1);
  else w_.feedback->setOperator(it.op, core::operatorTable()[static_cast<std::size_t>(it.op)].params[static_cast<std::size_t>(it.param)]);
  loaded_ = i;
  w_.feedback->markSuggestion(i);
  select(it.first, it.last);
  updatePath();
  w_.view->frameSelection();
  w_.feedback->showPalette();  // what was loaded, and Apply
  const core::RunRecord* r = shownRun();
  const bool applied = r && std::any_of(r->feedback.begin(), r->feedback.end(), [&](const auto& f) { return f.item == it; });
  if (applied)
    emit message(tr("The suggestion on steps %1–%2 is already applied to this run: Undo (Ctrl+Z) takes it back, or "
                    "change the correction to give another.").arg(it.first).arg(it.last), 8000);
  else
    emit message(tr("Loaded the suggestion on steps %1–%2: look at the preview, then Apply (Return), change it or "
                    "ignore it.").arg(it.first).arg(it.last), 8000);
  return true;
}

void RunPresenter::setSupportMap(bool on, double speed) {
  support_on_ = on, support_speed_ = speed;
  updateSupportMap();
}

void RunPresenter::updateSupportMap() {
  Scene& sc = w_.view->scene();
  sc.support_map.clear();
  if (support_on_ && t_) {
    sim::SupportMapConfig cfg;
    cfg.speed = support_speed_;
    const auto& kappas = t_->learner().config().support.kappas;
    const sim::Arena& a = t_->arena();
    const auto m = sim::supportMap(a.track(), a.camera(), t_->learner(), a.course(core::CourseId::full()), cfg);
    const int weak = ui::setSupportMap(sc, m, static_cast<int>(kappas.size()));
    emit message(m.empty() ? tr("Support map: no data yet.")
                           : tr("Support map at %1 m/s: %2% of the centreline beyond τ(κ=%3) (red).")
                                 .arg(cfg.speed, 0, 'f', 2)
                                 .arg(100.0 * weak / static_cast<double>(m.size()), 0, 'f', 0)
                                 .arg(kappas.back()),
                 6000);
  }
  w_.view->redraw();
}

void RunPresenter::beginDemo(const core::CourseId& c, bool live) {
  before_demo_ = shown_;
  live_ = live;
  ended_ = false;
  clearSelection();
  w_.feedback->setOperator(FeedbackDock::kNoChoice);
  w_.feedback->setPaletteEnabled(false);
  shown_ = -1;
  demo_ = true;
  w_.playback->stop();
  w_.playback->setRun(core::RunRecord{});
  // The run chosen before stays chosen in the history: "no run shown" would contradict it.
  w_.playback->plot()->setEmptyText(tr("v and ω appear here as the robot is driven"));
  Scene& sc = w_.view->scene();
  sc.path.clear();
  sc.given.clear();
  sc.robot.reset();
  sc.highlight_region = c.region();
  w_.view->setFollowing(true);
  w_.view->setFocus();
  updatePreview();
  // A dock left scrolled down (to suggestions now gone) shows its first line: what the palette
  // waits for. Once laid out, as the suggestions' rows leave it shorter.
  QTimer::singleShot(0, w_.feedback, [f = w_.feedback] { f->showPalette(); });
}

void RunPresenter::demoStepped(const sim::Episode& e) {
  Scene& sc = w_.view->scene();
  if (!e.trace().empty()) {
    const auto& s = e.trace().back();
    const int n_levels = static_cast<int>(t_->learner().config().support.kappas.size());
    const core::RunKind kind = live_ ? core::RunKind::Practice : core::RunKind::Demo;
    sc.path.push_back({static_cast<float>(s.x), static_cast<float>(s.y), static_cast<float>(s.theta),
                       stepColour(s, kind, by_selection_, t_->learner().primitiveCount(), n_levels),
                       live_ && s.mode == core::ActionMode::Intervention});
    // The commanded v and ω as they are driven (the plot had "no execution" until the end).
    if (w_.playback->plot()->steps() < static_cast<int>(e.trace().size())) w_.playback->plot()->append(s.a[0], s.a[1]);
  }
  sc.robot = e.pose();
  w_.view->redraw();
  if (w_.camera_dock->isVisible()) w_.camera->showLive(t_->arena().track(), t_->arena().camera(), e);
}

// Until it is kept or discarded, the view frames what was driven and where the robot stopped.
void RunPresenter::demoEnded() {
  ended_ = true;
  updatePreview();
  w_.view->setFollowing(false);
  w_.view->reviewPath();
}

QString RunPresenter::waitText() const {
  if (!demo_) return {};
  if (live_)
    return ended_ ? tr("Keep or discard the live practice run first.") : tr("Finish the live practice run first (Esc ends it).");
  return ended_ ? tr("Keep or discard the demonstration first.") : tr("Finish the demonstration first (Esc ends it).");
}

void RunPresenter::endDemo(const core::RunRecord* kept) {
  demo_ = live_ = ended_ = false;
  w_.feedback->setPaletteEnabled(true);
  w_.playback->plot()->setEmptyText(tr("no run shown"));
  w_.view->setFollowing(false);
  w_.view->endReview(kept != nullptr);  // a kept run stays in sight
  const core::RunRecord* r = kept ? kept : t_->history().find(before_demo_);
  before_demo_ = -1;
  if (r) return show(r);
  refresh();
}

}  // namespace scaffold::ui
