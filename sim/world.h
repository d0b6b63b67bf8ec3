// The Box2D world: the track's collision borders (at width/2 - robot radius from the
// centreline, so the robot is a point) as chain shapes, and the robot as a body whose
// velocity is set each step from the noisy action (paper Eq. 3). Leaving the track is
// detected exactly by a Box2D ray cast of each step's motion against the borders.
#pragma once
#include <memory>

#include "core/types.h"
#include "sim/rng.h"
#include "sim/track.h"

class b2World;
class b2Body;

namespace scaffold::sim {

struct WorldConfig {
  double dt = 1.0 / 30.0;       // s
  double noise_v_sd = 0.1;      // m/s: actuation noise N(0, 0.01), variance 0.01
  double noise_omega_sd = 0.1;  // rad/s
  core::Limits limits;
};

class World {
 public:
  World(const Track& track, WorldConfig cfg = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // measured: the velocity the encoders report before the first step (a robot already moving).
  void reset(const Pose& p, const core::Act& measured = core::Act::Zero());
  // Clamps `action` to the limits, adds actuation noise from rng, advances dt. Returns
  // false if the motion of this step crossed a border (the robot has left the track).
  bool step(const core::Act& action, Rng& rng);

  Pose pose() const;
  // Velocity actually applied in the last step (commanded + noise), as the wheel encoders see it.
  core::Act measuredVelocity() const { return measured_; }
  const WorldConfig& config() const { return cfg_; }
  bool offTrack() const { return off_track_; }
  // Once off track: the fraction (0..1) of the leaving step's motion at which the border was
  // crossed.
  double crossingFraction() const { return crossing_; }
  const Track& track() const { return track_; }

 private:
  const Track& track_;
  WorldConfig cfg_;
  std::unique_ptr<b2World> world_;
  b2Body* robot_ = nullptr;
  core::Act measured_ = core::Act::Zero();
  bool off_track_ = false;
  double crossing_ = 1.0;
};

}  // namespace scaffold::sim
