// libFuzzer target: the track loader. Only the loader's reported errors may escape.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/json_util.h"
#include "sim/track.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto j = scaffold::core::parseJsonText(text);
    const auto t = scaffold::sim::Track::fromJson(j, "fuzz.json");
    if (!(t.length() > 0)) __builtin_trap();
    (void)t.project(t.samples().front().p.x, t.samples().front().p.y);
    (void)t.poseAt(t.length() / 2);
  } catch (const scaffold::core::LoadError&) {
  } catch (const std::runtime_error& e) {
    // Track::fromJson reports "fuzz.json: /pointer: problem".
    if (std::string(e.what()).rfind("fuzz.json: ", 0) != 0) throw;
  }
  return 0;
}
