#include "sim/evaluation.h"

#include <atomic>

#include "core/parallel.h"
#include "core/stats.h"
#include "core/tuning.h"
#include "sim/policy.h"

namespace scaffold::sim {

Summary summarize(const std::vector<RunResult>& runs) {
  Summary s;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> comp, sp, spmax, rot, eff;
  for (const auto& r : runs) {
    comp.push_back(r.metrics.completion);
    sp.push_back(r.metrics.speed_mean);
    spmax.push_back(r.metrics.speed_max);
    rot.push_back(r.metrics.rot_max);
    if (r.metrics.complete) eff.push_back(r.metrics.time), ++s.complete;
    s.steps += r.metrics.steps;
    s.sim_seconds += r.metrics.time;
  }
  const auto c = core::meanStd(comp), v = core::meanStd(sp), vm = core::meanStd(spmax), w = core::meanStd(rot);
  s.completion_mean = c.mean, s.completion_std = c.std;
  s.speed_mean = v.mean, s.speed_mean_std = v.std;
  s.speed_max = vm.mean, s.speed_max_std = vm.std;
  s.rot_max = w.mean, s.rot_max_std = w.std;
  if (!eff.empty()) {
    const auto e = core::meanStd(eff);
    s.efficiency_mean = e.mean;
    if (eff.size() >= 2) s.efficiency_std = e.std;  // a sample sd needs two: none is not 0
  }
  return s;
}

std::vector<RunResult> evaluateController(const Track& track, const ControllerFactory& make, const Course& course, int runs,
                                          std::uint64_t seed, int jobs, const EpisodeConfig& cfg,
                                          std::vector<std::vector<core::TraceStep>>* traces, const EvalControl& control) {
  const Camera camera(track, cfg.camera);
  std::vector<RunResult> out(static_cast<std::size_t>(std::max(0, runs)));
  if (traces) traces->assign(out.size(), {});
  // Each run writes its own entry: the results do not depend on `jobs`.
  core::parallelEach(out.size(), std::max(1, jobs), [&](std::size_t i) {
    if (control.cancel && control.cancel->load()) return;
    const std::unique_ptr<Controller> c = make();
    const std::uint64_t s = streamSeed(seed, 1000 + static_cast<std::uint64_t>(i));
    Episode e(track, camera, course, s, cfg);
    e.runToEnd(*c);
    auto& r = out[i];
    r.index = static_cast<int>(i), r.seed = s, r.outcome = e.outcome(), r.metrics = e.metrics();
    if (traces) (*traces)[i] = e.trace();
    if (control.done) ++*control.done;
  });
  if (control.cancel && control.cancel->load()) throw core::Cancelled();
  return out;
}

std::vector<RunResult> evaluatePolicy(const Track& track, const core::Learner& learner, core::PolicyId policy,
                                      const Course& course, int runs, std::uint64_t seed, int jobs, const EpisodeConfig& cfg,
                                      std::vector<std::vector<core::TraceStep>>* traces, const EvalControl& control) {
  const ControllerFactory make = [&] { return std::make_unique<LearnedPolicy>(learner, policy); };
  return evaluateController(track, make, course, runs, seed, jobs, cfg, traces, control);
}

}  // namespace scaffold::sim
