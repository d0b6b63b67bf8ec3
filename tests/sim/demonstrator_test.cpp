// The scripted teacher's hands: key presses on the teleoperation controller, at most one per
// key interval, toward a cautious speed and the line it aims at.
#include "sim/demonstrator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

using namespace scaffold;

namespace {
sim::EpisodeResult drive(const std::string& region, std::uint64_t seed, const sim::DemonstratorConfig& cfg = {},
                         int* keys = nullptr, double* cruise = nullptr) {
  const sim::Track& t = test::paperTrack();
  static const sim::Camera cam(t);
  const sim::Course c = sim::courseFor(t, core::CourseId::region(region));
  sim::Demonstrator d(t, c, seed, cfg);
  sim::EpisodeResult r = sim::runEpisode(t, cam, c, d, 100 + seed);
  if (keys) *keys = d.keysPressed();
  if (cruise) *cruise = d.cruise();
  return r;
}
}  // namespace

TEST(Demonstrator, PressesOneKeyAtATimeEveryKeyInterval) {
  const sim::DemonstratorConfig cfg;  // a key every 3 frames, 0.1 m/s or 0.25 rad/s per press
  int keys = 0;
  const auto r = drive("left", 4, cfg, &keys);
  int changes = 0;
  core::Act prev = core::Act::Zero();
  for (std::size_t i = 0; i < r.trace.size(); ++i) {
    const core::Act a = r.trace[i].a;
    const double dv = a[0] - prev[0], dw = a[1] - prev[1];
    if (dv != 0 || dw != 0) {
      ++changes;
      EXPECT_EQ(i % static_cast<std::size_t>(cfg.key_interval), 0u) << "a key between intervals at step " << i;
      // One key: one of the two targets moves by one step.
      const bool speed_key = std::abs(std::abs(dv) - cfg.teleop.dv) < 1e-12 && dw == 0;
      const bool turn_key = std::abs(std::abs(dw) - cfg.teleop.domega) < 1e-12 && dv == 0;
      EXPECT_TRUE(speed_key || turn_key) << "step " << i << ": dv " << dv << ", dw " << dw;
    }
    prev = a;
  }
  EXPECT_GT(changes, 10);
  EXPECT_LE(changes, keys);  // a press at a limit changes nothing
}

TEST(Demonstrator, DrivesEachRegionCautiously) {
  for (const char* region : {"left", "straight", "right"}) {
    double cruise = 0;
    const auto r = drive(region, 7, {}, nullptr, &cruise);
    EXPECT_EQ(r.outcome, core::Outcome::Success) << region;
    // Never more than half a key step above the cruise speed it chose.
    EXPECT_LE(r.metrics.speed_max, cruise + 0.05 + 1e-9) << region;
    EXPECT_GT(r.metrics.speed_mean, 0.3) << region;
  }
}

TEST(Demonstrator, CruiseVariesBetweenDemonstrationsWithinItsSpread) {
  sim::DemonstratorConfig cfg;
  std::vector<double> cruises;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    sim::Demonstrator d(test::paperTrack(), sim::courseFor(test::paperTrack(), core::CourseId::full()), seed, cfg);
    EXPECT_GE(d.cruise(), cfg.cruise * (1 - cfg.cruise_spread));
    EXPECT_LE(d.cruise(), cfg.cruise * (1 + cfg.cruise_spread));
    cruises.push_back(d.cruise());
  }
  std::sort(cruises.begin(), cruises.end());
  EXPECT_LT(cruises.front(), cruises.back());
}

TEST(Demonstrator, SameSeedSameDemonstration) {
  const auto a = drive("straight", 3), b = drive("straight", 3);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) EXPECT_EQ(a.trace[i].a, b.trace[i].a);
  const auto c = drive("straight", 4);
  EXPECT_NE(a.metrics.speed_mean, c.metrics.speed_mean);
}
