// The method comparison over seeds: from each seed's results.json "methods", per method its
// final policy's completion, speed and success (with the Wilson interval), its practice,
// datapoints and teacher effort, and the effort at which its learning curve first reached 90 %.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace scaffold::app {

// `policies`: sweepSummary's per-policy summary (for completion, speed, success).
nlohmann::json methodsSummary(const std::vector<std::pair<std::uint64_t, nlohmann::json>>& seeds,
                              const nlohmann::json& policies);
// The sweep report's section; empty when no seed has methods.
std::string methodsSweepMarkdown(const nlohmann::json& summary);

}  // namespace scaffold::app
