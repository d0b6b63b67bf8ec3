#include "core/stats.h"

#include <cmath>

namespace scaffold::core {

MeanStd meanStd(const std::vector<double>& x) {
  MeanStd r;
  r.n = x.size();
  if (x.empty()) return r;
  double s = 0;
  for (double v : x) s += v;
  r.mean = s / static_cast<double>(x.size());
  if (x.size() < 2) return r;
  double ss = 0;
  for (double v : x) ss += (v - r.mean) * (v - r.mean);
  r.std = std::sqrt(ss / static_cast<double>(x.size() - 1));
  return r;
}

}  // namespace scaffold::core
