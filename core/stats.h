// Summary statistics for evaluation metrics and sweeps over seeds.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

namespace scaffold::core {

struct MeanStd {
  double mean = 0, std = 0;  // std: sample standard deviation (n - 1); 0 for fewer than 2 values
  std::size_t n = 0;
};
MeanStd meanStd(const std::vector<double>& x);

// Median (the mean of the two middle values for an even count); 0 for no values.
double median(std::vector<double> x);

// Wilson score interval for k successes in n trials at confidence z (1.96: 95 %).
struct Interval {
  double lo = 0, hi = 0;
};
Interval wilson(std::size_t k, std::size_t n, double z = 1.959963984540054);

// The quantile of Student's t distribution with `df` degrees of freedom (df >= 1) at
// probability p in (0, 1): the t CDF through the regularized incomplete beta function,
// inverted by bisection to about 1e-12.
double studentT(double p, double df);
// The 95 % confidence interval of the mean of x, mean ± t(0.975, n - 1) sd / sqrt(n) (the
// seeds of a sweep as the sample); nullopt for fewer than 2 values.
std::optional<Interval> meanInterval95(const std::vector<double>& x);

}  // namespace scaffold::core
