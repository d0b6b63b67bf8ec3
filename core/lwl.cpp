#include "core/lwl.h"

#include <cmath>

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

LwlPrediction LwlModel::predict(const Obs& z) const {
  LwlPrediction p;
  if (Z_.rows() == 0) return p;
  thread_local Eigen::ArrayXd scratch_;
  scaledSquaredDistances(Z_, z, s_, scratch_);
  Eigen::Index imin = 0;
  const double dmin = scratch_.minCoeff(&imin);
  // Shift by the minimum: the nearest point has weight exactly 1, so the normaliser >= 1.
  scratch_ = (dmin - scratch_).exp();
  const double wsum = scratch_.sum();
  p.a = (A_.transpose() * scratch_.matrix()) / wsum;
  p.nn_distance = std::sqrt(std::max(0.0, dmin));
  p.nn_index = imin;
  return p;
}

}  // namespace scaffold::core
