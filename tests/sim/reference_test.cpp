#include "sim/reference.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/evaluation.h"

using namespace scaffold;

namespace {
constexpr double kWidth = 1.5;
core::Obs obs(double a, double b, double c, double d) {
  core::Obs z;
  z << 1.0, 0.0, a, b, c, d;
  return z;
}
}  // namespace

TEST(Reference, CentredOnAStraightDrivesStraightAtTopSpeed) {
  const sim::ReferenceController rc(kWidth);
  const core::Act a = rc.act(obs(0, 0, 0, -kWidth / 2));  // right edge 0.75 m to the right
  EXPECT_DOUBLE_EQ(a[0], rc.config().top_speed);
  EXPECT_NEAR(a[1], 0.0, 1e-12);
}

TEST(Reference, PursuesTheCentreLinePointAtTheLookahead) {
  // Straight edge y = c x + d: the centre line is y = c x + d + w/2. Its point at distance L
  // solves (1 + c^2) x^2 + 2 c e x + e^2 - L^2 = 0 with e = d + w/2, in closed form here.
  const double c = 0.1, d = -kWidth / 2 + 0.2, e = d + kWidth / 2, L = 0.8;
  const double x = (-c * e + std::sqrt(c * c * e * e - (1 + c * c) * (e * e - L * L))) / (1 + c * c);
  const double y = c * x + e;
  const sim::ReferenceController rc(kWidth);
  const core::Act a = rc.act(obs(0, 0, c, d));
  EXPECT_NEAR(a[1], a[0] * 2 * y / (L * L), 1e-9);
  EXPECT_GT(a[1], 0);  // the centre is to the left: turn left
}

TEST(Reference, CurvatureAheadCapsTheSpeed) {
  // y = b x^2 with b = 1 / (2 R): curvature 1/R at x = 0, the sharpest over the preview.
  const double R = 2.5;
  const sim::ReferenceController rc(kWidth);
  const core::Act a = rc.act(obs(0, 1 / (2 * R), 0, -kWidth / 2));
  EXPECT_NEAR(a[0], std::sqrt(rc.config().lateral_accel * R), 1e-9);
}

TEST(Reference, DrivesThePaperTrackFastAndReliably) {
  const sim::Track t = sim::Track::load(SCAFFOLD_SOURCE_DIR "/resources/tracks/paper.json");
  const sim::ControllerFactory make = [&] { return std::make_unique<sim::ReferenceController>(t.width()); };
  const sim::Summary s = sim::summarize(sim::evaluateController(t, make, sim::courseFor(t, core::CourseId::full()), 30, 1, 2));
  EXPECT_GE(s.complete, 29);
  EXPECT_GE(s.speed_mean, 2.3);
}
