// Basic types of the FPS learner. Units: v in m/s, omega in rad/s.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>

namespace scaffold::core {

constexpr int kObsDim = 6;  // v, omega, a, b, c, d (paper Table 2)
constexpr int kActDim = 2;  // target v, target omega

using Obs = Eigen::Matrix<double, kObsDim, 1>;
using Act = Eigen::Matrix<double, kActDim, 1>;
using InvBandwidth = Eigen::Matrix<double, kObsDim, 1>;  // diagonal of Sigma^-1

inline const std::array<const char*, kObsDim> kObsNames = {"v", "omega", "a", "b", "c", "d"};
inline const std::array<const char*, kActDim> kActNames = {"target_v", "target_omega"};

// Robot actuation limits (SPEC section 1); commanded actions are clamped to them.
struct Limits {
  double v_min = 0.0, v_max = 3.5;        // m/s
  double omega_min = -5.0, omega_max = 5.0;  // rad/s
  Act clamp(const Act& a) const;
  bool operator==(const Limits&) const = default;
};

}  // namespace scaffold::core
