#include "sim/policy.h"

namespace scaffold::sim {

Decision toDecision(const core::PolicyOutput& o) { return {o.a, o.selected, o.nn_distance, o.strong, o.support_level}; }

Decision LearnedPolicy::decide(const core::Obs& z, int, const Pose&) { return toDecision(l_.predict(policy_, z, &hint_)); }

}  // namespace scaffold::sim
