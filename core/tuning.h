// Cross-validated inverse bandwidths (diagonal of Sigma^-1).
//
// Regression (one per dataset): minimise the 10-fold cross-validated squared action error,
// each action dimension divided by its variance so that v and omega count alike.
// Classification (one shared by all datasets, for primitive selection): minimise the
// 10-fold cross-validated error of the k-largest-kernel-sum classifier that labels a point
// with the dataset it belongs to.
//
// Folds are contiguous blocks of each dataset in recording order, so that a held-out point's
// immediate time neighbours are held out with it (random folds would reward bandwidths that
// only interpolate between consecutive timesteps). A large dataset is cross-validated on at
// most `max_points` evenly strided held-out points, each predicted from every point outside its
// fold: the bandwidth is chosen for the density of the data the policy will predict from.
//
// Search, in log space: s = base * m, base_k = 1 / variance of dimension k (1 where the
// variance is 0), every m_k within [min_factor, max_factor]. First a common factor m over
// `global_grid`; then a pattern search: for each step f of `dim_factors` (coarse to fine;
// f and 1/f are the same step) it tries multiplying one dimension, or all dimensions together,
// by f and by 1/f, keeps strict improvements, and sweeps until none is found (at most `sweeps`
// times). The common direction lets correlated dimensions move together, which coordinate
// steps alone cannot. A re-tune (the data grew) starts from the previous bandwidth instead of
// the grid and refines it with the steps of at most x2: a working policy moves only as far as
// the new evidence takes it. Deterministic.
#pragma once
#include <atomic>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/dataset.h"
#include "core/lwl.h"

namespace scaffold::core {

struct TuningConfig {
  int folds = 10;
  std::size_t max_points = 1000;        // held-out points per cross-validation (evenly strided)
  std::size_t max_train_points = 20000;  // larger datasets are cross-validated on a strided subset
  std::vector<double> global_grid = {0.0625, 0.125, 0.25, 0.5, 1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096};
  std::vector<double> dim_factors = {4.0, 2.0, 1.4142135623730951};
  int sweeps = 10;
  // Bounds of each dimension's factor: a kernel never wider than 4 standard deviations of its
  // feature (1/16), so no feature of z is switched off; and never narrower than 1/256 of one.
  double min_factor = 0.0625, max_factor = 65536;
  bool common_direction = true;  // the pattern search also scales all dimensions together
  // Work budget of one search, in kernel evaluations (a held-out point against a training
  // point); 0: none. A candidate that would take the search past it is not evaluated: the
  // search ends with the best bandwidth found. Counted, not timed, so it is deterministic.
  double max_work = 0;
  bool operator==(const TuningConfig&) const = default;
};

// What a search spent, for a caller that reports or shares a budget.
struct TuningStats {
  double work = 0;          // kernel evaluations
  int candidates = 0;       // bandwidths cross-validated
  bool budget_hit = false;  // a candidate was left out for the budget
  int stopped_early = 0;    // candidates whose cross-validation stopped once it could not win
};

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

// Runtime knobs of a long computation (tuning, re-derivation): how many threads it may use
// and a flag that cancels it. Not settings: never saved with a session, never compared.
struct TaskControl {
  int threads = 0;                           // 0: all hardware threads
  const std::atomic<bool>* cancel = nullptr;  // checked between candidates; set: throw Cancelled
  void check() const {
    if (cancel && cancel->load()) throw Cancelled();
  }
};

InvBandwidth baseInvBandwidth(const ObsMatrix& Z);

inline constexpr double kNoBound = std::numeric_limits<double>::infinity();

// Mean over held-out points of sum_k (a_pred_k - a_k)^2 / var_k. With max_queries > 0 only every
// stride-th row is held out (at most max_queries of them); each is predicted from all rows
// outside its fold.
//
// `bound`: the caller only wants to know whether the error is below it. The held-out errors
// are non-negative, so once those computed so far already reach the bound the rest cannot
// bring the mean under it: the evaluation stops and returns +inf. An error below the bound is
// always computed whole and is the same value, to the bit, as with no bound.
double cvRegressionError(const ObsMatrix& Z, const ActMatrix& A, const InvBandwidth& s, int folds, int threads = 1,
                         std::size_t max_queries = 0, double bound = kNoBound);
// start: the bandwidth to refine (a re-tune after the data grew), or null for a fresh search.
InvBandwidth tuneRegression(const Dataset& d, const TuningConfig& cfg, const TaskControl& control = {},
                            const InvBandwidth* start = nullptr, TuningStats* stats = nullptr);

// Fraction of held-out points whose top-k kernel sum is largest for another dataset. `bound`
// as for cvRegressionError: +inf once the misclassified points counted so far reach it.
double cvClassificationError(const std::vector<ObsMatrix>& classes, const InvBandwidth& s, int k, int folds,
                             int threads = 1, double bound = kNoBound);
InvBandwidth tuneClassification(const std::vector<const Dataset*>& datasets, int k, const TuningConfig& cfg,
                                const TaskControl& control = {}, const InvBandwidth* start = nullptr,
                                TuningStats* stats = nullptr);

// Every `stride`-th row so that at most max_points remain (all rows if fewer).
ObsMatrix subsampleRows(const ObsMatrix& Z, std::size_t max_points);
ActMatrix subsampleRows(const ActMatrix& A, std::size_t max_points);

}  // namespace scaffold::core
