// The example session a newcomer opens first (File > Open example): a short teaching session
// by the scripted teacher on a track — a few demonstrations of each primitive, a few practice
// runs on each region and on the full track answered with the teacher's feedback, and one
// last full-track practice run left unanswered, for the person to correct. Made by
// `scaffold example` when the project is built (build/resources/sessions/example.json), so
// that it follows the teacher and the learner as they change; deterministic in the seed.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "core/session.h"
#include "sim/demonstrator.h"
#include "sim/teacher.h"

namespace scaffold::sim {

struct ExampleConfig {
  std::uint64_t seed = 1;
  int demos = 3;          // demonstrations per primitive, on its region (the paper's PD_I)
  int region_runs = 4;    // practice runs with feedback per primitive, on its region
  int full_runs = 6;      // full-track practice runs with feedback
  int keep_full_traces = 5;  // runs whose full trace the session keeps (core::History)
  TeacherConfig teacher;
  DemonstratorConfig demonstrator;
};

// The session (with its history and the track) after that teaching; `progress` hears a line
// per run.
core::Session teachExample(const Track& track, const std::string& track_file, const ExampleConfig& cfg = {},
                           const std::function<void(const std::string&)>& progress = {});

}  // namespace scaffold::sim
