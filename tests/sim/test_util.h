// Helpers shared by the sim tests.
#pragma once
#include <string>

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
}  // namespace scaffold::test
