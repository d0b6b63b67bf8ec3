// The traces of one execution (paper Algorithms 1-2): prediction trace xi_d (z, a), position
// trace xi_p (x, y, theta, support) and selection trace xi_s (support, selected policy).
// Positions in the world frame, metres and radians.
#pragma once
#include <string>
#include <vector>

#include "core/types.h"

namespace scaffold::core {

// Who drove a step, as robomimic's human-in-the-loop datasets tag it: a person teleoperating a
// demonstration, the robot's own policy, or a person who took over a practice run.
enum class ActionMode : int { Teleop = -1, Robot = 0, Intervention = 1 };

struct TraceStep {
  Obs z = Obs::Zero();
  Act a = Act::Zero();       // the action the policy predicted (clamped), before actuation noise
  double x = 0, y = 0, theta = 0;
  double t = 0;              // seconds since the start of the execution
  int selected = -1;         // dataset index that predicted a (-1: teleoperation)
  double nn_distance = 0;    // in that dataset's support metric
  bool strong = false;       // strongly supported (kappa = strong kappa)
  int support_level = 0;     // index into the display kappas; == kappas.size() when weak
  double progress = 0;       // arc length along the course driven so far, metres
  ActionMode mode = ActionMode::Robot;
};

enum class Outcome { Success, OffTrack, Stopped, Timeout, Aborted };
std::string outcomeName(Outcome o);
bool parseOutcome(const std::string& s, Outcome& o);

// A feedback item: a timestep range [first, last] (inclusive) with credit or an operator.
struct FeedbackItem {
  int first = 0, last = 0;
  bool credit = true;
  int op = -1, param = -1;
  bool operator==(const FeedbackItem&) const = default;
};

// Where the points of one feedback item (or demonstration) went: count per dataset index.
using RouteCounts = std::vector<std::size_t>;

}  // namespace scaffold::core
