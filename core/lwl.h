// Locally Weighted Learning (paper Eq. 1-2, with the minus sign SPEC section 2 restores):
//   a(z) = sum_i phi(z, z_i) a_i,  phi = exp(-(z_i - z)^T S (z_i - z)) / normaliser,
// S = diag(s) the inverse bandwidth. Evaluated with log-sum-exp so that a query far from
// every point still gets a finite action (that of its nearest neighbours).
#pragma once
#include <Eigen/Core>
#include <limits>

#include "core/dataset.h"

namespace scaffold::core {

// Observations stored column-major, one contiguous column per dimension (vectorises).
using ObsMatrix = Eigen::Matrix<double, Eigen::Dynamic, kObsDim>;
using ActMatrix = Eigen::Matrix<double, Eigen::Dynamic, kActDim>;

// out_i = (Z_i - z)^T diag(s) (Z_i - z) for every row i.
void scaledSquaredDistances(const ObsMatrix& Z, const Obs& z, const InvBandwidth& s, Eigen::ArrayXd& out);

struct LwlPrediction {
  Act a = Act::Zero();
  // Distance to the nearest dataset point in the S-scaled metric: sqrt(min_i d_i).
  // Infinity for an empty model.
  double nn_distance = std::numeric_limits<double>::infinity();
  Eigen::Index nn_index = -1;
};

class LwlModel {
 public:
  void build(const Dataset& d, const InvBandwidth& s);
  void build(ObsMatrix Z, ActMatrix A, const InvBandwidth& s);
  // Thread-safe: the per-query buffer is thread-local.
  LwlPrediction predict(const Obs& z) const;
  Eigen::Index size() const { return Z_.rows(); }
  const ObsMatrix& observations() const { return Z_; }
  const ActMatrix& actions() const { return A_; }
  const InvBandwidth& invBandwidth() const { return s_; }

 private:
  ObsMatrix Z_;
  ActMatrix A_;
  InvBandwidth s_ = InvBandwidth::Ones();
};

ObsMatrix observationMatrix(const Dataset& d);
// The column pointers the vectorised kernels (core/lwl_kernel.h) read; A may be null.
namespace kernel { struct Columns; }
kernel::Columns columnsOf(const ObsMatrix& Z, const ActMatrix* A);
ActMatrix actionMatrix(const Dataset& d);

}  // namespace scaffold::core
