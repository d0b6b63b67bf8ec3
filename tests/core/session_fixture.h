// A small valid session as JSON, and the loader's message for a JSON or text (tests only).
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/session.h"

namespace scaffold::test {

// Two demonstrated points, one practice run with feedback whose points came from it.
inline core::json goodSession() {
  using namespace core;
  Session s;
  s.track = {{"format", "scaffold-track"}, {"name", "t"}};
  s.datasets.resize(6);
  s.bandwidths.resize(6);
  for (std::size_t j = 0; j < 6; ++j) s.datasets[j].name = j < 3 ? s.primitives[j] : s.primitives[j - 3] + ".feedback";
  for (int i = 0; i < 2; ++i)
    s.datasets[0].points.push_back({Obs::Constant(0.1 * i), Act(1, 0), {OriginKind::Demo, -1, -1, 1}});
  s.datasets[3].points.push_back({Obs::Constant(0.3), Act(1, 0.5), {OriginKind::Operator, 7, 1, 2}});
  RunRecord r;
  r.id = 2, r.policy = "left", r.outcome = Outcome::Success, r.completion = 100, r.duration = 1, r.speed_mean = 1;
  for (int i = 0; i < 3; ++i) {
    TraceStep st;
    st.x = i, st.t = i / 30.0, st.selected = 0;
    r.trace.push_back(st);
  }
  r.feedback.push_back({{0, 2, false, 7, 1}, {0, 0, 0, 1, 0, 0}, false, ""});
  s.history.push_back(r);
  s.next_id = 3;
  return sessionToJson(s);
}

inline std::string sessionError(const core::json& j, const core::SessionLimits& lim = {}) {
  try {
    core::sessionFromJson(j, lim);
  } catch (const core::LoadError& e) {
    return e.what();
  }
  return "";
}
inline std::string sessionTextError(const std::string& text, const core::SessionLimits& lim = {}) {
  try {
    core::sessionFromText(text, lim);
  } catch (const core::LoadError& e) {
    return e.what();
  }
  return "";
}

inline std::filesystem::path sessionTestDir() {
  static const std::filesystem::path d = [] {
    std::filesystem::path p = std::filesystem::temp_directory_path() / ("scaffold_session_read_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
  }();
  return d;
}

}  // namespace scaffold::test
