#include "core/study_summary.h"

#include <cstdio>
#include <sstream>

#include "core/csv.h"
#include "core/json_util.h"
#include "core/study_log.h"

namespace scaffold::core {

namespace {
// A log's lines are flat objects with short arrays (a suggestion list, points per dataset).
constexpr int kMaxLineDepth = 8;
// More 30 Hz steps than one run can have (a day of driving): a line claiming more is not counted.
constexpr long long kMaxSteps = 30LL * 86'400;

// Which event each column counts, and when only with a member's value.
struct Counted {
  const char* column;
  const char* event;
  const char* member = nullptr;  // with this boolean member true (or, with `is_false`, false)
  bool is_false = false;
};
const std::vector<Counted>& countedEvents() {
  static const std::vector<Counted> c = {
      {"openings", "log_opened"},
      {"demonstrations", "demonstration_started"},
      {"demonstrations_kept", "demonstration_kept", "take_over", true},
      {"demonstrations_discarded", "demonstration_discarded", "take_over", true},
      {"take_overs", "take_over_started"},
      {"take_overs_kept", "demonstration_kept", "take_over"},
      {"take_overs_discarded", "demonstration_discarded", "take_over"},
      {"keys", "key", "ignored", true},
      {"keys_ignored", "key", "ignored"},
      {"practice_runs", "practice_run"},
      {"live_practice_runs", "live_practice_started"},
      {"live_take_overs", "control_taken"},
      {"suggestions_asked", "suggestions_shown", "asked"},
      {"suggestions_chosen", "suggestion_chosen"},
      {"feedback_items", "feedback"},
      {"feedback_suggested", "feedback", "suggested"},
      {"feedback_taken_back", "feedback_taken_back"},
      {"steps_done", "step_done"},
      {"steps_cancelled", "step_cancelled"},
      {"undos", "undo"},
      {"redos", "redo"},
      {"evaluations", "evaluation_ended"},
      {"saves", "session_saved"},
  };
  return c;
}

// The events noted when a teaching step is asked for, before its policies are re-derived: a
// step then cancelled or failed left the session as it was, so they are not counted.
bool makesAStep(const std::string& event) {
  return event == "feedback" || event == "demonstration_kept" || event == "feedback_taken_back" ||
         event == "demonstration_deleted" || event == "live_practice_recorded" || event == "practice_run";
}

long long stepNo(const json& line) {
  const auto it = line.find("step_no");
  return it != line.end() && it->is_number_integer() ? it->get<long long>() : 0;
}

bool flag(const json& line, const char* member) {
  const auto it = line.find(member);
  return it != line.end() && it->is_boolean() && it->get<bool>();
}
}  // namespace

const std::vector<std::string>& studySummaryColumns() {
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c;
    for (const Counted& e : countedEvents()) c.push_back(e.column);
    c.push_back("demonstration_steps");
    c.push_back("unreadable_lines");
    return c;
  }();
  return cols;
}

StudySummary summarizeStudyLog(std::istream& in, const std::string& log) {
  StudySummary s;
  s.log = log;
  for (const Counted& e : countedEvents()) s.counts[e.column] = 0;
  s.counts["demonstration_steps"] = 0;
  double opening_t = 0, demo_start = -1;
  std::vector<std::string> step_columns;  // counted for the step asked for and not yet done
  // The columns each step of this opening counted, by step_no: an undo takes them back, a redo
  // counts them again, so the counts are of what the session holds.
  struct Step {
    std::vector<std::string> columns;
    bool applied = true;  // an undo takes back only a step that is applied, a redo only one undone
  };
  std::map<long long, Step> steps;
  std::string text;
  for (long long n = 1; std::getline(in, text); ++n) {
    json line;
    bool ok = false;
    try {
      line = parseJsonText(text, kMaxLineDepth);
      ok = line.is_object() && line.contains("event") && line["event"].is_string() && line.contains("at") &&
           line["at"].is_string() && line.contains("t") && line["t"].is_number();
    } catch (const LoadError&) {
    }
    const std::string event = ok ? line["event"].get<std::string>() : std::string();
    if (n == 1) {
      const bool ours = ok && event == "log_opened" && line.value("format", json()) == kStudyLogFormat;
      if (!ours) throw LoadError("", "line 1: not a Scaffold study log (its first line is not a log_opened line of one)");
      const json v = line.value("version", json());
      if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kStudyLogVersion)
        throw LoadError("", "line 1: a study log of version " + v.dump() + ", which this Scaffold does not read (it reads 1 to " +
                                std::to_string(kStudyLogVersion) + ")");
    }
    if (!ok) {
      ++s.unreadable_lines;
      continue;
    }
    const double t = line["t"].get<double>();
    const std::string at = line["at"].get<std::string>();
    if (s.first_at.empty()) s.first_at = at;
    s.last_at = at;
    if (event == "log_opened") {
      s.window_seconds += opening_t;
      opening_t = 0;
      demo_start = -1;  // a demonstration of the opening before ended with its window
    }
    opening_t = std::max(opening_t, t);
    if (event == "demonstration_started" || event == "take_over_started") demo_start = t;
    if (event == "demonstration_ended" && demo_start >= 0) {
      s.demonstration_seconds += t - demo_start;
      demo_start = -1;
    }
    for (const Counted& e : countedEvents())
      if (event == e.event && (!e.member || flag(line, e.member) != e.is_false)) {
        ++s.counts[e.column];
        if (makesAStep(event)) step_columns.push_back(e.column);
      }
    if (event == "step_cancelled" || event == "step_failed")
      for (const std::string& c : step_columns) --s.counts[c];
    if (event == "step_done" && stepNo(line) > 0) steps[stepNo(line)] = {step_columns, true};
    if (event == "undo" || event == "redo")
      if (const auto it = steps.find(stepNo(line)); it != steps.end() && it->second.applied == (event == "undo")) {
        it->second.applied = event == "redo";
        for (const std::string& c : it->second.columns) s.counts[c] += event == "undo" ? -1 : 1;
      }
    if (event == "demonstration_ended") {
      // A count of 30 Hz steps as the window writes it; anything else (a hand-edited line) adds none.
      const auto it = line.find("steps");
      if (it != line.end() && it->is_number_integer() && it->get<long long>() >= 0 && it->get<long long>() <= kMaxSteps)
        s.counts["demonstration_steps"] += it->get<long long>();
    }
    if (event == "log_opened") steps.clear();  // step numbers start again
    if (event == "step_done" || event == "step_cancelled" || event == "step_failed" || event == "log_opened")
      step_columns.clear();
  }
  s.window_seconds += opening_t;
  if (s.counts["openings"] == 0) throw LoadError("", "the file is empty: not a Scaffold study log");
  s.counts["unreadable_lines"] = s.unreadable_lines;
  return s;
}

std::string studySummaryCsv(const std::vector<StudySummary>& rows) {
  std::ostringstream o;
  o << "log,first_at,last_at,window_seconds,demonstration_seconds";
  for (const std::string& c : studySummaryColumns()) o << "," << c;
  o << "\n";
  for (const StudySummary& r : rows) {
    char secs[64];
    std::snprintf(secs, sizeof secs, "%.3f,%.3f", r.window_seconds, r.demonstration_seconds);
    o << csvField(r.log) << "," << csvField(r.first_at) << "," << csvField(r.last_at) << "," << secs;
    for (const std::string& c : studySummaryColumns()) o << "," << r.counts.at(c);
    o << "\n";
  }
  return o.str();
}

}  // namespace scaffold::core
