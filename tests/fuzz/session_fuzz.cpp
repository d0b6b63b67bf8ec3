// libFuzzer target: the session loader. Only LoadError (a reported bad file) may escape;
// anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/session.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  scaffold::core::SessionLimits lim;
  lim.max_points = 20000;
  lim.max_steps = 20000;
  lim.max_runs = 1000;
  try {
    const auto s = scaffold::core::sessionFromText(text, lim);
    // A session that loads must save and load again to the same thing.
    const auto back = scaffold::core::sessionFromText(scaffold::core::sessionToText(s), lim);
    if (!(back == s)) __builtin_trap();
  } catch (const scaffold::core::LoadError&) {
  }
  return 0;
}
