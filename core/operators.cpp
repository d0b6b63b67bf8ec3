#include "core/operators.h"

#include <cstdio>
#include <stdexcept>

namespace scaffold::core {

namespace {
constexpr int kTr = 0, kRot = 1;
}

const std::vector<OperatorInfo>& operatorTable() {
  static const std::vector<OperatorInfo> table = {
      {0, "Modify speed, static (rot)", {"cw", "ccw"}},
      {1, "Modify speed, static (tr)", {"dec", "inc"}},
      {2, "Modify speed, fractional (rot)", {"dec", "inc", "zero"}},
      {3, "Modify speed, fractional (tr)", {"dec", "inc", "zero"}},
      {4, "Modify speed, incremental fractional (rot)", {"dec", "inc"}},
      {5, "Modify speed, incremental fractional (tr)", {"dec", "inc"}},
      {6, "Adjust both, fractional", {"dec", "inc"}},
      {7, "Adjust turn, fractional", {"loosen", "tighten"}},
      {8, "Adjust turn, incremental fractional", {"loosen", "tighten"}},
  };
  return table;
}

int parameterIndex(int op, const std::string& name) {
  if (op < 0 || op > 8) return -1;
  const auto& ps = operatorTable()[static_cast<std::size_t>(op)].params;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps[i] == name) return static_cast<int>(i);
  return -1;
}

bool validOperator(int op, int param) {
  return op >= 0 && op <= 8 && param >= 0 &&
         param < static_cast<int>(operatorTable()[static_cast<std::size_t>(op)].params.size());
}

std::vector<BaseStep> composition(int op, int param) {
  if (!validOperator(op, param)) throw std::invalid_argument("invalid advice-operator " + std::to_string(op) +
                                                             " parameter " + std::to_string(param));
  // Parameter 0 is dec/cw/loosen (-1), 1 is inc/ccw/tighten (+1), 2 is zero.
  const double sgn = param == 0 ? -1.0 : 1.0;
  switch (op) {
    case 0: return {{kRot, BaseKind::Static, sgn}};
    case 1: return {{kTr, BaseKind::Static, sgn}};
    case 2: return {{kRot, param == 2 ? BaseKind::Zero : BaseKind::Fractional, sgn}};
    case 3: return {{kTr, param == 2 ? BaseKind::Zero : BaseKind::Fractional, sgn}};
    case 4: return {{kRot, BaseKind::Ramp, sgn}};
    case 5: return {{kTr, BaseKind::Ramp, sgn}};
    // 6: operators 3 and 2 with the same parameter: same turn radius, other speed.
    case 6: return {{kTr, BaseKind::Fractional, sgn}, {kRot, BaseKind::Fractional, sgn}};
    // 7: tighten = 2(inc) + 3(dec); loosen = 2(dec) + 3(inc).
    case 7: return {{kRot, BaseKind::Fractional, sgn}, {kTr, BaseKind::Fractional, -sgn}};
    // 8: operator 7 with the ramps of 4 and 5.
    case 8: return {{kRot, BaseKind::Ramp, sgn}, {kTr, BaseKind::Ramp, -sgn}};
  }
  return {};
}

Act applyOperator(int op, int param, const Act& a, double progress, const OperatorAmounts& amounts,
                  const Limits& limits) {
  Act out = a;
  for (const BaseStep& st : composition(op, param)) {
    double& x = out[st.dim];
    switch (st.kind) {
      case BaseKind::Static: x += st.sign * (st.dim == kTr ? amounts.static_tr : amounts.static_rot); break;
      case BaseKind::Fractional: x *= 1.0 + st.sign * amounts.fraction; break;
      case BaseKind::Zero: x = 0.0; break;
      case BaseKind::Ramp: x *= 1.0 + st.sign * amounts.ramp_fraction * std::clamp(progress, 0.0, 1.0); break;
    }
  }
  return limits.clamp(out);
}

namespace {
std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace

std::string effectText(int op, int param, const OperatorAmounts& amounts) {
  std::string out;
  for (const BaseStep& st : composition(op, param)) {
    const bool tr = st.dim == kTr;
    std::string part = tr ? "v " : "ω ";
    const std::string sign = st.sign > 0 ? "+" : "\u2212";  // U+2212 minus sign
    switch (st.kind) {
      case BaseKind::Static:
        part += sign + number(tr ? amounts.static_tr : amounts.static_rot) + (tr ? " m/s" : " rad/s");
        break;
      case BaseKind::Fractional: part += "× " + number(1.0 + st.sign * amounts.fraction); break;
      case BaseKind::Zero: part += "= 0"; break;
      case BaseKind::Ramp: part += "× 1 → " + number(1.0 + st.sign * amounts.ramp_fraction) + " along the segment"; break;
    }
    out += (out.empty() ? "" : ", ") + part;
  }
  return out;
}

}  // namespace scaffold::core
