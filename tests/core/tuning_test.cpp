#include "core/tuning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace scaffold::core;

namespace {
// a depends on z0 only (sin); z1..z5 are noise dimensions with a large spread.
Dataset synthetic(int n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-3, 3), wide(-30, 30);
  Dataset d;
  for (int i = 0; i < n; ++i) {
    DataPoint p;
    p.z[0] = u(g);
    for (int k = 1; k < kObsDim; ++k) p.z[k] = wide(g);
    p.a = Act(std::sin(p.z[0]), std::cos(p.z[0]));
    d.points.push_back(p);
  }
  return d;
}

double heldOutError(const Dataset& train, const Dataset& test, const InvBandwidth& s) {
  LwlModel m;
  m.build(train, s);
  double e = 0;
  for (const auto& p : test.points) e += (m.predict(p.z).a - p.a).squaredNorm();
  return e / static_cast<double>(test.size());
}
}  // namespace

TEST(Tuning, CrossValidationLowersHeldOutError) {
  const Dataset train = synthetic(600, 1), test = synthetic(300, 2);
  const InvBandwidth base = baseInvBandwidth(observationMatrix(train));
  TaskControl two_threads;
  two_threads.threads = 2;
  const InvBandwidth tuned = tuneRegression(train, TuningConfig{}, two_threads);
  const double e_base = heldOutError(train, test, base), e_tuned = heldOutError(train, test, tuned);
  EXPECT_LT(e_tuned, 0.5 * e_base) << "base " << e_base << " tuned " << e_tuned;
  // The relevant dimension gets relatively more weight than the noise dimensions.
  for (int k = 1; k < kObsDim; ++k) EXPECT_GT(tuned[0] / base[0], tuned[k] / base[k]);
}

TEST(Tuning, CvErrorIsIndependentOfThreadCount) {
  const Dataset d = synthetic(300, 3);
  const ObsMatrix Z = observationMatrix(d);
  const ActMatrix A = actionMatrix(d);
  const InvBandwidth s = baseInvBandwidth(Z);
  EXPECT_DOUBLE_EQ(cvRegressionError(Z, A, s, 10, 1), cvRegressionError(Z, A, s, 10, 2));
}

TEST(Tuning, ClassificationTuningSeparatesClustersOnRelevantDimension) {
  // Two classes differ only in z3 (by 1.0); the other dimensions are wide noise.
  std::mt19937 g(5);
  std::uniform_real_distribution<double> wide(-20, 20), n(-0.2, 0.2);
  Dataset a, b;
  for (int i = 0; i < 200; ++i) {
    DataPoint p;
    p.a = Act::Zero();
    for (int k = 0; k < kObsDim; ++k) p.z[k] = wide(g);
    p.z[3] = n(g);
    a.points.push_back(p);
    for (int k = 0; k < kObsDim; ++k) p.z[k] = wide(g);
    p.z[3] = 1.0 + n(g);
    b.points.push_back(p);
  }
  TuningConfig cfg;
  const InvBandwidth base = baseInvBandwidth(observationMatrix(a));
  std::vector<ObsMatrix> classes = {observationMatrix(a), observationMatrix(b)};
  const InvBandwidth tuned = tuneClassification({&a, &b}, 5, cfg);
  const double e_base = cvClassificationError(classes, base, 5, 10), e_tuned = cvClassificationError(classes, tuned, 5, 10);
  EXPECT_LT(e_tuned, 0.02);
  EXPECT_LE(e_tuned, e_base);
}

TEST(Tuning, SubsampleKeepsEveryStrideRow) {
  ObsMatrix Z(10, kObsDim);
  for (int i = 0; i < 10; ++i) Z.row(i).setConstant(i);
  const ObsMatrix s = subsampleRows(Z, 4);  // stride 3: rows 0, 3, 6, 9
  ASSERT_EQ(s.rows(), 4);
  EXPECT_EQ(s(1, 0), 3);
  EXPECT_EQ(s(3, 0), 9);
}

TEST(Tuning, CancelStopsTuning) {
  const Dataset d = synthetic(300, 4);
  std::atomic<bool> flag{true};
  TaskControl control;
  control.cancel = &flag;
  EXPECT_THROW(tuneRegression(d, TuningConfig{}, control), Cancelled);
  EXPECT_THROW(tuneClassification({&d, &d}, 5, TuningConfig{}, control), Cancelled);
  flag = false;
  EXPECT_NO_THROW(tuneRegression(d, TuningConfig{}, control));
}
