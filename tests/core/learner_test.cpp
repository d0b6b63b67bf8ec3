#include "core/learner.h"

#include <gtest/gtest.h>

#include <random>

using namespace scaffold::core;

namespace {
// Three primitives in separate clusters along z3, each with a constant action.
Learner clusteredLearner() {
  Learner l({"left", "straight", "right"}, LearnerConfig{});
  std::mt19937 g(11);
  std::normal_distribution<double> n(0, 0.05);
  for (int c = 0; c < 3; ++c) {
    Dataset d;
    for (int i = 0; i < 60; ++i) {
      DataPoint p;
      for (int k = 0; k < kObsDim; ++k) p.z[k] = n(g);
      p.z[3] += c - 1.0;
      p.a = Act(1.0 + c, 1.0 - c);
      d.points.push_back(p);
    }
    l.setDataset(c, d);
  }
  l.update();
  return l;
}

std::vector<TraceStep> traceAt(const Learner& l, const std::vector<Obs>& zs, bool scaffold, int dataset = 0) {
  std::vector<TraceStep> t;
  for (const auto& z : zs) {
    const PolicyOutput o = scaffold ? l.scaffold(z) : l.predict(dataset, z);
    TraceStep s;
    s.z = z, s.a = o.a, s.selected = o.selected, s.strong = o.strong, s.nn_distance = o.nn_distance;
    t.push_back(s);
  }
  return t;
}
}  // namespace

TEST(Learner, NamesAndIndices) {
  const Learner l({"left", "straight", "right"}, {});
  EXPECT_EQ(l.datasetCount(), 6);
  EXPECT_EQ(l.indexOf("right"), 2);
  EXPECT_EQ(l.indexOf("straight.feedback"), 4);
  EXPECT_EQ(l.indexOf("nope"), -1);
}

// The scaffolded policy can select a primitive whose own dataset or whose feedback set has
// points (selection chooses among all 2N), not one with neither.
TEST(Learner, APrimitiveIsSelectableWithDataInEitherOfItsDatasets) {
  Learner l({"left", "straight", "right"}, {});
  Dataset d;
  d.points.push_back({Obs::Zero(), Act(1, 0), {}});
  l.setDataset(0, d);  // left's own
  l.setDataset(5, d);  // right.feedback
  EXPECT_TRUE(l.selectable(0));
  EXPECT_FALSE(l.selectable(1));
  EXPECT_TRUE(l.selectable(2));
}

TEST(Learner, ScaffoldSelectsTheClusterAndPredictsItsAction) {
  const Learner l = clusteredLearner();
  for (int c = 0; c < 3; ++c) {
    Obs z = Obs::Zero();
    z[3] = c - 1.0;
    const PolicyOutput o = l.scaffold(z);
    EXPECT_EQ(o.selected, c);
    EXPECT_NEAR(o.a[0], 1.0 + c, 1e-6);
    EXPECT_TRUE(o.strong);
  }
}

TEST(Learner, PhaseTwoFeedbackIsRoutedBySupport) {
  Learner l = clusteredLearner();
  Obs near = Obs::Zero();
  near[3] = 0.0;  // inside "straight": strongly supported
  Obs far = Obs::Zero();
  far[3] = 0.0;
  far[0] = 5.0;  // far from every dataset along z0: weakly supported, still selects a primitive
  auto trace = traceAt(l, {near, far}, true);
  ASSERT_TRUE(trace[0].strong);
  ASSERT_FALSE(trace[1].strong);
  const int sel_far = trace[1].selected;
  FeedbackItem item;
  item.first = 0, item.last = 1, item.credit = false, item.op = 1, item.param = 1;  // faster
  const std::size_t before = l.dataset(1).size();
  const RouteCounts c = l.applyFeedback(trace, item, 2, 7);
  EXPECT_EQ(c[1], 1u);
  EXPECT_EQ(c[static_cast<std::size_t>(sel_far + 3)], 1u);
  EXPECT_EQ(l.dataset(1).size(), before + 1);
  const DataPoint& added = l.dataset(sel_far + 3).points.back();
  EXPECT_EQ(added.origin.kind, OriginKind::Operator);
  EXPECT_EQ(added.origin.op, 1);
  EXPECT_EQ(added.origin.run, 7);
  EXPECT_NEAR(added.a[0], trace[1].a[0] + 0.2, 1e-12);
  // Re-derived, the feedback dataset now takes part in selection near its point.
  l.update();
  EXPECT_EQ(l.select(far), sel_far + 3);
  // And points predicted by the feedback policy stay with it, even when weak.
  auto t2 = traceAt(l, {far}, true);
  EXPECT_EQ(t2[0].selected, sel_far + 3);
  item.first = item.last = 0, item.credit = true;
  const RouteCounts c2 = l.applyFeedback(t2, item, 2, 8);
  EXPECT_EQ(c2[static_cast<std::size_t>(sel_far + 3)], 1u);
}

TEST(Learner, PhaseOneCreditGoesToTheExecutingDataset) {
  Learner l = clusteredLearner();
  Obs far = Obs::Zero();
  far[0] = 5.0;
  auto trace = traceAt(l, {far, far, far}, false, 2);
  FeedbackItem credit;
  credit.first = 0, credit.last = 2;
  const RouteCounts c = l.applyFeedback(trace, credit, 1, 3);
  EXPECT_EQ(c[2], 3u);
  EXPECT_EQ(l.dataset(5).size(), 0u);
  EXPECT_EQ(l.dataset(2).points.back().origin.kind, OriginKind::Credit);
  EXPECT_EQ(l.dataset(2).points.back().a, trace[2].a);
}

TEST(Learner, BadSegmentsAreRejected) {
  Learner l = clusteredLearner();
  auto trace = traceAt(l, {Obs::Zero()}, true);
  FeedbackItem item;
  item.first = 0, item.last = 3;
  EXPECT_THROW(l.applyFeedback(trace, item, 2, 1), std::invalid_argument);
  item.last = 0, item.credit = false, item.op = 9, item.param = 0;
  EXPECT_THROW(l.applyFeedback(trace, item, 2, 1), std::invalid_argument);
}

TEST(Learner, RetunesOnlyWhenTheDatasetGrewEnough) {
  Learner l = clusteredLearner();
  const BandwidthState b = l.bandwidth(0);
  EXPECT_EQ(b.tuned_at, 60u);
  Dataset d = l.dataset(0);
  d.points.push_back(d.points.front());
  l.setDataset(0, d);
  l.update(PolicyId::dataset(0));
  EXPECT_EQ(l.bandwidth(0).tuned_at, 60u);  // 61 < 1.25 * 60
  for (int i = 0; i < 20; ++i) d.points.push_back(d.points[static_cast<std::size_t>(i)]);
  l.setDataset(0, d);
  l.update(PolicyId::dataset(0));
  EXPECT_EQ(l.bandwidth(0).tuned_at, 81u);
}

TEST(Learner, PredictingFromAStalePolicyIsRefused) {
  Learner l = clusteredLearner();
  const Obs z = Obs::Zero();
  EXPECT_FALSE(l.stale(PolicyId::scaffold()));
  l.addPoints(0, {{z, Act(0.5, 0.5), {}}});
  EXPECT_TRUE(l.stale(PolicyId::dataset(0)));
  EXPECT_FALSE(l.stale(PolicyId::dataset(1)));
  EXPECT_TRUE(l.stale(PolicyId::scaffold()));
  EXPECT_THROW(l.predict(0, z), StalePolicy);
  EXPECT_THROW(l.scaffold(z), StalePolicy);
  EXPECT_THROW(l.select(z), StalePolicy);
  EXPECT_NO_THROW(l.predict(1, z));  // untouched
  // Only what the dataset policy needs: it predicts again, the selection is still stale.
  l.update(PolicyId::dataset(0));
  EXPECT_NO_THROW(l.predict(0, z));
  EXPECT_THROW(l.scaffold(z), StalePolicy);
  l.update();
  EXPECT_FALSE(l.stale(PolicyId::scaffold()));
  EXPECT_NO_THROW(l.scaffold(z));
  // A set bandwidth makes its policy stale; nothing else.
  l.setBandwidth(2, {InvBandwidth::Constant(3.0), 60, true});
  EXPECT_TRUE(l.stale(PolicyId::dataset(2)));
  EXPECT_FALSE(l.stale(PolicyId::dataset(0)));
  l.update();
  EXPECT_EQ(l.model(2).invBandwidth(), InvBandwidth::Constant(3.0));
}

TEST(Learner, UpdateRederivesOnlyTheStaleAndIsRepeatable) {
  Learner l = clusteredLearner();
  const Learner before = l;
  l.update();  // nothing stale: nothing changes
  for (int j = 0; j < 3; ++j) EXPECT_EQ(l.bandwidth(j), before.bandwidth(j));
  EXPECT_EQ(l.scaffold(Obs::Constant(0.1)).a, before.scaffold(Obs::Constant(0.1)).a);
  // Re-deriving the same data again gives the same policy (the re-tune rule looks at sizes only).
  Dataset d = l.dataset(1);
  l.setDataset(1, d);
  l.update();
  EXPECT_EQ(l.bandwidth(1), before.bandwidth(1));
  EXPECT_EQ(l.predict(1, Obs::Constant(0.2)).a, before.predict(1, Obs::Constant(0.2)).a);
}

TEST(Learner, CancelledUpdateLeavesThePolicyStale) {
  Learner l({"left", "straight", "right"}, {});
  Dataset d;
  for (int i = 0; i < 40; ++i) d.points.push_back({Obs::Constant(0.01 * i), Act(1, 0), {}});
  l.setDataset(0, d);
  std::atomic<bool> cancel{true};
  EXPECT_THROW(l.update({1, &cancel}), Cancelled);
  EXPECT_TRUE(l.stale(PolicyId::dataset(0)));
  EXPECT_EQ(l.bandwidth(0).tuned_at, 0u);
  cancel = false;
  l.update({1, &cancel});
  EXPECT_EQ(l.bandwidth(0).tuned_at, 40u);
  EXPECT_FALSE(l.stale(PolicyId::scaffold()));
}

TEST(Learner, DemonstrationsGoToTheirDatasetOrAreRoutedByTheFpsRule) {
  Learner l = clusteredLearner();
  Obs near = Obs::Zero();  // inside "straight"
  Obs far = Obs::Zero();
  far[0] = 5.0;  // weakly supported
  std::vector<TraceStep> demo(2);
  demo[0].z = near, demo[0].a = Act(0.3, 0.1);
  demo[1].z = far, demo[1].a = Act(0.4, 0.2);
  // Into a primitive: every step, as demonstrated, with the demonstration's id.
  const RouteCounts into = l.addDemonstration(demo, PolicyId::dataset(2), 12);
  EXPECT_EQ(into, (RouteCounts{0, 0, 2, 0, 0, 0}));
  EXPECT_EQ(l.dataset(2).points.back().origin, (Origin{OriginKind::Demo, -1, -1, 12}));
  EXPECT_EQ(l.dataset(2).points.back().a, demo[1].a);
  // Full track: each step where the scaffolded policy would select and with its support.
  l = clusteredLearner();
  const int sel_far = l.scaffold(far).selected;
  ASSERT_FALSE(l.scaffold(far).strong);
  ASSERT_TRUE(l.scaffold(near).strong);
  const RouteCounts routed = l.addDemonstration(demo, PolicyId::scaffold(), 13);
  RouteCounts want(6, 0);
  ++want[static_cast<std::size_t>(l.indexOf("straight"))];
  ++want[static_cast<std::size_t>(sel_far + 3)];  // weak: to the selected primitive's feedback set
  EXPECT_EQ(routed, want);
  // Nothing to select from: nothing routed.
  Learner empty({"left", "straight", "right"}, {});
  EXPECT_EQ(empty.addDemonstration(demo, PolicyId::scaffold(), 1), RouteCounts(6, 0));
}

TEST(Learner, CorrectedActionsRampAlongTheSegment) {
  const Learner l = clusteredLearner();
  std::vector<TraceStep> trace(6);
  for (auto& s : trace) s.a = Act(1.0, 0.4);
  // Operator 5 (incremental fractional, translational), "inc": v * (1 + 0.25 * progress),
  // progress 0 at the segment's first step and 1 at its last.
  const std::vector<Act> c = l.correctedActions(trace, {1, 5, false, 5, parameterIndex(5, "inc")});
  ASSERT_EQ(c.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(c[static_cast<std::size_t>(i)][0], 1.0 + 0.25 * i / 4.0, 1e-15) << i;
    EXPECT_EQ(c[static_cast<std::size_t>(i)][1], 0.4);
  }
  // A one-step segment takes the whole ramp; credit leaves the actions as executed.
  EXPECT_NEAR(l.correctedActions(trace, {2, 2, false, 5, 1})[0][0], 1.25, 1e-15);
  EXPECT_EQ(l.correctedActions(trace, {0, 1, true, -1, -1})[1], trace[1].a);
  EXPECT_THROW(l.correctedActions(trace, {3, 6, true, -1, -1}), std::invalid_argument);
}

TEST(Learner, RemovingADemonstrationTouchesOnlyItsPoints) {
  Learner l = clusteredLearner();
  std::vector<TraceStep> demo(3);
  for (auto& s : demo) s.z = Obs::Constant(0.05);
  l.addDemonstration(demo, PolicyId::dataset(1), 7);
  l.addDemonstration(demo, PolicyId::dataset(2), 7);
  l.update();
  EXPECT_EQ(l.removeDemonstration(7), 6u);
  EXPECT_EQ(l.dataset(1).size(), 60u);
  EXPECT_EQ(l.dataset(2).size(), 60u);
  EXPECT_TRUE(l.stale(PolicyId::dataset(1)));
  EXPECT_FALSE(l.stale(PolicyId::dataset(0)));
  EXPECT_EQ(l.removeDemonstration(7), 0u);
}

// A practice run's feedback points (credit and operators, origin run 9) go; its neighbours'
// feedback, demonstrations and other origins of the same run id stay.
TEST(Learner, RemovingFeedbackTouchesOnlyThatRunsFeedback) {
  Learner l = clusteredLearner();
  const std::size_t before1 = l.dataset(1).size(), before4 = l.dataset(4).size();
  const auto point = [](OriginKind k, int run) { return DataPoint{Obs::Constant(0.05), Act::Zero(), {k, -1, -1, run}}; };
  l.addPoints(1, {point(OriginKind::Credit, 9), point(OriginKind::Operator, 9), point(OriginKind::Operator, 8)});
  l.addPoints(4, {point(OriginKind::Operator, 9), point(OriginKind::Demo, 9), point(OriginKind::Label, 9)});
  l.update();
  EXPECT_EQ(l.removeFeedback(9), 3u);
  EXPECT_EQ(l.dataset(1).size(), before1 + 1);
  EXPECT_EQ(l.dataset(1).points.back().origin.run, 8);
  EXPECT_EQ(l.dataset(4).size(), before4 + 2);  // the demonstration and the label stay
  EXPECT_TRUE(l.stale(PolicyId::dataset(1)));
  EXPECT_FALSE(l.stale(PolicyId::dataset(0)));
  EXPECT_EQ(l.removeFeedback(9), 0u);
}

TEST(Learner, PoliciesHaveNamesAndDataOrNot) {
  Learner l({"left", "straight", "right"}, {});
  EXPECT_FALSE(l.hasData(PolicyId::scaffold()));
  l.addPoints(4, {{Obs::Zero(), Act::Zero(), {}}});
  EXPECT_TRUE(l.hasData(PolicyId::scaffold()));
  EXPECT_TRUE(l.hasData(PolicyId::dataset(4)));
  EXPECT_FALSE(l.hasData(PolicyId::dataset(1)));
  EXPECT_EQ(l.policyName(PolicyId::scaffold()), "scaffold");
  EXPECT_EQ(l.policyName(PolicyId::dataset(4)), "straight.feedback");
  PolicyId p = PolicyId::scaffold();
  EXPECT_TRUE(l.policyNamed("right", p));
  EXPECT_EQ(p, PolicyId::dataset(2));
  EXPECT_TRUE(l.policyNamed("scaffold", p));
  EXPECT_TRUE(p.isScaffold());
  EXPECT_FALSE(l.policyNamed("up", p));
  EXPECT_THROW(PolicyId::dataset(-1), std::invalid_argument);
  EXPECT_THROW(PolicyId::scaffold().dataset(), std::logic_error);
}

TEST(Learner, AnUpdateSharesItsTuningBudgetAndNamesTheTunesItCut) {
  // With the default budget these small datasets tune to the end.
  Learner l = clusteredLearner();
  EXPECT_TRUE(l.budgetCutTunes().empty());
  EXPECT_EQ(l.budgetNote(), "");
  // A budget of one kernel evaluation: every fresh search stops after its first candidate,
  // the grid's first factor times the base bandwidth.
  LearnerConfig cfg;
  cfg.tune_budget = 1;
  Learner cut({"left", "straight", "right"}, cfg);
  for (int j = 0; j < 3; ++j) cut.setDataset(j, l.dataset(j));
  cut.update();
  EXPECT_EQ(cut.budgetCutTunes(), (std::vector<std::string>{"left", "straight", "right", "scaffold"}));
  for (int j = 0; j < 3; ++j) {
    const InvBandwidth base = baseInvBandwidth(observationMatrix(l.dataset(j)));
    for (int k = 0; k < kObsDim; ++k) EXPECT_DOUBLE_EQ(cut.bandwidth(j).s[k], base[k] * cfg.tuning.global_grid[0]) << j;
  }
  EXPECT_NE(cut.budgetNote().find("left, straight, right, scaffold"), std::string::npos) << cut.budgetNote();
  // No budget (<= 0) tunes as far as the search goes: the same bandwidths as the default.
  cfg.tune_budget = 0;
  Learner unbounded({"left", "straight", "right"}, cfg);
  for (int j = 0; j < 3; ++j) unbounded.setDataset(j, l.dataset(j));
  unbounded.update();
  EXPECT_TRUE(unbounded.budgetCutTunes().empty());
  for (int j = 0; j < 3; ++j) EXPECT_EQ(unbounded.bandwidth(j).s, l.bandwidth(j).s) << j;
}

// Datasets that need no tuning are derived side by side: the policies and support models do
// not depend on the number of threads, and equal those derived one dataset at a time.
TEST(Learner, UntunedDatasetsDeriveTheSameOnAnyNumberOfThreads) {
  const auto make = [] {
    Learner l({"left", "straight", "right"}, LearnerConfig{});
    std::mt19937 g(5);
    std::normal_distribution<double> n(0, 0.3);
    for (int j = 0; j < l.datasetCount(); ++j) {
      Dataset d;
      for (int i = 0; i < 200 + 150 * j; ++i) {  // sizes differ, so threads finish out of order
        DataPoint p;
        for (int k = 0; k < kObsDim; ++k) p.z[k] = n(g) + 0.01 * i;
        p.a = Act(std::sin(p.z[0]), std::cos(p.z[1]));
        d.points.push_back(p);
      }
      l.setDataset(j, d);
      l.setBandwidth(j, {InvBandwidth::Constant(1.5 + j), d.size(), true});
    }
    l.setSelectionBandwidth({InvBandwidth::Constant(2.0), l.totalPoints(), true});
    return l;
  };
  Learner one = make(), four = make(), each = make();
  one.update(TaskControl{1, nullptr});
  four.update(TaskControl{4, nullptr});
  for (int j = 0; j < each.datasetCount(); ++j) each.update(PolicyId::dataset(j));
  for (int j = 0; j < one.datasetCount(); ++j) {
    for (const Learner* l : {&four, &each}) {
      EXPECT_EQ(l->support(j).lambda, one.support(j).lambda) << j;
      EXPECT_EQ(l->support(j).mu, one.support(j).mu) << j;
      EXPECT_EQ(l->support(j).sigma, one.support(j).sigma) << j;
    }
    EXPECT_GT(one.support(j).mu, 0) << j;  // a real model, not the empty one
    for (int q = 0; q < 5; ++q) {
      const Obs z = Obs::Constant(0.1 * q);
      EXPECT_EQ(four.predict(j, z).a, one.predict(j, z).a);
      EXPECT_EQ(four.predict(j, z).nn_distance, one.predict(j, z).nn_distance);
    }
  }
}
