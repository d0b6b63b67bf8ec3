#include "core/session_settings.h"

#include "core/input_limits.h"

namespace scaffold::core {

namespace {
std::vector<double> readNumbers(const Node& n, std::size_t max, double lo, double hi) {
  const std::size_t sz = n.arraySize(max);
  std::vector<double> v(sz);
  for (std::size_t i = 0; i < sz; ++i) v[i] = n.at(i).number(lo, hi);
  return v;
}
}  // namespace

BandwidthState readBandwidth(const Node& n) {
  n.requireObject();
  BandwidthState b;
  const Node s = n.at("inv_bandwidth");
  if (s.arraySize(kObsDim) != kObsDim) s.fail("expected " + std::to_string(kObsDim) + " numbers");
  for (int k = 0; k < kObsDim; ++k) {
    const Node e = s.at(static_cast<std::size_t>(k));
    const double v = e.number();
    if (!(v > 0)) e.fail("inverse bandwidth must be > 0");
    b.s[k] = e.number(kMinInvBandwidth, kMaxInvBandwidth);
  }
  b.tuned_at = static_cast<std::size_t>(n.integerOr("tuned_at", 0, 0, 1'000'000'000));
  b.fixed = n.booleanOr("fixed", false);
  return b;
}

LearnerConfig readSessionSettings(const Node& n, int& keep_full) {
  using L = TuningSettingLimits;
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
  c.k_select = static_cast<int>(n.integerOr("k_select", c.k_select, 1, L::kMaxKSelect));
  c.tuning.folds = static_cast<int>(n.integerOr("cv_folds", c.tuning.folds, L::kMinFolds, L::kMaxFolds));
  c.tuning.max_points = static_cast<std::size_t>(n.integerOr("tune_max_points", static_cast<long long>(c.tuning.max_points),
                                                             L::kMinPoints, L::kMaxPoints));
  if (n.has("tune_global_grid"))
    c.tuning.global_grid = readNumbers(n.at("tune_global_grid"), L::kMaxGridValues, L::kMinGridValue, L::kMaxGridValue);
  if (n.has("tune_dim_factors"))
    c.tuning.dim_factors = readNumbers(n.at("tune_dim_factors"), L::kMaxDimFactors, L::kMinDimFactor, L::kMaxDimFactor);
  if (c.tuning.global_grid.empty()) n.at("tune_global_grid").fail("needs at least one value");
  c.tuning.sweeps = static_cast<int>(n.integerOr("tune_sweeps", c.tuning.sweeps, 0, L::kMaxSweeps));
  c.tuning.max_train_points = static_cast<std::size_t>(n.integerOr(
      "tune_max_train_points", static_cast<long long>(c.tuning.max_train_points), L::kMinPoints, L::kMaxTrainPoints));
  c.tuning.min_factor = n.numberOr("tune_min_factor", c.tuning.min_factor, L::kMinFactor, L::kMaxFactor);
  c.tuning.max_factor = n.numberOr("tune_max_factor", c.tuning.max_factor, L::kMinFactor, L::kMaxFactor);
  if (!(c.tuning.max_factor >= c.tuning.min_factor)) n.at("tune_max_factor").fail("must not be below tune_min_factor");
  const std::size_t candidates = c.tuning.global_grid.size() + c.tuning.dim_factors.size() *
                                                                    static_cast<std::size_t>(c.tuning.sweeps) * 2 * (kObsDim + 1);
  if (candidates > L::kMaxCandidates)
    n.fail("tune_global_grid, tune_sweeps and tune_dim_factors ask the tuning search to try " +
           std::to_string(c.tuning.global_grid.size()) + " + " + std::to_string(c.tuning.dim_factors.size()) + " x " +
           std::to_string(c.tuning.sweeps) + " x 14 = " + std::to_string(candidates) +
           " candidate bandwidths, more than the limit of " + std::to_string(L::kMaxCandidates) +
           " (which keeps re-tuning at load within seconds)");
  c.retune_growth = n.numberOr("retune_growth", c.retune_growth, 0, 1e6);
  keep_full = static_cast<int>(n.integerOr("keep_full_traces", keep_full, 1, 1'000'000));  // feedback needs the latest run's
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

}  // namespace scaffold::core
