// Helpers shared by the sim tests.
#pragma once
#include <string>

#include "sim/track.h"

namespace scaffold::test {
inline std::string trackPath(const std::string& name) {
  return std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/" + name + ".json";
}
inline const sim::Track& paperTrack() {
  static const sim::Track t = sim::Track::load(trackPath("paper"));
  return t;
}
inline std::string trackError(const nlohmann::json& j) {
  try {
    sim::Track::fromJson(j, "bad.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace scaffold::test
