#include "core/learner.h"

#include <algorithm>
#include <cstdio>

#include "core/parallel.h"
#include "core/selection.h"

namespace scaffold::core {

PolicyId PolicyId::dataset(int j) {
  if (j < 0) throw std::invalid_argument("dataset index " + std::to_string(j) + " is negative");
  return PolicyId(j);
}

int PolicyId::dataset() const {
  if (j_ < 0) throw std::logic_error("the scaffolded policy has no single dataset");
  return j_;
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
  sorted_.resize(2 * n);
  // Empty models are what empty datasets derive: nothing is stale yet.
  stale_.assign(2 * n, 0);
  for (auto& s : support_) s = fitSupport({}, cfg_.support);
}

int Learner::indexOf(const std::string& name) const {
  for (std::size_t j = 0; j < datasets_.size(); ++j)
    if (datasets_[j].name == name) return static_cast<int>(j);
  return -1;
}

std::string Learner::policyName(PolicyId p) const { return p.isScaffold() ? kScaffoldPolicyName : dataset(p.dataset()).name; }

bool Learner::policyNamed(const std::string& name, PolicyId& p) const {
  if (name == kScaffoldPolicyName) return p = PolicyId::scaffold(), true;
  const int j = indexOf(name);
  if (j < 0) return false;
  p = PolicyId::dataset(j);
  return true;
}

std::size_t Learner::totalPoints() const {
  std::size_t n = 0;
  for (const auto& d : datasets_) n += d.size();
  return n;
}

bool Learner::hasData(PolicyId p) const { return p.isScaffold() ? totalPoints() > 0 : !dataset(p.dataset()).empty(); }

bool Learner::selectable(int primitive) const {
  return !dataset(primitive).empty() || !dataset(primitive + primitiveCount()).empty();
}

void Learner::changed(std::size_t j) {
  stale_.at(j) = 1;
  selection_stale_ = true;
}

void Learner::setDataset(int j, Dataset d) {
  auto& slot = datasets_.at(static_cast<std::size_t>(j));
  d.name = slot.name;
  slot = std::move(d);
  changed(static_cast<std::size_t>(j));
}

void Learner::setBandwidth(int j, BandwidthState b) {
  bw_.at(static_cast<std::size_t>(j)) = b;
  stale_[static_cast<std::size_t>(j)] = 1;
}

void Learner::setSelectionBandwidth(BandwidthState b) {
  select_bw_ = b;
  selection_stale_ = true;
}

void Learner::addPoints(int j, const std::vector<DataPoint>& pts) {
  if (pts.empty()) return;
  auto& d = datasets_.at(static_cast<std::size_t>(j)).points;
  d.insert(d.end(), pts.begin(), pts.end());
  changed(static_cast<std::size_t>(j));
}

RouteCounts Learner::addDemonstration(const std::vector<TraceStep>& trace, PolicyId into, int demo_id) {
  std::vector<std::pair<int, Act>> given;
  given.reserve(trace.size());
  for (std::size_t i = 0; i < trace.size(); ++i) given.emplace_back(static_cast<int>(i), trace[i].a);
  return addTeacherPoints(trace, given, into, {OriginKind::Demo, -1, -1, demo_id});
}

RouteCounts Learner::addTeacherPoints(const std::vector<TraceStep>& trace, const std::vector<std::pair<int, Act>>& given,
                                      PolicyId into, Origin origin) {
  // Every target is found before any point is added: routing sees the policies as they were.
  std::vector<std::vector<DataPoint>> add(datasets_.size());
  for (const auto& [i, a] : given) {
    if (i < 0 || i >= static_cast<int>(trace.size()))
      throw std::invalid_argument("step " + std::to_string(i) + " is outside the execution's " +
                                  std::to_string(trace.size()) + " steps");
    const Obs& z = trace[static_cast<std::size_t>(i)].z;
    int target;
    if (into.isScaffold()) {
      const PolicyOutput o = scaffold(z);
      if (o.selected < 0) continue;
      target = routeTarget(o.selected, o.strong, primitiveCount(), 2);
    } else {
      target = into.dataset();
    }
    add.at(static_cast<std::size_t>(target)).push_back({z, a, origin});
  }
  RouteCounts counts(datasets_.size(), 0);
  for (std::size_t j = 0; j < add.size(); ++j) {
    counts[j] = add[j].size();
    addPoints(static_cast<int>(j), add[j]);
  }
  return counts;
}

std::vector<Act> Learner::correctedActions(const std::vector<TraceStep>& trace, const FeedbackItem& item) const {
  if (trace.empty()) throw std::invalid_argument("feedback on an empty execution");
  if (item.first < 0 || item.last < item.first || item.last >= static_cast<int>(trace.size()))
    throw std::invalid_argument("feedback segment [" + std::to_string(item.first) + ", " + std::to_string(item.last) +
                                "] is outside the execution's 0.." + std::to_string(trace.size() - 1));
  if (!item.credit && !validOperator(item.op, item.param))
    throw std::invalid_argument("invalid advice-operator " + std::to_string(item.op) + "/" + std::to_string(item.param));
  std::vector<Act> out;
  out.reserve(static_cast<std::size_t>(item.last - item.first + 1));
  const int span = item.last - item.first;
  for (int i = item.first; i <= item.last; ++i) {
    const Act& a = trace[static_cast<std::size_t>(i)].a;
    if (item.credit) {
      out.push_back(a);
    } else {
      // The incremental operators ramp from the segment's first step (0) to its last (1).
      const double progress = span > 0 ? static_cast<double>(i - item.first) / span : 1.0;
      out.push_back(applyOperator(item.op, item.param, a, progress, cfg_.operators, cfg_.limits));
    }
  }
  return out;
}

RouteCounts Learner::applyFeedback(const std::vector<TraceStep>& trace, const FeedbackItem& item, int phase,
                                   int run_id) {
  const std::vector<Act> corrected = correctedActions(trace, item);
  const Origin origin = item.credit ? Origin{OriginKind::Credit, -1, -1, run_id}
                                    : Origin{OriginKind::Operator, item.op, item.param, run_id};
  RouteCounts counts(datasets_.size(), 0);
  std::vector<std::vector<DataPoint>> add(datasets_.size());
  for (int i = item.first; i <= item.last; ++i) {
    const TraceStep& st = trace[static_cast<std::size_t>(i)];
    if (st.selected < 0 || st.selected >= datasetCount()) continue;
    const int target = routeTarget(st.selected, st.strong, primitiveCount(), phase);
    add[static_cast<std::size_t>(target)].push_back({st.z, corrected[static_cast<std::size_t>(i - item.first)], origin});
    ++counts[static_cast<std::size_t>(target)];
  }
  for (std::size_t j = 0; j < add.size(); ++j) addPoints(static_cast<int>(j), add[j]);
  return counts;
}

std::size_t Learner::removeDemonstration(int demo_id) {
  std::size_t n = 0;
  for (std::size_t j = 0; j < datasets_.size(); ++j) {
    const std::size_t k = datasets_[j].removeRun(OriginKind::Demo, demo_id);
    if (k > 0) changed(j);
    n += k;
  }
  return n;
}

std::size_t Learner::removeFeedback(int run) {
  std::size_t n = 0;
  for (std::size_t j = 0; j < datasets_.size(); ++j) {
    const std::size_t k = datasets_[j].removeRun(OriginKind::Credit, run) + datasets_[j].removeRun(OriginKind::Operator, run);
    if (k > 0) changed(j);
    n += k;
  }
  return n;
}

bool Learner::stale(PolicyId p) const {
  if (!p.isScaffold()) return stale_.at(static_cast<std::size_t>(p.dataset())) != 0;
  if (selection_stale_) return true;
  for (char s : stale_)
    if (s) return true;
  return false;
}

void Learner::requireFresh(PolicyId p) const {
  if (stale(p)) throw StalePolicy("the " + policyName(p) + " policy is out of date with its data: update() the learner first");
}

namespace {
// Whether a bandwidth tuned at `tuned_at` points is due for re-tuning at n points.
bool retuneDue(std::size_t n, std::size_t tuned_at, double growth) {
  return tuned_at == 0 || static_cast<double>(n) >= (1.0 + growth) * static_cast<double>(tuned_at) ||
         static_cast<double>(n) <= static_cast<double>(tuned_at) / (1.0 + growth);
}
// A tune's share of what is left of an update's budget (a search's max_work; 0: no budget).
double shareOf(double tune_budget, double left, int tunes_left) {
  if (tune_budget <= 0) return 0;
  return std::max(1.0, left / std::max(1, tunes_left));  // 1: only the first candidate
}
}  // namespace

bool Learner::tuneDue(std::size_t j) const {
  const BandwidthState& b = bw_[j];
  const std::size_t n = datasets_[j].size();
  return !b.fixed && n > 0 && retuneDue(n, b.tuned_at, cfg_.retune_growth);
}

bool Learner::selectionTuneDue() const {
  const std::size_t total = totalPoints();
  return !select_bw_.fixed && total > 0 && retuneDue(total, select_bw_.tuned_at, cfg_.retune_growth);
}

void Learner::update(const TaskControl& control) {
  budget_cut_.clear();
  int tunes = 0;
  for (std::size_t j = 0; j < datasets_.size(); ++j) tunes += stale_[j] && tuneDue(j);
  if (selection_stale_ && selectionTuneDue()) ++tunes;
  double budget = cfg_.tune_budget;
  rederiveUntuned(control);
  for (std::size_t j = 0; j < datasets_.size(); ++j) {
    if (!stale_[j]) continue;
    const bool due = tuneDue(j);
    rederive(j, control, budget, tunes);
    tunes -= due;
  }
  if (selection_stale_) rederiveSelection(control, budget);
}

// The stale datasets that need no tuning, side by side: each one's policy and support model
// depend on that dataset alone, so the threads change only the time (opening a saved session
// derives every dataset, and its kd-tree builds and copies are serial within one dataset).
// Largest first, each thread taking the next, so one large dataset does not wait behind small
// ones. Tuning ones stay in order below: they share the work budget, and each uses every thread.
void Learner::rederiveUntuned(const TaskControl& control) {
  std::vector<std::size_t> todo;
  for (std::size_t j = 0; j < datasets_.size(); ++j)
    if (stale_[j] && !tuneDue(j)) todo.push_back(j);
  std::stable_sort(todo.begin(), todo.end(),
                   [&](std::size_t a, std::size_t b) { return datasets_[a].size() > datasets_[b].size(); });
  parallelEach(todo.size(), control.threads, [&](std::size_t i) {
    double unused = 0;
    rederive(todo[i], control, unused, 0);
  });
}

std::string Learner::budgetNote() const {
  if (budget_cut_.empty()) return {};
  std::string names;
  const std::size_t n = budget_cut_.size(), shown = n <= 4 ? n : 3;
  for (std::size_t i = 0; i < shown; ++i) names += (i ? ", " : "") + budget_cut_[i];
  if (shown < n) names += " and " + std::to_string(n - shown) + " more";
  char budget[32];
  std::snprintf(budget, sizeof budget, "%.3g", cfg_.tune_budget);
  return "tuning stopped at its work budget (" + std::string(budget) + " kernel evaluations) for " + names +
         "; the best bandwidths found within it are used, and saving the session keeps them";
}

void Learner::update(PolicyId p, const TaskControl& control) {
  if (p.isScaffold()) return update(control);
  budget_cut_.clear();
  const auto j = static_cast<std::size_t>(p.dataset());
  double budget = cfg_.tune_budget;
  if (stale_.at(j)) rederive(j, control, budget, 1);
}

void Learner::rederive(std::size_t u, const TaskControl& control, double& budget, int tunes_left) {
  const Dataset& d = datasets_[u];
  BandwidthState& b = bw_[u];
  const std::size_t n = d.size();
  if (tuneDue(u)) {
    // A re-tune refines the bandwidth tuned before (a warm start); the first tune searches afresh.
    TuningConfig tc = cfg_.tuning;
    tc.max_work = shareOf(cfg_.tune_budget, budget, tunes_left);
    TuningStats st;
    b.s = tuneRegression(d, tc, control, b.tuned_at > 0 ? &b.s : nullptr, &st);
    b.tuned_at = n;
    budget -= st.work;
    if (st.budget_hit) budget_cut_.push_back(datasets_[u].name);
  }
  lwl_[u].build(d, b.s);
  support_[u] = fitSupport(nearestNeighbourDistances(lwl_[u].observations(), b.s), cfg_.support);
  select_Z_[u] = lwl_[u].observations();
  sorted_[u] = SortedRows(select_Z_[u], SortedRows::narrowestColumn(select_Z_[u], select_bw_.s));
  stale_[u] = 0;
}

void Learner::rederiveSelection(const TaskControl& control, double& budget) {
  std::vector<const Dataset*> ds;
  for (const auto& d : datasets_) ds.push_back(&d);
  BandwidthState& b = select_bw_;
  if (selectionTuneDue()) {
    TuningConfig tc = cfg_.tuning;
    tc.max_work = shareOf(cfg_.tune_budget, budget, 1);
    TuningStats st;
    b.s = tuneClassification(ds, cfg_.k_select, tc, control, b.tuned_at > 0 ? &b.s : nullptr, &st);
    b.tuned_at = totalPoints();
    budget -= st.work;
    if (st.budget_hit) budget_cut_.push_back(kScaffoldPolicyName);
  }
  // The sorted column was chosen under the metric before; a new one may narrow more.
  for (std::size_t u = 0; u < select_Z_.size(); ++u) {
    const int c = SortedRows::narrowestColumn(select_Z_[u], b.s);
    if (c != sorted_[u].column()) sorted_[u] = SortedRows(select_Z_[u], c);
  }
  selection_stale_ = false;
}

PolicyOutput Learner::predict(int j, const Obs& z) const {
  const auto u = static_cast<std::size_t>(j);
  if (stale_.at(u)) requireFresh(PolicyId::dataset(j));
  PolicyOutput out;
  const LwlPrediction p = lwl_[u].predict(z);
  out.a = cfg_.limits.clamp(p.a);
  out.selected = j;
  out.nn_distance = p.nn_distance;
  out.strong = support_[u].strong(p.nn_distance);
  out.support_level = support_[u].level(p.nn_distance);
  return out;
}

PolicyOutput Learner::predict(PolicyId p, const Obs& z, SelectionHint* hint) const {
  return p.isScaffold() ? scaffold(z, hint) : predict(p.dataset(), z);
}

int Learner::select(const Obs& z, std::vector<double>* log_weights, SelectionHint* hint) const {
  requireFresh(PolicyId::scaffold());
  std::vector<const ObsMatrix*> ptrs;
  ptrs.reserve(select_Z_.size());
  for (const auto& m : select_Z_) ptrs.push_back(&m);
  std::vector<const SortedRows*> sorted;
  if (hint) {
    sorted.reserve(sorted_.size());
    for (const auto& r : sorted_) sorted.push_back(&r);
  }
  return selectDataset(ptrs, z, select_bw_.s, cfg_.k_select, log_weights, hint, hint ? &sorted : nullptr);
}

PolicyOutput Learner::scaffold(const Obs& z, SelectionHint* hint) const {
  const int j = select(z, nullptr, hint);
  if (j < 0) return {};
  return predict(j, z);
}

}  // namespace scaffold::core
