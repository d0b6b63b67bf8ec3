// Summary statistics for evaluation metrics.
#pragma once
#include <vector>

namespace scaffold::core {

struct MeanStd {
  double mean = 0, std = 0;  // std: sample standard deviation (n - 1); 0 for fewer than 2 values
  std::size_t n = 0;
};
MeanStd meanStd(const std::vector<double>& x);

}  // namespace scaffold::core
