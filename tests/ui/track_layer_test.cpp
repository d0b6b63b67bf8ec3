// The track as drawn: the borders' vertices that are kept draw every sample of the track to
// within the tolerance, with about as few segments as a chord of that error allows, keeping
// every forced vertex (region edges); checked on synthetic lines and on the shipped tracks.
#include "ui/track_layer.h"

#include <gtest/gtest.h>

#include <tuple>

#include <cmath>
#include <numbers>

#include "ui/scene_renderer.h"

using namespace scaffold;
using sim::Vec2;

namespace {
double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// The largest distance of a skipped vertex from the chord that replaces it.
double chordError(const std::vector<Vec2>& pts, const std::vector<std::size_t>& keep) {
  double worst = 0;
  for (std::size_t k = 0; k + 1 < keep.size(); ++k)
    for (std::size_t i = keep[k]; i <= keep[k + 1]; ++i)
      worst = std::max(worst, segmentDistance(pts[i], pts[keep[k]], pts[keep[k + 1]]));
  return worst;
}

std::vector<Vec2> arc(double radius, double angle, int n) {
  std::vector<Vec2> p;
  for (int i = 0; i <= n; ++i) p.push_back({radius * std::cos(angle * i / n), radius * std::sin(angle * i / n)});
  return p;
}

const sim::Track& track(const char* name) {
  static std::map<std::string, sim::Track> tracks;
  auto it = tracks.find(name);
  if (it == tracks.end())
    it = tracks.emplace(name, sim::Track::load(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/" + name + ".json")).first;
  return it->second;
}
}  // namespace

TEST(TrackLayer, AStraightLineIsOneSegment) {
  std::vector<Vec2> p;
  for (int i = 0; i < 1000; ++i) p.push_back({0.01 * i, 0.5});
  EXPECT_EQ(ui::keptVertices({&p}, 0.01, {}), (std::vector<std::size_t>{0, 999}));
}

TEST(TrackLayer, AnArcIsDrawnWithinTheToleranceWithNearlyTheFewestChords) {
  for (const double tol : {0.001, 0.01, 0.05}) {
    const std::vector<Vec2> p = arc(3.0, std::numbers::pi / 2, 20000);
    const auto keep = ui::keptVertices({&p}, tol, {});
    EXPECT_LE(chordError(p, keep), tol * 1.01) << "tolerance " << tol;
    // A chord of sagitta tol spans 2 acos(1 - tol / R) of the arc: the fewest chords.
    const double fewest = std::ceil((std::numbers::pi / 2) / (2 * std::acos(1 - tol / 3.0)));
    EXPECT_LE(static_cast<double>(keep.size() - 1), fewest + 2) << "tolerance " << tol;
  }
}

TEST(TrackLayer, ForcedVerticesAndTheEndsAreKept) {
  std::vector<Vec2> p;
  for (int i = 0; i < 100; ++i) p.push_back({0.1 * i, 0});
  std::vector<char> forced(100, 0);
  forced[17] = forced[63] = 1;
  EXPECT_EQ(ui::keptVertices({&p}, 0.01, forced), (std::vector<std::size_t>{0, 17, 63, 99}));
}

TEST(TrackLayer, ALineThatTurnsBackOnItselfKeepsItsTurn) {
  // Out along x and back on the same line: no sideways deviation, yet a chord would cut it.
  std::vector<Vec2> p;
  for (int i = 0; i <= 50; ++i) p.push_back({0.1 * i, 0});
  for (int i = 49; i >= 0; --i) p.push_back({0.1 * i, 0});
  const auto keep = ui::keptVertices({&p}, 0.01, {});
  EXPECT_LE(chordError(p, keep), 0.01);
  EXPECT_NE(std::find(keep.begin(), keep.end(), 50u), keep.end());
}

TEST(TrackLayer, RepeatedVerticesEndAndStayWithinTheTolerance) {
  std::vector<Vec2> p = arc(2.0, 1.0, 400);
  for (int i = 0; i < 5; ++i) p.insert(p.begin() + 200, p[200]);
  p.insert(p.begin(), p.front());
  const auto keep = ui::keptVertices({&p}, 0.005, {});
  EXPECT_EQ(keep.back(), p.size() - 1);
  EXPECT_LE(chordError(p, keep), 0.005 * 1.01);
}

// A region chosen as the course shows its start (green) and finish (magenta) across the track
// at its bounds; with the full track chosen, only the track's own.
TEST(TrackLayer, TheChosenRegionHasItsOwnStartAndFinish) {
  const sim::Track& t = track("paper");
  const double px = 0.05;
  const auto full = ui::trackStrokes(t, "", px);
  const auto left = ui::trackStrokes(t, "left", px);
  ASSERT_EQ(left.size(), full.size() + 2);
  const sim::Region* r = t.region("left");
  ASSERT_NE(r, nullptr);
  for (const auto& [k, s, green] : {std::tuple{left.size() - 2, r->from, true}, std::tuple{left.size() - 1, r->to, false}}) {
    const ui::Stroke& line = left[k];
    const auto ends = t.lineAt(s);
    ASSERT_EQ(line.xy.size(), 4u);
    EXPECT_NEAR(line.xy[0], ends.first.x, 1e-5);
    EXPECT_NEAR(line.xy[1], ends.first.y, 1e-5);
    EXPECT_NEAR(line.xy[2], ends.second.x, 1e-5);
    EXPECT_NEAR(line.xy[3], ends.second.y, 1e-5);
    EXPECT_EQ(line.g > 0.5f, green);
    EXPECT_EQ(line.mode, ui::kGlLines);
  }
}

TEST(TrackLayer, BothBordersOfTheShippedTracksAreDrawnWithinAQuarterPixel) {
  for (const char* name : {"paper", "tight", "shuffle"}) {
    const sim::Track& t = track(name);
    for (const int size : {300, 900, 4000}) {  // a small window, the usual one, a close zoom
      const ui::ViewTransform v = ui::ViewTransform::fit(t, size, size * 2 / 3);
      const double px = 1.0 / v.scale, tol = ui::kChordTolPx * px;
      const auto strokes = ui::trackStrokes(t, "left", px);
      // The asphalt, a tint per region, two borders, two collision lines, start and finish,
      // and the chosen region's start and finish.
      ASSERT_EQ(strokes.size(), 1 + t.regions().size() + 8) << name;
      const std::size_t b = 1 + t.regions().size();
      const std::pair<const std::vector<Vec2>*, const ui::Stroke*> lines[] = {
          {&t.leftBorder(), &strokes[b]}, {&t.rightBorder(), &strokes[b + 1]},
          {&t.leftCollision(), &strokes[b + 2]}, {&t.rightCollision(), &strokes[b + 3]}};
      for (const auto& [line, stroke] : lines) {
        const auto& xy = stroke->xy;
        ASSERT_GE(xy.size(), 4u);
        std::size_t seg = 0;  // the drawn segment nearest the last sample: the line is followed in order
        double worst = 0;
        for (const Vec2& p : *line) {
          auto dist = [&](std::size_t s) {
            return segmentDistance(p, {xy[2 * s], xy[2 * s + 1]}, {xy[2 * s + 2], xy[2 * s + 3]});
          };
          while (seg + 2 < xy.size() / 2 && dist(seg + 1) <= dist(seg)) ++seg;
          worst = std::max(worst, dist(seg));
        }
        // Floats of world coordinates of a few tens of metres carry about 1e-6 m of rounding.
        EXPECT_LE(worst, tol + 1e-5) << name << " at " << size << " px: " << worst / px << " px";
      }
      // Where every sample was drawn before (one per 3 px), an arc of radius R now needs about
      // one per sqrt(2R) px: on these tracks at least 3 times fewer border vertices.
      if (size == 900) {
        EXPECT_LT(strokes[b].xy.size() / 2, t.leftBorder().size() / 3) << name << ": " << strokes[b].xy.size() / 2;
      }
    }
  }
}
