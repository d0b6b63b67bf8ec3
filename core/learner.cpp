#include "core/learner.h"

#include <stdexcept>

#include "core/selection.h"

namespace scaffold::core {

bool LearnerConfig::operator==(const LearnerConfig& o) const {
  return support.bins == o.support.bins && support.kappas == o.support.kappas &&
         support.strong_kappa == o.support.strong_kappa && tuning.folds == o.tuning.folds &&
         tuning.max_points == o.tuning.max_points && tuning.global_grid == o.tuning.global_grid &&
         tuning.dim_factors == o.tuning.dim_factors && tuning.sweeps == o.tuning.sweeps && k_select == o.k_select &&
         retune_growth == o.retune_growth && limits.v_min == o.limits.v_min && limits.v_max == o.limits.v_max &&
         limits.omega_min == o.limits.omega_min && limits.omega_max == o.limits.omega_max &&
         operators == o.operators;
}

Learner::Learner(std::vector<std::string> primitives, LearnerConfig cfg)
    : primitives_(std::move(primitives)), cfg_(std::move(cfg)) {
  const std::size_t n = primitives_.size();
  datasets_.resize(2 * n);
  for (std::size_t j = 0; j < n; ++j) {
    datasets_[j].name = primitives_[j];
    datasets_[j + n].name = primitives_[j] + ".feedback";
  }
  bw_.resize(2 * n);
  lwl_.resize(2 * n);
  support_.resize(2 * n);
  select_Z_.resize(2 * n);
  for (auto& s : support_) s = fitSupport({}, cfg_.support);
}

int Learner::indexOf(const std::string& name) const {
  for (std::size_t j = 0; j < datasets_.size(); ++j)
    if (datasets_[j].name == name) return static_cast<int>(j);
  return -1;
}

void Learner::setDataset(int j, Dataset d) {
  auto& slot = datasets_.at(static_cast<std::size_t>(j));
  d.name = slot.name;
  slot = std::move(d);
}

void Learner::addPoints(int j, const std::vector<DataPoint>& pts) {
  auto& d = datasets_.at(static_cast<std::size_t>(j)).points;
  d.insert(d.end(), pts.begin(), pts.end());
}

std::size_t Learner::removeDemo(int j, int demo_id) {
  return datasets_.at(static_cast<std::size_t>(j)).removeRun(OriginKind::Demo, demo_id);
}

void Learner::rederive(int j, bool force_retune) {
  const auto u = static_cast<std::size_t>(j);
  const Dataset& d = datasets_.at(u);
  BandwidthState& b = bw_[u];
  const std::size_t n = d.size();
  const bool due = b.tuned_at == 0 || static_cast<double>(n) >= (1.0 + cfg_.retune_growth) * static_cast<double>(b.tuned_at) ||
                   static_cast<double>(n) <= static_cast<double>(b.tuned_at) / (1.0 + cfg_.retune_growth);
  if (!b.fixed && n > 0 && (force_retune || due)) {
    b.s = tuneRegression(d, cfg_.tuning);
    b.tuned_at = n;
  }
  lwl_[u].build(d, b.s);
  support_[u] = fitSupport(nearestNeighbourDistances(lwl_[u].observations(), b.s), cfg_.support);
  select_Z_[u] = lwl_[u].observations();
}

void Learner::rederiveSelection(bool force_retune) {
  std::size_t total = 0;
  std::vector<const Dataset*> ds;
  for (const auto& d : datasets_) total += d.size(), ds.push_back(&d);
  BandwidthState& b = select_bw_;
  const bool due = b.tuned_at == 0 || static_cast<double>(total) >= (1.0 + cfg_.retune_growth) * static_cast<double>(b.tuned_at) ||
                   static_cast<double>(total) <= static_cast<double>(b.tuned_at) / (1.0 + cfg_.retune_growth);
  if (!b.fixed && total > 0 && (force_retune || due)) {
    b.s = tuneClassification(ds, cfg_.k_select, cfg_.tuning);
    b.tuned_at = total;
  }
}

void Learner::rederiveAll(bool force_retune) {
  for (int j = 0; j < datasetCount(); ++j) rederive(j, force_retune);
  rederiveSelection(force_retune);
}

PolicyOutput Learner::predict(int j, const Obs& z) const {
  PolicyOutput out;
  const auto u = static_cast<std::size_t>(j);
  const LwlPrediction p = lwl_.at(u).predict(z);
  out.a = cfg_.limits.clamp(p.a);
  out.dataset = j;
  out.nn_distance = p.nn_distance;
  out.strong = support_[u].strong(p.nn_distance);
  out.support_level = support_[u].level(p.nn_distance);
  return out;
}

int Learner::select(const Obs& z, std::vector<double>* log_weights) const {
  std::vector<const ObsMatrix*> ptrs;
  ptrs.reserve(select_Z_.size());
  for (const auto& m : select_Z_) ptrs.push_back(&m);
  return selectDataset(ptrs, z, select_bw_.s, cfg_.k_select, log_weights);
}

PolicyOutput Learner::scaffold(const Obs& z) const {
  const int j = select(z);
  if (j < 0) return {};
  return predict(j, z);
}

RouteCounts Learner::applyFeedback(const std::vector<TraceStep>& trace, const FeedbackItem& item, int phase,
                                   int run_id) {
  if (trace.empty()) throw std::invalid_argument("feedback on an empty execution");
  if (item.first < 0 || item.last < item.first || item.last >= static_cast<int>(trace.size()))
    throw std::invalid_argument("feedback segment [" + std::to_string(item.first) + ", " + std::to_string(item.last) +
                                "] is outside the execution's 0.." + std::to_string(trace.size() - 1));
  if (!item.credit && !validOperator(item.op, item.param))
    throw std::invalid_argument("invalid advice-operator " + std::to_string(item.op) + "/" + std::to_string(item.param));
  RouteCounts counts(datasets_.size(), 0);
  std::vector<std::vector<DataPoint>> add(datasets_.size());
  const int span = item.last - item.first;
  for (int i = item.first; i <= item.last; ++i) {
    const TraceStep& st = trace[static_cast<std::size_t>(i)];
    if (st.selected < 0 || st.selected >= datasetCount()) continue;
    const int target = routeTarget(st.selected, st.strong, primitiveCount(), phase);
    DataPoint p;
    p.z = st.z;
    if (item.credit) {
      p.a = st.a;
      p.origin = {OriginKind::Credit, -1, -1, run_id};
    } else {
      const double progress = span > 0 ? static_cast<double>(i - item.first) / span : 1.0;
      p.a = applyOperator(item.op, item.param, st.a, progress, cfg_.operators, cfg_.limits);
      p.origin = {OriginKind::Operator, item.op, item.param, run_id};
    }
    add[static_cast<std::size_t>(target)].push_back(p);
    ++counts[static_cast<std::size_t>(target)];
  }
  for (std::size_t j = 0; j < add.size(); ++j)
    if (!add[j].empty()) addPoints(static_cast<int>(j), add[j]);
  return counts;
}

}  // namespace scaffold::core
