// The 30 Hz teleoperation loop of a demonstration: a live episode on the arena, stepped by a
// timer with the Teleop controller's target. One static step of the target per key press,
// as in the paper (the window passes no auto-repeated presses): Up/Down ±0.1 m/s, Left/Right
// ±0.25 rad/s. The episode waits for the first arrow key before it starts stepping (so its
// stopped rule does not end a demonstration nobody has begun); Space brings the target to
// zero, takes that one step and pauses — paused time is not stepped, not recorded and does
// not count toward the stopped rule — until the next arrow key; Esc ends it. What is kept
// of it is the teaching's business (sim::Teaching::keepDemonstration).
#pragma once
#include <QObject>
#include <QTimer>
#include <memory>
#include <optional>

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
  State state() const { return state_; }
  bool active() const { return state_ != State::Idle && state_ != State::Ended; }
  // A Qt key while demonstrating (one press, not auto-repeat): true if it was a teleoperation key.
  bool key(int qt_key);
  const sim::Episode* episode() const { return episode_.get(); }
  const sim::Teleop& teleop() const { return teleop_; }
  const core::CourseId& course() const { return *course_; }
  std::uint64_t seed() const { return seed_; }
  // The ended episode, handed over; the loop is idle after take() or discard().
  sim::EpisodeResult take();
  void discard();

 signals:
  void stepped();       // after each 30 Hz step
  void stateChanged();  // waiting -> driving <-> paused
  void finished();      // the episode ended: success, off track, stopped, or Esc

 private:
  void tick();
  void setState(State s);
  QTimer timer_;
  std::unique_ptr<sim::Episode> episode_;
  sim::Teleop teleop_;
  std::optional<core::CourseId> course_;
  std::uint64_t seed_ = 0;
  State state_ = State::Idle;
  bool pause_after_step_ = false;
};

}  // namespace scaffold::ui
