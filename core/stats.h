// Summary statistics for evaluation metrics and sweeps over seeds.
#pragma once
#include <cstddef>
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

}  // namespace scaffold::core
