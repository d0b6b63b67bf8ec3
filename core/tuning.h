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
// only interpolate between consecutive timesteps).
//
// Search: s = base * m, base_k = 1 / variance of dimension k (1 where the variance is 0).
// First a common factor m over `global_grid`, then coordinate descent over each dimension's
// factor in `dim_factors`, `sweeps` times, keeping strict improvements only. Deterministic.
#pragma once
#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/dataset.h"
#include "core/lwl.h"

namespace scaffold::core {

struct TuningConfig {
  int folds = 10;
  std::size_t max_points = 1000;  // larger datasets are tuned on an evenly strided subset
  std::vector<double> global_grid = {0.0625, 0.125, 0.25, 0.5, 1, 2, 4, 8, 16, 32, 64};
  std::vector<double> dim_factors = {0.25, 0.5, 2.0, 4.0};
  int sweeps = 1;
  bool operator==(const TuningConfig&) const = default;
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

// Mean over held-out points of sum_k (a_pred_k - a_k)^2 / var_k.
double cvRegressionError(const ObsMatrix& Z, const ActMatrix& A, const InvBandwidth& s, int folds, int threads = 1);
InvBandwidth tuneRegression(const Dataset& d, const TuningConfig& cfg, const TaskControl& control = {});

// Fraction of held-out points whose top-k kernel sum is largest for another dataset.
double cvClassificationError(const std::vector<ObsMatrix>& classes, const InvBandwidth& s, int k, int folds,
                             int threads = 1);
InvBandwidth tuneClassification(const std::vector<const Dataset*>& datasets, int k, const TuningConfig& cfg,
                                const TaskControl& control = {});

// Every `stride`-th row so that at most max_points remain (all rows if fewer).
ObsMatrix subsampleRows(const ObsMatrix& Z, std::size_t max_points);
ActMatrix subsampleRows(const ActMatrix& A, std::size_t max_points);

}  // namespace scaffold::core
