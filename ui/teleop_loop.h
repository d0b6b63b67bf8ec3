// The 30 Hz teleoperation loop of a demonstration: a live episode on the arena, stepped by a
// timer with the Teleop controller's target. One static step of the target per key press,
// as in the paper (the window passes no auto-repeated presses): Up/Down ±0.1 m/s, Left/Right
// ±0.25 rad/s. The episode waits for the first arrow key before it starts stepping (so its
// stopped rule does not end a demonstration nobody has begun); Space pauses it where it is,
// its targets kept — paused time is not stepped, not recorded and does not count toward the
// stopped rule — until Space again or an arrow key (which also changes its target); Esc ends it. What is kept
// of it is the teaching's business (sim::Teaching::keepDemonstration).
// Live practice: the same loop with a learned policy driving (sim::LivePractice) from the
// first tick. T takes control — the arrow keys then steer the teleop target with the same
// static steps, from the robot's last command — and T again hands back; arrow keys while the
// policy drives are ignored (keyIgnored). Space pauses it as a demonstration's, whoever drives
// (an arrow key drives on only while the person drives). Esc, or the episode's own end, ends it;
// recording it is the teaching's business (sim::Teaching::recordPractice).
#pragma once
#include <QObject>
#include <QTimer>
#include <memory>
#include <optional>

#include "sim/live_practice.h"
#include "sim/teaching.h"
#include "sim/teleop.h"

namespace scaffold::ui {

class TeleopLoop : public QObject {
  Q_OBJECT
 public:
  enum class State { Idle, Waiting, Driving, Paused, Ended };
  explicit TeleopLoop(QObject* parent = nullptr);
  // Starts a demonstration on `course` of the arena (which must outlive it) from `seed`.
  void start(const sim::Arena& arena, const core::CourseId& course, std::uint64_t seed);
  // Starts a demonstration of a stretch of a run: from the robot's pose and velocity at its
  // start, with the target at the command it was executing (so the robot does not stop when the
  // hands take over); what is kept goes to the run's course.
  void start(const sim::Arena& arena, const sim::Stretch& stretch, std::uint64_t seed);
  // Starts a live practice run of `policy` of the learner (both must outlive it, and the
  // learner must not change while it runs) on `course` from `seed`: the policy drives at once.
  void startPractice(const sim::Arena& arena, const core::Learner& learner, core::PolicyId policy,
                     const core::CourseId& course, std::uint64_t seed);
  // A live practice run (active or ended), not a demonstration.
  bool practising() const { return live_ != nullptr; }
  const sim::LivePractice* livePractice() const { return live_.get(); }
  core::PolicyId policy() const { return policy_; }
  State state() const { return state_; }
  bool active() const { return state_ != State::Idle && state_ != State::Ended; }
  // A Qt key while driving (one press, not auto-repeat): true if it was a teleoperation key.
  bool key(int qt_key);
  const sim::Episode* episode() const { return episode_.get(); }
  // The target the keys steer: the demonstration's, or the live practice run's.
  const sim::Teleop& teleop() const { return live_ ? live_->teleop() : teleop_; }
  const core::CourseId& course() const { return *course_; }
  std::uint64_t seed() const { return seed_; }
  // Held (a modal dialog is up, so no key can reach the loop): no step is taken and no time
  // passes for the episode, whatever its state; released, it goes on as it was.
  void hold(bool on);
  bool held() const { return held_; }
  // Half speed: a step (1/30 s of the world) every 66 ms of the clock instead of 33, for a
  // person who needs more time to react. The world, its steps and what is recorded are the
  // same; only the clock between steps is longer.
  void setHalfSpeed(bool on) { timer_.setInterval(on ? 2 * kStepMs : kStepMs); }
  bool halfSpeed() const { return timer_.interval() > kStepMs; }
  // Correcting keys (COACH): in a live practice run the policy drives, an arrow key corrects
  // the step the person saw 0.2 s before it (the step shown, in a pause) and is reported by
  // corrected(); T still takes over, and once the person drives the arrows steer.
  void setCoachKeys(bool on) { coach_ = on; }
  bool coachKeys() const { return coach_; }
  // The step an arrow key would correct now; -1 when it would not (correcting keys off, not a
  // live run, the person drives, no step yet, or the step is one the person drove).
  int correctionStep() const;
  // The ended episode, handed over; the loop is idle after take() or discard().
  sim::EpisodeResult take();
  void discard();

 signals:
  void stepped();       // after each 30 Hz step
  void stateChanged();  // waiting -> driving <-> paused
  void finished();      // the episode ended: success, off track, stopped, or Esc
  void controlChanged(bool person);  // live practice: T took control (true) or handed it back
  void keyIgnored();                 // live practice: an arrow key while the policy drives
  // Live practice with correcting keys: an arrow key on `step` (Qt::Key_Up ... Key_Right).
  void corrected(int step, int qt_key);
  void correctionRefused();  // ... an arrow with no policy step to correct (correctionStep() -1)
  // A key the loop takes, before it acts on it (so it comes before what the key ends or
  // starts): the arrows, Space and Esc; in a live practice run T as well.
  void keyPressed(int qt_key);

 private:
  void tick();
  void setState(State s);
  bool practiceKey(int qt_key);
  void begin(std::unique_ptr<sim::Episode> e, const core::CourseId& course, std::uint64_t seed);
  QTimer timer_;
  static constexpr int kStepMs = 33;  // ~30 Hz, the control period
  std::unique_ptr<sim::Episode> episode_;
  sim::Teleop teleop_;
  std::unique_ptr<sim::LivePractice> live_;  // live practice only
  core::PolicyId policy_ = core::PolicyId::scaffold();
  std::optional<core::CourseId> course_;
  std::uint64_t seed_ = 0;
  State state_ = State::Idle;
  bool held_ = false;
  bool coach_ = false;
};

}  // namespace scaffold::ui
