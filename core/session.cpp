#include "core/session.h"

#include "core/atomic_file.h"

namespace scaffold::core {

bool Session::operator==(const Session& o) const {
  return track == o.track && track_file == o.track_file && config == o.config &&
         keep_full_traces == o.keep_full_traces && primitives == o.primitives && datasets == o.datasets &&
         bandwidths == o.bandwidths && selection == o.selection && history == o.history && phase == o.phase &&
         next_id == o.next_id;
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
       a = json::array();
  for (const auto& s : r.trace) {
    x.push_back(s.x), y.push_back(s.y), th.push_back(s.theta), t.push_back(s.t), sel.push_back(s.selected);
    lvl.push_back(s.support_level), strong.push_back(s.strong ? 1 : 0), nn.push_back(s.nn_distance);
    prog.push_back(s.progress);
    if (r.full_trace) z.push_back(vec(s.z)), a.push_back(vec(s.a));
  }
  json j = {{"x", x}, {"y", y}, {"theta", th}, {"t", t}, {"selected", sel}, {"support_level", lvl},
            {"strong", strong}, {"nn_distance", nn}, {"progress", prog}};
  if (r.full_trace) j["z"] = z, j["a"] = a;
  return j;
}

}  // namespace

json sessionToJson(const Session& s) {
  json ds = json::array();
  for (std::size_t j = 0; j < s.datasets.size(); ++j) {
    const Dataset& d = s.datasets[j];
    json pts = json::array();
    for (const auto& p : d.points) {
      json row = json::array();
      for (int k = 0; k < kObsDim; ++k) row.push_back(p.z[k]);
      row.push_back(p.a[0]), row.push_back(p.a[1]);
      row.push_back(static_cast<int>(p.origin.kind)), row.push_back(p.origin.op), row.push_back(p.origin.param);
      row.push_back(p.origin.run);
      pts.push_back(std::move(row));
    }
    json dj = {{"name", d.name}, {"points", std::move(pts)}};
    if (j < s.bandwidths.size()) dj["bandwidth"] = bandwidthJson(s.bandwidths[j]);
    ds.push_back(std::move(dj));
  }
  json hist = json::array();
  for (const auto& r : s.history) {
    json fb = json::array();
    for (const auto& f : r.feedback)
      fb.push_back({{"first", f.item.first}, {"last", f.item.last}, {"credit", f.item.credit}, {"op", f.item.op},
                    {"param", f.item.param}, {"added", f.added}});
    hist.push_back({{"id", r.id}, {"kind", runKindName(r.kind)}, {"phase", r.phase}, {"policy", r.policy},
                    {"region", r.course.region()},
                    {"seed", r.seed}, {"outcome", outcomeName(r.outcome)}, {"completion", r.completion},
                    {"duration", r.duration}, {"speed_mean", r.speed_mean}, {"full_trace", r.full_trace},
                    {"feedback", fb}, {"trace", traceJson(r)}});
  }
  return {{"format", "scaffold-session"},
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
}

std::string sessionToText(const Session& s) { return sessionToJson(s).dump(1) + "\n"; }

void saveSession(const std::string& path, const Session& s) { writeFileAtomic(path, sessionToText(s)); }

// ---- reading --------------------------------------------------------------------------

namespace {

InvBandwidth readVec6(const Node& n) {
  if (n.arraySize(kObsDim) != kObsDim) n.fail("expected " + std::to_string(kObsDim) + " numbers");
  InvBandwidth v;
  for (int k = 0; k < kObsDim; ++k) v[k] = n.at(static_cast<std::size_t>(k)).number();
  return v;
}

BandwidthState readBandwidth(const Node& n) {
  n.requireObject();
  BandwidthState b;
  b.s = readVec6(n.at("inv_bandwidth"));
  for (int k = 0; k < kObsDim; ++k)
    if (!(b.s[k] > 0)) n.at("inv_bandwidth").at(static_cast<std::size_t>(k)).fail("inverse bandwidth must be > 0");
  b.tuned_at = static_cast<std::size_t>(n.integerOr("tuned_at", 0, 0, 1'000'000'000));
  b.fixed = n.booleanOr("fixed", false);
  return b;
}

std::vector<double> readNumbers(const Node& n, std::size_t max, double lo, double hi) {
  const std::size_t sz = n.arraySize(max);
  std::vector<double> v(sz);
  for (std::size_t i = 0; i < sz; ++i) v[i] = n.at(i).number(lo, hi);
  return v;
}

LearnerConfig readConfig(const Node& n, int& keep_full) {
  n.requireObject();
  LearnerConfig c;
  if (n.has("kappas")) {
    c.support.kappas = readNumbers(n.at("kappas"), 16, 0, 1e6);
    if (c.support.kappas.empty()) n.at("kappas").fail("needs at least one kappa");
    for (std::size_t i = 1; i < c.support.kappas.size(); ++i)
      if (!(c.support.kappas[i] > c.support.kappas[i - 1])) n.at("kappas").at(i).fail("kappas must increase");
  }
  c.support.strong_kappa = n.numberOr("strong_kappa", c.support.strong_kappa, 0, 1e6);
  c.support.bins = static_cast<int>(n.integerOr("support_bins", c.support.bins, 1, 100000));
  c.k_select = static_cast<int>(n.integerOr("k_select", c.k_select, 1, 1000));
  c.tuning.folds = static_cast<int>(n.integerOr("cv_folds", c.tuning.folds, 2, 1000));
  c.tuning.max_points = static_cast<std::size_t>(n.integerOr("tune_max_points", static_cast<long long>(c.tuning.max_points), 10, 10'000'000));
  if (n.has("tune_global_grid")) c.tuning.global_grid = readNumbers(n.at("tune_global_grid"), 100, 1e-12, 1e12);
  if (n.has("tune_dim_factors")) c.tuning.dim_factors = readNumbers(n.at("tune_dim_factors"), 100, 1e-12, 1e12);
  if (c.tuning.global_grid.empty()) n.at("tune_global_grid").fail("needs at least one value");
  c.tuning.sweeps = static_cast<int>(n.integerOr("tune_sweeps", c.tuning.sweeps, 0, 100));
  c.tuning.max_train_points = static_cast<std::size_t>(
      n.integerOr("tune_max_train_points", static_cast<long long>(c.tuning.max_train_points), 10, 10'000'000));
  c.tuning.min_factor = n.numberOr("tune_min_factor", c.tuning.min_factor, 1e-12, 1e12);
  c.tuning.max_factor = n.numberOr("tune_max_factor", c.tuning.max_factor, 1e-12, 1e12);
  if (!(c.tuning.max_factor >= c.tuning.min_factor)) n.at("tune_max_factor").fail("must not be below tune_min_factor");
  c.retune_growth = n.numberOr("retune_growth", c.retune_growth, 0, 1e6);
  keep_full = static_cast<int>(n.integerOr("keep_full_traces", keep_full, 0, 1'000'000));
  if (n.has("limits")) {
    const Node l = n.at("limits");
    l.requireObject();
    c.limits.v_min = l.numberOr("v_min", c.limits.v_min, -100, 100);
    c.limits.v_max = l.numberOr("v_max", c.limits.v_max, -100, 100);
    c.limits.omega_min = l.numberOr("omega_min", c.limits.omega_min, -100, 100);
    c.limits.omega_max = l.numberOr("omega_max", c.limits.omega_max, -100, 100);
    if (!(c.limits.v_min < c.limits.v_max)) l.fail("v_min must be less than v_max");
    if (!(c.limits.omega_min < c.limits.omega_max)) l.fail("omega_min must be less than omega_max");
  }
  if (n.has("operators")) {
    const Node o = n.at("operators");
    o.requireObject();
    c.operators.static_rot = o.numberOr("static_rot", c.operators.static_rot, 0, 100);
    c.operators.static_tr = o.numberOr("static_tr", c.operators.static_tr, 0, 100);
    c.operators.fraction = o.numberOr("fraction", c.operators.fraction, 0, 1);
    c.operators.ramp_fraction = o.numberOr("ramp_fraction", c.operators.ramp_fraction, 0, 1);
  }
  return c;
}

void readTrace(const Node& n, RunRecord& r, const SessionLimits& lim) {
  n.requireObject();
  const std::size_t steps = n.at("x").arraySize(lim.max_steps);
  const char* names[] = {"y", "theta", "t", "selected", "support_level", "strong", "nn_distance", "progress"};
  for (const char* nm : names)
    if (n.at(nm).arraySize(lim.max_steps) != steps)
      n.at(nm).fail("has " + std::to_string(n.at(nm).raw().size()) + " entries, \"x\" has " + std::to_string(steps));
  if (r.full_trace) {
    for (const char* nm : {"z", "a"})
      if (n.at(nm).arraySize(lim.max_steps) != steps)
        n.at(nm).fail("has " + std::to_string(n.at(nm).raw().size()) + " entries, \"x\" has " + std::to_string(steps));
  }
  r.trace.resize(steps);
  for (std::size_t i = 0; i < steps; ++i) {
    TraceStep& s = r.trace[i];
    s.x = n.at("x").at(i).number();
    s.y = n.at("y").at(i).number();
    s.theta = n.at("theta").at(i).number();
    s.t = n.at("t").at(i).number(0);
    s.selected = static_cast<int>(n.at("selected").at(i).integer(-1, 1000));
    s.support_level = static_cast<int>(n.at("support_level").at(i).integer(0, 1000));
    s.strong = n.at("strong").at(i).integer(0, 1) == 1;
    s.nn_distance = n.at("nn_distance").at(i).number(0);
    s.progress = n.at("progress").at(i).number();
    if (r.full_trace) {
      const Node z = n.at("z").at(i), a = n.at("a").at(i);
      s.z = readVec6(z);
      if (a.arraySize(kActDim) != kActDim) a.fail("expected 2 numbers");
      s.a = Act(a.at(0).number(), a.at(1).number());
    }
  }
}

}  // namespace

Session sessionFromJson(const json& root, const SessionLimits& lim) {
  const Node n(root, "");
  n.requireObject();
  if (n.at("format").string() != "scaffold-session") n.at("format").fail("not a Scaffold session (expected \"scaffold-session\")");
  const long long version = n.at("version").integer(0, 1'000'000);
  if (version > kSessionVersion)
    n.at("version").fail("session format version " + std::to_string(version) + " is newer than this program's (" +
                         std::to_string(kSessionVersion) + "); update Scaffold to open it");
  if (version < 1) n.at("version").fail("unknown session format version " + std::to_string(version));
  Session s;
  s.track_file = n.stringOr("track_file", "");
  s.track = n.at("track").raw();
  n.at("track").requireObject();
  s.config = readConfig(n.at("settings"), s.keep_full_traces);
  const Node prim = n.at("primitives");
  const std::size_t np = prim.arraySize(lim.max_primitives);
  if (np == 0) prim.fail("needs at least one primitive");
  s.primitives.clear();
  for (std::size_t i = 0; i < np; ++i) {
    const std::string name = prim.at(i).string();
    if (name.empty() || name.find('.') != std::string::npos) prim.at(i).fail("primitive names must be non-empty and have no '.'");
    for (const auto& o : s.primitives)
      if (o == name) prim.at(i).fail("duplicate primitive \"" + name + "\"");
    s.primitives.push_back(name);
  }
  s.phase = static_cast<int>(n.integerOr("phase", 1, 1, 2));
  s.next_id = static_cast<int>(n.integerOr("next_id", 1, 1, 1'000'000'000));
  if (n.has("selection_bandwidth")) s.selection = readBandwidth(n.at("selection_bandwidth"));

  const Node ds = n.at("datasets");
  if (ds.arraySize(2 * np) != 2 * np)
    ds.fail("expected " + std::to_string(2 * np) + " datasets (each primitive and its feedback set), found " +
            std::to_string(ds.raw().size()));
  for (std::size_t j = 0; j < 2 * np; ++j) {
    const Node d = ds.at(j);
    d.requireObject();
    Dataset out;
    out.name = d.at("name").string();
    const std::string expect = j < np ? s.primitives[j] : s.primitives[j - np] + ".feedback";
    if (out.name != expect) d.at("name").fail("expected dataset \"" + expect + "\", found \"" + out.name + "\"");
    const Node pts = d.at("points");
    const std::size_t npts = pts.arraySize(lim.max_points);
    out.points.resize(npts);
    for (std::size_t i = 0; i < npts; ++i) {
      const Node row = pts.at(i);
      if (row.arraySize(12) != 12) row.fail("a point needs 12 values: v,omega,a,b,c,d,target_v,target_omega,kind,op,param,run");
      DataPoint& p = out.points[i];
      for (int k = 0; k < kObsDim; ++k) p.z[k] = row.at(static_cast<std::size_t>(k)).number();
      p.a = Act(row.at(6).number(), row.at(7).number());
      const int kind = static_cast<int>(row.at(8).integer(0, 2));
      p.origin.kind = static_cast<OriginKind>(kind);
      p.origin.op = static_cast<int>(row.at(9).integer(-1, 8));
      p.origin.param = static_cast<int>(row.at(10).integer(-1, 2));
      p.origin.run = static_cast<int>(row.at(11).integer(-1, 1'000'000'000));
      if (p.origin.kind == OriginKind::Operator && !validOperator(p.origin.op, p.origin.param))
        row.at(9).fail("invalid operator " + std::to_string(p.origin.op) + " with parameter " +
                       std::to_string(p.origin.param));
    }
    s.datasets.push_back(std::move(out));
    s.bandwidths.push_back(d.has("bandwidth") ? readBandwidth(d.at("bandwidth")) : BandwidthState{});
  }

  const Node hist = n.at("history");
  const std::size_t nh = hist.arraySize(lim.max_runs);
  for (std::size_t i = 0; i < nh; ++i) {
    const Node h = hist.at(i);
    h.requireObject();
    RunRecord r;
    r.id = static_cast<int>(h.at("id").integer(0, 1'000'000'000));
    if (!parseRunKind(h.at("kind").string(), r.kind)) h.at("kind").fail("expected \"practice\" or \"demo\"");
    r.phase = static_cast<int>(h.at("phase").integer(1, 2));
    r.policy = h.at("policy").string();
    r.course = CourseId::parse(h.stringOr("region", ""));
    r.seed = h.at("seed").unsignedInteger();
    if (!parseOutcome(h.at("outcome").string(), r.outcome)) h.at("outcome").fail("unknown outcome");
    r.completion = h.at("completion").number(0, 100);
    r.duration = h.at("duration").number(0);
    r.speed_mean = h.at("speed_mean").number(0);
    r.full_trace = h.booleanOr("full_trace", true);
    const Node fb = h.at("feedback");
    const std::size_t nf = fb.arraySize(100000);
    for (std::size_t k = 0; k < nf; ++k) {
      const Node f = fb.at(k);
      FeedbackRecord rec;
      rec.item.first = static_cast<int>(f.at("first").integer(0, 1'000'000'000));
      rec.item.last = static_cast<int>(f.at("last").integer(0, 1'000'000'000));
      if (rec.item.last < rec.item.first) f.at("last").fail("segment ends before it starts");
      rec.item.credit = f.at("credit").boolean();
      rec.item.op = static_cast<int>(f.at("op").integer(-1, 8));
      rec.item.param = static_cast<int>(f.at("param").integer(-1, 2));
      if (!rec.item.credit && !validOperator(rec.item.op, rec.item.param)) f.at("op").fail("invalid operator");
      const Node added = f.at("added");
      const std::size_t na = added.arraySize(2 * np);
      for (std::size_t q = 0; q < na; ++q)
        rec.added.push_back(static_cast<std::size_t>(added.at(q).integer(0, 1'000'000'000)));
      r.feedback.push_back(std::move(rec));
    }
    readTrace(h.at("trace"), r, lim);
    for (const auto& f : r.feedback)
      if (f.item.last >= static_cast<int>(r.trace.size()) && !r.trace.empty())
        h.at("feedback").fail("a segment ends past the run's last step");
    s.history.push_back(std::move(r));
  }
  return s;
}

Session loadSession(const std::string& path, const SessionLimits& lim) {
  const std::string text = readFileText(path);
  try {
    return sessionFromJson(parseJsonText(text), lim);
  } catch (const LoadError& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace scaffold::core
