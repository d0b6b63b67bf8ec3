// A session in robomimic's HDF5 layout (docs/export.md), written with libhdf5: one demo per
// run whose full trace the session holds (data/demo_K: actions, obs/features, obs/pose,
// rewards, dones, who drove each step and the feedback it received), robomimic's filter keys
// (mask/NAME) per course and per kind of run, and the learner's 2N datasets themselves
// (datasets/NAME), since FPS trains on those rather than on whole runs.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/session.h"

namespace scaffold::app {

struct RobomimicSummary {
  std::size_t demos = 0;           // data/demo_K groups written
  std::size_t steps = 0;           // their samples together (data's "total")
  std::vector<int> left_out;       // ids of the runs that keep only their path
};

// data's "env_args": a JSON object {"env_name": "scaffold", "env_kwargs": {track, camera,
// world, features, episode, learner settings, ...}}. The camera, world, feature and episode
// settings are the defaults every run is made with (a session file does not store them).
std::string robomimicEnvArgs(const core::Session& s);

// Writes the file atomically (core/atomic_file.h): to a temporary beside the target, then
// fsync and rename; a FIFO, device, folder or socket at `path` is refused. Throws
// core::WriteError "PATH: problem" (the target is then untouched). The same session gives the
// same bytes (no timestamps are stored).
RobomimicSummary writeRobomimic(const std::string& path, const core::Session& s);

}  // namespace scaffold::app
