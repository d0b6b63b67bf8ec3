// The teleoperation controller shared by the GUI and the scripted teacher: the arrow keys
// change the target speeds by static steps (paper section 4.2.1), space stops.
#pragma once
#include "core/types.h"

namespace scaffold::sim {

enum class Key { Up, Down, Left, Right, Space };

struct TeleopConfig {
  double dv = 0.1;       // m/s per Up/Down press
  double domega = 0.25;  // rad/s per Left/Right press (Left: counter-clockwise, +omega)
  core::Limits limits;
};

class Teleop {
 public:
  explicit Teleop(TeleopConfig cfg = {}) : cfg_(cfg) {}
  void press(Key k);
  void reset(const core::Act& target = core::Act::Zero()) { target_ = cfg_.limits.clamp(target); }
  // The commanded action: target v and target omega, within the limits.
  const core::Act& target() const { return target_; }
  const TeleopConfig& config() const { return cfg_; }

 private:
  TeleopConfig cfg_;
  core::Act target_ = core::Act::Zero();
};

}  // namespace scaffold::sim
