// The teaching operations without a window: what the protocol and the workstation both call.
#include "sim/teaching.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "sim/demonstrator.h"
#include "sim/evaluation.h"
#include "sim/policy.h"
#include "test_util.h"

using namespace scaffold;
using core::CourseId;
using core::PolicyId;

namespace {
const CourseId kLeft = CourseId::region("left"), kStraight = CourseId::region("straight");


sim::Teaching fresh() {
  return sim::Teaching(test::paperArena(), {core::Learner({"left", "straight", "right"}, {}), {}});
}

const core::RunRecord& demo(sim::Teaching& t, const CourseId& c, std::uint64_t seed, core::RouteCounts* added = nullptr) {
  sim::Demonstrator hands(test::paperArena().track(), test::paperArena().course(c), seed);
  return t.demonstrate(c, seed, hands, added);
}

// Two demonstrations of each primitive, derived.
sim::TeachingState taughtState() {
  static const sim::TeachingState s = [] {
    sim::Teaching t = fresh();
    for (const char* r : {"left", "straight", "right"})
      for (std::uint64_t k = 0; k < 2; ++k) demo(t, CourseId::region(r), 30 + k);
    t.update();
    return t.state();
  }();
  return s;
}
}  // namespace

TEST(Teaching, ArenaCoursesAndEpisodes) {
  const sim::Course full = test::paperArena().course(CourseId::full());
  EXPECT_EQ(full.s_start, test::paperArena().track().startS());
  EXPECT_EQ(full.s_end, test::paperArena().track().finishS());
  EXPECT_EQ(test::paperArena().course(kLeft).s_start, test::paperArena().track().region("left")->from);
  EXPECT_THROW(test::paperArena().course(CourseId::region("chicane")), std::invalid_argument);
  // A live episode starts where a whole run from the same seed starts.
  const auto live = test::paperArena().begin(kStraight, 9);
  sim::Demonstrator hands(test::paperArena().track(), test::paperArena().course(kStraight), 1);
  const sim::EpisodeResult whole = test::paperArena().run(kStraight, hands, 9);
  EXPECT_EQ(live->pose().x, whole.trace.front().x);
  EXPECT_EQ(live->pose().theta, whole.trace.front().theta);
}

TEST(Teaching, SeedsAreTheProtocolsStreams) {
  EXPECT_EQ(sim::seeds::demo(7, 2, 3), sim::streamSeed(7, 10203));
  EXPECT_EQ(sim::seeds::practice(7, 0, 4), sim::streamSeed(7, 21004));
  EXPECT_EQ(sim::seeds::fullPractice(7, 5), sim::streamSeed(7, 50005));
  EXPECT_EQ(sim::seeds::fullDemo(7, 5), sim::streamSeed(7, 60005));
  EXPECT_EQ(sim::seeds::curve(7), sim::streamSeed(7, 80000));
  EXPECT_EQ(sim::seeds::evaluation(7), sim::streamSeed(7, 90000));
  EXPECT_EQ(sim::seeds::workstation(core::RunKind::Demo, 2, 5), 2u * 7919 + 5);
  EXPECT_EQ(sim::seeds::workstation(core::RunKind::Practice, 2, 5), 2u * 104729 + 5);
  // The window's draws: one counter for both kinds, from the session's next id.
  sim::Teaching t = fresh();
  EXPECT_EQ(t.nextSeed(core::RunKind::Demo), 7919u + 1);
  EXPECT_EQ(t.nextSeed(core::RunKind::Practice), 2u * 104729 + 1);
}

TEST(Teaching, ARegionDemonstrationGoesToItsPrimitiveAndIsRecorded) {
  sim::Teaching t = fresh();
  core::RouteCounts added;
  const core::RunRecord& r = demo(t, kLeft, 5, &added);
  EXPECT_EQ(r.id, 1);
  EXPECT_EQ(r.kind, core::RunKind::Demo);
  EXPECT_EQ(r.phase, 1);
  EXPECT_EQ(r.policy, "left");
  EXPECT_EQ(r.course, kLeft);
  EXPECT_EQ(r.seed, 5u);
  EXPECT_EQ(r.outcome, core::Outcome::Success);
  EXPECT_EQ(added, (core::RouteCounts{r.trace.size(), 0, 0, 0, 0, 0}));
  EXPECT_EQ(t.history().next_id, 2);
  const core::Dataset& d = t.learner().dataset(0);
  ASSERT_EQ(d.size(), r.trace.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d.points[i].z, r.trace[i].z);
    EXPECT_EQ(d.points[i].a, r.trace[i].a);
    EXPECT_EQ(d.points[i].origin.run, r.id);
  }
  // The policy is stale until the explicit update.
  EXPECT_TRUE(t.learner().stale(PolicyId::dataset(0)));
  t.update(PolicyId::dataset(0));
  EXPECT_FALSE(t.learner().stale(PolicyId::dataset(0)));
}

TEST(Teaching, AFullTrackDemonstrationIsRoutedLikeFeedback) {
  sim::Teaching t(test::paperArena(), taughtState());
  const core::Learner before = t.learner();
  core::RouteCounts added;
  const core::RunRecord& r = demo(t, CourseId::full(), 8, &added);
  EXPECT_EQ(r.phase, 2);
  EXPECT_EQ(r.policy, "scaffold");
  // Each step where the scaffolded policy selects it: strong support to the primitive, weak to
  // its feedback dataset.
  core::RouteCounts want(6, 0);
  for (const auto& s : r.trace) {
    const core::PolicyOutput o = before.scaffold(s.z);
    ++want[static_cast<std::size_t>(o.strong ? o.selected : o.selected + 3)];
  }
  EXPECT_EQ(added, want);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(t.learner().dataset(j).size(), before.dataset(j).size() + want[static_cast<std::size_t>(j)]);
}

TEST(Teaching, PracticeNeedsDataAndRecordsTheRun) {
  sim::Teaching t = fresh();
  EXPECT_THROW(t.practise(kLeft, 1), std::runtime_error);
  EXPECT_THROW(t.practise(CourseId::full(), 1), std::runtime_error);
  EXPECT_THROW(t.practise(CourseId::region("chicane"), 1), std::invalid_argument);
  t.restore(taughtState());
  const core::RunRecord& r = t.practise(kLeft, 77);
  EXPECT_EQ(r.kind, core::RunKind::Practice);
  EXPECT_EQ(r.phase, 1);
  EXPECT_EQ(r.policy, "left");
  EXPECT_EQ(t.history().phase, 1);
  // The run is the learned policy driving from the seed, on the arena's episode configuration.
  sim::LearnedPolicy left(t.learner(), PolicyId::dataset(0));
  const sim::EpisodeResult direct = test::paperArena().run(kLeft, left, 77);
  ASSERT_EQ(r.trace.size(), direct.trace.size());
  EXPECT_EQ(r.trace.back().x, direct.trace.back().x);
  EXPECT_EQ(r.completion, direct.metrics.completion);
  for (const auto& s : r.trace) EXPECT_EQ(s.selected, 0);
  const core::RunRecord& full = t.practise(CourseId::full(), 78);
  EXPECT_EQ(full.phase, 2);
  EXPECT_EQ(full.policy, "scaffold");
  EXPECT_EQ(t.history().phase, 2);
}

TEST(Teaching, FeedbackGoesOnTheLatestPracticeRun) {
  sim::Teaching t(test::paperArena(), taughtState());
  EXPECT_THROW(t.giveFeedback({0, 3, true, -1, -1}), std::runtime_error);  // demonstrations only
  const core::RunRecord& r = t.practise(kStraight, 3);
  const std::size_t before = t.learner().dataset(1).size();
  const core::RouteCounts added = t.giveFeedback({2, 11, false, 1, core::parameterIndex(1, "inc")});
  EXPECT_EQ(added, (core::RouteCounts{0, 10, 0, 0, 0, 0}));  // phase 1: to the primitive that drove
  const core::Dataset& d = t.learner().dataset(1);
  ASSERT_EQ(d.size(), before + 10);
  EXPECT_NEAR(d.points.back().a[0], r.trace[11].a[0] + 0.2, 1e-12);
  EXPECT_EQ(d.points.back().origin.run, r.id);
  ASSERT_EQ(r.feedback.size(), 1u);
  EXPECT_EQ(r.feedback[0].added, added);
  EXPECT_THROW(t.giveFeedback({0, 100000, true, -1, -1}), std::invalid_argument);
  EXPECT_EQ(r.feedback.size(), 1u);
  // A later demonstration does not become the run feedback goes on.
  const int id = r.id;
  demo(t, kStraight, 4);
  EXPECT_EQ(t.history().latestPractice()->id, id);
}

TEST(Teaching, PreviewShowsTheCorrectionAndTheGhostPath) {
  sim::Teaching t(test::paperArena(), taughtState());
  const core::RunRecord& r = t.practise(kLeft, 12);
  ASSERT_GT(r.trace.size(), 40u);
  const core::FeedbackItem item{10, 39, false, 7, core::parameterIndex(7, "tighten")};
  const sim::CorrectionPreview p = t.preview(r, item);
  EXPECT_EQ(p.corrected, t.learner().correctedActions(r.trace, item));
  ASSERT_EQ(p.executed.size(), 30u);
  EXPECT_EQ(p.executed.front(), r.trace[10].a);
  EXPECT_EQ(p.policies, std::vector<int>{0});
  // Tighten: omega up by the fraction, v down by it (clamped).
  EXPECT_NEAR(p.corrected_mean[1], 1.25 * p.executed_mean[1], 1e-9);
  EXPECT_NEAR(p.corrected_mean[0], 0.75 * p.executed_mean[0], 1e-9);
  ASSERT_EQ(p.ghost.size(), 31u);
  EXPECT_EQ(p.ghost.front().x, r.trace[10].x);
  EXPECT_EQ(p.ghost.front().y, r.trace[10].y);
  // Nothing is applied by a preview.
  EXPECT_TRUE(r.feedback.empty());
  EXPECT_FALSE(t.learner().stale(PolicyId::scaffold()));
}

TEST(Teaching, DrivenPathIsTheNoiseFreeMotionModel) {
  const double dt = 1.0 / 30;
  // Straight: n steps at v along the heading.
  const auto line = sim::drivenPath({1, 2, std::numbers::pi / 2}, std::vector<core::Act>(30, core::Act(1.5, 0)), dt);
  ASSERT_EQ(line.size(), 31u);
  EXPECT_NEAR(line.back().x, 1.0, 1e-12);
  EXPECT_NEAR(line.back().y, 2.0 + 1.5, 1e-12);
  // Constant turn: Euler steps of Eq. 3 with heading k*a at step k (a = omega*dt), whose sums
  // have the closed forms sum cos(k a) = sin(n a/2) cos((n-1) a/2) / sin(a/2), likewise sin.
  const double v = 1.2, w = 0.9;
  const int n = 50;
  const auto arc = sim::drivenPath({0, 0, 0}, std::vector<core::Act>(static_cast<std::size_t>(n), core::Act(v, w)), dt);
  const double a = w * dt, g = std::sin(n * a / 2) / std::sin(a / 2);
  EXPECT_NEAR(arc.back().x, v * dt * g * std::cos((n - 1) * a / 2), 1e-12);
  EXPECT_NEAR(arc.back().y, v * dt * g * std::sin((n - 1) * a / 2), 1e-12);
}

TEST(Teaching, DeletingADemonstration) {
  sim::Teaching t(test::paperArena(), taughtState());
  const std::size_t before = t.learner().dataset(1).size();
  const int id = t.history().runs[2].id;  // the first demonstration of "straight"
  const std::size_t n = t.history().runs[2].trace.size();
  EXPECT_EQ(t.deleteDemonstration(id), n);
  EXPECT_EQ(t.learner().dataset(1).size(), before - n);
  EXPECT_EQ(t.history().find(id), nullptr);
  EXPECT_THROW(t.deleteDemonstration(id), std::invalid_argument);
  const int practice = t.practise(kLeft, 2).id;
  EXPECT_THROW(t.deleteDemonstration(practice), std::invalid_argument);
}

TEST(Teaching, RestoreBringsBackLearnerAndHistory) {
  sim::Teaching t(test::paperArena(), taughtState());
  const sim::TeachingState before = t.state();
  t.practise(kLeft, 5);
  t.giveFeedback({0, 9, true, -1, -1});
  t.update();
  t.restore(before);
  EXPECT_EQ(t.history(), before.history);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(t.learner().dataset(j), before.learner.dataset(j));
  EXPECT_EQ(t.learner().scaffold(core::Obs::Constant(0.2)).a, before.learner.scaffold(core::Obs::Constant(0.2)).a);
}

// The window's undo: the state before comes back but ids do not go back, so the next run's id
// is new; restore() would take next_id back and hand an undone run's id out again.
TEST(Teaching, RestoringKeepingIdsNeverHandsAnIdOutTwice) {
  sim::Teaching t(test::paperArena(), taughtState());
  const sim::TeachingState before = t.state();
  const int undone = t.practise(kLeft, 5).id;
  t.restoreKeepingIds(before);
  EXPECT_EQ(t.history().runs, before.history.runs);
  EXPECT_EQ(t.history().next_id, undone + 1);
  EXPECT_EQ(t.practise(kLeft, 6).id, undone + 1);
  // Undoing both runs: the state of before, and the next id still beyond both.
  t.restoreKeepingIds(before);
  EXPECT_EQ(t.history().runs, before.history.runs);
  EXPECT_EQ(t.history().next_id, undone + 2);
}

TEST(Teaching, TheSessionImageRoundTrips) {
  sim::Teaching t(test::paperArena(), taughtState());
  t.practise(CourseId::full(), 21);
  t.giveFeedback({5, 25, false, 3, core::parameterIndex(3, "inc")});
  t.update();
  core::EvaluationRecord eval;
  eval.label = "scaffolded policy on the full track after run #3 (N=2, seed 1)";
  eval.policy = "scaffold", eval.after_run = t.history().runs.back().id, eval.seed = 1;
  eval.summary = sim::summarize(sim::evaluatePolicy(t.arena().track(), t.learner(), PolicyId::scaffold(),
                                                    t.arena().course(CourseId::full()), 2, 1, 1));
  t.addEvaluation(eval);
  const core::Session image = t.image();
  EXPECT_EQ(image.evaluations, std::vector<core::EvaluationRecord>{eval});
  EXPECT_EQ(image.history, t.history().runs);
  EXPECT_EQ(image.phase, 2);
  EXPECT_EQ(image.next_id, t.history().next_id);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(image.bandwidths[static_cast<std::size_t>(j)], t.learner().bandwidth(j));
  const std::string path = (std::filesystem::temp_directory_path() / "scaffold_teaching_image.json").string();
  core::saveSession(path, image);
  const auto back = sim::Teaching::open(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back->history(), t.history());
  EXPECT_EQ(back->evaluations(), t.evaluations());
  EXPECT_FALSE(back->learner().stale(PolicyId::scaffold()));  // derived on opening
  for (int j = 0; j < 6; ++j) EXPECT_EQ(back->learner().bandwidth(j), t.learner().bandwidth(j));
  const core::Obs z = core::Obs::Constant(0.3);
  EXPECT_EQ(back->learner().scaffold(z).a, t.learner().scaffold(z).a);
  EXPECT_EQ(back->arena().track().json(), test::paperArena().track().json());
  EXPECT_THROW(sim::Teaching::open(path), std::runtime_error);  // gone
}

TEST(Teaching, AStretchStartsWhereTheRobotWas) {
  sim::Teaching t(test::paperArena(), taughtState());
  const core::RunRecord& r = t.practise(CourseId::full(), 5);
  ASSERT_GT(r.trace.size(), 60u);
  const sim::Stretch s = t.stretchOf(r, 20, 49);
  const core::TraceStep& a = r.trace[20];
  EXPECT_TRUE(s.course == CourseId::full());
  EXPECT_EQ(s.start.pose.x, a.x);
  EXPECT_EQ(s.start.pose.theta, a.theta);
  EXPECT_EQ(s.start.velocity, core::Act(a.z[0], a.z[1]));  // the measured velocity there
  EXPECT_EQ(s.target, a.a);                                  // the command the teleop target starts at
  // The stretch runs from the robot's arc length at step 20 to that at step 49, within the course.
  const sim::Course full = test::paperArena().course(CourseId::full());
  EXPECT_NEAR(s.along.s_start, full.s_start + a.progress, 0.3);
  EXPECT_NEAR(s.along.s_end, full.s_start + r.trace[49].progress, 0.3);
  EXPECT_GE(s.along.s_end, s.along.s_start + 0.5);
  EXPECT_LE(s.along.s_end, full.s_end);
  const int n = static_cast<int>(r.trace.size());
  EXPECT_THROW(t.stretchOf(r, -1, 3), std::invalid_argument);
  EXPECT_THROW(t.stretchOf(r, 5, 4), std::invalid_argument);
  EXPECT_THROW(t.stretchOf(r, 0, n), std::invalid_argument);
}

TEST(Teaching, AStretchDemonstrationIsKeptAndRoutedFromItsStart) {
  sim::Teaching t(test::paperArena(), taughtState());
  const core::RunRecord& r = t.practise(CourseId::full(), 5);
  const int id = r.id;
  const sim::Stretch s = t.stretchOf(r, 20, 79);
  const core::Learner before = t.learner();
  sim::Demonstrator hands(test::paperArena().track(), s.along, 6);
  hands.setStartTarget(s.target);
  core::RouteCounts added;
  double driven = 0;
  const core::RunRecord* d = t.demonstrateStretch(s, 6, hands, &added, &driven);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(driven, d->duration);
  EXPECT_EQ(d->kind, core::RunKind::Demo);
  EXPECT_TRUE(d->course == CourseId::full());
  EXPECT_EQ(d->trace.front().x, s.start.pose.x);  // it starts from the robot's pose ...
  EXPECT_EQ(d->trace.front().z[0], s.start.velocity[0]);  // ... moving as the robot was
  EXPECT_EQ(d->stretch_run, id);  // the record names where it took over
  EXPECT_EQ(d->stretch_step, 20);
  // Every demonstrated point is routed, as a full-track demonstration's are.
  std::size_t n = 0;
  for (auto x : added) n += x;
  EXPECT_EQ(n, d->trace.size());
  EXPECT_EQ(t.learner().totalPoints(), before.totalPoints() + n);
  // A demonstration is not a practice run: feedback still goes on the practice run.
  EXPECT_EQ(t.history().latestPractice()->id, id);
}

// Taking an answer back: the learner as before it, the run's feedback gone, the stretch
// demonstrations the answer added gone from the history; a run recorded since stays.
TEST(Teaching, TakingAnAnswerBackLeavesTheRunsRecordedSince) {
  sim::Teaching t(test::paperArena(), taughtState());
  const int id = t.practise(CourseId::full(), 5).id;
  const core::Learner before = t.learner();
  const int first_added = t.history().next_id;
  t.giveFeedback({10, 39, false, 0, core::parameterIndex(0, "cw")});
  t.update();  // the stretch's points are routed by the scaffolded policy
  const sim::Stretch s = t.stretchOf(*t.history().find(id), 40, 89);
  sim::Demonstrator hands(test::paperArena().track(), s.along, 6);
  hands.setStartTarget(s.target);
  ASSERT_NE(t.demonstrateStretch(s, 6, hands), nullptr);
  const int end_added = t.history().next_id;
  ASSERT_GT(t.learner().totalPoints(), before.totalPoints() + 30);
  t.update();
  const int next = t.practise(CourseId::full(), 7).id;  // the run that showed the answer failed
  const std::size_t runs = t.history().runs.size();
  t.takeBack(before, id, first_added, end_added);
  EXPECT_EQ(t.learner().totalPoints(), before.totalPoints());
  for (int j = 0; j < before.datasetCount(); ++j) EXPECT_TRUE(t.learner().dataset(j) == before.dataset(j)) << j;
  EXPECT_TRUE(t.history().find(id)->feedback.empty());
  EXPECT_EQ(t.history().find(first_added), nullptr);  // the stretch demonstration
  ASSERT_NE(t.history().find(next), nullptr);
  EXPECT_EQ(t.history().runs.size(), runs - 1);
  EXPECT_EQ(t.history().latestPractice()->id, next);  // feedback would go on the latest run
  EXPECT_THROW(t.takeBack(before, 999999, 0, 0), std::invalid_argument);
}

// The window's take-back, on a session whose learner before the feedback is not kept: the
// run's feedback points leave every dataset (the datasets are as before the feedback) and its
// items the record; a run without feedback is refused.
TEST(Teaching, TakingFeedbackBackRemovesItsPoints) {
  sim::Teaching t(test::paperArena(), taughtState());
  const int id = t.practise(kStraight, 3).id;
  const core::Learner before = t.learner();
  t.giveFeedback({2, 11, false, 1, core::parameterIndex(1, "inc")});
  t.giveFeedback({12, 20, true, -1, -1});
  EXPECT_EQ(t.takeBackFeedback(id), 19u);
  for (int j = 0; j < before.datasetCount(); ++j) EXPECT_TRUE(t.learner().dataset(j) == before.dataset(j)) << j;
  EXPECT_TRUE(t.history().find(id)->feedback.empty());
  EXPECT_THROW(t.takeBackFeedback(id), std::invalid_argument);
  EXPECT_THROW(t.takeBackFeedback(999999), std::invalid_argument);
}
