// A sweep: the reproduction over many seeds, and its summary (sweep.json, sweep.md and a
// figure of the per-seed spread), built only from the seeds' results.json files so that a
// sweep run here and one collected from folders made elsewhere (GNU parallel, a Slurm array)
// give the same bytes.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/sweep_read.h"

namespace scaffold::app {

// "1-10", "1,3,5", "1-3,7": ascending. Throws UsageError naming --option, also for a seed
// given twice.
std::vector<std::uint64_t> parseSeeds(const std::string& spec, const std::string& option = "seeds");

// Per policy: per-seed completion and speed, their median/min/max/mean/sd, the success rate
// over every evaluation run with its Wilson 95 % interval; per development entry: practice runs
// and datapoints per seed with median/min/max.
nlohmann::json sweepSummary(const std::vector<std::pair<std::uint64_t, nlohmann::json>>& seeds);
std::string sweepMarkdown(const nlohmann::json& summary);

// Writes sweep.json, sweep.md and, when this build draws figures, sweep_spread.png and .svg
// (and the methods' figures) into dir, all or none: each is written into a staging folder in
// dir first, and only once every one is written are they renamed into place (sweep.json last).
// Throws core::WriteError; a failure while writing leaves the previous summary as it was.
// With `only`, the summary is of those seeds (ascending) alone: the seed folders of other seeds
// in dir (an earlier sweep's) are named in `left_out` and not read.
void writeSweepSummary(const std::string& dir, const std::vector<std::uint64_t>* only = nullptr,
                       std::vector<std::string>* left_out = nullptr);

}  // namespace scaffold::app
