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

}  // namespace scaffold::core
