// Data support (paper section 3.3.2): the 1-nearest-neighbour distances between a dataset's
// points, in the S-scaled metric of the dataset's regression bandwidth, are modelled as a
// Poisson variable over the index of 50 equal bins spanning [0, max distance]. With lambda
// the mean bin index and w the bin width, mu = lambda*w and sigma = sqrt(lambda)*w, and the
// threshold for kappa is tau = mu + kappa*sigma. A query at distance l from its nearest
// dataset point is strongly supported iff l < tau(strong kappa = 5).
#pragma once
#include <vector>

#include "core/lwl.h"

namespace scaffold::core {

struct SupportConfig {
  int bins = 50;
  std::vector<double> kappas = {1.0, 3.0, 5.0};  // display colours, increasing
  double strong_kappa = 5.0;                      // decides strong support for routing
  bool operator==(const SupportConfig&) const = default;
};

struct SupportModel {
  double lambda = 0, bin_width = 0, mu = 0, sigma = 0;
  std::size_t n_distances = 0;
  std::vector<double> kappas;
  double strong_kappa = 5.0;

  double threshold(double kappa) const { return mu + kappa * sigma; }
  bool strong(double distance) const { return distance < threshold(strong_kappa); }
  // 0..kappas.size()-1: the first kappa whose threshold exceeds the distance;
  // kappas.size() when beyond all (weak support).
  int level(double distance) const;
};

// 1-NN distance of every row of Z to the other rows, metric diag(s): exact twins are found by
// sorting (distance 0), the rest by a kd-tree over the distinct rows, O(n log n) however many
// points coincide. `threads` split the searches (0: all hardware threads); the result is the same.
std::vector<double> nearestNeighbourDistances(const ObsMatrix& Z, const InvBandwidth& s, int threads = 0);
SupportModel fitSupport(const std::vector<double>& nn_distances, const SupportConfig& cfg);

}  // namespace scaffold::core
