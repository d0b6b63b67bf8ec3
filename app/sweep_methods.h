// The method comparison over seeds: from each seed's results.json "methods", per method its
// final policy's completion, speed and success (with the Wilson interval), its practice,
// datapoints and teacher effort, and the effort at which its learning curve first reached 90 %.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace scaffold::app {

// `policies`: sweepSummary's per-policy summary (for completion, speed, success). Each method
// also gets "curve": at every 10th full-track practice run, the medians over seeds of the
// completion and teacher seconds of each seed's latest learning-curve sample by then.
nlohmann::json methodsSummary(const std::vector<std::pair<std::uint64_t, nlohmann::json>>& seeds,
                              const nlohmann::json& policies);
// The sweep report's section; empty when no seed has methods.
std::string methodsSweepMarkdown(const nlohmann::json& summary);

// A median of counts (runs, points, keys) as the sweep's tables print it: whole ("66"), or
// with its .5 when it has one ("61.5"); printf's "%.0f" would round 61.5 to "62", 64.5 to "64".
std::string countText(double median);
// sweep_methods_by_runs and sweep_methods_by_effort (.png, .svg) into dir, from the summary's
// median curves, when this build draws figures and the sweep has methods.
void writeMethodsFigures(const nlohmann::json& summary, const std::string& dir);

}  // namespace scaffold::app
