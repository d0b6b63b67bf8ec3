// libFuzzer target: the CSV reader (datasets and predict queries).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto d = scaffold::core::readDatasetCsv(in, "fuzz.csv", "left", 0);
    for (const auto& p : d.points)
      for (int k = 0; k < scaffold::core::kObsDim; ++k)
        if (!std::isfinite(p.z[k])) __builtin_trap();
  } catch (const scaffold::core::CsvError&) {
  }
  return 0;
}
