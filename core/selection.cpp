#include "core/selection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/lwl_kernel.h"

namespace scaffold::core {

namespace {
// log sum_j exp(-best_j) over the ascending best[0..m), shifted by the smallest.
double logSumExpSorted(const double* best, int m) {
  if (m == 0 || !std::isfinite(best[0])) return -std::numeric_limits<double>::infinity();
  double sum = 0;
  for (int j = 0; j < m; ++j) sum += std::exp(best[0] - best[j]);
  return -best[0] + std::log(sum);
}
}  // namespace

double logSumExpSmallest(const double* d, Eigen::Index n, int k) {
  constexpr int kMax = 64;
  k = std::clamp(k, 1, kMax);
  double best[kMax];
  int m = 0;  // entries held in best[], ascending
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = d[i];
    if (m == k && !(x < best[m - 1])) continue;
    int j = m < k ? m++ : m - 1;
    while (j > 0 && best[j - 1] > x) best[j] = best[j - 1], --j;
    best[j] = x;
  }
  return logSumExpSorted(best, m);
}

double logSumExpSmallest(const ObsMatrix& Z, const Obs& z, const InvBandwidth& s, int k, std::size_t skip_begin,
                         std::size_t skip_end) {
  double best[64];
  const int m = kernel::smallestK(columnsOf(Z, nullptr), z.data(), s.data(), k, best, skip_begin, skip_end);
  return logSumExpSorted(best, m);
}

double selectionLogWeight(const ObsMatrix& Z, const Obs& z, const InvBandwidth& s, int k) {
  if (Z.rows() == 0) return -std::numeric_limits<double>::infinity();
  return logSumExpSmallest(Z, z, s, k);
}

namespace {
// selectionLogWeight, starting from the rows a previous query found nearest (rows), which it
// then replaces with this query's. Their distances, computed here in another order than the
// kernel's, are within a relative 1e-15 of its values; the bound's 1e-9 margin keeps every one
// of them below it, so at least k rows lie under the bound whenever k distinct rows are
// hinted (otherwise the kernel searches again without the bound).
double hintedLogWeight(const ObsMatrix& Z, const Obs& z, const InvBandwidth& s, int k, std::vector<std::size_t>& rows) {
  const auto n = static_cast<std::size_t>(Z.rows());
  double bound = std::numeric_limits<double>::infinity();
  if (static_cast<int>(rows.size()) == k) {
    double worst = 0;
    for (std::size_t r : rows) {
      if (r >= n) {
        worst = std::numeric_limits<double>::infinity();
        break;
      }
      double d = 0;
      for (int c = 0; c < kObsDim; ++c) {
        const double t = Z(static_cast<Eigen::Index>(r), c) - z[c];
        d += s[c] * (t * t);
      }
      worst = std::max(worst, d);
    }
    bound = std::nextafter(worst * (1 + 1e-9), std::numeric_limits<double>::infinity());
  }
  double best[64];
  std::size_t found[64];
  const int m = kernel::smallestK(columnsOf(Z, nullptr), z.data(), s.data(), k, best, 0, 0, bound, found);
  rows.assign(found, found + m);
  return logSumExpSorted(best, m);
}
}  // namespace

int selectDataset(const std::vector<const ObsMatrix*>& datasets, const Obs& z, const InvBandwidth& s, int k,
                  std::vector<double>* log_weights, SelectionHint* hint) {
  int best = -1;
  double best_w = -std::numeric_limits<double>::infinity();
  if (log_weights) log_weights->assign(datasets.size(), -std::numeric_limits<double>::infinity());
  if (hint) hint->rows.resize(datasets.size());
  for (std::size_t j = 0; j < datasets.size(); ++j) {
    if (!datasets[j] || datasets[j]->rows() == 0) continue;
    const double w = hint ? hintedLogWeight(*datasets[j], z, s, std::clamp(k, 1, 64), hint->rows[j])
                          : selectionLogWeight(*datasets[j], z, s, k);
    if (log_weights) (*log_weights)[j] = w;
    if (best < 0 || w > best_w) best_w = w, best = static_cast<int>(j);
  }
  return best;
}

int routeTarget(int selected, bool strong, int n, int phase) {
  if (phase == 1 || selected < 0) return selected;
  if (selected < n) return strong ? selected : selected + n;
  return selected;
}

}  // namespace scaffold::core
