#include "app/sweep_methods.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/stats.h"

namespace scaffold::app {

using nlohmann::json;

namespace {

json spreadOf(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  return {{"median", core::median(v)}, {"min", *std::min_element(v.begin(), v.end())},
          {"max", *std::max_element(v.begin(), v.end())}};
}

double numberAt(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

const char* kCounts[] = {"key_presses", "feedback_items", "stretches", "demonstrations", "takeovers",
                         "labels",      "practice_runs",  "driven_seconds", "watched_seconds", "datapoints",
                         "teacher_seconds"};

}  // namespace

json methodsSummary(const std::vector<std::pair<std::uint64_t, json>>& seeds, const json& policies) {
  std::vector<std::string> order;
  for (const auto& [s, j] : seeds)
    if (j.contains("methods") && j["methods"].is_array())
      for (const auto& m : j["methods"])
        if (std::find(order.begin(), order.end(), m.value("method", "")) == order.end()) order.push_back(m.value("method", ""));
  json out = json::array();
  for (const auto& name : order) {
    std::string final_policy;
    std::map<std::string, std::vector<double>> counts;
    std::vector<double> runs90, seconds90;
    int seeds_with = 0;
    for (const auto& [s, j] : seeds) {
      if (!j.contains("methods")) continue;
      for (const auto& m : j["methods"]) {
        if (m.value("method", "") != name) continue;
        ++seeds_with;
        final_policy = m.value("final_policy", "");
        for (const char* k : kCounts) counts[k].push_back(numberAt(m["teacher"], k));
        if (m.contains("first_90") && m["first_90"].is_object()) {
          runs90.push_back(numberAt(m["first_90"], "practice_runs"));
          seconds90.push_back(numberAt(m["first_90"], "teacher_seconds"));
        }
      }
    }
    json teacher = json::object();
    for (const char* k : kCounts) teacher[k] = spreadOf(counts[k]);
    json entry = {{"method", name}, {"final_policy", final_policy}, {"seeds", seeds_with}, {"teacher", teacher},
                  {"first_90", {{"seeds_reached", runs90.size()}, {"practice_runs", spreadOf(runs90)},
                                {"teacher_seconds", spreadOf(seconds90)}}}};
    if (policies.contains(final_policy)) {
      const json& p = policies[final_policy];
      entry["completion"] = p["completion"], entry["speed"] = p["speed"], entry["success"] = p["success"];
    }
    out.push_back(std::move(entry));
  }
  return out;
}

std::string methodsSweepMarkdown(const json& sm) {
  if (!sm.contains("methods") || sm["methods"].empty()) return "";
  std::ostringstream o;
  o << "## Teaching methods side by side\n\n"
       "Median [min, max] over seeds; success: complete evaluation runs of the final policy over all seeds, with the "
       "Wilson 95 % interval. Teacher minutes: the estimate of docs/methods.md, from the first demonstration on. "
       "First >= 90 %: the learning-curve sample (every 10 full-track practice runs) at which the final-policy "
       "completion first reached 90 %, over the seeds that reached it.\n\n"
       "| method | policy | completion % | success | Wilson 95 % | speed m/s | practice runs (all phases) | datapoints (all) | "
       "teacher min | first >= 90 %: seeds, runs, teacher min |\n|---|---|---|---|---|---|---|---|---|---|\n";
  char buf[640];
  const auto med = [](const json& s, double scale = 1.0) {
    char b[80];
    if (s.is_null()) return std::string("–");
    std::snprintf(b, sizeof b, "%.1f [%.1f, %.1f]", s["median"].get<double>() * scale, s["min"].get<double>() * scale,
                  s["max"].get<double>() * scale);
    return std::string(b);
  };
  for (const auto& m : sm["methods"]) {
    const json& t = m["teacher"];
    const json& f = m["first_90"];
    std::string comp = "–", success = "–", wil = "–", speed = "–";
    if (m.contains("completion")) {
      comp = med(m["completion"]);
      const json& s = m["success"];
      success = std::to_string(s["complete"].get<long>()) + "/" + std::to_string(s["runs"].get<long>());
      std::snprintf(buf, sizeof buf, "%.1f–%.1f %%", 100 * s["wilson95"][0].get<double>(), 100 * s["wilson95"][1].get<double>());
      wil = buf;
      std::snprintf(buf, sizeof buf, "%.2f [%.2f, %.2f]", m["speed"]["median"].get<double>(), m["speed"]["min"].get<double>(),
                    m["speed"]["max"].get<double>());
      speed = buf;
    }
    const std::string first = std::to_string(f["seeds_reached"].get<long>()) + " of " + std::to_string(m["seeds"].get<long>()) +
                              (f["seeds_reached"].get<long>() > 0
                                   ? "; " + med(f["practice_runs"]) + "; " + med(f["teacher_seconds"], 1.0 / 60)
                                   : std::string());
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", m["method"].get<std::string>().c_str(),
                  m["final_policy"].get<std::string>().c_str(), comp.c_str(), success.c_str(), wil.c_str(), speed.c_str(),
                  med(t["practice_runs"]).c_str(), med(t["datapoints"]).c_str(), med(t["teacher_seconds"], 1.0 / 60).c_str(),
                  first.c_str());
    o << buf;
  }
  o << "\nTeacher effort per method, median over seeds (all phases):\n\n"
       "| method | keys | feedback items | stretches | demonstrations | take-overs | labels | driven s | watched s |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : sm["methods"]) {
    const json& t = m["teacher"];
    const auto md = [&](const char* k) { return t[k].is_null() ? 0.0 : t[k]["median"].get<double>(); };
    std::snprintf(buf, sizeof buf, "| %s | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f |\n",
                  m["method"].get<std::string>().c_str(), md("key_presses"), md("feedback_items"), md("stretches"),
                  md("demonstrations"), md("takeovers"), md("labels"), md("driven_seconds"), md("watched_seconds"));
    o << buf;
  }
  o << "\n";
  return o.str();
}

}  // namespace scaffold::app
