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

int selectDataset(const std::vector<const ObsMatrix*>& datasets, const Obs& z, const InvBandwidth& s, int k,
                  std::vector<double>* log_weights) {
  int best = -1;
  double best_w = -std::numeric_limits<double>::infinity();
  if (log_weights) log_weights->assign(datasets.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < datasets.size(); ++j) {
    if (!datasets[j] || datasets[j]->rows() == 0) continue;
    const double w = selectionLogWeight(*datasets[j], z, s, k);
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
