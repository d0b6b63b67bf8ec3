// Every step of every run whose full trace the session holds, as one long CSV for
// spreadsheets (docs/export.md): one header line, then one row per step, runs in the order of
// the history. Runs that keep only their path are left out, as in the robomimic export.
#pragma once
#include <string>
#include <vector>

#include "core/session.h"

namespace scaffold::app {

std::vector<std::string> csvRunsHeader();
// Numbers with round-trip precision; a text field (kind, course, policy) with a comma, quote
// or line break is quoted as RFC 4180 says. Throws std::invalid_argument for a feedback item
// outside its trace.
std::string csvRuns(const core::Session& s);

}  // namespace scaffold::app
