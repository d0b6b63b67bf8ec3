// Seeded random numbers. Normal deviates are made here (Box-Muller on the 53-bit uniform),
// not by std::normal_distribution, whose algorithm differs between standard libraries:
// the same seed must give the same results file everywhere.
#pragma once
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace scaffold::sim {

// SplitMix64: derives independent stream seeds from one seed.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) : g_(splitmix64(seed)) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal(double sd) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_ * sd;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2 * std::numbers::pi * u2) * sd;
  }
  std::uint64_t next() { return g_(); }

 private:
  std::mt19937_64 g_;
  double spare_ = 0;
  bool has_spare_ = false;
};

// Seed of stream `k` of an execution seeded with `seed`.
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t k) { return splitmix64(seed * 0x100000001B3ull + k); }

}  // namespace scaffold::sim
