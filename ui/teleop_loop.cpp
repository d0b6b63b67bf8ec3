#include "ui/teleop_loop.h"

namespace scaffold::ui {

TeleopLoop::TeleopLoop(QObject* parent) : QObject(parent) {
  timer_.setInterval(33);  // ~30 Hz, the control period
  connect(&timer_, &QTimer::timeout, this, &TeleopLoop::tick);
}

void TeleopLoop::start(const sim::Arena& arena, const core::CourseId& course, std::uint64_t seed) {
  teleop_.reset();
  course_ = course;
  seed_ = seed;
  episode_ = arena.begin(course, seed);
  timer_.start();
}

bool TeleopLoop::key(int k) {
  if (!episode_) return false;
  switch (k) {
    case Qt::Key_Up: teleop_.press(sim::Key::Up); return true;
    case Qt::Key_Down: teleop_.press(sim::Key::Down); return true;
    case Qt::Key_Left: teleop_.press(sim::Key::Left); return true;
    case Qt::Key_Right: teleop_.press(sim::Key::Right); return true;
    case Qt::Key_Space: teleop_.press(sim::Key::Space); return true;
    case Qt::Key_Escape: episode_->abort(); return true;
  }
  return false;
}

void TeleopLoop::tick() {
  if (!episode_) return timer_.stop();
  sim::Decision d;
  d.a = teleop_.target();
  episode_->step(d);
  emit stepped();
  if (episode_->done()) {
    timer_.stop();
    emit finished();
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
}

}  // namespace scaffold::ui
