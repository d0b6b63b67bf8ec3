#include "core/operators.h"

#include <gtest/gtest.h>

using namespace scaffold::core;

namespace {
const OperatorAmounts kAmt;
const Limits kLim;
Act apply(int op, const std::string& param, Act a, double progress = 1.0) {
  const int p = parameterIndex(op, param);
  EXPECT_GE(p, 0) << op << " " << param;
  return applyOperator(op, p, a, progress, kAmt, kLim);
}
void expectAct(const Act& got, double v, double w) {
  EXPECT_NEAR(got[0], v, 1e-12);
  EXPECT_NEAR(got[1], w, 1e-12);
}
}  // namespace

TEST(Operators, StaticRotational) {
  expectAct(apply(0, "cw", Act(1, 0.5)), 1, 0.25);
  expectAct(apply(0, "ccw", Act(1, 0.5)), 1, 0.75);
}
TEST(Operators, StaticTranslational) {
  expectAct(apply(1, "dec", Act(1, 0.5)), 0.8, 0.5);
  expectAct(apply(1, "inc", Act(1, 0.5)), 1.2, 0.5);
}
TEST(Operators, FractionalRotational) {
  expectAct(apply(2, "dec", Act(1, 0.8)), 1, 0.6);
  expectAct(apply(2, "inc", Act(1, 0.8)), 1, 1.0);
  expectAct(apply(2, "zero", Act(1, 0.8)), 1, 0.0);
  expectAct(apply(2, "inc", Act(1, -0.8)), 1, -1.0);  // fraction keeps the turn direction
}
TEST(Operators, FractionalTranslational) {
  expectAct(apply(3, "dec", Act(2, 0.3)), 1.5, 0.3);
  expectAct(apply(3, "inc", Act(2, 0.3)), 2.5, 0.3);
  expectAct(apply(3, "zero", Act(2, 0.3)), 0, 0.3);
}
TEST(Operators, IncrementalRampsAlongSegment) {
  expectAct(apply(4, "inc", Act(1, 1.0), 0.0), 1, 1.0);
  expectAct(apply(4, "inc", Act(1, 1.0), 0.5), 1, 1.125);
  expectAct(apply(4, "dec", Act(1, 1.0), 1.0), 1, 0.75);
  expectAct(apply(5, "inc", Act(2, 0.0), 0.5), 2.25, 0.0);
  expectAct(apply(5, "dec", Act(2, 0.0), 1.0), 1.5, 0.0);
}
TEST(Operators, AdjustBothKeepsRadius) {
  const Act a(2.0, 1.0), b = apply(6, "inc", a);
  expectAct(b, 2.5, 1.25);
  EXPECT_NEAR(b[0] / b[1], a[0] / a[1], 1e-12);
  expectAct(apply(6, "dec", a), 1.5, 0.75);
}
TEST(Operators, AdjustTurn) {
  expectAct(apply(7, "tighten", Act(2.0, 1.0)), 1.5, 1.25);
  expectAct(apply(7, "loosen", Act(2.0, 1.0)), 2.5, 0.75);
  expectAct(apply(7, "tighten", Act(2.0, -1.0)), 1.5, -1.25);  // right turns tighten too
  expectAct(apply(8, "tighten", Act(2.0, 1.0), 0.5), 1.75, 1.125);
  expectAct(apply(8, "loosen", Act(2.0, 1.0), 1.0), 2.5, 0.75);
}
TEST(Operators, ResultsAreClamped) {
  expectAct(apply(1, "dec", Act(0.1, 0)), 0.0, 0);
  expectAct(apply(3, "inc", Act(3.2, 0)), 3.5, 0);
  expectAct(apply(0, "ccw", Act(1, 4.9)), 1, 5.0);
  expectAct(apply(2, "inc", Act(1, -4.5)), 1, -5.0);
}
TEST(Operators, CompositionsAreBuiltFromBaseline) {
  // 7 tighten = 2 inc + 3 dec, applied one after the other.
  const Act a(2.0, 0.8);
  const Act step = applyOperator(3, 0, applyOperator(2, 1, a, 1, kAmt, kLim), 1, kAmt, kLim);
  const Act seven = applyOperator(7, 1, a, 1, kAmt, kLim);
  EXPECT_NEAR((step - seven).norm(), 0, 1e-12);
  EXPECT_EQ(composition(6, 1).size(), 2u);
  EXPECT_EQ(composition(8, 0).size(), 2u);
}
TEST(Operators, AmountsAreData) {
  OperatorAmounts amt;
  amt.static_tr = 0.5;
  const Act r = applyOperator(1, 1, Act(1, 0), 1, amt, kLim);
  EXPECT_NEAR(r[0], 1.5, 1e-12);
}
TEST(Operators, InvalidOperatorsAreRejected) {
  EXPECT_FALSE(validOperator(9, 0));
  EXPECT_FALSE(validOperator(0, 2));
  EXPECT_TRUE(validOperator(2, 2));
  EXPECT_THROW(composition(1, 2), std::invalid_argument);
  EXPECT_EQ(parameterIndex(7, "tighten"), 1);
  EXPECT_EQ(parameterIndex(7, "faster"), -1);
}

TEST(Operators, EffectTextIsTheCompositionWithTheAmounts) {
  const auto text = [](int op, const std::string& param, const OperatorAmounts& a = {}) {
    return effectText(op, parameterIndex(op, param), a);
  };
  EXPECT_EQ(text(0, "cw"), "ω \u22120.25 rad/s");
  EXPECT_EQ(text(0, "ccw"), "ω +0.25 rad/s");
  EXPECT_EQ(text(1, "inc"), "v +0.2 m/s");
  EXPECT_EQ(text(2, "zero"), "ω = 0");
  EXPECT_EQ(text(3, "dec"), "v × 0.75");
  EXPECT_EQ(text(5, "inc"), "v × 1 → 1.25 along the segment");
  EXPECT_EQ(text(6, "inc"), "v × 1.25, ω × 1.25");
  EXPECT_EQ(text(7, "tighten"), "ω × 1.25, v × 0.75");  // tighten mostly lowers the speed
  EXPECT_EQ(text(8, "loosen"), "ω × 1 → 0.75 along the segment, v × 1 → 1.25 along the segment");
  OperatorAmounts big;
  big.fraction = 0.5, big.static_rot = 0.1;
  EXPECT_EQ(text(7, "loosen", big), "ω × 0.5, v × 1.5");  // a session's own amounts
  EXPECT_EQ(text(0, "cw", big), "ω \u22120.1 rad/s");
  EXPECT_THROW(effectText(9, 0, {}), std::invalid_argument);
}
