#include "app/report_methods.h"

#include <cstdio>
#include <sstream>

namespace scaffold::app {

nlohmann::json effortJson(const sim::TeacherEffort& e, const sim::EffortModel& m) {
  return {{"key_presses", e.key_presses},
          {"feedback_items", e.feedback_items},
          {"stretches", e.stretches},
          {"demonstrations", e.demonstrations},
          {"takeovers", e.takeovers},
          {"labels", e.labels},
          {"taken_back", e.taken_back},
          {"practice_runs", e.practice_runs},
          {"driven_seconds", e.driven_seconds},
          {"watched_seconds", e.watched_seconds},
          {"datapoints", e.datapoints},
          {"teacher_seconds", e.seconds(m)}};
}

nlohmann::json teacherSettingsJson(const sim::TeacherConfig& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const sim::TeacherSetting& s : sim::teacherSettings(c)) {
    if (s.kind == sim::SettingKind::Flag) j[s.name] = s.value != 0;
    else if (s.kind == sim::SettingKind::Integer) j[s.name] = static_cast<int>(s.value);
    else j[s.name] = s.value;
  }
  return j;
}

std::string teacherChangesText(const nlohmann::json& settings) {
  const nlohmann::json defaults = teacherSettingsJson(sim::TeacherConfig{});
  std::string out;
  for (const auto& [name, value] : settings.items())
    if (!defaults.contains(name) || defaults[name] != value) out += (out.empty() ? "" : ", ") + name + " = " + value.dump();
  return out;
}

nlohmann::json effortModelJson(const sim::EffortModel& m) {
  return {{"teacher_seconds", "watched_seconds + driven_seconds + per_segment * (feedback_items + stretches) + "
                              "per_demonstration * demonstrations + per_takeover * takeovers + per_label * labels"},
          {"per_segment", m.per_segment},
          {"per_demonstration", m.per_demonstration},
          {"per_takeover", m.per_takeover},
          {"per_label", m.per_label}};
}

const sim::CurvePoint* firstReaching(const std::vector<sim::CurvePoint>& curve, double completion) {
  for (const auto& c : curve)
    if (c.summary.completion_mean >= completion) return &c;
  return nullptr;
}

nlohmann::json methodsJson(const sim::ProtocolResult& r, const sim::EffortModel& m, const sim::CoachConfig& coach) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& mr : r.methods) {
    nlohmann::json curve = nlohmann::json::array();
    for (const auto& c : mr.curve)
      curve.push_back({{"practice_runs", c.practice_runs}, {"completion_mean", c.summary.completion_mean},
                       {"completion_std", c.summary.completion_std}, {"speed_mean", c.summary.speed_mean},
                       {"teacher_seconds", c.effort.seconds(m)}, {"datapoints", c.effort.datapoints}});
    const sim::CurvePoint* f = firstReaching(mr.curve, 90.0);
    nlohmann::json first90 = nullptr;
    if (f) first90 = {{"practice_runs", f->practice_runs}, {"teacher_seconds", f->effort.seconds(m)}};
    out.push_back({{"method", sim::methodName(mr.method)}, {"final_policy", mr.final_policy},
                   {"teacher", effortJson(mr.effort, m)}, {"curve", curve}, {"first_90", first90}});
    if (mr.method == sim::Method::Coach) out.back()["speed_wish"] = coach.critic_speed ? "critic" : "cruise";
  }
  return out;
}

std::string methodsMarkdown(const sim::ProtocolResult& r, const sim::EffortModel& m) {
  std::ostringstream o;
  o << "## Teaching methods side by side\n\n"
       "Every method starts from the same 3 demonstrations per primitive and practises with the same teacher, "
       "budgets, stop rules and practice-run seeds (docs/methods.md). Effort counts everything from the first "
       "demonstration; teacher minutes is the estimate of docs/methods.md.\n\n"
       "| method | final policy | completion % | speed m/s | full-track runs | datapoints (all phases) | keys | feedback items | "
       "stretches | take-overs | labels | driven s | teacher min | first >= 90 % at (runs, teacher min) |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& mr : r.methods) {
    const auto* e = r.evaluation(mr.final_policy);
    const auto& dev = r.development.at(mr.final_policy);
    const sim::TeacherEffort& t = mr.effort;
    char buf[512];
    const sim::CurvePoint* f = firstReaching(mr.curve, 90.0);
    char first[64] = "not reached";
    if (f) std::snprintf(first, sizeof first, "%d, %.1f", f->practice_runs, f->effort.seconds(m) / 60.0);
    std::snprintf(buf, sizeof buf, "| %s | %s | %.1f ± %.1f | %.2f | %d | %zu | %d | %d | %d | %d | %d | %.0f | %.1f | %s |\n",
                  sim::methodName(mr.method).c_str(), mr.final_policy.c_str(), e ? e->summary.completion_mean : 0.0,
                  e ? e->summary.completion_std : 0.0, e ? e->summary.speed_mean : 0.0, dev.practice_runs, t.datapoints,
                  t.key_presses, t.feedback_items, t.stretches, t.takeovers, t.labels, t.driven_seconds,
                  t.seconds(m) / 60.0, first);
    o << buf;
  }
  o << "\n";
  return o.str();
}

std::string methodsCurveCsv(const sim::ProtocolResult& r, const sim::EffortModel& m) {
  std::ostringstream o;
  o.precision(10);
  o << "method,practice_runs,completion_mean,completion_std,speed_mean,teacher_seconds,datapoints\n";
  for (const auto& mr : r.methods)
    for (const auto& c : mr.curve)
      o << sim::methodName(mr.method) << "," << c.practice_runs << "," << c.summary.completion_mean << ","
        << c.summary.completion_std << "," << c.summary.speed_mean << "," << c.effort.seconds(m) << ","
        << c.effort.datapoints << "\n";
  return o.str();
}

}  // namespace scaffold::app
