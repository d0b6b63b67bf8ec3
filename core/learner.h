// The FPS learner: 2N datasets (N primitives, then their N feedback datasets), the policies
// derived from them, primitive selection and the routing of feedback (paper section 3).
#pragma once
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/lwl.h"
#include "core/operators.h"
#include "core/support.h"
#include "core/trace.h"
#include "core/tuning.h"

namespace scaffold::core {

struct LearnerConfig {
  SupportConfig support;
  TuningConfig tuning;
  int k_select = 5;             // k largest kernel values summed for selection
  double retune_growth = 0.25;  // re-tune a bandwidth when its dataset grew by this fraction
  Limits limits;
  OperatorAmounts operators;
  bool operator==(const LearnerConfig& o) const;
};

// Inverse bandwidth of one dataset (or of selection) and when it was tuned.
struct BandwidthState {
  InvBandwidth s = InvBandwidth::Ones();
  std::size_t tuned_at = 0;  // dataset size at the last tuning; 0: never tuned
  bool fixed = false;        // set by the user: never re-tuned
  bool operator==(const BandwidthState&) const = default;
};

struct PolicyOutput {
  Act a = Act::Zero();  // clamped to the limits
  int dataset = -1;
  double nn_distance = 0;
  bool strong = false;
  int support_level = 0;
};

// Where the points of one feedback item went: count per dataset index.
using RouteCounts = std::vector<std::size_t>;

class Learner {
 public:
  Learner(std::vector<std::string> primitives, LearnerConfig cfg);

  int primitiveCount() const { return static_cast<int>(primitives_.size()); }
  int datasetCount() const { return static_cast<int>(datasets_.size()); }
  const std::vector<std::string>& primitives() const { return primitives_; }
  // "left", ..., then "left.feedback", ...; -1 if unknown.
  int indexOf(const std::string& name) const;
  const Dataset& dataset(int j) const { return datasets_.at(static_cast<std::size_t>(j)); }
  const BandwidthState& bandwidth(int j) const { return bw_.at(static_cast<std::size_t>(j)); }
  const BandwidthState& selectionBandwidth() const { return select_bw_; }
  const SupportModel& support(int j) const { return support_.at(static_cast<std::size_t>(j)); }
  const LwlModel& model(int j) const { return lwl_.at(static_cast<std::size_t>(j)); }
  const LearnerConfig& config() const { return cfg_; }
  // Re-tuning then throws core::Cancelled as soon as *flag is set (nullptr: never).
  void setCancelFlag(const std::atomic<bool>* flag) { cfg_.tuning.cancel = flag; }

  // Replaces state wholesale (session load); call rederiveAll() after.
  void setDataset(int j, Dataset d);
  void setBandwidth(int j, BandwidthState b) { bw_.at(static_cast<std::size_t>(j)) = b; }
  void setSelectionBandwidth(BandwidthState b) { select_bw_ = b; }
  void addPoints(int j, const std::vector<DataPoint>& pts);
  std::size_t removeDemo(int j, int demo_id);

  // Re-derives policy j: re-tunes its bandwidth if due (see retune_growth), rebuilds the
  // regression model and the support model. rederiveSelection re-tunes the shared
  // classification bandwidth when the datasets grew enough.
  void rederive(int j, bool force_retune = false);
  void rederiveSelection(bool force_retune = false);
  void rederiveAll(bool force_retune = false);

  PolicyOutput predict(int j, const Obs& z) const;
  // Selection among every non-empty dataset (phase 2, or phase 1 with several primitives).
  int select(const Obs& z, std::vector<double>* log_weights = nullptr) const;
  PolicyOutput scaffold(const Obs& z) const;

  // Makes the points of one feedback item from an execution trace and adds each to the
  // dataset the routing rule picks (phase 1: the dataset that predicted it). Steps without a
  // predicting dataset (teleoperation) are skipped. Returns the counts per dataset; the
  // affected policies must be re-derived afterwards (rederive).
  RouteCounts applyFeedback(const std::vector<TraceStep>& trace, const FeedbackItem& item, int phase, int run_id);

 private:
  std::vector<std::string> primitives_;
  LearnerConfig cfg_;
  std::vector<Dataset> datasets_;
  std::vector<BandwidthState> bw_;
  BandwidthState select_bw_;
  std::vector<LwlModel> lwl_;
  std::vector<SupportModel> support_;
  std::vector<ObsMatrix> select_Z_;  // observations per dataset, for selection
};

}  // namespace scaffold::core
