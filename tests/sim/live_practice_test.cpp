// A practice run driven live: the policy decides until the person takes over, the person's
// teleop target (from the robot's last command, static key steps) until they hand back; and
// the count of take-overs in a recorded trace.
#include "sim/live_practice.h"

#include <gtest/gtest.h>

#include "sim/demonstrator.h"
#include "sim/policy.h"
#include "sim/teaching.h"
#include "test_util.h"

using namespace scaffold;
using core::ActionMode;
using core::CourseId;

namespace {

void stepN(sim::Episode& e, sim::Controller& c, int n) {
  for (int i = 0; i < n && !e.done(); ++i) e.step(c.decide(e.observation(), e.stepIndex(), e.pose()));
}
}  // namespace

TEST(LivePractice, TheRobotDrivesUntilThePersonTakesOverFromItsLastCommand) {
  // A robot that always commands the same speeds, from a dataset it names.
  auto robot = std::make_unique<test::ConstantController>(sim::Decision{core::Act(0.6, 0.2), 2, 0.1, true, 1});
  test::ConstantController* r = robot.get();
  sim::LivePractice live(std::move(robot));
  live.begin();
  EXPECT_EQ(r->begun, 1);
  const auto e = test::paperArena().begin(CourseId::region("straight"), 5);
  // Keys while the robot drives change nothing.
  EXPECT_FALSE(live.press(sim::Key::Up));
  stepN(*e, live, 10);
  ASSERT_EQ(e->trace().size(), 10u);
  for (const auto& s : e->trace()) {
    EXPECT_EQ(s.mode, ActionMode::Robot);
    EXPECT_EQ(s.a, r->decision.a);
    EXPECT_EQ(s.selected, 2);
  }
  live.takeOver();
  EXPECT_TRUE(live.personDriving());
  EXPECT_EQ(live.teleop().target(), r->decision.a);  // the robot's command, not zero
  EXPECT_TRUE(live.press(sim::Key::Up));
  EXPECT_TRUE(live.press(sim::Key::Right));
  EXPECT_TRUE(live.press(sim::Key::Right));
  stepN(*e, live, 5);
  live.takeOver();  // already driving: not a second take-over
  // 0.6 + 0.1 m/s; 0.2 - 2 x 0.25 rad/s: the demonstration's static steps.
  const core::Act driven(0.7, 0.2 - 0.5);
  for (std::size_t i = 10; i < 15; ++i) {
    const auto& s = e->trace()[i];
    EXPECT_EQ(s.mode, ActionMode::Intervention);
    EXPECT_NEAR(s.a[0], driven[0], 1e-12);
    EXPECT_NEAR(s.a[1], driven[1], 1e-12);
    EXPECT_EQ(s.selected, -1);
  }
  live.handBack();
  EXPECT_FALSE(live.personDriving());
  stepN(*e, live, 4);
  for (std::size_t i = 15; i < 19; ++i) EXPECT_EQ(e->trace()[i].mode, ActionMode::Robot);
  // A second take-over starts from the robot's command again, not from where the hands left it.
  live.takeOver();
  EXPECT_EQ(live.teleop().target(), r->decision.a);
  stepN(*e, live, 3);
  EXPECT_EQ(live.takeovers(), 2);
  EXPECT_EQ(live.interventionSteps(), 8);
  EXPECT_EQ(live.keysPressed(), 3);
  const sim::TakeoverCount n = sim::countTakeovers(e->trace());
  EXPECT_EQ(n.takeovers, 2);
  EXPECT_EQ(n.steps, 8);
  // begin() starts afresh: the robot drives, nothing counted.
  live.begin();
  EXPECT_FALSE(live.personDriving());
  EXPECT_EQ(live.takeovers(), 0);
  EXPECT_EQ(live.interventionSteps(), 0);
}

TEST(LivePractice, TheLearnedPolicysStepsAreItsPredictions) {
  sim::Teaching t(test::paperArena(), {core::Learner({"left", "straight", "right"}, {}), {}});
  const CourseId straight = CourseId::region("straight");
  for (std::uint64_t k = 0; k < 2; ++k) {
    sim::Demonstrator hands(test::paperArena().track(), test::paperArena().course(straight), k);
    t.demonstrate(straight, 40 + k, hands);
  }
  t.update();
  const core::PolicyId p = t.policyFor(straight);
  sim::LivePractice live(std::make_unique<sim::LearnedPolicy>(t.learner(), p));
  live.begin();
  const auto e = test::paperArena().begin(straight, 8);
  stepN(*e, live, 20);
  // Same as the policy driving alone from the same seed (the episode's noise is seeded).
  sim::LearnedPolicy alone(t.learner(), p);
  const sim::EpisodeResult whole = test::paperArena().run(straight, alone, 8);
  ASSERT_GE(whole.trace.size(), 20u);
  for (std::size_t i = 0; i < 20; ++i) {
    const auto& s = e->trace()[i];
    EXPECT_EQ(s.mode, ActionMode::Robot);
    EXPECT_EQ(s.a, whole.trace[i].a);
    EXPECT_EQ(s.selected, 1);  // the straight primitive's dataset
    EXPECT_EQ(s.x, whole.trace[i].x);
  }
  const core::Act last = e->trace().back().a;
  live.takeOver();
  EXPECT_EQ(live.teleop().target(), last);
}

TEST(LivePractice, CountsTakeoversInATrace) {
  std::vector<core::TraceStep> trace(12);
  for (auto& s : trace) s.a = core::Act(0.5, 0.0);
  // R R I I I R I R R I I I: three take-overs, 7 steps.
  for (int i : {2, 3, 4, 6, 9, 10, 11}) trace[static_cast<std::size_t>(i)].mode = ActionMode::Intervention;
  trace[0].mode = ActionMode::Teleop;  // a person demonstrating is not a take-over
  trace[9].a = core::Act::Zero();  // a step that commands the robot to stand is driven, not data
  const sim::TakeoverCount n = sim::countTakeovers(trace);
  EXPECT_EQ(n.data, 6);
  EXPECT_FALSE(sim::isTakeoverData(trace[9]));
  EXPECT_EQ(n.takeovers, 3);
  EXPECT_EQ(n.steps, 7);
  EXPECT_EQ(sim::countTakeovers({}).takeovers, 0);
}
