#include "core/support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>

#include "core/parallel.h"

namespace scaffold::core {

namespace {
// Row-major copy of the scaled points for nanoflann.
struct ScaledCloud {
  std::vector<double> pts;  // n * kObsDim
  std::vector<std::size_t> owner;  // the row of Z each cloud point stands for
  std::size_t n = 0;
  std::size_t kdtree_get_point_count() const { return n; }
  double kdtree_get_pt(std::size_t i, std::size_t k) const { return pts[i * kObsDim + k]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};
// The nearest point other than `self` below an initial bound on its squared distance (which
// must exceed the true one: then `worst` ends as that distance).
struct NearestOther {
  std::size_t self;
  double worst;
  double worstDist() const { return worst; }
  bool full() const { return true; }
  bool addPoint(double d2, std::size_t i) {
    if (i != self && d2 < worst) worst = d2;
    return true;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, ScaledCloud>, ScaledCloud,
                                                  kObsDim, std::size_t>;
}  // namespace

int SupportModel::level(double distance) const {
  for (std::size_t i = 0; i < kappas.size(); ++i)
    if (distance < threshold(kappas[i])) return static_cast<int>(i);
  return static_cast<int>(kappas.size());
}

std::vector<double> nearestNeighbourDistances(const ObsMatrix& Z, const InvBandwidth& s, int threads) {
  const auto n = static_cast<std::size_t>(Z.rows());
  std::vector<double> out;
  if (n < 2) return out;
  std::vector<double> scaled(n * kObsDim);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < kObsDim; ++k)
      scaled[i * kObsDim + static_cast<std::size_t>(k)] = Z(static_cast<Eigen::Index>(i), k) * std::sqrt(s[k]);
  // Exact duplicates first: a point with a twin is at distance 0, and a kd-tree search among
  // many equal points visits every one of them (no box is farther than the distance 0 found),
  // which made a robot standing still cost O(n^2). Sorting the rows finds the twins in
  // O(n log n); the tree then holds one point per distinct row.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const auto row = [&](std::size_t i) { return &scaled[i * kObsDim]; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::lexicographical_compare(row(a), row(a) + kObsDim, row(b), row(b) + kObsDim);
  });
  out.assign(n, std::numeric_limits<double>::infinity());
  ScaledCloud cloud;
  for (std::size_t g = 0; g < n;) {
    std::size_t e = g + 1;
    while (e < n && std::equal(row(order[g]), row(order[g]) + kObsDim, row(order[e]))) ++e;
    for (std::size_t q = g; e - g > 1 && q < e; ++q) out[order[q]] = 0.0;
    cloud.pts.insert(cloud.pts.end(), row(order[g]), row(order[g]) + kObsDim);
    cloud.owner.push_back(e - g == 1 ? order[g] : n);  // n: a group, its distance is known
    ++cloud.n;
    g = e;
  }
  if (cloud.n < 2) return out;  // all points coincide
  // The constructor builds the tree (the cloud is complete here): no second buildIndex().
  Tree tree(kObsDim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  // The searches are independent (each writes its own entry), so threads split them and the
  // result does not depend on their number. Each starts with the distance to the point's
  // neighbours in recording order as its bound: along a trajectory that is near the nearest
  // distance, so the search prunes from its first node instead of after its first leaves.
  // The bound is a little above that distance, so the tree still finds and measures the
  // nearest point itself: the same distance as an unbounded search, bit for bit.
  const auto search = [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      const std::size_t i = cloud.owner[c];
      if (i == n) continue;
      double bound = std::numeric_limits<double>::infinity();
      for (std::size_t j : {i - 1, i + 1}) {
        if (j >= n) continue;  // i - 1 wraps around for i = 0
        double d2 = 0;
        for (int k = 0; k < kObsDim; ++k) {
          const double diff = row(i)[k] - row(j)[k];
          d2 += diff * diff;
        }
        bound = std::min(bound, d2);
      }
      NearestOther result{c, bound * (1 + 1e-9) + std::numeric_limits<double>::min()};
      tree.findNeighbors(result, &cloud.pts[c * kObsDim], nanoflann::SearchParams());
      out[i] = std::sqrt(std::max(0.0, result.worst));
    }
  };
  // At least 4,096 points a thread: fewer cost less than starting it.
  const std::size_t parts = std::min<std::size_t>(static_cast<std::size_t>(resolveThreads(threads)), cloud.n / 4096 + 1);
  parallelChunks(cloud.n, static_cast<int>(parts), search);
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
