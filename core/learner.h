// The FPS learner: 2N datasets (N primitives, then their N feedback datasets), the policies
// derived from them, primitive selection and the routing of feedback (paper section 3).
//
// The learner owns its data and the policies derived from it, and knows which derived
// policies are stale: a change to dataset j makes policy j and the selection stale; a set
// bandwidth makes its policy stale. update() re-derives what is stale, explicitly (it may
// take seconds: re-tuning); nothing is re-derived on the side. Predicting from a stale policy
// throws StalePolicy, so a prediction always reflects the data.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/dataset.h"
#include "core/lwl.h"
#include "core/operators.h"
#include "core/selection.h"
#include "core/support.h"
#include "core/trace.h"
#include "core/tuning.h"

namespace scaffold::core {

struct LearnerConfig {
  SupportConfig support;
  TuningConfig tuning;
  int k_select = 5;             // k largest kernel values summed for selection
  double retune_growth = 0.25;  // re-tune a bandwidth when its dataset grew by this fraction
  // Kernel evaluations that one update() may spend on tuning, shared in order by the tunes it
  // runs (each may use what is left divided by the tunes still to run). It bounds the time
  // of opening any accepted session that must be tuned (about 10 s on the project's 2-core
  // machine); the protocol's updates stay well below it. See docs/session-format.md.
  double tune_budget = 4e9;  // <= 0: no budget
  Limits limits;
  OperatorAmounts operators;
  bool operator==(const LearnerConfig&) const = default;
};

// Inverse bandwidth of one dataset (or of selection) and when it was tuned.
struct BandwidthState {
  InvBandwidth s = InvBandwidth::Ones();
  std::size_t tuned_at = 0;  // dataset size at the last tuning; 0: never tuned
  bool fixed = false;        // set by the user: never re-tuned
  bool operator==(const BandwidthState&) const = default;
};

// Which policy acts: one dataset's, or the scaffolded policy (selection among every
// non-empty dataset, then the selected dataset's prediction).
class PolicyId {
 public:
  static PolicyId scaffold() { return PolicyId(-1); }
  static PolicyId dataset(int j);  // j >= 0, else std::invalid_argument
  bool isScaffold() const { return j_ < 0; }
  int dataset() const;  // the dataset index; std::logic_error for the scaffolded policy
  bool operator==(const PolicyId&) const = default;

 private:
  explicit PolicyId(int j) : j_(j) {}
  int j_;
};
inline constexpr const char* kScaffoldPolicyName = "scaffold";

struct PolicyOutput {
  Act a = Act::Zero();  // clamped to the limits
  int selected = -1;    // the dataset that predicted a; -1 when no dataset has data
  double nn_distance = 0;
  bool strong = false;
  int support_level = 0;
};

// Thrown by a prediction from a policy whose data changed since its last update().
struct StalePolicy : std::logic_error {
  using std::logic_error::logic_error;
};

class Learner {
 public:
  Learner(std::vector<std::string> primitives, LearnerConfig cfg);

  int primitiveCount() const { return static_cast<int>(primitives_.size()); }
  int datasetCount() const { return static_cast<int>(datasets_.size()); }
  const std::vector<std::string>& primitives() const { return primitives_; }
  // "left", ..., then "left.feedback", ...; -1 if unknown.
  int indexOf(const std::string& name) const;
  // A dataset's name, or "scaffold"; and back (false for an unknown name).
  std::string policyName(PolicyId p) const;
  bool policyNamed(const std::string& name, PolicyId& p) const;
  const Dataset& dataset(int j) const { return datasets_.at(static_cast<std::size_t>(j)); }
  const BandwidthState& bandwidth(int j) const { return bw_.at(static_cast<std::size_t>(j)); }
  const BandwidthState& selectionBandwidth() const { return select_bw_; }
  const SupportModel& support(int j) const { return support_.at(static_cast<std::size_t>(j)); }
  const LwlModel& model(int j) const { return lwl_.at(static_cast<std::size_t>(j)); }
  const LearnerConfig& config() const { return cfg_; }
  std::size_t totalPoints() const;
  // A dataset policy has data when its dataset has points; the scaffolded policy when any has.
  bool hasData(PolicyId p) const;
  // Whether the scaffolded policy can select primitive j: selection chooses among all 2N
  // datasets, so its own dataset or its feedback set has points.
  bool selectable(int primitive) const;

  // ---- data (each change makes the policies that depend on it stale) ----
  void setDataset(int j, Dataset d);  // keeps the slot's name
  void setBandwidth(int j, BandwidthState b);
  void setSelectionBandwidth(BandwidthState b);
  void addPoints(int j, const std::vector<DataPoint>& pts);

  // A demonstration's steps as points with origin (Demo, run = demo_id): all into dataset j
  // for `into` = dataset(j), or, for the scaffolded policy, each routed as FPS routes
  // feedback (section 3.3.2): by the dataset the scaffolded policy selects at the step and
  // that prediction's support (so the policies must be up to date). Steps where no dataset
  // can be selected (all empty) are skipped. Returns the counts per dataset.
  RouteCounts addDemonstration(const std::vector<TraceStep>& trace, PolicyId into, int demo_id);
  // Points a teacher gave on a practice run: for each (step index, action), the step's z with
  // that action and `origin` (Label or Intervention, run = the practice run's id), placed as a
  // demonstration's steps are (see addDemonstration). std::invalid_argument for a step outside
  // the trace.
  RouteCounts addTeacherPoints(const std::vector<TraceStep>& trace, const std::vector<std::pair<int, Act>>& given,
                               PolicyId into, Origin origin);
  // Makes the points of one feedback item from an execution trace and adds each to the
  // dataset the routing rule picks (phase 1: the dataset that predicted it). Steps without a
  // predicting dataset (teleoperation) are skipped. Returns the counts per dataset.
  RouteCounts applyFeedback(const std::vector<TraceStep>& trace, const FeedbackItem& item, int phase, int run_id);
  // The actions of the item's segment [first, last] after the correction: as executed for
  // credit, else the advice-operator applied with the ramp's progress along the segment.
  // Throws std::invalid_argument for a segment outside the trace or an invalid operator.
  std::vector<Act> correctedActions(const std::vector<TraceStep>& trace, const FeedbackItem& item) const;
  // Removes the points of demonstration `demo_id` from every dataset; returns how many.
  std::size_t removeDemonstration(int demo_id);
  // Removes the feedback points (credit and advice-operators) made from practice run `run`
  // from every dataset; returns how many.
  std::size_t removeFeedback(int run);

  // ---- derived policies ----
  bool stale(PolicyId p) const;  // whether predicting from p needs update() first
  // Re-derives every stale dataset policy, then the selection if it is stale. A dataset
  // policy is re-derived by re-tuning its bandwidth if due (see retune_growth), rebuilding the
  // regression model and the support model; the selection by re-tuning the shared
  // classification bandwidth when the datasets grew enough. Throws Cancelled when
  // control.cancel is set (what was re-derived before stays so; the rest stays stale).
  void update(const TaskControl& control = {});
  // Only what policy p needs: a dataset policy alone (phase 1 practice on one primitive), or
  // everything for the scaffolded policy.
  void update(PolicyId p, const TaskControl& control = {});

  // Names of the tunes that the last update() cut short at the work budget ("scaffold" for
  // selection); empty when every search ran to its end.
  const std::vector<std::string>& budgetCutTunes() const { return budget_cut_; }
  // A sentence for the user about budgetCutTunes(); empty when it is empty.
  std::string budgetNote() const;

  PolicyOutput predict(int j, const Obs& z) const;
  // hint: the caller's record of the previous query's selection, for one execution; it makes
  // the next selection cheaper, never different (SelectionHint).
  PolicyOutput predict(PolicyId p, const Obs& z, SelectionHint* hint = nullptr) const;
  // Selection among every non-empty dataset (phase 2, or phase 1 with several primitives).
  int select(const Obs& z, std::vector<double>* log_weights = nullptr, SelectionHint* hint = nullptr) const;
  PolicyOutput scaffold(const Obs& z, SelectionHint* hint = nullptr) const;

 private:
  // budget: what is left of the update's tuning budget; a tune takes its share (divided among
  // tunes_left) and subtracts what it spent.
  void rederiveUntuned(const TaskControl& control);
  void rederive(std::size_t j, const TaskControl& control, double& budget, int tunes_left);
  void rederiveSelection(const TaskControl& control, double& budget);
  bool tuneDue(std::size_t j) const;
  bool selectionTuneDue() const;
  void changed(std::size_t j);  // dataset j's data changed
  void requireFresh(PolicyId p) const;

  std::vector<std::string> primitives_;
  LearnerConfig cfg_;
  std::vector<Dataset> datasets_;
  std::vector<BandwidthState> bw_;
  BandwidthState select_bw_;
  std::vector<LwlModel> lwl_;
  std::vector<SupportModel> support_;
  std::vector<ObsMatrix> select_Z_;  // observations per dataset, for selection
  std::vector<SortedRows> sorted_;   // the same sorted by a column, for hinted selection
  std::vector<char> stale_;          // per dataset policy
  bool selection_stale_ = false;
  std::vector<std::string> budget_cut_;
};

}  // namespace scaffold::core
