#include "sim/track.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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
  // The sharpest turns, from the files' radii: paper.json's r = 2.5 m, tight.json's r = 2 m.
  EXPECT_NEAR(paperTrack().maxCurvature(), 1 / 2.5, 1e-9);
  EXPECT_NEAR(t.maxCurvature(), 1 / 2.0, 1e-9);
}

TEST(Track, BadFilesAreRejectedWithFileAndPlace) {
  nlohmann::json good = paperTrack().json();
  auto j = good;
  j["width"] = 0.5;
  EXPECT_EQ(test::trackError(j).rfind("bad.json: /width: width must exceed twice the robot radius", 0), 0u);
  j = good;
  j["segments"][2]["type"] = "spiral";
  EXPECT_EQ(test::trackError(j), "bad.json: /segments/2/type: unknown segment type \"spiral\" (expected \"straight\" or \"arc\")");
  // The name is printed in the reports' tables (SF_F@name): one line without | or `.
  j = good;
  j["name"] = "a|b";
  EXPECT_EQ(test::trackError(j),
            "bad.json: /name: \"a|b\" holds \"|\" (a name is printed in the reports' tables: one line, without | or `)");
  j["name"] = "two\nlines";
  EXPECT_NE(test::trackError(j).find("holds a control character"), std::string::npos) << test::trackError(j);
  j["name"] = "";
  EXPECT_EQ(test::trackError(j), "bad.json: /name: \"\" is empty");
  j["name"] = "Paper (Fig. 2) – ours";
  EXPECT_EQ(test::trackError(j), "");
  j = good;
  j["segments"][1].erase("radius");
  EXPECT_EQ(test::trackError(j), "bad.json: /segments/1: missing required field \"radius\"");
  // A problem of the whole file names no pointer (it read "bad.json: /: ...").
  j = good;
  j.erase("width");
  EXPECT_EQ(test::trackError(j), "bad.json: missing required field \"width\"");
  j = good;
  j["segments"][1]["radius"] = 0.5;
  EXPECT_NE(test::trackError(j).find("/segments/1/radius: arc radius must exceed half the track width"), std::string::npos);
  j = good;
  j["regions"]["left"]["to"] = 5.0;
  EXPECT_NE(test::trackError(j).find("/regions/left/to: region must end"), std::string::npos);
  // Region names are printed and chosen by name: one line without | or `, and not "full".
  j = good;
  j["regions"]["a|b"] = j["regions"]["left"];
  EXPECT_EQ(test::trackError(j), "bad.json: /regions/a|b: the region's name \"a|b\" holds \"|\" (a name is printed in "
                                 "the reports' tables: one line, without | or `)");
  j = good;
  j["regions"]["full"] = j["regions"]["left"];
  EXPECT_EQ(test::trackError(j), "bad.json: /regions/full: a region may not be named \"full\": that names the whole track");
  j = good;
  j["regions"][""] = j["regions"]["left"];
  EXPECT_EQ(test::trackError(j), "bad.json: /regions/: the region's name \"\" is empty");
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

TEST(Track, AnEmbeddedTrackNamesTheFileAndTheFullPointer) {
  nlohmann::json j = paperTrack().json();
  j["width"] = "wide";
  try {
    sim::Track::fromJson(j, "s.json", {}, "/track");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "s.json: /track/width: expected a number, found string");
  }
  j = nlohmann::json::array();
  try {
    sim::Track::fromJson(j, "s.json", {}, "/track");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "s.json: /track: expected an object, found array");
  }
}

namespace {
std::filesystem::path trackDir() {
  static const auto d = [] {
    auto p = std::filesystem::temp_directory_path() / ("scaffold_track_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
  }();
  return d;
}
std::string loadError(const std::string& path) {
  try {
    sim::Track::load(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Track, SpecialFilesAreRefusedWithoutBlocking) {
  const auto fifo = trackDir() / "fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(loadError(fifo.string()), fifo.string() + ": is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(loadError("/dev/zero"), "/dev/zero: is a character device, not a regular file");
  EXPECT_EQ(loadError(trackDir().string()), trackDir().string() + ": is a folder, not a file");
}

// A 34 MB track of a million real segments (and a 3 MB one of a million "{}") never finished
// loading (the callback parse was quadratic): now it is refused at segment 10,001. Guarded by
// the ctest TIMEOUT; the speed is in BM_LoadTrack/1000000.
TEST(Track, LinearTimeForAMillionSegments) {
  for (const std::string seg : {R"({"type":"straight","length":1.0})", "{}"}) {
    const auto p = trackDir() / "million.json";
    {
      std::ofstream o(p);
      o << R"({"format":"scaffold-track","version":1,"width":1.5,"robot_radius":0.3,"start":{"x":0,"y":0,"heading_deg":0},"segments":[)";
      for (int i = 0; i < 1'000'000; ++i) o << (i ? "," : "") << seg;
      o << "]}";
    }
    EXPECT_EQ(loadError(p.string()), p.string() + ": /segments: array has more than the limit of 10000 elements");
  }
}
