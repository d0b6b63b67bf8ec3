#include "core/history.h"

#include <stdexcept>
#include <string>

namespace scaffold::core {

std::string runKindName(RunKind k) { return k == RunKind::Demo ? "demo" : "practice"; }

bool parseRunKind(const std::string& s, RunKind& k) {
  if (s == "practice") return k = RunKind::Practice, true;
  if (s == "demo") return k = RunKind::Demo, true;
  return false;
}

CourseId CourseId::region(std::string name) {
  if (name.empty() || name == "full") throw std::invalid_argument("\"" + name + "\" names the full track, not a region");
  CourseId c;
  c.region_ = std::move(name);
  return c;
}

CourseId CourseId::parse(const std::string& s) { return s.empty() || s == "full" ? full() : region(s); }

std::string utcTimeProblem(const std::string& t) {
  // Digits where the pattern has 9, the rest as written; then an optional fraction and Z.
  static const std::string pattern = "9999-99-99T99:99:99";
  bool ok = t.size() > pattern.size() && t.size() <= pattern.size() + 11 && t.back() == 'Z';
  for (std::size_t i = 0; ok && i < pattern.size(); ++i)
    ok = pattern[i] == '9' ? (t[i] >= '0' && t[i] <= '9') : t[i] == pattern[i];
  if (ok && t.size() > pattern.size() + 1) {
    ok = t[pattern.size()] == '.' && t.size() > pattern.size() + 2;
    for (std::size_t i = pattern.size() + 1; ok && i + 1 < t.size(); ++i) ok = t[i] >= '0' && t[i] <= '9';
  }
  if (!ok) return "is not a UTC time such as \"2026-12-24T16:40:05.123Z\"";
  const int month = std::stoi(t.substr(5, 2)), day = std::stoi(t.substr(8, 2)), hour = std::stoi(t.substr(11, 2)),
            minute = std::stoi(t.substr(14, 2)), second = std::stoi(t.substr(17, 2));
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 60)
    return "is not a valid date and time";
  return "";
}

bool RunRecord::operator==(const RunRecord& o) const {
  if (!(id == o.id && kind == o.kind && phase == o.phase && policy == o.policy && course == o.course &&
        seed == o.seed && outcome == o.outcome && completion == o.completion && duration == o.duration &&
        speed_mean == o.speed_mean && feedback == o.feedback && full_trace == o.full_trace &&
        stretch_run == o.stretch_run && stretch_step == o.stretch_step && recorded_at == o.recorded_at &&
        trace.size() == o.trace.size()))
    return false;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const auto &a = trace[i], &b = o.trace[i];
    if (a.x != b.x || a.y != b.y || a.theta != b.theta || a.t != b.t || a.selected != b.selected ||
        a.nn_distance != b.nn_distance || a.strong != b.strong || a.support_level != b.support_level ||
        a.progress != b.progress)
      return false;
    if (full_trace && (a.z != b.z || a.a != b.a)) return false;
  }
  return true;
}

void keepFullTraces(std::vector<RunRecord>& runs, int keep) {
  int kept = 0;
  for (auto it = runs.rbegin(); it != runs.rend(); ++it) {
    if (!it->full_trace) continue;
    if (++kept <= keep) continue;
    it->full_trace = false;
    for (auto& st : it->trace) st.z.setZero(), st.a.setZero();
  }
}

RunRecord& History::add(RunRecord r) {
  runs.push_back(std::move(r));
  keepFullTraces(runs, keep_full_traces);
  return runs.back();
}

RunRecord* History::find(int id) {
  for (auto& r : runs)
    if (r.id == id) return &r;
  return nullptr;
}

const RunRecord* History::find(int id) const { return const_cast<History*>(this)->find(id); }

RunRecord* History::latestPractice() {
  for (auto it = runs.rbegin(); it != runs.rend(); ++it)
    if (it->kind == RunKind::Practice && it->full_trace) return &*it;
  return nullptr;
}

const RunRecord* History::latestPractice() const { return const_cast<History*>(this)->latestPractice(); }

bool History::remove(int id) { return std::erase_if(runs, [id](const RunRecord& r) { return r.id == id; }) > 0; }

}  // namespace scaffold::core
