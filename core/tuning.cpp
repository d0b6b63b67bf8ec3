#include "core/tuning.h"

#include "core/lwl_kernel.h"
#include "core/parallel.h"
#include "core/selection.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <map>
#include <cmath>
#include <functional>
#include <limits>

namespace scaffold::core {

namespace {

// Contiguous fold of row i in a set of n rows.
inline int foldOf(Eigen::Index i, Eigen::Index n, int folds) {
  return static_cast<int>((i * folds) / std::max<Eigen::Index>(n, 1));
}

template <class M>
M stridedRows(const M& X, std::size_t max_points) {
  const auto n = static_cast<std::size_t>(X.rows());
  if (n <= max_points || max_points == 0) return X;
  const std::size_t stride = (n + max_points - 1) / max_points;
  M out((n + stride - 1) / stride, X.cols());
  for (std::size_t i = 0, j = 0; i < n; i += stride, ++j)
    out.row(static_cast<Eigen::Index>(j)) = X.row(static_cast<Eigen::Index>(i));
  return out;
}

// The search of the header comment, on factors m (s = base * m) held as log2 values.
// candidate_cost: kernel evaluations of one error() call, for the work budget.
// error(s, bound) may stop early and return +inf once its error is known to be >= bound: the
// search only ever asks "is this candidate better than the best so far?", and the best only
// gets better, so a candidate once known not to beat it never will (also from the cache).
InvBandwidth search(const InvBandwidth& base, const TuningConfig& cfg, const TaskControl& control,
                    const std::function<double(const InvBandwidth&, double)>& error, const InvBandwidth* start,
                    double candidate_cost, TuningStats* stats) {
  TuningStats local;
  TuningStats& st = stats ? *stats : local;
  st = {};
  using Point = std::array<double, kObsDim>;
  const double lo = std::log2(cfg.min_factor), hi = std::log2(cfg.max_factor);
  std::map<std::array<long long, kObsDim>, double> seen;  // each point's error is computed once
  const auto eval = [&](const Point& x, double bound) {
    std::array<long long, kObsDim> key;
    for (int k = 0; k < kObsDim; ++k) key[static_cast<std::size_t>(k)] = std::llround(x[static_cast<std::size_t>(k)] * 4096);
    if (const auto it = seen.find(key); it != seen.end()) return it->second;
    // The first candidate is always evaluated, so that a search has a result.
    if (cfg.max_work > 0 && st.candidates > 0 && st.work + candidate_cost > cfg.max_work) {
      st.budget_hit = true;
      return std::numeric_limits<double>::infinity();  // never an improvement; not remembered
    }
    control.check();
    st.work += candidate_cost;
    ++st.candidates;
    InvBandwidth s;
    for (int k = 0; k < kObsDim; ++k) s[k] = base[k] * std::exp2(x[static_cast<std::size_t>(k)]);
    const double e = error(s, bound);
    if (bound < kNoBound && e == kNoBound) ++st.stopped_early;
    seen.emplace(key, e);
    return e;
  };
  const auto inside = [&](const Point& x) {
    for (double v : x)
      if (v < lo - 1e-9 || v > hi + 1e-9) return false;
    return true;
  };
  Point best{};
  double best_err = std::numeric_limits<double>::infinity();
  if (start) {
    // Warm start from the previous bandwidth, on the new data's scale.
    for (int k = 0; k < kObsDim; ++k) {
      const double r = (*start)[k] / base[k];
      best[static_cast<std::size_t>(k)] = std::clamp(r > 0 && std::isfinite(r) ? std::log2(r) : 0.0, lo, hi);
    }
    best_err = eval(best, kNoBound);
  } else {
    for (double g : cfg.global_grid) {
      Point x;
      x.fill(std::clamp(std::log2(g), lo, hi));
      const double e = eval(x, best_err);
      if (e < best_err) best_err = e, best = x;
    }
  }
  // Steps coarse to fine; f and 1/f are one step.
  std::vector<double> steps;
  for (double f : cfg.dim_factors) {
    const double st = std::abs(std::log2(f));
    if (start && st > 1 + 1e-9) continue;  // a warm start refines: steps of at most x2
    if (st > 1e-9 && std::none_of(steps.begin(), steps.end(), [&](double x) { return std::abs(x - st) < 1e-9; }))
      steps.push_back(st);
  }
  std::sort(steps.rbegin(), steps.rend());
  for (double step : steps) {
    for (int sweep = 0; sweep < cfg.sweeps; ++sweep) {
      bool improved = false;
      for (int k = 0; k <= (cfg.common_direction ? kObsDim : kObsDim - 1); ++k) {  // k == kObsDim: all together
        for (double sign : {1.0, -1.0}) {
          Point x = best;
          if (k < kObsDim) x[static_cast<std::size_t>(k)] += sign * step;
          else for (double& v : x) v += sign * step;
          if (!inside(x)) continue;
          const double bound = best_err - 1e-12 * std::abs(best_err);
          const double e = eval(x, bound);
          if (e < bound) best_err = e, best = x, improved = true;
        }
      }
      if (!improved) break;
    }
  }
  InvBandwidth s;
  for (int k = 0; k < kObsDim; ++k) s[k] = base[k] * std::exp2(best[static_cast<std::size_t>(k)]);
  return s;
}

}  // namespace

ObsMatrix subsampleRows(const ObsMatrix& Z, std::size_t max_points) { return stridedRows(Z, max_points); }
ActMatrix subsampleRows(const ActMatrix& A, std::size_t max_points) { return stridedRows(A, max_points); }

InvBandwidth baseInvBandwidth(const ObsMatrix& Z) {
  InvBandwidth s = InvBandwidth::Ones();
  if (Z.rows() < 2) return s;
  for (int k = 0; k < kObsDim; ++k) {
    const double mean = Z.col(k).mean();
    const double var = (Z.col(k).array() - mean).square().mean();
    if (var > 1e-12) s[k] = 1.0 / var;
  }
  return s;
}

namespace {
// cvRegressionError, with the held-out queries taken in `order` (a permutation of the query
// numbers; null: in query order) and the per-query errors left in *rows. The order decides
// only when a bounded evaluation can stop: the errors, and their sum in query order, are the
// same for every order.
double cvRegression(const ObsMatrix& Z, const ActMatrix& A, const InvBandwidth& s, int folds, int threads,
                    std::size_t max_queries, double bound, const std::vector<std::size_t>* order,
                    std::vector<double>* rows) {
  const Eigen::Index n = Z.rows();
  if (n < 2) return 0.0;
  const Eigen::Index stride =
      max_queries == 0 ? 1 : std::max<Eigen::Index>(1, (n + static_cast<Eigen::Index>(max_queries) - 1) / static_cast<Eigen::Index>(max_queries));
  const Eigen::Index nq = (n + stride - 1) / stride;
  folds = std::min<int>(folds, static_cast<int>(n));
  Eigen::Array<double, 1, kActDim> inv_var;
  for (int k = 0; k < kActDim; ++k) {
    const double mean = A.col(k).mean();
    const double var = (A.col(k).array() - mean).square().mean();
    inv_var[k] = var > 1e-12 ? 1.0 / var : 1.0;
  }
  // Per-query errors summed in query order afterwards: the result does not depend on threads.
  std::vector<double> local;
  std::vector<double>& row_err = rows ? *rows : local;
  row_err.assign(static_cast<std::size_t>(nq), 0.0);
  // Stopping early: the errors so far, summed in whatever order the threads finish them. That
  // sum and the final one (in query order) are sums of the same non-negative terms, each within
  // a relative n * 2^-53 of the exact sum, so a partial sum beyond the bound by a relative 1e-6
  // proves the mean is at or above it.
  const double stop_at = bound * static_cast<double>(nq) * (1 + 1e-6);
  std::atomic<double> so_far{0.0};
  std::atomic<bool> stopped{false};
  const kernel::Columns c = columnsOf(Z, &A);
  // Thread t takes the t-th, (t + P)-th, ... query of the order, so that all of them work
  // down the order together.
  const auto parts = static_cast<std::size_t>(std::max<Eigen::Index>(1, std::min<Eigen::Index>(resolveThreads(threads), nq)));
  parallelChunks(parts, static_cast<int>(parts), [&](std::size_t tb, std::size_t te) {
    std::vector<double> d(static_cast<std::size_t>(n));
    for (std::size_t pos = tb; te > tb && pos < static_cast<std::size_t>(nq); pos += parts) {
      if (stopped.load(std::memory_order_relaxed)) return;
      const auto qi = static_cast<Eigen::Index>(order ? (*order)[pos] : pos);
      const Eigen::Index i = qi * stride;
      const int f = foldOf(i, n, folds);
      const Eigen::Index fb = (static_cast<Eigen::Index>(f) * n + folds - 1) / folds;
      const Eigen::Index fe = std::min<Eigen::Index>((static_cast<Eigen::Index>(f + 1) * n + folds - 1) / folds, n);
      const Obs q = Z.row(i).transpose();
      const kernel::Nearest nn =
          kernel::distances(c, q.data(), s.data(), d.data(), static_cast<std::size_t>(fb), static_cast<std::size_t>(fe));
      if (!std::isfinite(nn.d)) continue;
      double sums[3];
      kernel::weightedSums(c, d.data(), nn.d, sums);
      const Act a(sums[1] / sums[0], sums[2] / sums[0]);
      const double err = ((a.transpose().array() - A.row(i).array()).square() * inv_var).sum();
      row_err[static_cast<std::size_t>(qi)] = err;
      if (stop_at < kNoBound && so_far.fetch_add(err, std::memory_order_relaxed) + err >= stop_at)
        stopped.store(true, std::memory_order_relaxed);
    }
  });
  if (stopped.load()) return kNoBound;
  double total = 0;
  for (double x : row_err) total += x;
  return total / static_cast<double>(nq);
}
}  // namespace

double cvRegressionError(const ObsMatrix& Z, const ActMatrix& A, const InvBandwidth& s, int folds, int threads,
                         std::size_t max_queries, double bound) {
  return cvRegression(Z, A, s, folds, threads, max_queries, bound, nullptr, nullptr);
}

InvBandwidth tuneRegression(const Dataset& d, const TuningConfig& cfg, const TaskControl& control,
                            const InvBandwidth* start, TuningStats* stats) {
  if (stats) *stats = {};
  const ObsMatrix Z = subsampleRows(observationMatrix(d), cfg.max_train_points);
  const ActMatrix A = subsampleRows(actionMatrix(d), cfg.max_train_points);
  const InvBandwidth base = baseInvBandwidth(Z);
  if (Z.rows() < 4) return base;
  const int threads = resolveThreads(control.threads);
  // Each held-out point is compared with every training row (its own fold's rows are skipped
  // but still read).
  const auto n = static_cast<double>(Z.rows());
  const double stride = std::max(1.0, std::ceil(n / static_cast<double>(std::max<std::size_t>(cfg.max_points, 1))));
  const double queries = cfg.max_points == 0 ? n : std::ceil(n / stride);
  std::vector<double> rows;          // the last evaluation's per-query errors
  std::vector<std::size_t> order;    // the queries by the best candidate's error, largest first
  return search(base, cfg, control,
                [&](const InvBandwidth& s, double bound) {
                  const double e = cvRegression(Z, A, s, cfg.folds, threads, cfg.max_points, bound,
                                                order.empty() ? nullptr : &order, &rows);
                  // Below its bound: the search's new best (it takes every such candidate).
                  // Candidates near it err most where it errs most, so later ones take those
                  // queries first and, if they cannot win, reach the bound sooner.
                  if (e < bound) {
                    order.resize(rows.size());
                    for (std::size_t q = 0; q < order.size(); ++q) order[q] = q;
                    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rows[a] > rows[b]; });
                  }
                  return e;
                },
                start,
                queries * n, stats);
}

double cvClassificationError(const std::vector<ObsMatrix>& classes, const InvBandwidth& s, int k, int folds,
                             int threads, double bound) {
  std::size_t total = 0;
  for (const auto& c : classes) total += static_cast<std::size_t>(c.rows());
  if (total == 0 || classes.size() < 2) return 0.0;
  // Flatten (class, row) pairs so threads share the work evenly.
  std::vector<std::pair<int, Eigen::Index>> queries;
  queries.reserve(total);
  for (std::size_t c = 0; c < classes.size(); ++c)
    for (Eigen::Index i = 0; i < classes[c].rows(); ++i) queries.emplace_back(static_cast<int>(c), i);
  const int nthreads = resolveThreads(threads);
  std::vector<std::size_t> wrong(static_cast<std::size_t>(nthreads), 0);
  // Stopping early: the count so far only grows, and so does count / total.
  std::atomic<std::size_t> wrong_so_far{0};
  std::atomic<bool> stopped{false};
  const auto reaches = [&](std::size_t w) { return static_cast<double>(w) / static_cast<double>(total) >= bound; };
  parallelChunks(static_cast<std::size_t>(nthreads), nthreads, [&](std::size_t tb, std::size_t te) {
    for (auto t = static_cast<Eigen::Index>(tb); t < static_cast<Eigen::Index>(te); ++t) {
      const auto qn = static_cast<Eigen::Index>(queries.size());
      for (Eigen::Index q = qn * t / nthreads; q < qn * (t + 1) / nthreads; ++q) {
        if (stopped.load(std::memory_order_relaxed)) return;
        const auto [ci, i] = queries[static_cast<std::size_t>(q)];
        const Obs z = classes[static_cast<std::size_t>(ci)].row(i).transpose();
        int best_c = -1;
        double best_w = -std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < classes.size(); ++c) {
          const ObsMatrix& X = classes[c];
          if (X.rows() == 0) continue;
          // The query's own fold of its class is held out: rows [fb, fe), as foldOf assigns them.
          std::size_t fb = 0, fe = 0;
          if (static_cast<int>(c) == ci) {
            const Eigen::Index m = X.rows();
            const int cf = std::min<int>(folds, static_cast<int>(m));
            const int f = foldOf(i, m, cf);
            fb = static_cast<std::size_t>((static_cast<Eigen::Index>(f) * m + cf - 1) / cf);
            fe = static_cast<std::size_t>(std::min<Eigen::Index>((static_cast<Eigen::Index>(f + 1) * m + cf - 1) / cf, m));
          }
          const double w = logSumExpSmallest(X, z, s, k, fb, fe);
          if (!std::isfinite(w)) continue;
          if (w > best_w) best_w = w, best_c = static_cast<int>(c);
        }
        if (best_c != ci) {
          ++wrong[static_cast<std::size_t>(t)];
          if (bound < kNoBound && reaches(wrong_so_far.fetch_add(1, std::memory_order_relaxed) + 1))
            stopped.store(true, std::memory_order_relaxed);
        }
      }
    }
  });
  if (stopped.load()) return kNoBound;
  std::size_t w = 0;
  for (auto x : wrong) w += x;
  return static_cast<double>(w) / static_cast<double>(total);
}

InvBandwidth tuneClassification(const std::vector<const Dataset*>& datasets, int k, const TuningConfig& cfg,
                                const TaskControl& control, const InvBandwidth* start, TuningStats* stats) {
  if (stats) *stats = {};
  std::vector<ObsMatrix> classes;
  std::size_t total = 0;
  for (const Dataset* d : datasets)
    if (d && !d->empty()) total += d->size();
  if (total == 0) return InvBandwidth::Ones();
  for (const Dataset* d : datasets) {
    if (!d || d->empty()) continue;
    // Each class keeps its share of the point budget.
    const std::size_t budget = std::max<std::size_t>(
        1, cfg.max_points * d->size() / std::max<std::size_t>(total, cfg.max_points));
    classes.push_back(subsampleRows(observationMatrix(*d), budget));
  }
  ObsMatrix all(0, kObsDim);
  for (const auto& c : classes) {
    ObsMatrix tmp(all.rows() + c.rows(), kObsDim);
    tmp << all, c;
    all = std::move(tmp);
  }
  const InvBandwidth base = baseInvBandwidth(all);
  if (classes.size() < 2) return base;
  const int threads = resolveThreads(control.threads);
  // Each point of every class is a query against every point of every class.
  const auto rows = static_cast<double>(all.rows());
  return search(base, cfg, control,
                [&](const InvBandwidth& s, double bound) {
                  return cvClassificationError(classes, s, k, cfg.folds, threads, bound);
                },
                start,
                rows * rows, stats);
}

}  // namespace scaffold::core
