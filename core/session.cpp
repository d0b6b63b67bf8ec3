#include "core/session.h"

#include <functional>
#include <utility>
#include <vector>

#include "core/atomic_file.h"

namespace scaffold::core {

bool Session::operator==(const Session& o) const {
  return track == o.track && track_file == o.track_file && config == o.config &&
         keep_full_traces == o.keep_full_traces && primitives == o.primitives && datasets == o.datasets &&
         bandwidths == o.bandwidths && selection == o.selection && history == o.history && phase == o.phase &&
         next_id == o.next_id && evaluations == o.evaluations;
}

Session sessionImage(const Learner& l, const History& h, const nlohmann::json& track, const std::string& track_file) {
  Session s;
  s.track = track;
  s.track_file = track_file;
  s.config = l.config();
  s.keep_full_traces = h.keep_full_traces;
  s.primitives = l.primitives();
  for (int j = 0; j < l.datasetCount(); ++j) {
    s.datasets.push_back(l.dataset(j));
    s.bandwidths.push_back(l.bandwidth(j));
  }
  s.selection = l.selectionBandwidth();
  s.history = h.runs;
  s.phase = h.phase;
  s.next_id = h.next_id;
  return s;
}

Learner learnerOf(const Session& s) {
  Learner l(s.primitives, s.config);
  for (int j = 0; j < l.datasetCount(); ++j) {
    if (static_cast<std::size_t>(j) < s.datasets.size()) l.setDataset(j, s.datasets[static_cast<std::size_t>(j)]);
    if (static_cast<std::size_t>(j) < s.bandwidths.size()) l.setBandwidth(j, s.bandwidths[static_cast<std::size_t>(j)]);
  }
  l.setSelectionBandwidth(s.selection);
  return l;
}

History historyOf(const Session& s) {
  History h;
  h.runs = s.history;
  h.next_id = s.next_id;
  h.phase = s.phase;
  h.keep_full_traces = s.keep_full_traces;
  return h;
}

// ---- writing --------------------------------------------------------------------------

namespace {

json vec(const Eigen::Ref<const Eigen::VectorXd>& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json bandwidthJson(const BandwidthState& b) {
  return {{"inv_bandwidth", vec(b.s)}, {"tuned_at", b.tuned_at}, {"fixed", b.fixed}};
}

json configJson(const LearnerConfig& c, int keep_full) {
  return {{"kappas", c.support.kappas},
          {"strong_kappa", c.support.strong_kappa},
          {"support_bins", c.support.bins},
          {"k_select", c.k_select},
          {"cv_folds", c.tuning.folds},
          {"tune_max_points", c.tuning.max_points},
          {"tune_global_grid", c.tuning.global_grid},
          {"tune_dim_factors", c.tuning.dim_factors},
          {"tune_sweeps", c.tuning.sweeps},
          {"tune_max_train_points", c.tuning.max_train_points},
          {"tune_min_factor", c.tuning.min_factor},
          {"tune_max_factor", c.tuning.max_factor},
          {"retune_growth", c.retune_growth},
          {"keep_full_traces", keep_full},
          {"limits",
           {{"v_min", c.limits.v_min}, {"v_max", c.limits.v_max}, {"omega_min", c.limits.omega_min},
            {"omega_max", c.limits.omega_max}}},
          {"operators",
           {{"static_rot", c.operators.static_rot}, {"static_tr", c.operators.static_tr},
            {"fraction", c.operators.fraction}, {"ramp_fraction", c.operators.ramp_fraction}}}};
}

json traceJson(const RunRecord& r) {
  json x = json::array(), y = json::array(), th = json::array(), t = json::array(), sel = json::array(),
       lvl = json::array(), strong = json::array(), nn = json::array(), prog = json::array(), z = json::array(),
       a = json::array(), mode = json::array();
  for (const auto& s : r.trace) {
    x.push_back(s.x), y.push_back(s.y), th.push_back(s.theta), t.push_back(s.t), sel.push_back(s.selected);
    lvl.push_back(s.support_level), strong.push_back(s.strong ? 1 : 0), nn.push_back(s.nn_distance);
    prog.push_back(s.progress), mode.push_back(static_cast<int>(s.mode));
    if (r.full_trace) z.push_back(vec(s.z)), a.push_back(vec(s.a));
  }
  json j = {{"x", x}, {"y", y}, {"theta", th}, {"t", t}, {"selected", sel}, {"support_level", lvl},
            {"strong", strong}, {"nn_distance", nn}, {"progress", prog}, {"mode", mode}};
  if (r.full_trace) j["z"] = z, j["a"] = a;
  return j;
}

}  // namespace

namespace {
// Marks where sessionToText writes a bulk part; U+0001 makes it unlike any name a person
// types, and sessionToText checks that it occurs nowhere else.
const std::string& bulkToken() {
  static const std::string t = "\x01scaffold-bulk-";
  return t;
}

// The DOM of a session; with `bulk` false each dataset's points and each run's trace is a
// placeholder string (bulkToken() + "P<dataset>" or "T<run>") that sessionToText fills in.
json sessionJson(const Session& s, bool bulk) {
  json ds = json::array();
  for (std::size_t j = 0; j < s.datasets.size(); ++j) {
    const Dataset& d = s.datasets[j];
    json pts = json::array();
    for (const auto& p : d.points) {
      if (!bulk) break;
      json row = json::array();
      for (int k = 0; k < kObsDim; ++k) row.push_back(p.z[k]);
      row.push_back(p.a[0]), row.push_back(p.a[1]);
      row.push_back(static_cast<int>(p.origin.kind)), row.push_back(p.origin.op), row.push_back(p.origin.param);
      row.push_back(p.origin.run);
      pts.push_back(std::move(row));
    }
    json dj = {{"name", d.name}, {"points", bulk ? std::move(pts) : json(bulkToken() + "P" + std::to_string(j))}};
    if (j < s.bandwidths.size()) dj["bandwidth"] = bandwidthJson(s.bandwidths[j]);
    ds.push_back(std::move(dj));
  }
  json hist = json::array();
  for (std::size_t i = 0; i < s.history.size(); ++i) {
    const RunRecord& r = s.history[i];
    json fb = json::array();
    for (const auto& f : r.feedback) {
      fb.push_back({{"first", f.item.first}, {"last", f.item.last}, {"credit", f.item.credit}, {"op", f.item.op},
                    {"param", f.item.param}, {"added", f.added}});
      // Written only when recorded: a session made without them keeps its bytes.
      if (f.suggested) fb.back()["suggested"] = true;
      if (!f.given_at.empty()) fb.back()["given_at"] = f.given_at;
    }
    hist.push_back({{"id", r.id}, {"kind", runKindName(r.kind)}, {"phase", r.phase}, {"policy", r.policy},
                    {"region", r.course.region()},
                    {"seed", r.seed}, {"outcome", outcomeName(r.outcome)}, {"completion", r.completion},
                    {"duration", r.duration}, {"speed_mean", r.speed_mean}, {"full_trace", r.full_trace},
                    {"feedback", fb},
                    {"trace", bulk ? traceJson(r) : json(bulkToken() + "T" + std::to_string(i))}});
    if (r.stretch_run >= 0) hist.back()["stretch"] = {{"run", r.stretch_run}, {"step", r.stretch_step}};
    if (!r.recorded_at.empty()) hist.back()["recorded_at"] = r.recorded_at;
  }
  json evals = json::array();
  for (const auto& e : s.evaluations) evals.push_back(evaluationJson(e));
  json out = {{"format", "scaffold-session"},
              {"version", kSessionVersion},
              {"track_file", s.track_file},
              {"track", s.track},
              {"settings", configJson(s.config, s.keep_full_traces)},
              {"primitives", s.primitives},
              {"phase", s.phase},
              {"next_id", s.next_id},
              {"selection_bandwidth", bandwidthJson(s.selection)},
              {"datasets", ds},
              {"history", hist}};
  // Only when there are some: a session without evaluations keeps the bytes it always had.
  if (!s.evaluations.empty()) out["evaluations"] = std::move(evals);
  return out;
}

// Text in exactly the layout json::dump(1) gives (an array: "[\n", each element on its own
// line one space deeper, "]" at the array's own indent; "[]" when empty), written straight
// from the session's vectors.
template <class Elem>
void writeArray(std::string& o, int indent, std::size_t n, Elem&& elem) {
  if (n == 0) {
    o += "[]";
    return;
  }
  o += "[\n";
  for (std::size_t i = 0; i < n; ++i) {
    o.append(static_cast<std::size_t>(indent + 1), ' ');
    elem(o, i, indent + 1);
    o += i + 1 < n ? ",\n" : "\n";
  }
  o.append(static_cast<std::size_t>(indent), ' ');
  o += ']';
}

template <class T>
void writeValue(std::string& o, const T& v) {
  o += json(v).dump();  // the DOM's number formatting, so the text is the same
}

void writePoints(std::string& o, int indent, const Dataset& d) {
  writeArray(o, indent, d.points.size(), [&](std::string& o, std::size_t i, int in) {
    const DataPoint& p = d.points[i];
    writeArray(o, in, 12, [&](std::string& o, std::size_t k, int) {
      if (k < kObsDim) writeValue(o, p.z[static_cast<Eigen::Index>(k)]);
      else if (k < 8) writeValue(o, p.a[static_cast<Eigen::Index>(k - kObsDim)]);
      else if (k == 8) writeValue(o, static_cast<int>(p.origin.kind));
      else writeValue(o, k == 9 ? p.origin.op : k == 10 ? p.origin.param : p.origin.run);
    });
  });
}

// The trace object as traceJson builds it: members in the DOM's (sorted) key order.
void writeTrace(std::string& o, int indent, const RunRecord& r) {
  using Column = std::function<void(std::string&, const TraceStep&, int)>;
  const auto num = [](auto f) { return Column([f](std::string& o, const TraceStep& s, int) { writeValue(o, f(s)); }); };
  const auto vecColumn = [](auto f) {
    return Column([f](std::string& o, const TraceStep& s, int in) {
      const auto v = f(s);
      writeArray(o, in, static_cast<std::size_t>(v.size()),
                 [&](std::string& o, std::size_t k, int) { writeValue(o, v[static_cast<Eigen::Index>(k)]); });
    });
  };
  std::vector<std::pair<const char*, Column>> cols;
  if (r.full_trace) cols.emplace_back("a", vecColumn([](const TraceStep& s) { return s.a; }));
  cols.emplace_back("mode", num([](const TraceStep& s) { return static_cast<int>(s.mode); }));
  cols.emplace_back("nn_distance", num([](const TraceStep& s) { return s.nn_distance; }));
  cols.emplace_back("progress", num([](const TraceStep& s) { return s.progress; }));
  cols.emplace_back("selected", num([](const TraceStep& s) { return s.selected; }));
  cols.emplace_back("strong", num([](const TraceStep& s) { return s.strong ? 1 : 0; }));
  cols.emplace_back("support_level", num([](const TraceStep& s) { return s.support_level; }));
  cols.emplace_back("t", num([](const TraceStep& s) { return s.t; }));
  cols.emplace_back("theta", num([](const TraceStep& s) { return s.theta; }));
  cols.emplace_back("x", num([](const TraceStep& s) { return s.x; }));
  cols.emplace_back("y", num([](const TraceStep& s) { return s.y; }));
  if (r.full_trace) cols.emplace_back("z", vecColumn([](const TraceStep& s) { return s.z; }));
  o += "{\n";
  for (std::size_t c = 0; c < cols.size(); ++c) {
    o.append(static_cast<std::size_t>(indent + 1), ' ');
    o += '"';
    o += cols[c].first;
    o += "\": ";
    writeArray(o, indent + 1, r.trace.size(),
               [&](std::string& o, std::size_t i, int in) { cols[c].second(o, r.trace[i], in); });
    o += c + 1 < cols.size() ? ",\n" : "\n";
  }
  o.append(static_cast<std::size_t>(indent), ' ');
  o += '}';
}

}  // namespace

json sessionToJson(const Session& s) { return sessionJson(s, true); }

// The same text as sessionToJson(s).dump(1), without the DOM of the bulk (points, traces),
// which takes about 300 bytes a point, several times the text: the DOM of everything else
// is dumped with placeholders, which are then replaced by the bulk written as text.
std::string sessionToText(const Session& s) {
  const std::string skeleton = sessionJson(s, false).dump(1);
  const std::string quoted = json(bulkToken()).dump();  // the token as the dump spells it
  const std::string mark = quoted.substr(0, quoted.size() - 1);  // without the closing quote
  std::size_t marks = 0;
  for (std::size_t at = skeleton.find(mark); at != std::string::npos; at = skeleton.find(mark, at + 1)) ++marks;
  if (marks != s.datasets.size() + s.history.size()) return sessionToJson(s).dump(1) + "\n";  // a name held the token
  std::string out;
  std::size_t from = 0;
  const auto fill = [&](char part, std::size_t index, auto&& write) {
    std::string placeholder = mark;
    placeholder += part;
    placeholder += std::to_string(index);
    placeholder += '"';
    const std::size_t at = skeleton.find(placeholder, from);
    const std::size_t line = skeleton.rfind('\n', at) + 1;
    const int indent = static_cast<int>(skeleton.find_first_not_of(' ', line) - line);
    out.append(skeleton, from, at - from);
    write(out, indent);
    from = at + placeholder.size();
  };
  for (std::size_t j = 0; j < s.datasets.size(); ++j)
    fill('P', j, [&](std::string& o, int in) { writePoints(o, in, s.datasets[j]); });
  for (std::size_t i = 0; i < s.history.size(); ++i)
    fill('T', i, [&](std::string& o, int in) { writeTrace(o, in, s.history[i]); });
  out.append(skeleton, from, std::string::npos);
  out += '\n';
  return out;
}

void saveSession(const std::string& path, const Session& s) {
  const std::string text = sessionToText(s);
  // What is written must open again: read back before anything is replaced, so that a session
  // the loader would refuse (a writer and reader that disagree) never takes a good file's place.
  try {
    sessionFromText(text);
  } catch (const LoadError& e) {
    throw WriteError(path + ": the session would not open again (" + e.what() + "); nothing was replaced");
  }
  writeFileAtomic(path, text);
}

json settingsJson(const LearnerConfig& c, int keep_full_traces) { return configJson(c, keep_full_traces); }

}  // namespace scaffold::core
