#include "ui/teaching_commands.h"

#include <QCheckBox>
#include <QMessageBox>
#include <QPushButton>
#include <cmath>
#include <numeric>

#include "sim/episode.h"
#include "sim/teacher.h"
#include "sim/track.h"
#include "ui/background_task.h"
#include "ui/demo_bar.h"
#include "ui/run_presenter.h"
#include "ui/teaching_toolbar.h"
#include "ui/teleop_loop.h"
#include "ui/wording.h"

namespace scaffold::ui {

namespace {
constexpr double kTakeOverSeconds = 3.0;  // s: the least a person's take-over of a stretch lasts

// A step with the states before and after it, and the run shown on each side of it: undo and
// redo show that run again (selected in the history, drawn, ready for feedback), as right
// before or right after the step; without it the views would stay on whatever run still
// exists, so a redone practice run came back in the history but not on screen.
class StepCommand : public QUndoCommand {
 public:
  struct Shown {
    int before = -1, after = -1;  // run ids; -1 (or a run that is gone): the views choose
  };
  StepCommand(sim::Teaching& t, RunPresenter& p, const QString& text, sim::TeachingState before, sim::TeachingState after,
              Shown shown)
      : QUndoCommand(text), t_(t), p_(p), before_(std::move(before)), after_(std::move(after)), shown_(shown) {}
  void undo() override {
    t_.restoreKeepingIds(before_);
    show(shown_.before);
  }
  void redo() override {
    if (first_) return void(first_ = false);  // already applied (and shown) when pushed
    t_.restoreKeepingIds(after_);
    show(shown_.after);
  }

 private:
  // The window refreshes every view after the stack moves; this only picks the run it shows.
  void show(int id) {
    if (const core::RunRecord* r = t_.history().find(id)) p_.show(r);
  }
  sim::Teaching& t_;
  RunPresenter& p_;
  sim::TeachingState before_, after_;
  Shown shown_;
  bool first_ = true;
};
}  // namespace

TeachingCommands::TeachingCommands(Parts p, QObject* parent) : QObject(parent), p_(p) {
  connect(p_.teleop, &TeleopLoop::finished, this, &TeachingCommands::finishDemo);
  connect(p_.shown, &RunPresenter::takeBackRequested, this, &TeachingCommands::takeBackFeedback);
  connect(p_.teleop, &TeleopLoop::stepped, this, [this] {
    p_.shown->demoStepped(*p_.teleop->episode());
    demoProgress();
  });
  connect(p_.teleop, &TeleopLoop::stateChanged, this, &TeachingCommands::demoProgress);
  connect(p_.teleop, &TeleopLoop::controlChanged, this, &TeachingCommands::controlChanged);
  connect(p_.teleop, &TeleopLoop::corrected, this, &TeachingCommands::corrected);
  connect(p_.teleop, &TeleopLoop::correctionRefused, this, &TeachingCommands::correctionRefused);
  connect(p_.teleop, &TeleopLoop::keyIgnored, this,
          [this] {
            emit message(p_.teleop->state() == TeleopLoop::State::Paused
                             ? tr("The robot drives this run (paused): press T to take over, then the arrow keys steer "
                                  "(or Teach > Correct with arrow keys).")
                             : tr("The robot is driving: press T to take over, then the arrow keys steer (or Teach > "
                                  "Correct with arrow keys)."),
                         4000);
          });
}

void TeachingCommands::setTeaching(sim::Teaching* t) {
  // A demonstration of the previous session is dropped with it.
  p_.teleop->discard();
  p_.demo_bar->dismiss();
  pending_ = false;
  unasked_.clear();  // another session: its empty primitives are asked about afresh
  t_ = t;
  emit demoChanged();
}

bool TeachingCommands::busy() const { return p_.task->running(); }

bool TeachingCommands::demonstrating() const { return pending_ || p_.teleop->active(); }

bool TeachingCommands::practisingLive() const { return p_.teleop->active() && p_.teleop->practising(); }

QString TeachingCommands::finishFirst() const { return p_.shown->waitText(); }

void TeachingCommands::demonstrate() {
  if (busy() || demonstrating()) return;
  const core::CourseId c = p_.toolbar->course();
  take_over_.clear();
  stretch_ = {};
  emit message({}, 0);  // the bar above the view says what to do now; older words no longer hold
  p_.teleop->start(t_->arena(), c, t_->nextSeed(core::RunKind::Demo));
  note("demonstration_started", {{"course", c.name()}, {"half_speed", p_.teleop->halfSpeed()}});
  p_.shown->beginDemo(c);
  p_.shown->demoStepped(*p_.teleop->episode());  // the robot at its start, before the first step
  demoProgress();
  emit demoChanged();
}

void TeachingCommands::demonstrateFrom(const core::RunRecord& run, int first, int last) {
  if (busy() || demonstrating()) return;
  if (!run.full_trace) return emit message(tr("Run #%1 keeps only its path: choose a recent run.").arg(run.id), 5000);
  sim::Stretch s;
  try {
    s = t_->stretchOf(run, first, last);
  } catch (const std::exception& e) {
    return emit message(QString::fromStdString(e.what()), 5000);
  }
  // A person needs time to take the keys: a stretch shorter than kTakeOverSeconds at the
  // speed the robot had there is driven that far along the course (the teacher's suggestions are
  // 1 s, and a newcomer's take-over of one ended before the keys did anything).
  const sim::Course course = t_->arena().course(run.course);
  const double reach = s.along.s_start + kTakeOverSeconds * std::max(1.0, s.start.velocity[0]);  // m
  if (s.along.s_end < reach) s.along.s_end = std::max(s.along.s_end, std::min(course.s_end, reach));
  take_over_ = tr("at step %1 of run #%2").arg(first).arg(run.id);
  stretch_ = s;
  had_suggestions_ = p_.shown->shownRun() == &run && !p_.shown->suggestions().empty();
  emit message({}, 0);
  p_.teleop->start(t_->arena(), s, t_->nextSeed(core::RunKind::Demo));
  note("take_over_started", {{"run", run.id},
                             {"first", first},
                             {"last", last},
                             {"course", run.course.name()},
                             {"half_speed", p_.teleop->halfSpeed()}});
  p_.shown->beginDemo(s.course);
  p_.shown->demoStepped(*p_.teleop->episode());
  demoProgress();
  emit demoChanged();
}

QString TeachingCommands::halfSpeedText() const { return p_.teleop->halfSpeed() ? tr(" · half speed") : QString(); }

// " on its left" after an exit over the left border (the robot's left, along the track).
QString TeachingCommands::exitSideText() const {
  if (p_.teleop->episode()->outcome() != core::Outcome::OffTrack) return {};
  const sim::Pose& p = p_.teleop->episode()->pose();
  return t_->arena().track().project(p.x, p.y).lateral > 0 ? tr(" on its left") : tr(" on its right");
}

// Where the robot is against the track's borders, as the teacher judges a near-miss (beyond
// 0.6 of the free half width): a newcomer at the whole-track zoom could not tell how close the
// robot was, and steered the wrong way. Left and right are the robot's, along the track.
QString TeachingCommands::borderText() const {
  const sim::Track& track = t_->arena().track();
  const sim::Pose& p = p_.teleop->episode()->pose();
  const double lateral = track.project(p.x, p.y).lateral;
  if (std::abs(lateral) <= sim::TeacherConfig{}.border_fraction * track.freeHalfWidth()) return {};
  return lateral > 0 ? tr(" · ⚠ near the left edge") : tr(" · ⚠ near the right edge");
}

// The bar's readout: the keys, the state, the commanded speeds.
void TeachingCommands::demoProgress() {
  if (!p_.teleop->active()) return;
  if (p_.teleop->practising()) return liveProgress();
  const sim::Episode& e = *p_.teleop->episode();
  const core::Act& a = p_.teleop->teleop().target();
  const QString where = courseText(p_.teleop->course());
  const QString speeds = tr("target v %1 m/s, ω %2 rad/s · t %3 s").arg(fixedText(a[0], 2)).arg(fixedText(a[1], 2)).arg(e.time(), 0, 'f', 1) +
                         halfSpeedText() + borderText();
  switch (p_.teleop->state()) {
    case TeleopLoop::State::Waiting:
      if (!take_over_.isEmpty())
        return p_.demo_bar->showDriving(tr("Ready to take over %1 on the %2 for the next %3 m, where the robot drove at v %4 "
                                           "m/s, ω %5 rad/s: the first arrow key drives on from there (each press ±0.1 m/s or "
                                           "±0.25 rad/s), Space pauses, Esc ends.")
                                            .arg(take_over_, where)
                                            .arg(stretch_.along.s_end - stretch_.along.s_start, 0, 'f', 1)
                                            .arg(fixedText(a[0], 2))
                                            .arg(fixedText(a[1], 2)));
      // Every run starts a little off the centre line and askew (EpisodeConfig's start
      // spread), and a newcomer who drives straight ahead leaves the track without knowing why.
      // A person who keeps leaving the track at full speed may not look in the Teach menu for
      // Half-speed driving: the bar names it, and says when it is on.
      return p_.demo_bar->showDriving(tr("Ready to demonstrate on the %1: press ↑ to start (each press +0.1 m/s), ←/→ "
                                         "turn (±0.25 rad/s per press), Space pauses, Esc ends. Like every run, it starts "
                                         "up to %2° askew and off the centre line: steer it back first.%3")
                                          .arg(where)
                                          .arg(sim::EpisodeConfig{}.start_heading_deg, 0, 'f', 0)
                                          .arg(p_.teleop->halfSpeed() ? tr(" Half-speed driving is on.")
                                                                      : tr(" Too fast to steer? Teach > Half-speed driving "
                                                                           "gives twice the time.")));
    case TeleopLoop::State::Paused:
      return p_.demo_bar->showDriving(tr("Paused (nothing is recorded): Space or an arrow key drives on at the targets, Esc ends.   %1").arg(speeds));
    default:
      return p_.demo_bar->showDriving(tr("Demonstrating on the %1: ↑/↓ speed, ←/→ turn, Space pause, Esc end.   %2").arg(where, speeds));
  }
}

// A take-over discarded or cancelled leaves its run as it was: its suggestions listed again if
// they were, and its segment selected, to try again or to correct it instead.
bool TeachingCommands::backToStretch() {
  const core::RunRecord* from = stretch_.run >= 0 ? p_.shown->shownRun() : nullptr;
  if (!from || from->id != stretch_.run || stretch_.last >= static_cast<int>(from->trace.size())) return false;
  if (had_suggestions_) p_.shown->suggest();
  p_.shown->select(stretch_.first, stretch_.last);
  return true;
}

QString TeachingCommands::demoName() const {
  if (p_.teleop->practising()) return tr("live practice run");
  return take_over_.isEmpty() ? tr("demonstration") : tr("take-over %1").arg(take_over_);
}

void TeachingCommands::finishDemo() {
  if (p_.teleop->practising()) return finishLive();
  const sim::Episode& e = *p_.teleop->episode();
  p_.shown->demoEnded();
  if (e.trace().empty()) {
    // Ended before the first step: nothing to keep.
    note("demonstration_ended", {{"take_over", !take_over_.isEmpty()}, {"steps", 0}, {"outcome", "cancelled"}});
    p_.teleop->discard();
    p_.demo_bar->dismiss();
    p_.shown->endDemo(nullptr);
    const bool again = backToStretch();
    emit demoChanged();
    return emit message(again ? tr("Take-over cancelled before it started: its segment is selected again.")
                              : tr("Demonstration cancelled before it started."),
                        4000);
  }
  pending_ = true;
  const sim::Metrics m = e.metrics();
  // A take-over's completion is of its stretch, as its bar says.
  note("demonstration_ended", {{"take_over", !take_over_.isEmpty()},
                               {"steps", m.steps},
                               {"outcome", core::outcomeName(e.outcome())},
                               {"completion", m.completion}});
  // A take-over drives the selected stretch, not the course: its end is the stretch's.
  const bool stretch = !take_over_.isEmpty();
  const QString ended = outcomeText(e.outcome(), stretch) + exitSideText();
  // One that left the track teaches leaving it, too: said, since Keep is as near as Discard
  // (a newcomer kept one), and the scripted teacher discards such a demonstration.
  const QString question = e.outcome() == core::Outcome::OffTrack
                               ? tr("If kept, it teaches the robot to leave the track as well: discarding it is "
                                    "usual. Keep it anyway?")
                               : tr("Keep it in the data?");
  p_.demo_bar->showEnded(tr("The %1 %2 after %3 (%4 s, %5% of the %6). %7")
                             .arg(demoName(), ended, stepsText(m.steps))
                             .arg(m.time, 0, 'f', 1)
                             .arg(m.completion, 0, 'f', 0)
                             .arg(stretch ? tr("stretch") : tr("course"), question));
  emit demoChanged();
}

// Where points went: on the full track to the selected primitive or its feedback set
// (docs/teacher.md); short enough for the status bar of a 900 px window with four datasets.
// "added to the left dataset" for one ("149 points (left 149)" read as 149 left over; "added to
// right" as a direction); ": 127 to left, 32 to left feedback" for several ("routed (left
// 127, …)" said nothing to a newcomer). A kept full-track demonstration said only its total.
QString TeachingCommands::whereText(const core::RouteCounts& added) const {
  QStringList parts, names;  // "26 to left", and the names alone
  for (std::size_t j = 0; j < added.size(); ++j)
    if (added[j]) {
      names << datasetText(t_->learner(), static_cast<int>(j));
      parts << tr("%1 to %2").arg(added[j]).arg(names.back());
    }
  if (names.isEmpty()) return {};
  return names.size() == 1 ? tr("added to the %1 dataset").arg(names.front()) : tr(": %1").arg(parts.join(", "));
}

void TeachingCommands::keepDemo() {
  if (!pending_ || busy()) return;
  if (p_.teleop->practising()) return recordLive();
  pending_ = false;
  p_.demo_bar->dismiss();
  const int shown_before = p_.shown->lastShown();
  sim::TeachingState before = t_->state();
  core::RouteCounts added;
  const core::CourseId c = p_.teleop->course();
  const std::uint64_t seed = p_.teleop->seed();
  const core::RunRecord& kept =
      t_->keepDemonstration(c, seed, p_.teleop->take(), &added, stretch_.run >= 0 ? &stretch_ : nullptr);
  const std::size_t n = std::accumulate(added.begin(), added.end(), std::size_t{0});
  note("demonstration_kept",
       {{"take_over", !take_over_.isEmpty()}, {"run", kept.id}, {"course", c.name()}, {"points", n}, {"added", added}});
  const QString where = whereText(added);
  const QString points = where.isEmpty()          ? pointsText(n)
                         : where.startsWith(':') ? tr("%1 (%2)").arg(pointsText(n), where.mid(2))
                                                 : pointsText(n) + " " + where;
  // A take-over corrects the run it was taken from: that run is shown again (with its
  // suggestions, if they were listed), to go on correcting it; the take-over is in the history.
  const core::RunRecord* from = stretch_.run >= 0 ? t_->history().find(stretch_.run) : nullptr;
  const bool back = from != nullptr, resuggest = back && had_suggestions_;
  p_.shown->endDemo(back ? from : &kept);
  emit demoChanged();
  const QString name = demoName();
  rederive(name.left(1).toUpper() + name.mid(1), std::move(before), shown_before, back ? stretch_.run : kept.id,
           [this, points, name, back, resuggest, id = kept.id, from = stretch_.run] {
             if (resuggest) p_.shown->suggest();
             return back ? tr("Kept the %1: %2, as run #%3. Run #%4 is shown again.").arg(name, points).arg(id).arg(from)
                         : tr("Kept the %1: %2.").arg(name, points);
           });
}

void TeachingCommands::discardDemo() {
  if (!pending_) return;
  if (p_.teleop->practising()) return discardLive();
  pending_ = false;
  note("demonstration_discarded", {{"take_over", !take_over_.isEmpty()}, {"steps", p_.teleop->episode()->stepIndex()}});
  p_.teleop->discard();
  p_.demo_bar->dismiss();
  p_.shown->endDemo(nullptr);
  const bool again = backToStretch();
  emit demoChanged();
  emit message(again ? tr("Take-over discarded: its segment is selected again.") : tr("Demonstration discarded."), 4000);
}

bool TeachingCommands::confirmCourse(const core::CourseId& c) {
  if (!c.isFull()) return true;
  // The scaffolded policy selects among the primitives; an empty one can never be selected.
  const core::Learner& l = t_->learner();
  QStringList empty;
  std::set<int> empty_ids;
  bool news = false;  // an empty primitive the person has not said to stop asking about
  for (int j = 0; j < l.primitiveCount(); ++j) {
    if (l.selectable(j)) {
      unasked_.erase(j);  // it got data: should it become empty again, that is worth asking about
      continue;
    }
    empty << datasetText(l, j);
    empty_ids.insert(j);
    news = news || !unasked_.count(j);
  }
  if (empty.isEmpty() || empty.size() == l.primitiveCount() || !news) return true;
  QMessageBox box(QMessageBox::Question, tr("Practice on the full track"), emptyPrimitivesText(empty), QMessageBox::Cancel,
                  p_.window);
  box.setObjectName("FullTrackQuestion");
  QPushButton* anyway = box.addButton(tr("Practise anyway"), QMessageBox::AcceptRole);
  // For a person who practises without that primitive on purpose; it holds only with
  // "Practise anyway" (a remembered Cancel would make Ctrl+P silently do nothing).
  auto* again = new QCheckBox(tr("Don't ask again this session"), &box);
  again->setObjectName("DontAskAgain");
  box.setCheckBox(again);
  box.setDefaultButton(QMessageBox::Cancel);
  box.setEscapeButton(QMessageBox::Cancel);
  box.exec();
  if (box.clickedButton() == anyway) {
    if (again->isChecked()) unasked_.insert(empty_ids.begin(), empty_ids.end());
    return true;
  }
  emit message(tr("No practice run: demonstrate the empty primitives first."), 5000);
  return false;
}

void TeachingCommands::practice() {
  if (busy()) return;
  if (demonstrating()) return emit message(finishFirst(), 4000);
  const core::CourseId c = p_.toolbar->course();
  if (!confirmCourse(c)) return;
  const int phase_before = t_->history().phase;
  const int shown_before = p_.shown->lastShown();
  sim::TeachingState before = t_->state();
  try {
    t_->practise(c, t_->nextSeed(core::RunKind::Practice));
  } catch (const std::exception& e) {
    return emit message(sentenceText(e.what()), 8000);  // e.g. a primitive with no data: say what to do
  }
  const core::RunRecord& r = t_->history().runs.back();
  note("practice_run", {{"run", r.id},
                        {"course", r.course.name()},
                        {"policy", r.policy},
                        {"outcome", core::outcomeName(r.outcome)},
                        {"completion", r.completion},
                        {"speed_mean", r.speed_mean},
                        {"steps", r.trace.size()}});
  done(tr("Practice run"), std::move(before), shown_before, r.id);
  // Shown whole at once, so that its path can be selected and corrected right away; K replays it.
  p_.shown->show(&r);
  QString text = tr("Practice run #%1 %2 (%3% of the course at %4 m/s). Select a segment to give feedback, ask "
                    "for suggestions (Ctrl+T) or replay it (K).")
                     .arg(r.id)
                     .arg(outcomeText(r.outcome))
                     .arg(r.completion, 0, 'f', 0)
                     .arg(r.speed_mean, 0, 'f', 2);
  // The run's outcome first, the phase after it: a long message is cut at its end.
  if (phase_before == 1 && t_->history().phase == 2)
    text += tr(" Phase 2 from here: feedback goes to each primitive or its feedback set.");
  emit message(text, 0);
}

void TeachingCommands::applyFeedback(const core::FeedbackItem& item, bool suggested) {
  if (busy() || demonstrating()) return;
  const core::RunRecord* r = t_->history().latestPractice();
  if (!r || r != p_.shown->shownRun())
    return emit message(tr("Feedback goes on the latest practice run: select it in the history."), 5000);
  sim::TeachingState before = t_->state();
  core::RouteCounts added;
  try {
    added = t_->giveFeedback(item, suggested);
  } catch (const std::exception& e) {
    QMessageBox::warning(p_.window, tr("Feedback"), QString::fromStdString(e.what()));
    return;
  }
  const std::size_t total = std::accumulate(added.begin(), added.end(), std::size_t{0});
  core::StudyLog::Fields given = feedbackFields(item);
  given["run"] = r->id;
  given["suggested"] = suggested;
  if (suggested) given["suggestion"] = p_.shown->loadedSuggestion();  // its index in the list
  given["points"] = total;
  given["added"] = added;
  note("feedback", given);
  const QString what = itemText(item);
  const QString where = whereText(added);
  // The learner adds a point for every step a policy drove; the steps it left out are the ones
  // the person drove (a take-over), in the data already as driven. Said, since the count alone
  // left it unexplained.
  const int driven = item.last - item.first + 1 - static_cast<int>(total);
  const QString skipped = driven == 0 ? QString()
                                      : tr("; the %1 you drove %2 in the data already")
                                            .arg(stepsText(driven), driven == 1 ? tr("is") : tr("are"));
  rederive(what, std::move(before), r->id, r->id, [what, where, total, skipped] {
    if (total == 0) return tr("%1 added nothing%2.").arg(what, skipped);
    return tr("%1 applied: %2%3%4").arg(what, pointsText(total), where.startsWith(':') ? where : " " + where, skipped);
  });
}

void TeachingCommands::removePoints(const std::function<std::size_t()>& remove, const QString& refused,
                                    const QString& step, bool keep_shown, const std::function<QString(std::size_t)>& said) {
  if (demonstrating()) return emit message(finishFirst(), 4000);
  if (busy()) return;
  const int shown_before = p_.shown->lastShown();
  sim::TeachingState before = t_->state();
  std::size_t n = 0;
  try {
    n = remove();
  } catch (const std::invalid_argument&) {
    return emit message(refused, 4000);
  }
  rederive(step, std::move(before), shown_before, keep_shown ? shown_before : -1, [said, n] { return said(n); });
}

void TeachingCommands::deleteDemonstration(int id) {
  removePoints(
      [&] {
        const std::size_t n = t_->deleteDemonstration(id);
        note("demonstration_deleted", {{"run", id}, {"points", n}});
        return n;
      },
      tr("Select a demonstration in the history."), tr("Delete demonstration #%1").arg(id), false,
      [id](std::size_t n) { return tr("Deleted demonstration #%1 (%2 points)").arg(id).arg(n); });
}

void TeachingCommands::takeBackFeedback(int run) {
  removePoints(
      [&] {
        const std::size_t n = t_->takeBackFeedback(run);
        note("feedback_taken_back", {{"run", run}, {"points", n}});
        p_.shown->clearSuggestions();  // they were made with that feedback in the data
        return n;
      },
      tr("Run #%1 has no feedback to take back.").arg(run), tr("Take back the feedback on #%1").arg(run), true,
      [run](std::size_t n) {
        return tr("Took back the feedback on run #%1 (%2). Practise again to see whether the policy does better.")
            .arg(run)
            .arg(pointsText(n));
      });
}

void TeachingCommands::done(const QString& text, sim::TeachingState before, int shown_before, int shown_after) {
  p_.undo->push(new StepCommand(*t_, *p_.shown, text, std::move(before), t_->state(), {shown_before, shown_after}));
  note("step_done", {{"step", text.toStdString()}});
}

void TeachingCommands::rederive(const QString& text, sim::TeachingState before, int shown_before, int shown_after,
                                std::function<QString()> message) {
  emit this->message(tr("%1: re-deriving the policies...").arg(text), 0);
  sim::Teaching* t = t_;
  p_.task->start([t](const BackgroundTask::Control& c) { t->update(c.task()); },
                 [=, this, before = std::move(before)](BackgroundTask::Result r, const QString& error) mutable {
                   if (r == BackgroundTask::Result::Done) {
                     done(text, std::move(before), shown_before, shown_after);
                     return emit this->message(message(), 6000);
                   }
                   t->restoreKeepingIds(std::move(before));
                   note(r == BackgroundTask::Result::Cancelled ? "step_cancelled" : "step_failed",
                        {{"step", text.toStdString()}, {"error", error.toStdString()}});
                   emit restored();
                   emit this->message(r == BackgroundTask::Result::Cancelled
                                          ? tr("Cancelled: the session is as it was before.")
                                          : tr("Failed (%1): the session is as it was before.").arg(error),
                                      5000);
                 });
}

}  // namespace scaffold::ui
