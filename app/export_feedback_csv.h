// Every feedback item of a session as one CSV row (`scaffold export --format feedback`,
// docs/export.md): for studies of teaching, what was given on which run, where (steps and
// seconds), how many points it added, whether it was the scripted teacher's suggestion taken
// as suggested, and when (wall-clock UTC, where the window recorded it).
#pragma once
#include <string>
#include <vector>

#include "core/session.h"

namespace scaffold::app {

std::vector<std::string> feedbackCsvHeader();
// Runs in the order of the history, items in the order given; text fields quoted as RFC 4180
// says. The seconds need the run's trace (a run with feedback always has its steps).
std::string feedbackCsv(const core::Session& s);

}  // namespace scaffold::app
