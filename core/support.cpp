#include "core/support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>

namespace scaffold::core {

namespace {
// Row-major copy of the scaled points for nanoflann.
struct ScaledCloud {
  std::vector<double> pts;  // n * kObsDim
  std::size_t n = 0;
  std::size_t kdtree_get_point_count() const { return n; }
  double kdtree_get_pt(std::size_t i, std::size_t k) const { return pts[i * kObsDim + k]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, ScaledCloud>, ScaledCloud,
                                                  kObsDim, std::size_t>;
}  // namespace

int SupportModel::level(double distance) const {
  for (std::size_t i = 0; i < kappas.size(); ++i)
    if (distance < threshold(kappas[i])) return static_cast<int>(i);
  return static_cast<int>(kappas.size());
}

std::vector<double> nearestNeighbourDistances(const ObsMatrix& Z, const InvBandwidth& s) {
  const auto n = static_cast<std::size_t>(Z.rows());
  std::vector<double> out;
  if (n < 2) return out;
  ScaledCloud cloud;
  cloud.n = n;
  cloud.pts.resize(n * kObsDim);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < kObsDim; ++k)
      cloud.pts[i * kObsDim + static_cast<std::size_t>(k)] = Z(static_cast<Eigen::Index>(i), k) * std::sqrt(s[k]);
  Tree tree(kObsDim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t idx[2];
    double d2[2];
    const std::size_t found = tree.knnSearch(&cloud.pts[i * kObsDim], 2, idx, d2);
    // The query itself is normally among the two results; with duplicate points it may not
    // be, and then both results are at distance 0 anyway.
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < found; ++j)
      if (idx[j] != i) best = std::min(best, d2[j]);
    out[i] = std::sqrt(std::max(0.0, best));
  }
  return out;
}

SupportModel fitSupport(const std::vector<double>& d, const SupportConfig& cfg) {
  SupportModel m;
  m.kappas = cfg.kappas;
  m.strong_kappa = cfg.strong_kappa;
  m.n_distances = d.size();
  if (d.empty()) return m;  // no distances (fewer than 2 points): every query is weakly supported
  const double dmax = *std::max_element(d.begin(), d.end());
  if (!(dmax > 0)) return m;  // all points coincide
  m.bin_width = dmax / cfg.bins;
  double sum = 0;
  for (double x : d) {
    const int b = std::min(cfg.bins - 1, static_cast<int>(x / m.bin_width));
    sum += b;
  }
  m.lambda = sum / static_cast<double>(d.size());  // Poisson maximum-likelihood estimate
  m.mu = m.lambda * m.bin_width;
  m.sigma = std::sqrt(m.lambda) * m.bin_width;
  return m;
}

}  // namespace scaffold::core
