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
// factor once, each within [1e-2, 1e2]: at most 1e12 * 1e6 * (1e2)^(8 * 2) = 1e50.
//
// Tuning cost: a session whose bandwidths are absent (or stale) is re-tuned when it is opened.
// One tuning evaluates |global grid| + sweeps * 6 * |dim factors| candidate bandwidths, each a
// cross-validation over at most tune_max_points points (cost ~ points^2), for each of the 2N
// datasets and for selection. The limits below bound that work; docs/reliability.md gives the
// measured worst case (every setting at its limit, 16 primitives).
#pragma once
#include <cstddef>

namespace scaffold::core {

constexpr double kMaxAbsValue = 1e6;  // |v|, |omega|, |a..d|, |target_v|, |target_omega|
constexpr double kMinInvBandwidth = 1e-100;
constexpr double kMaxInvBandwidth = 1e100;

struct TuningSettingLimits {
  static constexpr int kMinFolds = 2, kMaxFolds = 100;
  static constexpr std::size_t kMinPoints = 10, kMaxPoints = 2000;
  static constexpr std::size_t kMaxGridValues = 16;
  static constexpr double kMinGridValue = 1e-6, kMaxGridValue = 1e6;
  static constexpr std::size_t kMaxDimFactors = 8;
  static constexpr double kMinDimFactor = 1e-2, kMaxDimFactor = 1e2;
  static constexpr int kMaxSweeps = 2;
  static constexpr int kMaxKSelect = 64;  // the selection kernel sums at most 64 values
};

}  // namespace scaffold::core
