// The 30 Hz teleoperation loop of a demonstration: a live episode on the arena, stepped by a
// timer with the Teleop controller's target; the arrow keys change the target, Space stops,
// Esc ends the demonstration. What is kept of it is the teaching's business
// (sim::Teaching::keepDemonstration).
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
  explicit TeleopLoop(QObject* parent = nullptr);
  // Starts a demonstration on `course` of the arena (which must outlive it) from `seed`.
  void start(const sim::Arena& arena, const core::CourseId& course, std::uint64_t seed);
  bool active() const { return episode_ != nullptr; }
  // A Qt key while demonstrating: true if it was one of the teleoperation keys.
  bool key(int qt_key);
  const sim::Episode* episode() const { return episode_.get(); }
  const sim::Teleop& teleop() const { return teleop_; }
  const core::CourseId& course() const { return *course_; }
  std::uint64_t seed() const { return seed_; }
  // The ended episode, handed over; the loop is idle after take() or discard().
  sim::EpisodeResult take();
  void discard();

 signals:
  void stepped();   // after each 30 Hz step
  void finished();  // the episode ended: success, off track, stopped, or Esc

 private:
  void tick();
  QTimer timer_;
  std::unique_ptr<sim::Episode> episode_;
  sim::Teleop teleop_;
  std::optional<core::CourseId> course_;
  std::uint64_t seed_ = 0;
};

}  // namespace scaffold::ui
