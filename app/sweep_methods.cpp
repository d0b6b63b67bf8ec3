#include "app/sweep_methods.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "app/figures.h"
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

const char* kCounts[] = {"key_presses",    "feedback_items",  "stretches",  "demonstrations",
                         "takeovers",      "labels",          "taken_back", "practice_runs",
                         "driven_seconds", "watched_seconds", "datapoints", "teacher_seconds"};

}  // namespace

// The learning curve over seeds: at every 10th full-track practice run r up to the longest
// seed's, the median over seeds of the completion and the teacher seconds of each seed's latest
// sample at or before r (a method that stopped keeps its final policy and effort).
static json medianCurve(const std::vector<const json*>& curves) {
  double last = 0;
  for (const json* c : curves)
    if (!c->empty()) last = std::max(last, numberAt(c->back(), "practice_runs"));
  json out = json::array();
  for (double r = 0;; r = std::min(r + 10, last)) {
    std::vector<double> comp, secs;
    for (const json* c : curves) {
      const json* at = nullptr;
      for (const auto& p : *c)
        if (numberAt(p, "practice_runs") <= r) at = &p;
      if (at) comp.push_back(numberAt(*at, "completion_mean")), secs.push_back(numberAt(*at, "teacher_seconds"));
    }
    if (!comp.empty())
      out.push_back({{"practice_runs", r}, {"completion_median", core::median(comp)}, {"teacher_seconds_median", core::median(secs)}});
    if (r >= last) break;
  }
  return out;
}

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
    std::vector<const json*> curves;
    int seeds_with = 0;
    for (const auto& [s, j] : seeds) {
      if (!j.contains("methods")) continue;
      for (const auto& m : j["methods"]) {
        if (m.value("method", "") != name) continue;
        ++seeds_with;
        final_policy = m.value("final_policy", "");
        if (m.contains("curve") && m["curve"].is_array()) curves.push_back(&m["curve"]);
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
                                {"teacher_seconds", spreadOf(seconds90)}}},
                  {"curve", medianCurve(curves)}};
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
  // Counts (runs, points): whole numbers as such, the median with its .5 when it has one.
  const auto count = [](const json& s) {
    char b[80];
    if (s.is_null()) return std::string("–");
    std::snprintf(b, sizeof b, "%s [%.0f, %.0f]", countText(s["median"].get<double>()).c_str(), s["min"].get<double>(),
                  s["max"].get<double>());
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
                                   ? "; " + count(f["practice_runs"]) + "; " + med(f["teacher_seconds"], 1.0 / 60)
                                   : std::string());
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", m["method"].get<std::string>().c_str(),
                  m["final_policy"].get<std::string>().c_str(), comp.c_str(), success.c_str(), wil.c_str(), speed.c_str(),
                  count(t["practice_runs"]).c_str(), count(t["datapoints"]).c_str(), med(t["teacher_seconds"], 1.0 / 60).c_str(),
                  first.c_str());
    o << buf;
  }
  if (figures::writer())
    o << "\nThe learning curves over seeds (the median over seeds of each seed's latest sample by every 10th "
         "full-track practice run; a method that stopped keeps its final policy and effort):\n\n"
         "![by practice runs](sweep_methods_by_runs.svg)\n![by teacher time](sweep_methods_by_effort.svg)\n";
  o << "\nTeacher effort per method, median over seeds (all phases):\n\n"
       "| method | keys | feedback items | stretches | demonstrations | take-overs | labels | answers taken back | driven s | "
       "watched s |\n"
       "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : sm["methods"]) {
    const json& t = m["teacher"];
    const auto md = [&](const char* k) { return t[k].is_null() ? 0.0 : t[k]["median"].get<double>(); };
    o << "| " << m["method"].get<std::string>();
    for (const char* k : {"key_presses", "feedback_items", "stretches", "demonstrations", "takeovers", "labels", "taken_back"})
      o << " | " << countText(md(k));
    std::snprintf(buf, sizeof buf, " | %.0f | %.0f |\n", md("driven_seconds"), md("watched_seconds"));  // seconds: whole
    o << buf;
  }
  o << "\n";
  return o.str();
}

void writeMethodsFigures(const json& sm, const std::string& dir) {
  figures::FigureWriter* w = figures::writer();
  if (!w || !sm.contains("methods") || sm["methods"].empty()) return;
  for (const bool effort : {false, true}) {
    figures::LineChart c;
    c.title = effort ? "Completion against teacher time, median over seeds"
                     : "Completion during full-track practice, median over seeds";
    c.x.title = effort ? "teacher minutes (median, from the first demonstration)" : "full-track practice runs";
    c.y.title = "completion (%, median)";
    c.y.percent = true;
    for (const auto& m : sm["methods"]) {
      figures::Series s{m["method"].get<std::string>() + " (" + m["final_policy"].get<std::string>() + ")", {}, {}, {}};
      for (const auto& p : m["curve"]) {
        s.x.push_back(effort ? p["teacher_seconds_median"].get<double>() / 60 : p["practice_runs"].get<double>());
        s.y.push_back(p["completion_median"].get<double>());
      }
      c.series.push_back(s);
    }
    w->line(c, (std::filesystem::path(dir) / (effort ? "sweep_methods_by_effort" : "sweep_methods_by_runs")).string(), {});
  }
}

std::string countText(double m) {
  char b[40];
  std::snprintf(b, sizeof b, m == std::floor(m) ? "%.0f" : "%.1f", m);
  return b;
}

}  // namespace scaffold::app
