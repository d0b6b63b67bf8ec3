#include "core/lwl.h"

#include <cmath>
#include <vector>

#include "core/lwl_kernel.h"

namespace scaffold::core {

void scaledSquaredDistances(const ObsMatrix& Z, const Obs& z, const InvBandwidth& s, Eigen::ArrayXd& out) {
  out.resize(Z.rows());
  out = s[0] * (Z.col(0).array() - z[0]).square();
  for (int k = 1; k < kObsDim; ++k) out += s[k] * (Z.col(k).array() - z[k]).square();
}

ObsMatrix observationMatrix(const Dataset& d) {
  ObsMatrix Z(static_cast<Eigen::Index>(d.size()), kObsDim);
  for (std::size_t i = 0; i < d.size(); ++i) Z.row(static_cast<Eigen::Index>(i)) = d.points[i].z.transpose();
  return Z;
}

ActMatrix actionMatrix(const Dataset& d) {
  ActMatrix A(static_cast<Eigen::Index>(d.size()), kActDim);
  for (std::size_t i = 0; i < d.size(); ++i) A.row(static_cast<Eigen::Index>(i)) = d.points[i].a.transpose();
  return A;
}

void LwlModel::build(const Dataset& d, const InvBandwidth& s) { build(observationMatrix(d), actionMatrix(d), s); }

void LwlModel::build(ObsMatrix Z, ActMatrix A, const InvBandwidth& s) {
  Z_ = std::move(Z);
  A_ = std::move(A);
  s_ = s;
}

kernel::Columns columnsOf(const ObsMatrix& Z, const ActMatrix* A) {
  kernel::Columns c;
  c.n = static_cast<std::size_t>(Z.rows());
  for (int k = 0; k < kObsDim; ++k) c.z[k] = Z.col(k).data();
  for (int k = 0; k < kActDim; ++k) c.a[k] = A ? A->col(k).data() : nullptr;
  return c;
}

LwlPrediction LwlModel::predict(const Obs& z) const {
  LwlPrediction p;
  if (Z_.rows() == 0) return p;
  thread_local std::vector<double> scratch;
  scratch.resize(static_cast<std::size_t>(Z_.rows()));
  const kernel::Columns c = columnsOf(Z_, &A_);
  const kernel::Nearest nn = kernel::distances(c, z.data(), s_.data(), scratch.data());
  // Weights exp(dmin - d_i): the nearest point has weight exactly 1, so the normaliser >= 1.
  double sums[3];
  kernel::weightedSums(c, scratch.data(), nn.d, sums);
  p.a = Act(sums[1] / sums[0], sums[2] / sums[0]);
  p.nn_distance = std::sqrt(std::max(0.0, nn.d));
  p.nn_index = nn.i;
  return p;
}

}  // namespace scaffold::core
