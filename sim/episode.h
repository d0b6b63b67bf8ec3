// One execution on a course (the full track or a region) from a seeded random start pose,
// stepped at 30 Hz until success, off-track, stopped or timeout (SPEC section 1). Records
// the traces of Algorithms 1-2 and computes the paper's metrics.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/history.h"
#include "core/trace.h"
#include "sim/camera.h"
#include "sim/features.h"
#include "sim/world.h"

namespace scaffold::sim {

struct Course {
  double s_start = 0, s_end = 0;  // arc lengths of the start and finish lines
  core::CourseId id = core::CourseId::full();
  double length() const { return s_end - s_start; }
};
// A step that both crosses the finish line (arc length s_before -> s_after passes s_end) and
// leaves the track (at `crossing_fraction` of its motion) is a success if the finish came first.
bool finishedBeforeLeaving(double s_before, double s_after, double s_end, double crossing_fraction);

// The full track, or the named region; throws std::invalid_argument for an unknown region.
Course courseFor(const Track& t, const core::CourseId& id);

struct EpisodeConfig {
  WorldConfig world;
  CameraConfig camera;
  FeatureConfig features;
  double max_time = 180.0;        // s: then Timeout
  double stop_speed = 0.05;       // m/s: commanded speed below this counts as stopped...
  double stop_time = 1.0;         // s: ...for this long
  double start_grace = 2.0;       // s: no stop failure before this time
  double start_lateral = 0.5;     // start offset uniform in +/- this fraction of the free half width
  double start_heading_deg = 10;  // start heading uniform in +/- this, about the track direction
};

struct Metrics {
  double completion = 0;   // percent of the course driven (0..100)
  double speed_mean = 0;   // m/s, commanded translational speed averaged over steps
  double speed_max = 0;    // m/s
  double rot_max = 0;      // rad/s, max |commanded omega|
  double time = 0;         // s
  bool complete = false;   // reached the finish line
  int steps = 0;
};

// What a controller decides for one step.
struct Decision {
  core::Act a = core::Act::Zero();
  int selected = -1;  // dataset that predicted it; -1 for teleoperation
  double nn_distance = 0;
  bool strong = false;
  int support_level = 0;
  core::ActionMode mode = core::ActionMode::Robot;  // who decided: the policy, or a person's keys
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void begin() {}
  // z: the current observation; step: index; pose: where the robot is (for teachers only,
  // who see the view; learned policies must use z).
  virtual Decision decide(const core::Obs& z, int step, const Pose& pose) = 0;
};

// Where an execution begins when not at a random point of the course's start line: e.g. a
// demonstration of one stretch of a practice run, from the pose and velocity the robot had there.
struct StartState {
  Pose pose;
  core::Act velocity = core::Act::Zero();  // m/s, rad/s: the measured velocity of the first observation
};

class Episode {
 public:
  Episode(const Track& track, const Camera& camera, Course course, std::uint64_t seed, const EpisodeConfig& cfg = {},
          const std::optional<StartState>& start = std::nullopt);

  bool done() const { return outcome_.has_value(); }
  core::Outcome outcome() const { return outcome_.value_or(core::Outcome::Aborted); }
  const core::Obs& observation() const { return z_; }
  const Pose& pose() const { return pose_; }
  const CameraFrame& frame() const { return frame_; }
  const FeatureExtractor& features() const { return features_; }
  int stepIndex() const { return static_cast<int>(trace_.size()); }
  double time() const { return static_cast<double>(trace_.size()) * cfg_.world.dt; }
  double progress() const { return best_progress_; }  // m along the course
  const Course& course() const { return course_; }

  // Executes one decision; records the step. No effect once done.
  void step(const Decision& d);
  void abort();  // the user ended it (e.g. Esc)
  void runToEnd(Controller& c);

  const std::vector<core::TraceStep>& trace() const { return trace_; }
  Metrics metrics() const;

 private:
  void observe();
  const Track& track_;
  const Camera& camera_;
  Course course_;
  EpisodeConfig cfg_;
  World world_;
  Rng start_rng_, act_rng_, cam_rng_;
  FeatureExtractor features_;
  CameraFrame frame_;
  core::Obs z_ = core::Obs::Zero();
  Pose pose_;
  Track::Projection proj_;
  double best_progress_ = 0;
  double slow_time_ = 0;
  std::optional<core::Outcome> outcome_;
  std::vector<core::TraceStep> trace_;
};

// Runs a whole episode (convenience).
struct EpisodeResult {
  core::Outcome outcome;
  std::vector<core::TraceStep> trace;
  Metrics metrics;
};
EpisodeResult runEpisode(const Track& track, const Camera& camera, const Course& course, Controller& c,
                         std::uint64_t seed, const EpisodeConfig& cfg = {},
                         const std::optional<StartState>& start = std::nullopt);

}  // namespace scaffold::sim
