// The scripted teacher's settings by name, as the command line and results.json give them
// (`scaffold reproduce --teacher NAME=VALUE`): every TeacherConfig field, in the order of
// docs/teacher.md. A researcher compares teachers without rebuilding, and a results file says
// which teacher made it.
#pragma once
#include <string>
#include <vector>

#include "sim/teacher.h"

namespace scaffold::sim {

enum class SettingKind { Number, Integer, Flag };

struct TeacherSetting {
  std::string name;  // the TeacherConfig field's name
  SettingKind kind;
  double value;  // a flag is 0 or 1
};

// Every setting of `c`, in the table's order.
std::vector<TeacherSetting> teacherSettings(const TeacherConfig& c);

// Sets the setting `name` of `c` from `text`: a number ("0.9", at most 1e6), an integer ("10",
// at most 1e9) or a flag ("true", "false"). Returns the problem, empty when it was set: an
// unknown name (the message lists the names), a value of the wrong kind, too large, or below the
// least that makes sense (a window of at least 1 step, speeds above 0). sweep --collect checks
// the settings a results.json records with it too.
std::string setTeacherSetting(TeacherConfig& c, const std::string& name, const std::string& text);

}  // namespace scaffold::sim
