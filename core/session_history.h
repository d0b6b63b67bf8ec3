// Streaming the "history" of a session file (core/session_read.cpp): each run's scalars are
// kept as a small DOM and checked with Node when the run ends; its feedback items and trace
// columns are checked and stored as they arrive. The first trace column to arrive is kept in
// a flat buffer whose length fixes the number of steps; later columns go straight into the
// steps, so a trace costs its final size plus one column.
#pragma once
#include <memory>
#include <vector>

#include "core/json_stream.h"
#include "core/session.h"

namespace scaffold::core {

// What has been read so far against the session's totals. Memory: the decoded session may
// take 2 x the file size + 48 MiB; a growing array may hold twice its size for a moment, so
// the process stays within 4 x the file size + ~100 MiB. Files Scaffold writes need well under
// 1 x their size; only hand-made files with unusually short numbers (e.g. long runs of "0,")
// come near the budget. Points and steps: the totals SessionLimits allows.
struct LoadTally {
  std::size_t memory_limit = 0, memory = 0, points = 0, steps = 0;
  void take(JsonReader& r, std::size_t bytes) {
    memory += bytes;
    if (memory > memory_limit)
      r.fail("holding this session would take more than " + std::to_string(memory_limit >> 20) +
             " MiB of memory (twice the file's size plus 48 MiB): the file has unusually many values for its size");
  }
};

// What the session's final checks need from each run.
struct RunFacts {
  int max_selected = -1, max_level = 0;  // largest dataset index and support level in the trace
  std::size_t max_added = 0;             // longest "added" of its feedback
};

constexpr std::size_t kMaxSessionDatasets = 32;  // twice the primitive limit; exactly 2N is checked at the end
// Limits of the small members kept as DOMs (a track fits): entries per container, values.
constexpr std::size_t kSmallElements = 10'000, kSmallValues = 200'000;

class HistoryReader final : public JsonHandler {
 public:
  HistoryReader(std::vector<RunRecord>& runs, std::vector<RunFacts>& facts, const SessionLimits& lim, LoadTally& b);
  ~HistoryReader() override;
  const char* expects() const override { return "an array"; }
  void beginArray(JsonReader&) override {}
  JsonHandler& element(JsonReader& r, std::size_t i) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scaffold::core
