// Teaching by intervention: the gate that takes a practice run over and hands it back, the
// labels DAgger's teacher gives, and how both become data.
#include "sim/intervention.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/policy.h"
#include "sim/teaching.h"
#include "test_util.h"

using namespace scaffold;
using core::ActionMode;
using core::CourseId;

namespace {

sim::EpisodeResult supervised(sim::Controller& robot, const CourseId& c, std::uint64_t seed, sim::Supervisor** out,
                              sim::Demonstrator& hands) {
  static std::unique_ptr<sim::Supervisor> gate;
  gate = std::make_unique<sim::Supervisor>(test::paperArena().track(), robot, hands);
  *out = gate.get();
  return test::paperArena().run(c, *gate, seed);
}
}  // namespace

TEST(Supervisor, TakesOverARobotHeadingOffTheTrackAndHandsBack) {
  const CourseId straight = CourseId::region("straight");
  test::ConstantController veer({core::Act(0.8, 0.5)});  // always turns left: off a straight
  const sim::EpisodeResult alone = test::paperArena().run(straight, veer, 3);
  ASSERT_EQ(alone.outcome, core::Outcome::OffTrack);

  sim::Demonstrator hands(test::paperArena().track(), test::paperArena().course(straight), 3);
  sim::Supervisor* gate = nullptr;
  const sim::EpisodeResult r = supervised(veer, straight, 3, &gate, hands);
  EXPECT_NE(r.outcome, core::Outcome::OffTrack);
  // Taken over before it left, handed back (it veers again), taken over again.
  EXPECT_GE(gate->takeovers(), 2);
  EXPECT_GE(gate->firstTakeoverStep(), 0);
  EXPECT_LT(gate->firstTakeoverStep(), static_cast<int>(alone.trace.size()));
  int driven = 0, handbacks = 0;
  for (std::size_t i = 0; i < r.trace.size(); ++i) {
    const ActionMode m = r.trace[i].mode;
    driven += m == ActionMode::Intervention;
    if (i > 0 && r.trace[i - 1].mode == ActionMode::Intervention && m == ActionMode::Robot) ++handbacks;
    if (m == ActionMode::Robot) {
      EXPECT_EQ(r.trace[i].a, veer.decision.a);
    }
  }
  EXPECT_EQ(driven, gate->interventionSteps());
  EXPECT_GE(handbacks, 1);
  EXPECT_EQ(r.trace[static_cast<std::size_t>(gate->firstTakeoverStep())].mode, ActionMode::Intervention);
  EXPECT_GT(gate->keysPressed(), 0);
  // The teacher drives at least min_frames each time it takes over.
  int run = 0;
  for (std::size_t i = 0; i <= r.trace.size(); ++i) {
    if (i < r.trace.size() && r.trace[i].mode == ActionMode::Intervention) ++run;
    else if (run > 0) {
      if (i < r.trace.size()) {
        EXPECT_GE(run, sim::InterventionConfig{}.min_frames);
      }
      run = 0;
    }
  }
}

TEST(Supervisor, LeavesAGoodDriverAlone) {
  const CourseId left = CourseId::region("left");
  sim::Demonstrator driver(test::paperArena().track(), test::paperArena().course(left), 5);
  sim::Demonstrator hands(test::paperArena().track(), test::paperArena().course(left), 6);
  sim::Supervisor* gate = nullptr;
  const sim::EpisodeResult r = supervised(driver, left, 5, &gate, hands);
  EXPECT_EQ(r.outcome, core::Outcome::Success);
  EXPECT_EQ(gate->takeovers(), 0);
  EXPECT_EQ(gate->firstTakeoverStep(), -1);
}

// Drives as the demonstrator does, then brakes to a halt at step 90.
struct Brakes : sim::Controller {
  sim::Demonstrator driver;
  explicit Brakes(const CourseId& c) : driver(test::paperArena().track(), test::paperArena().course(c), 5) {}
  void begin() override { driver.begin(); }
  sim::Decision decide(const core::Obs& z, int step, const sim::Pose& p) override {
    sim::Decision d = driver.decide(z, step, p);
    if (step >= 90) d.a = core::Act::Zero();
    return d;
  }
};

TEST(Supervisor, TakesOverARobotThatIsStopping) {
  const CourseId left = CourseId::region("left");  // the good driver of LeavesAGoodDriverAlone
  Brakes brakes(left);
  EXPECT_EQ(test::paperArena().run(left, brakes, 5).outcome, core::Outcome::Stopped);  // 1 s after braking
  sim::Demonstrator hands(test::paperArena().track(), test::paperArena().course(left), 2);
  sim::Supervisor* gate = nullptr;
  const sim::EpisodeResult r = supervised(brakes, left, 5, &gate, hands);
  // Step 90's command shows in the pose of step 91, seen 6 frames late (97); slow for
  // stall_time (15 frames) from there: step 111, before the run would stop (step 119).
  EXPECT_EQ(gate->firstTakeoverStep(), 111);
  EXPECT_EQ(r.outcome, core::Outcome::Success);
}

TEST(DaggerLabels, AreTheDemonstratorsWishAtEveryThirdVisitedPose) {
  // On the first straight (heading west from the origin), 0.2 m left of the centre (south):
  // the aim point 1.2 m ahead on the centre line is at bearing -atan(0.2 / 1.2).
  std::vector<core::TraceStep> trace(7);
  for (auto& st : trace) st.x = -1.0, st.y = -0.2, st.theta = std::acos(-1.0), st.z[0] = 0.5;
  const sim::DemonstratorConfig cfg;
  const auto labels = sim::daggerLabels(test::paperTrack(), cfg, trace, 3);
  ASSERT_EQ(labels.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(labels[k].first, static_cast<int>(3 * k));
    EXPECT_NEAR(labels[k].second[0], cfg.cruise, 1e-12);  // straight ahead within 1.5 m
    EXPECT_NEAR(labels[k].second[1], -cfg.steer_gain * std::atan(0.2 / 1.2), 1e-6);
  }
  EXPECT_EQ(sim::daggerLabels(test::paperTrack(), cfg, trace, 1).size(), 7u);
}

TEST(Teaching, TakeOverStepsOfARecordedPracticeRunBecomeData) {
  sim::Teaching t(test::paperArena(), {core::Learner({"left", "straight", "right"}, {}), {}});
  const CourseId straight = CourseId::region("straight");
  EXPECT_THROW(t.recordPractice(core::PolicyId::dataset(1), straight, 1, {}), std::runtime_error);  // no data
  sim::Demonstrator d(test::paperArena().track(), test::paperArena().course(straight), 8);
  t.demonstrate(straight, 8, d);
  t.update();
  sim::LearnedPolicy robot(t.learner(), core::PolicyId::dataset(1));
  sim::Demonstrator hands(test::paperArena().track(), test::paperArena().course(straight), 9);
  sim::Supervisor gate(test::paperArena().track(), robot, hands);
  sim::EpisodeResult r = test::paperArena().run(straight, gate, 4);
  // Mark a known stretch as taken over, whatever the gate did.
  for (auto& st : r.trace) st.mode = ActionMode::Robot;
  for (int i = 10; i < 25; ++i) r.trace[static_cast<std::size_t>(i)].mode = ActionMode::Intervention;
  const std::size_t before = t.learner().dataset(1).size();
  core::RouteCounts added;
  const core::RunRecord& run = t.recordPractice(core::PolicyId::dataset(1), straight, 4, r, &added);
  EXPECT_EQ(added, (core::RouteCounts{0, 15, 0, 0, 0, 0}));  // phase 1: into the primitive
  const core::Dataset& ds = t.learner().dataset(1);
  ASSERT_EQ(ds.size(), before + 15);
  EXPECT_EQ(ds.points[before].z, r.trace[10].z);
  EXPECT_EQ(ds.points[before].a, r.trace[10].a);
  EXPECT_EQ(ds.points.back().origin, (core::Origin{core::OriginKind::Intervention, -1, -1, run.id}));
  EXPECT_EQ(run.kind, core::RunKind::Practice);
  EXPECT_EQ(run.trace[12].mode, ActionMode::Intervention);
  EXPECT_EQ(core::breakdown(ds).intervention, 15u);
}

// A person who took over a robot that had not moved yet, and has not pressed a key, commands
// it to stand: those steps are not data. The first step that drives is.
TEST(Teaching, StandingTakeOverStepsAreNotData) {
  sim::Teaching t(test::paperArena(), {core::Learner({"left", "straight", "right"}, {}), {}});
  const CourseId straight = CourseId::region("straight");
  sim::Demonstrator d(test::paperArena().track(), test::paperArena().course(straight), 8);
  t.demonstrate(straight, 8, d);
  t.update();
  sim::LearnedPolicy robot(t.learner(), core::PolicyId::dataset(1));
  sim::EpisodeResult r = test::paperArena().run(straight, robot, 4);
  ASSERT_GT(r.trace.size(), 30u);
  for (auto& st : r.trace) st.mode = ActionMode::Robot;
  for (int i = 0; i < 20; ++i) {
    auto& st = r.trace[static_cast<std::size_t>(i)];
    st.mode = ActionMode::Intervention;
    if (i < 12) st.a = core::Act::Zero();
  }
  r.trace[12].a = core::Act(0.1, 0.0);  // the first key: 0.1 m/s
  r.trace[13].a = core::Act(0.0, 0.25);  // turning on the spot drives
  const std::size_t before = t.learner().dataset(1).size();
  core::RouteCounts added;
  t.recordPractice(core::PolicyId::dataset(1), straight, 4, r, &added);
  EXPECT_EQ(added, (core::RouteCounts{0, 8, 0, 0, 0, 0}));
  const core::Dataset& ds = t.learner().dataset(1);
  ASSERT_EQ(ds.size(), before + 8);
  EXPECT_EQ(ds.points[before].z, r.trace[12].z);
  EXPECT_EQ(ds.points[before + 1].a, core::Act(0.0, 0.25));
}

TEST(Teaching, LabelsGoOnTheLatestPracticeRun) {
  sim::Teaching t(test::paperArena(), {core::Learner({"left", "straight", "right"}, {}), {}});
  const CourseId straight = CourseId::region("straight");
  EXPECT_THROW(t.giveLabels({{0, core::Act(1, 0)}}), std::runtime_error);
  sim::Demonstrator d(test::paperArena().track(), test::paperArena().course(straight), 8);
  t.demonstrate(straight, 8, d);
  t.update();
  const core::RunRecord& run = t.practise(straight, 5);
  const core::RouteCounts n = t.giveLabels({{0, core::Act(1.0, 0.1)}, {6, core::Act(0.9, -0.1)}});
  EXPECT_EQ(n, (core::RouteCounts{0, 2, 0, 0, 0, 0}));
  const core::DataPoint& p = t.learner().dataset(1).points.back();
  EXPECT_EQ(p.z, run.trace[6].z);
  EXPECT_EQ(p.a, core::Act(0.9, -0.1));
  EXPECT_EQ(p.origin, (core::Origin{core::OriginKind::Label, -1, -1, run.id}));
  EXPECT_THROW(t.giveLabels({{100000, core::Act(1, 0)}}), std::invalid_argument);
}
