// What a study log (core/study_log.h) says about its participant, in counts and seconds: one
// row per log for a table across participants (`scaffold study-summary`). The log is read as
// written: lines that do not parse (one a power cut left unfinished) are counted, not fatal;
// a file whose first line is not a study log's log_opened is refused.
#pragma once
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace scaffold::core {

struct StudySummary {
  std::string log;  // as named on the command line
  std::string first_at, last_at;  // UTC wall time of the first and last line
  double window_seconds = 0;         // summed over openings: each opening's last t
  double demonstration_seconds = 0;  // wall time from each start (demonstration or take-over) to its end
  long long unreadable_lines = 0;    // lines that are not one JSON object with event, at and t
  // Counts by the column names of studySummaryColumns() (openings, demonstrations, ...).
  std::map<std::string, long long> counts;
};

// The CSV's columns after log, first_at, last_at, window_seconds and demonstration_seconds,
// in order; each is a count (docs/workstation.md, "Study logs", says what each counts).
const std::vector<std::string>& studySummaryColumns();

// Reads one log. Throws LoadError "line 1: ..." when the first line is not a study log's
// log_opened of a version this reads (the command line adds the file's name).
StudySummary summarizeStudyLog(std::istream& in, const std::string& log);

// The rows as CSV: a header line, then one line per log (fields quoted where needed).
std::string studySummaryCsv(const std::vector<StudySummary>& rows);

}  // namespace scaffold::core
