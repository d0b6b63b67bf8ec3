#include "core/lwl.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scaffold::core;

namespace {
Dataset threePoints() {
  Dataset d;
  DataPoint p;
  p.z = Obs::Zero();
  p.a = Act(1.0, 0.0);
  d.points.push_back(p);
  p.z = Obs::Zero();
  p.z[0] = 1.0;
  p.a = Act(2.0, 1.0);
  d.points.push_back(p);
  p.z = Obs::Zero();
  p.z[1] = 2.0;
  p.a = Act(0.0, -1.0);
  d.points.push_back(p);
  return d;
}
}  // namespace

TEST(Lwl, MatchesHandComputedWeights) {
  LwlModel m;
  InvBandwidth s = InvBandwidth::Ones();
  s[1] = 0.5;
  m.build(threePoints(), s);
  Obs z = Obs::Zero();
  z[0] = 0.5;
  // d = (0.25, 0.25, 0.25 + 0.5*4 = 2.25); weights e^-d normalised.
  const double w0 = std::exp(-0.25), w1 = std::exp(-0.25), w2 = std::exp(-2.25), W = w0 + w1 + w2;
  const LwlPrediction p = m.predict(z);
  EXPECT_NEAR(p.a[0], (w0 * 1 + w1 * 2 + w2 * 0) / W, 1e-12);
  EXPECT_NEAR(p.a[1], (w0 * 0 + w1 * 1 + w2 * -1) / W, 1e-12);
  EXPECT_NEAR(p.nn_distance, 0.5, 1e-12);
}

TEST(Lwl, FarQueryGivesNearestNeighbourActionFinite) {
  LwlModel m;
  m.build(threePoints(), InvBandwidth::Ones());
  Obs z = Obs::Zero();
  z[0] = 1e6;  // exp(-1e12) underflows: without log-sum-exp this would be 0/0
  const LwlPrediction p = m.predict(z);
  ASSERT_TRUE(std::isfinite(p.a[0]) && std::isfinite(p.a[1]));
  EXPECT_DOUBLE_EQ(p.a[0], 2.0);
  EXPECT_DOUBLE_EQ(p.a[1], 1.0);
  EXPECT_EQ(p.nn_index, 1);
}

TEST(Lwl, EmptyModelHasInfiniteDistance) {
  LwlModel m;
  m.build(Dataset{}, InvBandwidth::Ones());
  EXPECT_TRUE(std::isinf(m.predict(Obs::Zero()).nn_distance));
}

TEST(Lwl, ScaledDistancesUseDiagonalMetric) {
  ObsMatrix Z(1, kObsDim);
  Z << 1, 2, 3, 4, 5, 6;
  InvBandwidth s;
  s << 1, 2, 3, 4, 5, 6;
  Eigen::ArrayXd d;
  scaledSquaredDistances(Z, Obs::Zero(), s, d);
  EXPECT_DOUBLE_EQ(d[0], 1 + 8 + 27 + 64 + 125 + 216);
}

// ---- pinned results: computed with the plain Eigen implementation before the
// speed work, printed with 17 significant digits. The fast kernel must reproduce them to
// 1e-12 (relative): it may reorder sums and use its own exp, and it may drop kernel mass below
// 1e-12 of the total, but nothing more.
#include "core/selection.h"
#include "core/tuning.h"
#include "sim/rng.h"
#define PINNED_PREDICTIONS                                       \
  {{0.61726722342015938, 0.67526586940966149, 1.9133492537991814},   \
   {0.34403816156511213, 0.59887387060692454, 1.8277457759084634},   \
   {-0.81280471503170049, -0.61133821819519996, 1.4166930312575965}, \
   {-0.52844956389032949, -0.74425704610002741, 1.595940225457865},  \
   {0.72115170245418503, 0.28596147865941157, 2.6722030827268224}}
#define PINNED_NN {616, 947, 1815, 2292, 2937}
#define PINNED_CV 0.15644834548534792
#define PINNED_SEL 0
#define PINNED_LW0 (-3.2139618409594126)
#define PINNED_LW1 (-3.4833643325694688)

namespace {
Dataset pinnedDataset(std::size_t n, std::uint64_t seed) {
  scaffold::sim::Rng rng(seed);
  Dataset d;
  for (std::size_t i = 0; i < n; ++i) {
    DataPoint p;
    // A trajectory-like set: a slow drift plus noise, so that nearby rows are nearby points.
    const double t = static_cast<double>(i) / static_cast<double>(n);
    for (int k = 0; k < kObsDim; ++k) p.z[k] = std::sin(6.0 * t + k) * (1.0 + 0.3 * k) + rng.normal(0.3);
    p.a = Act(std::tanh(p.z[0] + 0.5 * p.z[2]), 0.5 * std::sin(p.z[1]) - 0.2 * p.z[3]);
    d.points.push_back(p);
  }
  return d;
}
const InvBandwidth kPinS = (InvBandwidth() << 3.0, 1.5, 8.0, 0.7, 2.0, 5.0).finished();
std::vector<Obs> pinnedQueries() {
  std::vector<Obs> q;
  for (int j = 0; j < 5; ++j) {
    Obs z;
    for (int k = 0; k < kObsDim; ++k) z[k] = std::cos(1.3 * j + 0.7 * k) * (0.5 + 0.4 * j);
    q.push_back(z);
  }
  return q;
}
}  // namespace

TEST(LwlPinned, PredictionsUnchangedBySpeedWork) {
  LwlModel m;
  m.build(pinnedDataset(3001, 9), kPinS);
  const double want[5][3] = PINNED_PREDICTIONS;
  const int want_nn[5] = PINNED_NN;
  const auto q = pinnedQueries();
  for (std::size_t j = 0; j < q.size(); ++j) {
    const LwlPrediction p = m.predict(q[j]);
    EXPECT_NEAR(p.a[0], want[j][0], 1e-12 * std::max(1.0, std::abs(want[j][0])));
    EXPECT_NEAR(p.a[1], want[j][1], 1e-12 * std::max(1.0, std::abs(want[j][1])));
    EXPECT_NEAR(p.nn_distance, want[j][2], 1e-12 * want[j][2]);
    EXPECT_EQ(p.nn_index, want_nn[j]);
  }
}

TEST(LwlPinned, CrossValidationAndSelectionUnchangedBySpeedWork) {
  const Dataset d = pinnedDataset(1500, 4);
  const ObsMatrix Z = observationMatrix(d);
  const ActMatrix A = actionMatrix(d);
  const double cv1 = cvRegressionError(Z, A, kPinS, 10, 1), cv2 = cvRegressionError(Z, A, kPinS, 10, 2);
  EXPECT_NEAR(cv1, PINNED_CV, 1e-12 * PINNED_CV);
  EXPECT_EQ(cv1, cv2);  // threads do not change it
  const ObsMatrix Z2 = observationMatrix(pinnedDataset(800, 5));
  std::vector<double> lw;
  const auto q = pinnedQueries();
  const int sel = selectDataset({&Z, &Z2}, q[1], kPinS, 5, &lw);
  EXPECT_EQ(sel, PINNED_SEL);
  EXPECT_NEAR(lw[0], PINNED_LW0, 1e-12 * std::abs(PINNED_LW0));
  EXPECT_NEAR(lw[1], PINNED_LW1, 1e-12 * std::abs(PINNED_LW1));
}
