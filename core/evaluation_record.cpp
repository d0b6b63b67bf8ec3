#include "core/evaluation_record.h"

namespace scaffold::core {

namespace {

json optional(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

// Null or a number in [0, 1e6] (s).
std::optional<double> readOptional(const Node& n, const std::string& key) {
  if (!n.has(key) || n.at(key).raw().is_null()) return std::nullopt;
  return n.at(key).number(0, 1e6);
}

}  // namespace

json evalSummaryJson(const EvalSummary& s) {
  return {{"runs", s.runs},
          {"complete", s.complete},
          {"completion_mean", s.completion_mean},
          {"completion_std", s.completion_std},
          {"speed_mean", s.speed_mean},
          {"speed_mean_std", s.speed_mean_std},
          {"speed_max", s.speed_max},
          {"speed_max_std", s.speed_max_std},
          {"rot_max", s.rot_max},
          {"rot_max_std", s.rot_max_std},
          {"efficiency_mean", optional(s.efficiency_mean)},
          {"efficiency_std", optional(s.efficiency_std)}};
}

json evaluationJson(const EvaluationRecord& e) {
  json j = evalSummaryJson(e.summary);
  j.update({{"label", e.label},
            {"policy", e.policy},
            {"region", e.region},
            {"track_file", e.track_file},
            {"after_run", e.after_run},
            {"seed", e.seed},
            {"steps", e.summary.steps},
            {"sim_seconds", e.summary.sim_seconds}});
  return j;
}

EvaluationRecord readEvaluation(const Node& n) {
  n.requireObject();
  EvaluationRecord e;
  const auto text = [&](const char* key, bool required) {
    if (!required && !n.has(key)) return std::string();
    const Node v = n.at(key);
    std::string s = v.string();
    if (s.size() > kMaxEvaluationText) v.fail("is longer than " + std::to_string(kMaxEvaluationText) + " bytes");
    // The label is printed on a line of its own (inspect, the Evaluate table). The other texts
    // are names and a path as the session holds them elsewhere (a primitive's name is checked
    // where the primitives are read), so a session that opened saves again with its rows.
    if (std::string(key) == "label")
      for (const unsigned char c : s)
        if (c < 0x20 || c == 0x7f) v.fail("holds a control character");
    return s;
  };
  e.label = text("label", true);
  e.policy = text("policy", true);
  if (e.policy.empty()) n.at("policy").fail("names no policy");
  e.region = text("region", false);
  if (e.region == "full") n.at("region").fail("\"full\" names the whole track: leave it empty");
  e.track_file = text("track_file", false);
  e.after_run = static_cast<int>(n.integerOr("after_run", 0, 0, 1'000'000'000));
  e.seed = n.at("seed").unsignedInteger();
  EvalSummary& s = e.summary;
  s.runs = static_cast<int>(n.at("runs").integer(1, 1'000'000));
  s.complete = static_cast<int>(n.at("complete").integer(0, s.runs));
  s.completion_mean = n.at("completion_mean").number(0, 100);
  s.completion_std = n.at("completion_std").number(0, 100);
  // Speeds are measured (noisy about 0 at rest): any finite value a robot could reach.
  s.speed_mean = n.at("speed_mean").number(-1e6, 1e6);
  s.speed_mean_std = n.at("speed_mean_std").number(0, 1e6);
  s.speed_max = n.at("speed_max").number(-1e6, 1e6);
  s.speed_max_std = n.at("speed_max_std").number(0, 1e6);
  s.rot_max = n.at("rot_max").number(0, 1e6);
  s.rot_max_std = n.at("rot_max_std").number(0, 1e6);
  s.efficiency_mean = readOptional(n, "efficiency_mean");
  s.efficiency_std = readOptional(n, "efficiency_std");
  if (s.efficiency_mean.has_value() != (s.complete > 0))
    n.at(n.has("efficiency_mean") ? "efficiency_mean" : "complete")
        .fail(s.complete > 0 ? "a time of the complete runs is needed when some completed"
                             : "no run completed, so there is no time of complete runs");
  if (s.efficiency_std && s.complete < 2)
    n.at("efficiency_std").fail("a spread of the complete runs' time needs two of them (null otherwise)");
  s.steps = n.integerOr("steps", 0, 0, 1'000'000'000'000LL);
  s.sim_seconds = n.numberOr("sim_seconds", 0, 0, 1e12);
  return e;
}

}  // namespace scaffold::core
