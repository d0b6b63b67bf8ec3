#include "core/trace.h"

namespace scaffold::core {

std::string outcomeName(Outcome o) {
  switch (o) {
    case Outcome::Success: return "success";
    case Outcome::OffTrack: return "off_track";
    case Outcome::Stopped: return "stopped";
    case Outcome::Timeout: return "timeout";
    case Outcome::Aborted: return "aborted";
  }
  return "aborted";
}

bool parseOutcome(const std::string& s, Outcome& o) {
  for (Outcome c : {Outcome::Success, Outcome::OffTrack, Outcome::Stopped, Outcome::Timeout, Outcome::Aborted})
    if (outcomeName(c) == s) return o = c, true;
  return false;
}

}  // namespace scaffold::core
