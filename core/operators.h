// Advice-operators (paper Table 1, SPEC section 3). Operators 0-5 are the baseline operators,
// each acting on one action dimension; 6-8 are compositions of them (operator scaffolding).
// The amounts are data (OperatorAmounts), stored with the session.
#pragma once
#include <string>
#include <vector>

#include "core/types.h"

namespace scaffold::core {

struct OperatorAmounts {
  double static_rot = 0.25;       // rad/s, operator 0
  double static_tr = 0.2;         // m/s, operator 1
  double fraction = 0.25;         // operators 2, 3, 6, 7
  double ramp_fraction = 0.25;    // operators 4, 5, 8: final fraction of the ramp
  bool operator==(const OperatorAmounts&) const = default;
};

// A baseline operator applied with a direction: the building block of every operator.
enum class BaseKind { Static, Fractional, Zero, Ramp };
struct BaseStep {
  int dim;        // 0: translational (v), 1: rotational (omega)
  BaseKind kind;
  double sign;    // +1 increase (or ccw), -1 decrease (or cw)
};

struct OperatorInfo {
  int id;
  std::string name;
  std::vector<std::string> params;  // parameter names, e.g. {"dec", "inc", "zero"}
};

const std::vector<OperatorInfo>& operatorTable();  // ids 0..8
// Parameter name -> index for operator `op`; -1 if unknown.
int parameterIndex(int op, const std::string& name);
bool validOperator(int op, int param);

// The composition of baseline steps that operator `op` with parameter `param` stands for.
std::vector<BaseStep> composition(int op, int param);

// Applies operator `op`/`param` to one point of a segment; `progress` in [0, 1] is the point's
// position along the segment (used by the incremental operators). The result is clamped.
Act applyOperator(int op, int param, const Act& a, double progress, const OperatorAmounts& amounts,
                  const Limits& limits);

// What operator `op` with parameter `param` does to each point of a segment, written out from
// its composition with the amounts (UTF-8): "ω × 1.25, v × 0.75" for 7 tighten, "ω −0.25 rad/s"
// for 0 cw, "v × 1 → 1.25 along the segment" for 5 inc. Throws like composition().
std::string effectText(int op, int param, const OperatorAmounts& amounts);

}  // namespace scaffold::core
