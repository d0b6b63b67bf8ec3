// The method comparison in `scaffold reproduce`'s outputs: each method's teacher effort and
// learning curve in results.json, its table in report.md, methods_curve.csv.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "sim/protocol.h"
#include "sim/teacher_settings.h"

namespace scaffold::app {

// Every count of the effort, and the estimate of the teacher's time (teacher_seconds).
nlohmann::json effortJson(const sim::TeacherEffort& e, const sim::EffortModel& m);
nlohmann::json effortModelJson(const sim::EffortModel& m);
// results.json's "teacher_settings": every setting of the scripted teacher that made it.
nlohmann::json teacherSettingsJson(const sim::TeacherConfig& c);
// The settings of `settings` (a teacherSettingsJson) that are not the defaults of
// docs/teacher.md, as "take_back = false, patience = 60"; empty when there are none.
std::string teacherChangesText(const nlohmann::json& settings);
// The first sample of the curve at or above `completion` percent, if any.
const sim::CurvePoint* firstReaching(const std::vector<sim::CurvePoint>& curve, double completion);
// results.json's "methods": per method its final policy, effort, curve and the effort at
// which the curve first reached 90 %.
// coach: the watching teacher's settings, recorded in coach's entry (`speed_wish`).
nlohmann::json methodsJson(const sim::ProtocolResult& r, const sim::EffortModel& m, const sim::CoachConfig& coach = {});
// The report's section: one row per method.
std::string methodsMarkdown(const sim::ProtocolResult& r, const sim::EffortModel& m);
// One row per curve sample of every method.
std::string methodsCurveCsv(const sim::ProtocolResult& r, const sim::EffortModel& m);

}  // namespace scaffold::app
