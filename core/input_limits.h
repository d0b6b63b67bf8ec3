// The ranges every way in accepts: CSV import, predict queries, session files and the
// workstation all check against these, so an import never writes a session that cannot be
// opened and nothing accepted can make a derived value non-finite.
//
// Why these bounds keep everything finite: with every observation and action value within
// +-kMaxAbsValue, a squared difference is at most 4e12; with inverse bandwidths within
// [kMinInvBandwidth, kMaxInvBandwidth] a scaled squared distance is at most 6 * 1e100 * 4e12
// = 2.4e113, far below the largest double (1.8e308), so LWL weights, nearest-neighbour
// distances, support thresholds and selection weights stay finite. Tuning keeps inside the
// bandwidth range: its base 1/variance lies in [1e-12, 1e12] (or is 1), one global factor is
// within [1e-6, 1e6], and each sweep multiplies a dimension by at most every per-dimension
// factor once, each within [1e-2, 1e2]; the candidate limit below allows at most 10 such
// factors per dimension (6 * sweeps * factors <= 63): at most 1e12 * 1e6 * (1e2)^10 = 1e38.
//
// Tuning cost: a session whose bandwidths are absent (or stale) is re-tuned when it is opened.
// One tuning tries at most |global grid| + |dim factors| * sweeps * 14 candidate bandwidths,
// each a cross-validation of at most tune_max_points held-out points against at most
// tune_max_train_points, for each of the 2N datasets and for selection (whose cost grows with
// k_select). The limits below bound each setting; what bounds their product, and so the time
// of opening any accepted session, is the learner's work budget per update
// (LearnerConfig::tune_budget): 16 primitives (32 datasets of 6,218 random points) with every
// setting at its limit open in 4.3-4.9 s on the project's 2-core machine (docs/reliability.md).
// Beyond a limit a session is refused naming the setting.
#pragma once
#include <cstddef>

namespace scaffold::core {

constexpr double kMaxAbsValue = 1e6;  // |v|, |omega|, |a..d|, |target_v|, |target_omega|
constexpr double kMinInvBandwidth = 1e-100;
constexpr double kMaxInvBandwidth = 1e100;

struct TuningSettingLimits {
  static constexpr int kMinFolds = 2, kMaxFolds = 100;
  static constexpr std::size_t kMinPoints = 10, kMaxPoints = 1000;
  // |global grid| + |dim factors| * sweeps * 2 * (6 + 1): the pattern search's most evaluations
  // (each step tried up and down on every dimension and on all together, once per sweep).
  static constexpr std::size_t kMaxCandidates = 448;
  static constexpr std::size_t kMaxTrainPoints = 20000;  // tune_max_train_points
  static constexpr double kMinFactor = 1e-6, kMaxFactor = 1e6;  // tune_min_factor, tune_max_factor
  static constexpr std::size_t kMaxGridValues = 64;
  static constexpr double kMinGridValue = 1e-6, kMaxGridValue = 1e6;
  static constexpr std::size_t kMaxDimFactors = 10;
  static constexpr double kMinDimFactor = 1e-2, kMaxDimFactor = 1e2;
  static constexpr int kMaxSweeps = 10;
  static constexpr int kMaxKSelect = 16;
};

}  // namespace scaffold::core
