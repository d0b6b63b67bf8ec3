// The settings and bandwidths of a session file, checked against the ranges every way in
// shares (core/input_limits.h): value ranges and the tuning limits that bound the cost of
// re-tuning when a session is opened.
#pragma once
#include "core/json_util.h"
#include "core/learner.h"

namespace scaffold::core {

// "settings": throws LoadError naming the setting; keep_full gets "keep_full_traces".
LearnerConfig readSessionSettings(const Node& n, int& keep_full);
// {"inv_bandwidth": [6 numbers], "tuned_at": N, "fixed": bool}
BandwidthState readBandwidth(const Node& n);

}  // namespace scaffold::core
