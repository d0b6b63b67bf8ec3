// TeachingCommands' live practice run: the policy drives in real time, the person may take
// over with T; the run is recorded when it ends, the steps the person drove as data if the
// person keeps them (Keep / Discard, as a demonstration).
#include <QMessageBox>
#include <algorithm>
#include <numeric>
#include <utility>

#include "sim/coach.h"
#include "sim/episode.h"
#include "ui/demo_bar.h"
#include "ui/run_presenter.h"
#include "ui/teaching_commands.h"
#include "ui/teaching_toolbar.h"
#include "ui/teleop_loop.h"
#include "ui/wording.h"

namespace scaffold::ui {

void TeachingCommands::practiseLive() {
  if (busy()) return;
  if (demonstrating()) return emit message(finishFirst(), 4000);
  const core::CourseId c = p_.toolbar->course();
  if (!confirmCourse(c)) return;
  core::PolicyId policy = core::PolicyId::scaffold();
  try {
    policy = t_->policyFor(c);
    if (!t_->learner().hasData(policy))
      throw std::runtime_error(policy.isScaffold() ? "no dataset has data yet: demonstrate the primitives first"
                                                   : "the " + t_->learner().policyName(policy) +
                                                         " primitive has no data yet: demonstrate it first");
  } catch (const std::exception& e) {
    return emit message(sentenceText(e.what()), 8000);
  }
  take_over_.clear();
  stretch_ = {};
  corrections_.clear();
  p_.teleop->startPractice(t_->arena(), t_->learner(), policy, c, t_->nextSeed(core::RunKind::Practice));
  note("live_practice_started",
       {{"course", c.name()},
        {"policy", t_->learner().policyName(policy)},
        {"half_speed", p_.teleop->halfSpeed()},
        {"coach_keys", p_.teleop->coachKeys()}});
  p_.shown->beginDemo(c, true);
  p_.shown->demoStepped(*p_.teleop->episode());  // the robot at its start, before the first step
  demoProgress();
  emit demoChanged();
}

// The bar's readout of a live practice run: who drives, the keys, the commanded speeds.
void TeachingCommands::liveProgress() {
  const sim::Episode& e = *p_.teleop->episode();
  const sim::LivePractice& live = *p_.teleop->livePractice();
  const core::Act& a = live.lastCommand();
  const QString where = courseText(p_.teleop->course());
  const QString speeds =
      tr("v %1 m/s, ω %2 rad/s · t %3 s").arg(fixedText(a[0], 2)).arg(fixedText(a[1], 2)).arg(e.time(), 0, 'f', 1) + halfSpeedText();
  if (p_.teleop->state() == TeleopLoop::State::Paused && p_.teleop->coachKeys() && !live.personDriving())
    return p_.demo_bar->showDriving(tr("Paused: ↑/↓ faster/slower, ←/→ more left/right correct the step shown (%1 so far), "
                                       "Space lets the policy drive on, T takes over, Esc ends.   %2")
                                        .arg(correctionsText(static_cast<int>(corrections_.size())))
                                        .arg(speeds));
  if (p_.teleop->state() == TeleopLoop::State::Paused)
    return p_.demo_bar->showDriving(
        (live.personDriving() ? tr("Paused (nothing is recorded): Space or an arrow key drives on, T hands back to the "
                                   "robot, Esc ends.   %1")
                              : tr("Paused (nothing is recorded): Space lets the policy drive on, T takes over, Esc "
                                   "ends.   %1"))
            .arg(speeds));
  if (live.personDriving()) {
    const core::Act& target = live.teleop().target();
    return p_.demo_bar->showDriving(tr("You are driving (take-over %1): ↑/↓ speed ±0.1 m/s, ←/→ turn ±0.25 rad/s, T hands "
                                       "back to the robot, Space pauses, Esc ends.   target v %2 m/s, ω %3 rad/s · t %4 s")
                                        .arg(live.takeovers())
                                        .arg(fixedText(target[0], 2))
                                        .arg(fixedText(target[1], 2))
                                        .arg(e.time(), 0, 'f', 1) +
                                    halfSpeedText() + borderText());
  }
  const core::PolicyId p = p_.teleop->policy();
  const QString who = p.isScaffold() ? tr("scaffolded") : QString::fromStdString(t_->learner().policyName(p));
  if (p_.teleop->coachKeys())
    return p_.demo_bar->showDriving(tr("Live practice on the %1: the %2 policy drives. ↑/↓ faster/slower, ←/→ more "
                                       "left/right correct it (%3 so far), T takes over, Space pauses, Esc ends.   %4")
                                        .arg(where, who)
                                        .arg(correctionsText(static_cast<int>(corrections_.size())))
                                        .arg(speeds));
  p_.demo_bar->showDriving(tr("Live practice on the %1: the %2 policy drives. T takes over (the arrow keys then steer "
                              "from its speed), Space pauses, Esc ends.   %3")
                               .arg(where, who, speeds));
}

void TeachingCommands::controlChanged(bool person) {
  const sim::LivePractice& live = *p_.teleop->livePractice();
  const int step = p_.teleop->episode()->stepIndex();
  note(person ? "control_taken" : "control_handed_back", {{"step", step}});
  if (person) {
    const core::Act& a = live.teleop().target();
    // Taken in a pause, the run waits for the person's first key.
    return emit message((p_.teleop->state() == TeleopLoop::State::Paused
                             ? tr("You have control (take-over %1, at step %2), paused: an arrow key or Space drives on "
                                  "from v %3 m/s, ω %4 rad/s. T hands back.")
                             : tr("You have control (take-over %1, at step %2): driving on at v %3 m/s, ω %4 rad/s. T "
                                  "hands back."))
                            .arg(live.takeovers())
                            .arg(step)
                            .arg(fixedText(a[0], 2))
                            .arg(fixedText(a[1], 2)),
                        0);
  }
  emit message(tr("Handed back to the robot at step %1 (%2 driven by you so far).").arg(step).arg(stepsText(live.interventionSteps())),
               5000);
}

// An arrow key while the policy drives, with correcting keys on: a one-step correction of the
// step the person saw (sim::coachKey), given when the run is recorded.
void TeachingCommands::corrected(int step, int qt_key) {
  const bool speed = qt_key == Qt::Key_Up || qt_key == Qt::Key_Down;
  const bool more = qt_key == Qt::Key_Up || qt_key == Qt::Key_Left;
  corrections_.push_back(sim::coachKey(step, speed, more));
  const core::FeedbackItem& k = corrections_.back();
  const std::string& param = core::operatorTable()[static_cast<std::size_t>(k.op)].params[static_cast<std::size_t>(k.param)];
  note("correction_key", {{"step", step}, {"op", k.op}, {"param", param}});
  const QString what = speed ? (more ? tr("faster") : tr("slower")) : (more ? tr("more left") : tr("more right"));
  emit message(tr("Correction %1: %2 at step %3 (%4), given when the run ends (the robot drives on as it would).")
                   .arg(corrections_.size())
                   .arg(what)
                   .arg(step)
                   .arg(QString::fromStdString(core::effectText(k.op, k.param, t_->learner().config().operators))),
               3000);
  demoProgress();
}

void TeachingCommands::correctionRefused() {
  emit message(p_.teleop->episode() && p_.teleop->episode()->trace().empty()
                   ? tr("No correction: the run has not taken its first step yet.")
                   : tr("No correction: the step shown is one you drove (corrections are of the policy's steps)."),
               4000);
}

void TeachingCommands::setCoachKeys(bool on) {
  p_.teleop->setCoachKeys(on);
  refreshBar();
  emit message(on ? tr("Correcting keys on: in a live practice run (Ctrl+L) the arrow keys correct the policy as it "
                       "drives; T still takes over.")
                  : tr("Correcting keys off: in a live practice run the arrow keys steer once you take over (T)."),
               6000);
}

void TeachingCommands::finishLive() {
  p_.shown->demoEnded();
  const sim::Metrics m = p_.teleop->episode()->metrics();
  note("live_practice_ended", {{"steps", m.steps},
                               {"outcome", p_.teleop->episode()->trace().empty() ? std::string("cancelled")
                                                                                 : core::outcomeName(p_.teleop->episode()->outcome())},
                               {"completion", m.completion}});
  if (p_.teleop->episode()->trace().empty()) {
    // Ended before the first step: no run.
    p_.demo_bar->dismiss();
    p_.teleop->discard();
    p_.shown->endDemo(nullptr);
    emit demoChanged();
    return emit message(tr("Live practice run cancelled before it started."), 4000);
  }
  // Steps the person drove become data only if the person keeps them, as a demonstration is
  // kept: a take-over that went wrong (too slow on the keys, off the track) had gone into the
  // data at once, and Undo took the whole run with it. A run the robot drove alone is
  // recorded at once, as any practice run.
  const auto& trace = p_.teleop->episode()->trace();
  const auto driven = std::count_if(trace.begin(), trace.end(), [](const core::TraceStep& s) { return sim::isTakeoverData(s); });
  if (driven == 0) return recordLive();
  pending_ = true;
  // Corrections given in the run wait with it: kept with it, or dropped with it.
  const int keys = static_cast<int>(corrections_.size());
  p_.demo_bar->showEnded(
      keys == 0 ? tr("The live practice run %1 (%2% of the course), %3 of it driven by you. Keep the run, with "
                     "the steps you drove as data? Discard drops both.")
                      .arg(outcomeText(p_.teleop->episode()->outcome()) + exitSideText())
                      .arg(m.completion, 0, 'f', 0)
                      .arg(stepsText(static_cast<int>(driven)))
                : tr("The live practice run %1 (%2% of the course), %3 of it driven by you, %4. Keep the run, with "
                     "the steps you drove and your corrections as data? Discard drops all of them.")
                      .arg(outcomeText(p_.teleop->episode()->outcome()) + exitSideText())
                      .arg(m.completion, 0, 'f', 0)
                      .arg(stepsText(static_cast<int>(driven)), correctionsText(keys)),
      tr("run"));
  emit demoChanged();
  emit message(keys == 0 ? tr("Keep the run with the steps you drove (Ctrl+K), or discard both (Ctrl+Del).")
                         : tr("Keep the run with the steps you drove and your corrections (Ctrl+K), or discard all "
                              "(Ctrl+Del)."),
               0);
}

void TeachingCommands::discardLive() {
  pending_ = false;
  const int keys = static_cast<int>(std::exchange(corrections_, {}).size());
  note("live_practice_discarded", {{"steps", p_.teleop->episode()->stepIndex()}, {"corrections", keys}});
  p_.teleop->discard();
  p_.demo_bar->dismiss();
  p_.shown->endDemo(nullptr);
  emit demoChanged();
  emit message(keys == 0 ? tr("Live practice run discarded, with the steps you drove.")
                         : tr("Live practice run discarded, with the steps you drove and %1.").arg(correctionsText(keys)),
               4000);
}

void TeachingCommands::recordLive() {
  pending_ = false;
  p_.demo_bar->dismiss();
  const int shown_before = p_.shown->lastShown();
  const core::PolicyId policy = p_.teleop->policy();
  const core::CourseId c = p_.teleop->course();
  const std::uint64_t seed = p_.teleop->seed();
  const int phase_before = t_->history().phase;
  sim::TeachingState before = t_->state();
  core::RouteCounts added;
  const core::RunRecord* r = nullptr;
  int corrections = 0;
  try {
    r = &t_->recordPractice(policy, c, seed, p_.teleop->take(), &added);
    // The correcting keys, on the run just recorded: one undo step with it.
    for (const core::FeedbackItem& k : corrections_) {
      const core::RouteCounts n = t_->giveFeedback(k);
      if (added.size() < n.size()) added.resize(n.size());
      for (std::size_t d = 0; d < n.size(); ++d) added[d] += n[d];
      ++corrections;
    }
    r = t_->history().find(r->id);
  } catch (const std::exception& e) {
    t_->restoreKeepingIds(std::move(before));
    p_.shown->endDemo(nullptr);
    emit demoChanged();
    QMessageBox::warning(p_.window, tr("Live practice run"), QString::fromStdString(e.what()));
    return;
  }
  p_.shown->endDemo(r);
  emit demoChanged();
  const sim::TakeoverCount n = sim::countTakeovers(r->trace);
  const std::size_t points = std::accumulate(added.begin(), added.end(), std::size_t{0});
  note("live_practice_recorded", {{"run", r->id},
                                  {"outcome", core::outcomeName(r->outcome)},
                                  {"completion", r->completion},
                                  {"takeovers", n.takeovers},
                                  {"steps_driven", n.steps},
                                  {"corrections", corrections},
                                  {"points", points},
                                  {"added", added}});
  QString text = tr("Live practice run #%1 %2 (%3% of the course at %4 m/s)")
                     .arg(r->id)
                     .arg(outcomeText(r->outcome))
                     .arg(r->completion, 0, 'f', 0)
                     .arg(r->speed_mean, 0, 'f', 2);
  if (n.takeovers > 0 && corrections > 0)
    text += tr(", %1, %2 driven by you, %3: %4 added.")
                .arg(takeoversText(n.takeovers), stepsText(n.steps), correctionsText(corrections), pointsText(points));
  else if (n.takeovers > 0)
    text += tr(", %1, %2 driven by you: %3 added.").arg(takeoversText(n.takeovers), stepsText(n.steps), pointsText(points));
  else if (corrections > 0)
    text += tr(", %1: %2 added.").arg(correctionsText(corrections), pointsText(points));
  else
    text += ".";
  text += tr(" Select a segment to give feedback, or ask for suggestions (Ctrl+T).");
  // The run's outcome first, the phase after it: a long message is cut at its end.
  if (phase_before == 1 && t_->history().phase == 2)
    text += tr(" Phase 2 from here: feedback goes to each primitive or its feedback set.");
  if (points == 0) {
    done(tr("Live practice run"), std::move(before), shown_before, r->id);
    return emit message(text, 0);
  }
  rederive(tr("Live practice run"), std::move(before), shown_before, r->id, [text] { return text; });
}

}  // namespace scaffold::ui
