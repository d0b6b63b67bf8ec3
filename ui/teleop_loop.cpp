#include "ui/teleop_loop.h"

namespace scaffold::ui {

TeleopLoop::TeleopLoop(QObject* parent) : QObject(parent) {
  timer_.setInterval(33);  // ~30 Hz, the control period
  connect(&timer_, &QTimer::timeout, this, &TeleopLoop::tick);
}

void TeleopLoop::setState(State s) {
  if (s == state_) return;
  state_ = s;
  if (s == State::Driving) timer_.start();
  else timer_.stop();
  emit stateChanged();
}

void TeleopLoop::start(const sim::Arena& arena, const core::CourseId& course, std::uint64_t seed) {
  teleop_.reset();
  course_ = course;
  seed_ = seed;
  episode_ = arena.begin(course, seed);
  pause_after_step_ = false;
  state_ = State::Idle;
  setState(State::Waiting);
}

void TeleopLoop::start(const sim::Arena& arena, const sim::Stretch& stretch, std::uint64_t seed) {
  teleop_.reset(stretch.target);
  course_ = stretch.course;
  seed_ = seed;
  episode_ = arena.begin(stretch.along, seed, stretch.start);
  pause_after_step_ = false;
  state_ = State::Idle;
  setState(State::Waiting);
}

bool TeleopLoop::key(int k) {
  if (!active()) return false;
  switch (k) {
    case Qt::Key_Up: teleop_.press(sim::Key::Up); break;
    case Qt::Key_Down: teleop_.press(sim::Key::Down); break;
    case Qt::Key_Left: teleop_.press(sim::Key::Left); break;
    case Qt::Key_Right: teleop_.press(sim::Key::Right); break;
    case Qt::Key_Space:
      teleop_.press(sim::Key::Space);
      // One step at the zero target (the stop the person asked for), then the pause.
      if (state_ == State::Driving) pause_after_step_ = true;
      emit stateChanged();
      return true;
    case Qt::Key_Escape:
      episode_->abort();
      setState(State::Ended);
      emit finished();
      return true;
    default: return false;
  }
  pause_after_step_ = false;
  setState(State::Driving);  // the first arrow key starts the episode; any arrow key resumes it
  emit stateChanged();
  return true;
}

void TeleopLoop::tick() {
  if (!episode_ || state_ != State::Driving) return timer_.stop();
  sim::Decision d;
  d.a = teleop_.target();
  d.mode = core::ActionMode::Teleop;
  episode_->step(d);
  emit stepped();
  if (episode_->done()) {
    setState(State::Ended);
    emit finished();
  } else if (pause_after_step_) {
    pause_after_step_ = false;
    setState(State::Paused);
  }
}

sim::EpisodeResult TeleopLoop::take() {
  sim::EpisodeResult r{episode_->outcome(), episode_->trace(), episode_->metrics()};
  discard();
  return r;
}

void TeleopLoop::discard() {
  timer_.stop();
  episode_.reset();
  pause_after_step_ = false;
  state_ = State::Idle;
  emit stateChanged();
}

}  // namespace scaffold::ui
