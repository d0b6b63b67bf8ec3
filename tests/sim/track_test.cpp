#include "sim/track.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_util.h"

using namespace scaffold;
using scaffold::test::paperTrack;

TEST(Track, PaperTrackGeometry) {
  const sim::Track& t = paperTrack();
  // 4 straights of 4 m... : sum of the segment lengths in paper.json.
  const double pi = std::numbers::pi;
  const double expect = 4 + 3 + 4 + 3 + 4 + 2 + 8 + 4 + 6 * (3.0 * pi / 2) + 2.5 * pi / 2;
  EXPECT_NEAR(t.length(), expect, 1e-9);
  EXPECT_DOUBLE_EQ(t.finishS(), t.length());
  ASSERT_NE(t.region("left"), nullptr);
  ASSERT_NE(t.region("straight"), nullptr);
  ASSERT_NE(t.region("right"), nullptr);
  // After the first straight and the right quarter turn (r = 3) the heading is north and the
  // position is (-4 - 3, 3).
  const sim::Pose p = t.poseAt(4 + 3 * pi / 2);
  EXPECT_NEAR(p.x, -7, 1e-6);
  EXPECT_NEAR(p.y, 3, 1e-6);
  EXPECT_NEAR(std::remainder(p.theta - pi / 2, 2 * pi), 0, 1e-6);
}

TEST(Track, RegionsCoverTheirTurns) {
  const sim::Track& t = paperTrack();
  auto meanCurv = [&](const std::string& r) {
    double sum = 0;
    int n = 0;
    for (const auto& s : t.samples())
      if (s.s >= t.region(r)->from && s.s <= t.region(r)->to) sum += s.curvature, ++n;
    return sum / n;
  };
  EXPECT_GT(meanCurv("left"), 0.1);
  EXPECT_LT(meanCurv("right"), -0.1);
  EXPECT_NEAR(meanCurv("straight"), 0, 1e-12);
}

TEST(Track, ProjectionGivesArcLengthAndLateralOffset) {
  const sim::Track& t = paperTrack();
  const sim::Pose p = t.poseAt(20.0);
  const double lat = 0.3;
  const auto pr = t.project(p.x - lat * std::sin(p.theta), p.y + lat * std::cos(p.theta));
  EXPECT_NEAR(pr.s, 20.0, 1e-3);
  EXPECT_NEAR(pr.lateral, lat, 1e-3);
}

TEST(Track, BordersAreAtHalfWidthAndShrunkByTheRadius) {
  const sim::Track& t = paperTrack();
  const std::size_t i = t.samples().size() / 2;
  const auto& c = t.samples()[i].p;
  EXPECT_NEAR(std::hypot(t.leftBorder()[i].x - c.x, t.leftBorder()[i].y - c.y), 0.75, 1e-9);
  EXPECT_NEAR(std::hypot(t.rightCollision()[i].x - c.x, t.rightCollision()[i].y - c.y), 0.45, 1e-9);
}

TEST(Track, SecondTrackLoadsAndDiffers) {
  const sim::Track t = sim::Track::load(test::trackPath("tight"));
  EXPECT_NE(t.length(), paperTrack().length());
  EXPECT_EQ(t.regions().size(), 3u);
}

TEST(Track, BadFilesAreRejectedWithFileAndPlace) {
  nlohmann::json good = paperTrack().json();
  auto j = good;
  j["width"] = 0.5;
  EXPECT_EQ(test::trackError(j).rfind("bad.json: /width: width must exceed twice the robot radius", 0), 0u);
  j = good;
  j["segments"][2]["type"] = "spiral";
  EXPECT_EQ(test::trackError(j), "bad.json: /segments/2/type: unknown segment type \"spiral\" (expected \"straight\" or \"arc\")");
  j = good;
  j["segments"][1].erase("radius");
  EXPECT_EQ(test::trackError(j), "bad.json: /segments/1: missing required field \"radius\"");
  j = good;
  j["segments"][1]["radius"] = 0.5;
  EXPECT_NE(test::trackError(j).find("/segments/1/radius: arc radius must exceed half the track width"), std::string::npos);
  j = good;
  j["regions"]["left"]["to"] = 5.0;
  EXPECT_NE(test::trackError(j).find("/regions/left/to: region must end"), std::string::npos);
  // A course that comes back onto its own first straight.
  j = good;
  j["segments"] = nlohmann::json::array({{{"type", "straight"}, {"length", 10.0}},
                                         {{"type", "arc"}, {"radius", 2.0}, {"angle_deg", 180}},
                                         {{"type", "straight"}, {"length", 10.0}},
                                         {{"type", "arc"}, {"radius", 2.0}, {"angle_deg", 180}},
                                         {{"type", "straight"}, {"length", 5.0}}});
  j.erase("regions");
  EXPECT_NE(test::trackError(j).find("/segments: the course overlaps itself"), std::string::npos) << test::trackError(j);
  j = good;
  j["version"] = 2;
  EXPECT_NE(test::trackError(j).find("/version: written by a newer Scaffold (track format version 2"), std::string::npos);
  EXPECT_THROW(sim::Track::load("/nonexistent/track.json"), std::runtime_error);
}
