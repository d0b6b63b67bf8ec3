#include "core/sorted_rows.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace scaffold::core {

SortedRows::SortedRows(const ObsMatrix& Z, int column) {
  if (column < 0 || column >= kObsDim) return;
  column_ = column;
  const auto n = static_cast<std::size_t>(Z.rows());
  stored_.resize(n);
  std::iota(stored_.begin(), stored_.end(), std::size_t{0});
  const auto key = [&](std::size_t r) { return Z(static_cast<Eigen::Index>(r), column); };
  const auto numbers_end =
      std::stable_partition(stored_.begin(), stored_.end(), [&](std::size_t r) { return !std::isnan(key(r)); });
  numbers_ = static_cast<std::size_t>(numbers_end - stored_.begin());
  std::stable_sort(stored_.begin(), numbers_end, [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  sorted_.resize(Z.rows(), kObsDim);
  for (std::size_t i = 0; i < n; ++i) sorted_.row(static_cast<Eigen::Index>(i)) = Z.row(static_cast<Eigen::Index>(stored_[i]));
}

int SortedRows::narrowestColumn(const ObsMatrix& Z, const InvBandwidth& s) {
  if (Z.rows() < 2) return -1;
  int best = -1;
  double best_spread = 0;
  for (int c = 0; c < kObsDim; ++c) {
    const auto col = Z.col(c).array();
    const double mean = col.mean(), var = (col - mean).square().mean();
    const double spread = s[c] * var;
    if (std::isfinite(spread) && spread > best_spread) best_spread = spread, best = c;
  }
  return best;
}

bool SortedRows::windowExact(double s_c, double bound) {
  // 2^-960: every product and square below stays a normal number, so each rounding is relative
  // (at most 2^-53), which the window's relative margins cover many times over.
  constexpr double kLow = 0x1p-960, kHigh = 0x1p960;
  const double r = bound / s_c;
  return s_c >= kLow && s_c <= kHigh && bound >= kLow && bound <= kHigh && r >= kLow && r <= kHigh;
}

std::pair<std::size_t, std::size_t> SortedRows::window(double q_c, double s_c, double bound) const {
  // |z_c - q_c| <= sqrt(bound / s_c), widened by a relative 1e-6, far beyond every rounding in
  // the kernel's term and in this half width (windowExact: all of them relative); and by
  // |q_c| * 1e-12 for the rounding of z_c - q_c when q_c is large beside the half width.
  const double half = std::sqrt(bound / s_c) * (1 + 1e-6);
  const double lo_v = q_c - half - std::abs(q_c) * 1e-12;
  const double hi_v = q_c + half + std::abs(q_c) * 1e-12;
  const double* col = sorted_.col(column_).data();
  const double* lo = std::lower_bound(col, col + numbers_, lo_v);
  const double* hi = std::upper_bound(lo, col + numbers_, hi_v);
  return {static_cast<std::size_t>(lo - col), static_cast<std::size_t>(hi - col)};
}

kernel::Columns SortedRows::columns(std::size_t lo, std::size_t hi) const {
  kernel::Columns c;
  c.n = hi - lo;
  for (int k = 0; k < kObsDim; ++k) c.z[k] = sorted_.col(k).data() + lo;
  for (int k = 0; k < kActDim; ++k) c.a[k] = nullptr;
  return c;
}

}  // namespace scaffold::core
