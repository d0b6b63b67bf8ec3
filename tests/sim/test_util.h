// Helpers shared by the sim tests.
#pragma once
#include <string>

#include "core/operators.h"
#include "sim/episode.h"
#include "sim/teaching.h"
#include "sim/track.h"

namespace scaffold::test {
inline std::string trackPath(const std::string& name) {
  return std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/" + name + ".json";
}
inline const sim::Track& paperTrack() {
  static const sim::Track t = sim::Track::load(trackPath("paper"));
  return t;
}
// One arena on the paper track, shared by a test binary's cases.
inline const sim::Arena& paperArena() {
  static const sim::Arena a(paperTrack());
  return a;
}
// A robot that always decides the same: its action, and what it says predicted it.
struct ConstantController : sim::Controller {
  sim::Decision decision;
  int begun = 0;  // executions begun
  explicit ConstantController(sim::Decision d) : decision(d) {}
  void begin() override { ++begun; }
  sim::Decision decide(const core::Obs&, int, const sim::Pose&) override { return decision; }
};
inline std::string trackError(const nlohmann::json& j) {
  try {
    sim::Track::fromJson(j, "bad.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
// 20 m straight along +x, a left arc of radius 3 m (curvature 1/3 1/m), 20 m straight: the
// teacher's test track, whose offsets, curvatures and good speeds can be worked out by hand.
inline const sim::Track& lTrack() {
  static const sim::Track t = sim::Track::fromJson(
      {{"format", "scaffold-track"},
       {"version", 1},
       {"name", "L"},
       {"width", 1.5},
       {"robot_radius", 0.3},
       {"start", {{"x", 0.0}, {"y", 0.0}, {"heading_deg", 0.0}}},
       {"segments",
        {{{"type", "straight"}, {"length", 20.0}}, {{"type", "arc"}, {"radius", 3.0}, {"angle_deg", 90}},
         {{"type", "straight"}, {"length", 20.0}}}}},
      "L.json");
  return t;
}
// An advice-operator feedback item on steps first..last.
inline core::FeedbackItem op(int first, int last, int id, const char* param) {
  return {first, last, false, id, core::parameterIndex(id, param)};
}
}  // namespace scaffold::test
