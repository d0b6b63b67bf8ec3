#include "core/dataset.h"

#include <algorithm>

namespace scaffold::core {

Act Limits::clamp(const Act& a) const {
  return Act(std::clamp(a[0], v_min, v_max), std::clamp(a[1], omega_min, omega_max));
}

std::size_t Dataset::removeRun(OriginKind kind, int run) {
  const auto before = points.size();
  std::erase_if(points, [&](const DataPoint& p) { return p.origin.kind == kind && p.origin.run == run; });
  return before - points.size();
}

OriginBreakdown breakdown(const Dataset& d) {
  OriginBreakdown b;
  for (const auto& p : d.points) {
    switch (p.origin.kind) {
      case OriginKind::Demo: ++b.demo; break;
      case OriginKind::Credit: ++b.credit; break;
      case OriginKind::Label: ++b.label; break;
      case OriginKind::Intervention: ++b.intervention; break;
      case OriginKind::Operator:
        if (p.origin.op >= 0 && p.origin.op < 9) ++b.op[static_cast<std::size_t>(p.origin.op)];
        break;
    }
  }
  return b;
}

}  // namespace scaffold::core
