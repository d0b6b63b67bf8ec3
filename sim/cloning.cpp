#include "sim/cloning.h"

namespace scaffold::sim {

core::Learner cloneLearner(const Track& train, const CloneConfig& cfg, Summary* reference) {
  const Course full = courseFor(train, core::CourseId::full());
  std::vector<std::vector<core::TraceStep>> traces;
  const ControllerFactory make = [&] { return std::make_unique<ReferenceController>(train.width(), cfg.reference); };
  const auto runs = evaluateController(train, make, full, cfg.runs, cfg.train_seed, cfg.jobs, {}, &traces);
  if (reference) *reference = summarize(runs);
  core::Dataset d;
  for (std::size_t r = 0; r < traces.size(); ++r)
    for (const auto& st : traces[r]) d.points.push_back({st.z, st.a, {core::OriginKind::Demo, -1, -1, static_cast<int>(r)}});
  core::Learner l({"left", "straight", "right"}, cfg.learner);
  l.setDataset(1, std::move(d));
  core::TaskControl control;
  control.threads = cfg.jobs;
  l.update(core::PolicyId::dataset(1), control);
  return l;
}

CloneResult cloneReference(const Track& train, const Track& eval, const CloneConfig& cfg) {
  CloneResult r;
  const core::Learner l = cloneLearner(train, cfg, &r.reference);
  r.points = l.dataset(1).size();
  r.inv_bandwidth = l.bandwidth(1).s;
  r.clone = summarize(
      evaluatePolicy(eval, l, core::PolicyId::dataset(1), courseFor(eval, core::CourseId::full()), cfg.eval_runs, cfg.eval_seed, cfg.jobs));
  return r;
}

}  // namespace scaffold::sim
