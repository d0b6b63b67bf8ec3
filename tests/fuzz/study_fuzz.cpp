// libFuzzer target: the study log's reader (scaffold study-summary).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/json_util.h"
#include "core/study_summary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const scaffold::core::StudySummary s = scaffold::core::summarizeStudyLog(in, "fuzz.jsonl");
    // Every counted line is a line of the input: no count beyond the number of lines (but the
    // steps driven, a sum of the lines' own counts).
    const long long lines = 1 + static_cast<long long>(std::count(data, data + size, '\n'));
    for (const auto& [name, n] : s.counts)
      if (n < 0 || (n > lines && name != "demonstration_steps")) __builtin_trap();
    (void)scaffold::core::studySummaryCsv({s});
  } catch (const scaffold::core::LoadError&) {
  }
  return 0;
}
