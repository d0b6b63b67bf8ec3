#include "sim/policy.h"

namespace scaffold::sim {

Decision toDecision(const core::PolicyOutput& o) { return {o.a, o.dataset, o.nn_distance, o.strong, o.support_level}; }

Decision DatasetPolicy::decide(const core::Obs& z, int, const Pose&) { return toDecision(l_.predict(j_, z)); }

Decision ScaffoldPolicy::decide(const core::Obs& z, int, const Pose&) { return toDecision(l_.scaffold(z)); }

}  // namespace scaffold::sim
