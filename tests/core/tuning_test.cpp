#include "core/tuning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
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

namespace {
// The CV error at s as tuneRegression measures it (all rows train, at most max_points queries).
double cvAt(const Dataset& d, const InvBandwidth& s, const TuningConfig& cfg) {
  return cvRegressionError(observationMatrix(d), actionMatrix(d), s, cfg.folds, 1, cfg.max_points);
}
}  // namespace

TEST(Tuning, TheSearchEndsAtALocalMinimumWithinItsBounds) {
  const Dataset d = synthetic(400, 5);
  TuningConfig cfg;
  const InvBandwidth base = baseInvBandwidth(observationMatrix(d));
  const InvBandwidth s = tuneRegression(d, cfg);
  const double e = cvAt(d, s, cfg);
  // No grid point is better, and no final step (x sqrt2 on one dimension or all) improves it.
  for (double g : cfg.global_grid) EXPECT_LE(e, cvAt(d, base * g, cfg) + 1e-12) << g;
  for (int k = 0; k <= kObsDim; ++k)
    for (double f : {std::sqrt(2.0), 1 / std::sqrt(2.0)}) {
      InvBandwidth x = s;
      if (k < kObsDim) {
        x[k] *= f;
      } else {
        x *= f;
      }
      bool inside = true;
      for (int i = 0; i < kObsDim; ++i) inside = inside && x[i] / base[i] >= cfg.min_factor * 0.999 && x[i] / base[i] <= cfg.max_factor * 1.001;
      if (inside) {
        EXPECT_LE(e, cvAt(d, x, cfg) + 1e-12) << "dimension " << k << " factor " << f;
      }
    }
  for (int k = 0; k < kObsDim; ++k) {
    EXPECT_GE(s[k] / base[k], cfg.min_factor * 0.999);
    EXPECT_LE(s[k] / base[k], cfg.max_factor * 1.001);
  }
  // Tighter bounds are respected: the noise dimensions want wide kernels, the relevant one narrow.
  TuningConfig tight = cfg;
  tight.min_factor = 0.5;
  tight.max_factor = 2;
  const InvBandwidth t = tuneRegression(d, tight);
  for (int k = 0; k < kObsDim; ++k) {
    EXPECT_GE(t[k] / base[k], 0.5 * 0.999) << k;
    EXPECT_LE(t[k] / base[k], 2 * 1.001) << k;
  }
}

TEST(Tuning, AWarmStartRefinesThePreviousBandwidth) {
  const Dataset d = synthetic(400, 6);
  const TuningConfig cfg;
  const InvBandwidth base = baseInvBandwidth(observationMatrix(d));
  // From a poor start the refinement never ends worse than where it started ... (0.3 is no
  // power of sqrt2, so a search that ignored the start could not end on start's lattice)
  const InvBandwidth start = base * 0.3;
  const InvBandwidth s = tuneRegression(d, cfg, {}, &start);
  EXPECT_LT(cvAt(d, s, cfg), cvAt(d, start, cfg));
  // ... and it moves by steps of at most x2: every factor is start's times a power of sqrt2.
  for (int k = 0; k < kObsDim; ++k) {
    const double steps = std::log2(s[k] / start[k]) * 2;
    EXPECT_NEAR(steps, std::round(steps), 1e-9) << k;
  }
  // Started at the fresh search's answer, it stays within one x2 step of it per dimension.
  const InvBandwidth fresh = tuneRegression(d, cfg);
  const InvBandwidth again = tuneRegression(d, cfg, {}, &fresh);
  EXPECT_LE(cvAt(d, again, cfg), cvAt(d, fresh, cfg) + 1e-12);
}

TEST(Tuning, HeldOutQueriesAreAStrideOfTheRowsPredictedFromAllOthers) {
  const Dataset d = synthetic(200, 7);
  const ObsMatrix Z = observationMatrix(d);
  const ActMatrix A = actionMatrix(d);
  const InvBandwidth s = baseInvBandwidth(Z) * 4.0;
  // max_queries >= rows: every row is held out, as without a limit.
  EXPECT_DOUBLE_EQ(cvRegressionError(Z, A, s, 10, 1, 200), cvRegressionError(Z, A, s, 10, 1, 0));
  // 100 queries: rows 0, 2, 4, ..., each predicted by an LWL model of the rows outside its fold.
  double want = 0;
  const Eigen::RowVector2d inv_var = (A.rowwise() - A.colwise().mean()).array().square().colwise().mean().inverse();
  for (int i = 0; i < 200; i += 2) {
    const int f = i * 10 / 200;
    Dataset train;
    for (int r = 0; r < 200; ++r)
      if (r * 10 / 200 != f) train.points.push_back(d.points[static_cast<std::size_t>(r)]);
    LwlModel m;
    m.build(train, s);
    const Act a = m.predict(d.points[static_cast<std::size_t>(i)].z).a;
    want += ((a - d.points[static_cast<std::size_t>(i)].a).transpose().array().square() * inv_var.array()).sum();
  }
  EXPECT_NEAR(cvRegressionError(Z, A, s, 10, 2, 100), want / 100, 1e-9);
}

TEST(Tuning, TheWorkBudgetEndsTheSearchAfterTheCandidatesItPays) {
  const Dataset d = synthetic(400, 8);
  TuningConfig cfg;
  // 400 rows, all held out in turn (max_points 1000), each against all 400 rows.
  const double per_candidate = 400.0 * 400.0;
  TuningStats full;
  const InvBandwidth unbounded = tuneRegression(d, cfg, {}, nullptr, &full);
  EXPECT_FALSE(full.budget_hit);
  EXPECT_GT(full.candidates, 20);
  EXPECT_DOUBLE_EQ(full.work, full.candidates * per_candidate);
  // A budget of 5 candidates: the first 5 grid values, and the best of them is the answer.
  cfg.max_work = 5.5 * per_candidate;
  TuningStats cut;
  const InvBandwidth s = tuneRegression(d, cfg, {}, nullptr, &cut);
  EXPECT_TRUE(cut.budget_hit);
  EXPECT_EQ(cut.candidates, 5);
  EXPECT_DOUBLE_EQ(cut.work, 5 * per_candidate);
  const InvBandwidth base = baseInvBandwidth(observationMatrix(d));
  double best = std::numeric_limits<double>::infinity();
  InvBandwidth expect = base;
  for (int i = 0; i < 5; ++i) {
    const double e = cvAt(d, base * cfg.global_grid[static_cast<std::size_t>(i)], cfg);
    if (e < best) best = e, expect = base * cfg.global_grid[static_cast<std::size_t>(i)];
  }
  for (int k = 0; k < kObsDim; ++k) EXPECT_DOUBLE_EQ(s[k], expect[k]) << k;
  // A budget below one candidate still evaluates the first; a budget the search never
  // reaches changes nothing.
  cfg.max_work = 1;
  EXPECT_EQ((tuneRegression(d, cfg, {}, nullptr, &cut), cut.candidates), 1);
  cfg.max_work = full.work;
  EXPECT_EQ(tuneRegression(d, cfg, {}, nullptr, &cut), unbounded);
  EXPECT_FALSE(cut.budget_hit);
}

TEST(Tuning, ClassificationWorkIsEveryPointAgainstEveryPoint) {
  const Dataset a = synthetic(100, 9), b = synthetic(50, 10);
  TuningStats st;
  (void)tuneClassification({&a, &b}, 5, TuningConfig{}, {}, nullptr, &st);
  EXPECT_GT(st.candidates, 0);
  EXPECT_DOUBLE_EQ(st.work, st.candidates * 150.0 * 150.0);
}

TEST(Tuning, ACrossValidationAskedAboutABoundStopsOnlyWhenItCannotBeBelowIt) {
  const Dataset d = synthetic(500, 11);
  const ObsMatrix Z = observationMatrix(d);
  const ActMatrix A = actionMatrix(d);
  const InvBandwidth s = baseInvBandwidth(Z) * 2.0;
  for (int threads : {1, 2}) {
    const double e = cvRegressionError(Z, A, s, 10, threads, 200);
    ASSERT_GT(e, 0);
    // Below the bound (or at it): computed whole, the same bits as without a bound.
    EXPECT_EQ(cvRegressionError(Z, A, s, 10, threads, 200, e * 1.001), e) << threads;
    EXPECT_EQ(cvRegressionError(Z, A, s, 10, threads, 200, e), e) << threads;
    // Known to reach the bound: +inf, never a value that could pass for an improvement.
    EXPECT_EQ(cvRegressionError(Z, A, s, 10, threads, 200, e * 0.999), kNoBound) << threads;
    EXPECT_EQ(cvRegressionError(Z, A, s, 10, threads, 200, 0.0), kNoBound) << threads;
  }
  std::vector<ObsMatrix> classes = {observationMatrix(synthetic(150, 12)), observationMatrix(synthetic(150, 13))};
  const InvBandwidth sc = baseInvBandwidth(classes[0]);
  const double ce = cvClassificationError(classes, sc, 5, 10, 2);
  ASSERT_GT(ce, 0);  // two samples of one distribution: about half are taken for the other
  EXPECT_EQ(cvClassificationError(classes, sc, 5, 10, 2, ce + 1e-9), ce);
  EXPECT_EQ(cvClassificationError(classes, sc, 5, 10, 2, ce), kNoBound);  // ce itself reaches it
  EXPECT_EQ(cvClassificationError(classes, sc, 5, 10, 1, ce * 0.5), kNoBound);
}

TEST(Tuning, TheSearchStopsCandidatesThatCannotWinAndFindsWhatEveryCandidateWholeFinds) {
  const Dataset d = synthetic(400, 14);
  TuningConfig cfg;
  TuningStats st;
  const InvBandwidth s = tuneRegression(d, cfg, {}, nullptr, &st);
  EXPECT_GT(st.stopped_early, st.candidates / 2);
  // The same search with each candidate cross-validated whole: the grid, then the pattern.
  const ObsMatrix Z = observationMatrix(d);
  const ActMatrix A = actionMatrix(d);
  const InvBandwidth base = baseInvBandwidth(Z);
  std::array<double, kObsDim> best{};
  double best_err = kNoBound;
  const auto err = [&](const std::array<double, kObsDim>& x) {
    InvBandwidth c;
    for (int k = 0; k < kObsDim; ++k) c[k] = base[k] * std::exp2(x[static_cast<std::size_t>(k)]);
    return cvRegressionError(Z, A, c, cfg.folds, 1, cfg.max_points);
  };
  for (double g : cfg.global_grid) {
    std::array<double, kObsDim> x;
    x.fill(std::log2(g));
    if (const double e = err(x); e < best_err) best_err = e, best = x;
  }
  const double lo = std::log2(cfg.min_factor), hi = std::log2(cfg.max_factor);
  for (double step : {2.0, 1.0, 0.5}) {  // log2 of 4, 2 and sqrt 2
    for (int sweep = 0; sweep < cfg.sweeps; ++sweep) {
      bool improved = false;
      for (int k = 0; k <= kObsDim; ++k)
        for (double sign : {1.0, -1.0}) {
          std::array<double, kObsDim> x = best;
          if (k < kObsDim) x[static_cast<std::size_t>(k)] += sign * step;
          else for (double& v : x) v += sign * step;
          if (std::any_of(x.begin(), x.end(), [&](double v) { return v < lo - 1e-9 || v > hi + 1e-9; })) continue;
          if (const double e = err(x); e < best_err - 1e-12 * std::abs(best_err)) best_err = e, best = x, improved = true;
        }
      if (!improved) break;
    }
  }
  for (int k = 0; k < kObsDim; ++k) EXPECT_EQ(s[k], base[k] * std::exp2(best[static_cast<std::size_t>(k)])) << k;
}
