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
