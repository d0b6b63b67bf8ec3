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
// The k smallest distances from z to the rows of Z below `bound` (finite), by a window of
// sorted's rows: every row below the bound lies in it. false when fewer than k lie below it.
bool smallestInWindow(const SortedRows& sorted, const Obs& z, const InvBandwidth& s, int k, double bound, double* best,
                      std::vector<std::size_t>& rows) {
  const int c = sorted.column();
  const auto [lo, hi] = sorted.window(z[c], s[c], bound);
  std::size_t found[64];
  const int m = kernel::smallestK(sorted.columns(lo, hi), z.data(), s.data(), k, best, 0, 0, bound, found);
  // Had fewer than k window rows been below the bound, the kernel searched the window again
  // without it, and its k-th smallest is then at or above the bound.
  if (m < k || !(best[m - 1] < bound)) return false;
  rows.resize(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) rows[static_cast<std::size_t>(j)] = sorted.storedRow(lo + found[j]);
  return true;
}

// selectionLogWeight, starting from the rows a previous query found nearest (rows), which it
// then replaces with this query's. Their distances, computed here in another order than the
// kernel's, are within a relative 1e-15 of its values; the bound's 1e-9 margin keeps every one
// of them below it, so at least k rows lie under the bound whenever k distinct rows are
// hinted (otherwise the kernel searches again without the bound).
double hintedLogWeight(const ObsMatrix& Z, const SortedRows* sorted, const Obs& z, const InvBandwidth& s, int k,
                       std::vector<std::size_t>& rows) {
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
  if (sorted && sorted->column() >= 0 && sorted->rows() == n && SortedRows::windowExact(s[sorted->column()], bound) &&
      smallestInWindow(*sorted, z, s, k, bound, best, rows))
    return logSumExpSorted(best, static_cast<int>(rows.size()));
  std::size_t found[64];
  const int m = kernel::smallestK(columnsOf(Z, nullptr), z.data(), s.data(), k, best, 0, 0, bound, found);
  rows.assign(found, found + m);
  return logSumExpSorted(best, m);
}
}  // namespace

int selectDataset(const std::vector<const ObsMatrix*>& datasets, const Obs& z, const InvBandwidth& s, int k,
                  std::vector<double>* log_weights, SelectionHint* hint, const std::vector<const SortedRows*>* sorted) {
  int best = -1;
  double best_w = -std::numeric_limits<double>::infinity();
  if (log_weights) log_weights->assign(datasets.size(), -std::numeric_limits<double>::infinity());
  if (hint) hint->rows.resize(datasets.size());
  for (std::size_t j = 0; j < datasets.size(); ++j) {
    if (!datasets[j] || datasets[j]->rows() == 0) continue;
    const SortedRows* sj = sorted && j < sorted->size() ? (*sorted)[j] : nullptr;
    const double w = hint ? hintedLogWeight(*datasets[j], sj, z, s, std::clamp(k, 1, 64), hint->rows[j])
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
