// The file image of a teaching session: the track, the learner's settings, all 2N datasets
// with their tuned bandwidths, and the history of demonstrations and practice runs with their
// feedback. Stored as versioned JSON (docs/session-format.md); saved atomically. The image is
// made from a learner and its history when saving, and read back into them when loading:
// nothing is kept in step with a live learner.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/evaluation_record.h"
#include "core/history.h"
#include "core/json_util.h"
#include "core/learner.h"

namespace scaffold::core {

// 2: each trace step records who drove it ("mode"); version 1 files, which lack it, are read
// with the mode their run's kind implies.
constexpr int kSessionVersion = 2;

// What a session file may hold. Chosen so that opening any accepted session takes seconds on
// a 2-core machine (docs/reliability.md gives the measured worst cases): the support model's
// exact 1-NN search costs ~20 us of CPU per point of 6-D random data, parsing ~10 ns per byte
// and ~100 ns per value. Checked while the file streams in.
struct SessionLimits {
  std::size_t max_points = 200'000;          // in all datasets together
  std::size_t max_steps = 1'000'000;         // per trace
  std::size_t max_total_steps = 2'000'000;   // in all traces together
  std::size_t max_runs = 100'000;
  std::size_t max_feedback = 100'000;        // feedback items per run
  std::size_t max_primitives = 16;
  std::size_t max_bytes = std::size_t(256) << 20;  // file size
  std::size_t max_values = 24'000'000;       // JSON values in the whole file, members not read included
};

struct Session {
  nlohmann::json track;        // the track's JSON, embedded so the session is self-contained
  std::string track_file;      // where it was loaded from (informational)
  LearnerConfig config;
  int keep_full_traces = 5;    // runs whose full trace (z, a) is kept; older keep the path
  std::vector<std::string> primitives = {"left", "straight", "right"};
  std::vector<Dataset> datasets;           // 2N
  std::vector<BandwidthState> bandwidths;  // 2N
  BandwidthState selection;
  std::vector<RunRecord> history;
  int phase = 1;
  int next_id = 1;
  std::vector<EvaluationRecord> evaluations;  // the Evaluate table's rows, in order
  bool operator==(const Session& o) const;
};

// The image of a learner (its primitives, settings, datasets and bandwidths) and its history.
Session sessionImage(const Learner& l, const History& h, const nlohmann::json& track, const std::string& track_file);
// A learner holding the image's datasets and bandwidths. Its policies are stale: update() it
// (which re-tunes only bandwidths that are not tuned yet) before predicting.
Learner learnerOf(const Session& s);
History historyOf(const Session& s);

json sessionToJson(const Session& s);
// The "settings" member of a session file: the learner's settings and keep_full_traces.
json settingsJson(const LearnerConfig& c, int keep_full_traces);
std::string sessionToText(const Session& s);

// Reading (core/session_read.cpp) streams the text once, in linear time and memory bounded
// by the file's size; every problem is a LoadError "/pointer: problem".
Session sessionFromText(std::string_view text, const SessionLimits& lim = {});
Session sessionFromJson(const json& j, const SessionLimits& lim = {});  // the same, via j.dump()
// Also refuses what is not a regular file (core/input_file.h). Throws std::runtime_error
// "FILE: /pointer: problem" (InputError for the file itself).
Session loadSession(const std::string& path, const SessionLimits& lim = {});
// A file whose JSON this version cannot read, ending with a top-level "version" newer than
// kSessionVersion (`tail`: its last bytes), is a newer Scaffold's: the message to give
// instead of the syntax error alone; "" otherwise.
std::string newerVersionNote(std::string_view tail);
// Atomic; the text is read back first, and a session that would not open again is refused
// (WriteError naming the problem) with nothing replaced.
void saveSession(const std::string& path, const Session& s);

}  // namespace scaffold::core
