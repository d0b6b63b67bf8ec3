#include "core/selection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scaffold::core {

double selectionLogWeight(const ObsMatrix& Z, const Obs& z, const InvBandwidth& s, int k, Eigen::ArrayXd& d) {
  if (Z.rows() == 0) return -std::numeric_limits<double>::infinity();
  scaledSquaredDistances(Z, z, s, d);
  const auto kk = static_cast<std::ptrdiff_t>(std::min<Eigen::Index>(k, d.size()));
  double* b = d.data();
  std::partial_sort(b, b + kk, b + d.size());
  double sum = 0;
  for (std::ptrdiff_t j = 0; j < kk; ++j) sum += std::exp(b[0] - b[j]);
  return -b[0] + std::log(sum);
}

int selectDataset(const std::vector<const ObsMatrix*>& datasets, const Obs& z, const InvBandwidth& s, int k,
                  std::vector<double>* log_weights) {
  Eigen::ArrayXd scratch;
  int best = -1;
  double best_w = -std::numeric_limits<double>::infinity();
  if (log_weights) log_weights->assign(datasets.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < datasets.size(); ++j) {
    if (!datasets[j] || datasets[j]->rows() == 0) continue;
    const double w = selectionLogWeight(*datasets[j], z, s, k, scratch);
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
