#include "ui/teleop_loop.h"

#include <algorithm>

#include "sim/coach.h"
#include "sim/policy.h"
#include "ui/drive_keys.h"

namespace scaffold::ui {

TeleopLoop::TeleopLoop(QObject* parent) : QObject(parent) {
  timer_.setInterval(kStepMs);
  connect(&timer_, &QTimer::timeout, this, &TeleopLoop::tick);
}

void TeleopLoop::setState(State s) {
  if (s == state_) return;
  state_ = s;
  if (s == State::Driving && !held_) timer_.start();
  else timer_.stop();
  emit stateChanged();
}

void TeleopLoop::hold(bool on) {
  held_ = on;
  if (on) timer_.stop();
  else if (state_ == State::Driving) timer_.start();
}

void TeleopLoop::begin(std::unique_ptr<sim::Episode> e, const core::CourseId& course, std::uint64_t seed) {
  course_ = course;
  seed_ = seed;
  episode_ = std::move(e);
  state_ = State::Idle;
}

void TeleopLoop::start(const sim::Arena& arena, const core::CourseId& course, std::uint64_t seed) {
  teleop_.reset();
  live_.reset();
  begin(arena.begin(course, seed), course, seed);
  setState(State::Waiting);
}

void TeleopLoop::start(const sim::Arena& arena, const sim::Stretch& stretch, std::uint64_t seed) {
  teleop_.reset(stretch.target);
  live_.reset();
  begin(arena.begin(stretch.along, seed, stretch.start), stretch.course, seed);
  setState(State::Waiting);
}

void TeleopLoop::startPractice(const sim::Arena& arena, const core::Learner& learner, core::PolicyId policy,
                               const core::CourseId& course, std::uint64_t seed) {
  live_ = std::make_unique<sim::LivePractice>(std::make_unique<sim::LearnedPolicy>(learner, policy), teleop_.config());
  live_->begin();
  policy_ = policy;
  begin(arena.begin(course, seed), course, seed);
  setState(State::Driving);  // the policy drives from the first tick
}

int TeleopLoop::correctionStep() const {
  if (!coach_ || !live_ || live_->personDriving() || !active()) return -1;
  const auto& trace = episode_->trace();
  const int shown = static_cast<int>(trace.size()) - 1;
  if (shown < 0) return -1;  // before the first step: nothing shown to correct
  const int late = state_ == State::Paused ? 0 : sim::coachReactionSteps(1000.0 / timer_.interval());
  // Not a step the person drove (handed back less than 0.2 s ago): the policy's first after it.
  int step = std::max(0, shown - late);
  while (step < shown && trace[static_cast<std::size_t>(step)].mode == core::ActionMode::Intervention) ++step;
  return trace[static_cast<std::size_t>(step)].mode == core::ActionMode::Intervention ? -1 : step;
}

bool TeleopLoop::practiceKey(int k) {
  const auto arrow = [](int q) -> std::optional<sim::Key> {
    switch (q) {
      case Qt::Key_Up: return sim::Key::Up;
      case Qt::Key_Down: return sim::Key::Down;
      case Qt::Key_Left: return sim::Key::Left;
      case Qt::Key_Right: return sim::Key::Right;
      default: return std::nullopt;
    }
  };
  if (k == Qt::Key_T) {
    const bool take = !live_->personDriving();
    if (take) live_->takeOver();
    else live_->handBack();
    emit controlChanged(take);
    emit stateChanged();
    return true;
  }
  if (const auto a = arrow(k)) {
    if (coach_ && !live_->personDriving()) {
      if (const int step = correctionStep(); step >= 0) emit corrected(step, k);
      else emit correctionRefused();
      return true;
    }
    if (!live_->press(*a)) return emit keyIgnored(), true;
    if (state_ == State::Paused) setState(State::Driving);  // as in a demonstration: an arrow drives on
    emit stateChanged();
    return true;
  }
  if (k == Qt::Key_Escape) {
    episode_->abort();
    setState(State::Ended);
    emit finished();
    return true;
  }
  if (k == Qt::Key_Space) {
    // A pause holds the run where it is, whoever drives: a person watching the policy stops
    // to look before taking over (T while paused takes control; the run stays held until
    // Space, or an arrow key once the person drives). Nothing is stepped or recorded.
    if (state_ == State::Driving) setState(State::Paused);
    else if (state_ == State::Paused) setState(State::Driving);
    emit stateChanged();
    return true;
  }
  return false;
}

bool TeleopLoop::key(int k) {
  if (!active()) return false;
  if (DriveKeys::isDrivingKey(k) && (live_ || k != Qt::Key_T)) emit keyPressed(k);
  if (live_) return practiceKey(k);
  switch (k) {
    case Qt::Key_Up: teleop_.press(sim::Key::Up); break;
    case Qt::Key_Down: teleop_.press(sim::Key::Down); break;
    case Qt::Key_Left: teleop_.press(sim::Key::Left); break;
    case Qt::Key_Right: teleop_.press(sim::Key::Right); break;
    case Qt::Key_Space:
      // A pause freezes the robot where it is, its targets kept: nothing is stepped or
      // recorded until Space again or an arrow key. (A pause that first stepped once at a zero
      // target put a "stop here" step into the data, at the speed the robot still had, and
      // every step after it, speeding up again from zero, taught slowing down.)
      if (state_ == State::Driving) setState(State::Paused);
      else if (state_ == State::Paused) setState(State::Driving);
      emit stateChanged();
      return true;
    case Qt::Key_Escape:
      episode_->abort();
      setState(State::Ended);
      emit finished();
      return true;
    default: return false;
  }
  setState(State::Driving);  // the first arrow key starts the episode; any arrow key resumes it
  emit stateChanged();
  return true;
}

void TeleopLoop::tick() {
  if (!episode_ || state_ != State::Driving || held_) return timer_.stop();
  if (live_) {
    episode_->step(live_->decide(episode_->observation(), episode_->stepIndex(), episode_->pose()));
  } else {
    sim::Decision d;
    d.a = teleop_.target();
    d.mode = core::ActionMode::Teleop;
    episode_->step(d);
  }
  emit stepped();
  if (episode_->done()) {
    setState(State::Ended);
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
  live_.reset();
  state_ = State::Idle;
  emit stateChanged();
}

}  // namespace scaffold::ui
