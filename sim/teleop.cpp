#include "sim/teleop.h"

namespace scaffold::sim {

void Teleop::press(Key k) {
  switch (k) {
    case Key::Up: target_[0] += cfg_.dv; break;
    case Key::Down: target_[0] -= cfg_.dv; break;
    case Key::Left: target_[1] += cfg_.domega; break;
    case Key::Right: target_[1] -= cfg_.domega; break;
    case Key::Space: target_.setZero(); break;
  }
  target_ = cfg_.limits.clamp(target_);
  // Snap values that a series of +/- steps left as rounding residue back to zero.
  if (std::abs(target_[0]) < 1e-9) target_[0] = 0;
  if (std::abs(target_[1]) < 1e-9) target_[1] = 0;
}

}  // namespace scaffold::sim
