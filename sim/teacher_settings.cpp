#include "sim/teacher_settings.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <variant>

#include "core/input_limits.h"

namespace scaffold::sim {

namespace {
using Field = std::variant<double TeacherConfig::*, int TeacherConfig::*, bool TeacherConfig::*>;
constexpr double kMaxNumber = core::kMaxAbsValue;  // what every reader of the tool's files accepts
constexpr int kMaxInteger = 1'000'000'000;  // runs, steps, items
struct Entry {
  const char* name;
  Field field;
  double min = 0;  // the least value that makes sense (a window of 0 steps would never end)
  // The most that makes sense: a fraction of the good speed, the free half width or the
  // course is at most 1 (above it a rule could never fire, or always would).
  double max = kMaxNumber;
};
const std::vector<Entry>& table() {
  static const std::vector<Entry> t = {
      {"top_speed", &TeacherConfig::top_speed, 0.01},
      {"lateral_accel", &TeacherConfig::lateral_accel, 0.01},
      {"preview", &TeacherConfig::preview},
      {"slow_fraction", &TeacherConfig::slow_fraction, 0, 1},
      {"fast_fraction", &TeacherConfig::fast_fraction, 1},
      {"border_fraction", &TeacherConfig::border_fraction, 0, 1},
      {"heading_lookahead", &TeacherConfig::heading_lookahead},
      {"turn_curvature", &TeacherConfig::turn_curvature},
      {"window", &TeacherConfig::window, 1},
      {"failure_lookback", &TeacherConfig::failure_lookback},
      {"max_items", &TeacherConfig::max_items},
      {"weak_level", &TeacherConfig::weak_level},
      {"standing_speed", &TeacherConfig::standing_speed},
      {"satisfied_runs", &TeacherConfig::satisfied_runs, 1},
      {"good_fraction", &TeacherConfig::good_fraction, 0, 1},
      {"answer_good_runs", &TeacherConfig::answer_good_runs},
      {"trend_window", &TeacherConfig::trend_window, 1},
      {"trend_margin", &TeacherConfig::trend_margin},
      {"patience", &TeacherConfig::patience, 1},
      {"take_back", &TeacherConfig::take_back},
      {"take_back_runs", &TeacherConfig::take_back_runs},
      {"take_back_margin", &TeacherConfig::take_back_margin, 0, 1},
      {"take_back_before", &TeacherConfig::take_back_before},
      {"take_back_after", &TeacherConfig::take_back_after},
  };
  return t;
}

std::string minText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v == std::floor(v) ? "%.0f" : "%g", v);
  return buf;
}

std::string names() {
  std::string out;
  for (const Entry& e : table()) out += (out.empty() ? "" : ", ") + std::string(e.name);
  return out;
}
}  // namespace

std::vector<TeacherSetting> teacherSettings(const TeacherConfig& c) {
  std::vector<TeacherSetting> out;
  for (const Entry& e : table()) {
    if (auto d = std::get_if<double TeacherConfig::*>(&e.field)) out.push_back({e.name, SettingKind::Number, c.**d});
    else if (auto i = std::get_if<int TeacherConfig::*>(&e.field)) out.push_back({e.name, SettingKind::Integer, double(c.**i)});
    else out.push_back({e.name, SettingKind::Flag, c.*std::get<bool TeacherConfig::*>(e.field) ? 1.0 : 0.0});
  }
  return out;
}

std::string setTeacherSetting(TeacherConfig& c, const std::string& name, const std::string& text) {
  for (const Entry& e : table()) {
    if (name != e.name) continue;
    const char *b = text.data(), *end = text.data() + text.size();
    if (auto d = std::get_if<double TeacherConfig::*>(&e.field)) {
      double v = 0;
      const auto r = std::from_chars(b, end, v);
      if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v) || v < e.min || v > e.max)
        return name + ": \"" + text + "\" is not a number from " + minText(e.min) + " to " + minText(e.max);
      c.**d = v + 0.0;  // -0 is 0
    } else if (auto i = std::get_if<int TeacherConfig::*>(&e.field)) {
      int v = 0;
      const auto r = std::from_chars(b, end, v);
      if (text.empty() || r.ec != std::errc() || r.ptr != end || v < e.min || v > kMaxInteger)
        return name + ": \"" + text + "\" is not a whole number from " + minText(e.min) + " to " +
               std::to_string(kMaxInteger);
      c.**i = v;
    } else {
      if (text != "true" && text != "false") return name + ": \"" + text + "\" is not true or false";
      c.*std::get<bool TeacherConfig::*>(e.field) = text == "true";
    }
    return {};
  }
  return "no teacher setting \"" + name + "\"; the settings are: " + names();
}

}  // namespace scaffold::sim
