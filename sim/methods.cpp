#include "sim/methods.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace scaffold::sim {

namespace {
constexpr Method kAll[] = {Method::Fps, Method::Demo, Method::Dagger, Method::HgDagger, Method::Coach};
}

std::string methodName(Method m) {
  switch (m) {
    case Method::Fps: return "fps";
    case Method::Demo: return "demo";
    case Method::Dagger: return "dagger";
    case Method::HgDagger: return "hgdagger";
    case Method::Coach: return "coach";
  }
  return "?";
}

bool parseMethod(const std::string& s, Method& m) {
  for (Method k : kAll)
    if (methodName(k) == s) return m = k, true;
  return false;
}

std::vector<Method> parseMethods(const std::string& list) {
  std::vector<Method> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    Method m;
    if (!parseMethod(item, m))
      throw std::invalid_argument("unknown method \"" + item + "\" (expected fps, demo, dagger, hgdagger or coach)");
    if (std::find(out.begin(), out.end(), m) != out.end())
      throw std::invalid_argument("method \"" + item + "\" is listed twice");
    out.push_back(m);
  }
  if (out.empty()) throw std::invalid_argument("no method given (expected e.g. fps,demo,dagger,hgdagger,coach)");
  if (!list.empty() && list.back() == ',') throw std::invalid_argument("a method list ends with a comma");
  std::stable_sort(out.begin(), out.end(), [](Method a, Method b) { return static_cast<int>(a) < static_cast<int>(b); });
  return out;
}

char methodLetter(Method m) {
  switch (m) {
    case Method::Fps: return 'F';
    case Method::Demo: return 'D';
    case Method::Dagger: return 'A';
    case Method::HgDagger: return 'H';
    case Method::Coach: return 'C';
  }
  return '?';
}

TeacherEffort& TeacherEffort::operator+=(const TeacherEffort& o) {
  key_presses += o.key_presses, feedback_items += o.feedback_items, stretches += o.stretches;
  demonstrations += o.demonstrations, takeovers += o.takeovers, labels += o.labels, taken_back += o.taken_back;
  practice_runs += o.practice_runs, driven_seconds += o.driven_seconds, watched_seconds += o.watched_seconds;
  datapoints += o.datapoints;
  return *this;
}

double TeacherEffort::seconds(const EffortModel& m) const {
  return watched_seconds + driven_seconds + m.per_segment * (feedback_items + stretches) +
         m.per_demonstration * demonstrations + m.per_takeover * takeovers + m.per_label * labels;
}

}  // namespace scaffold::sim
