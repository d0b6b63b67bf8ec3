// Reading a sweep's seed folders for its summary: the "seed-<N>" folders of a folder and each
// one's results.json (as `scaffold reproduce` writes it), checked field by field, since they
// may come from other processes, machines or hands. A results.json is opened by
// core/input_file (regular files only, at most kMaxResultsBytes) and parsed by the loaders'
// own JSON reader (nesting, duplicate keys and element limits).
#pragma once
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace scaffold::app {

// A full-protocol results.json is tens of kilobytes (20 KB for --quick); 16 MiB leaves room
// for a thousand times that while a folder of seeds stays within memory.
constexpr std::size_t kMaxResultsBytes = std::size_t(16) << 20;
constexpr std::size_t kMaxResultsElements = 100'000;  // entries of one array or object
constexpr std::size_t kMaxResultsValues = 2'000'000;  // values in the whole file

// The parts of one results.json the summary reads (track, quick, policies, development,
// methods), each checked for type and range; throws core::LoadError ("/pointer: problem").
// Counts are integers with 0 <= complete <= runs; completions are percentages in [0, 100].
// `seed` is the seed of its folder: a "seed" field that differs is refused.
nlohmann::json checkSeedResults(const nlohmann::json& results, std::uint64_t seed);

// The seed folders "seed-<N>" of dir (N any seed `reproduce --seed` accepts, 0 to 2^64 - 1,
// leading zeros allowed) with their checked results.json, by ascending seed. Throws
// UsageError ("PATH: problem", JSON problems as "FILE: /pointer: problem") when there is none,
// when two folders name the same seed (seed-1 and seed-01), when a "seed-<digits>" entry is
// not a readable folder or names a seed beyond 2^64 - 1, when a results.json cannot be read,
// and when the seeds differ in track or in quick mode. With `only` (ascending), the folders of
// other seeds are not read; their names go to `left_out` (sorted) when given.
// Before a sweep writes the seed folders of `seeds` (ascending) into dir: refuses (UsageError)
// a folder that names one of them another way ("seed-03" for seed 3, written as "seed-3"), and
// a seed folder that is a symbolic link (its outputs would go, and replace, elsewhere).
void checkSeedFoldersToWrite(const std::string& dir, const std::vector<std::uint64_t>& seeds);

std::vector<std::pair<std::uint64_t, nlohmann::json>> readSeedResults(const std::string& dir,
                                                                      const std::vector<std::uint64_t>* only = nullptr,
                                                                      std::vector<std::string>* left_out = nullptr);

}  // namespace scaffold::app
