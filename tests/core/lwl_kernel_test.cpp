#include "core/lwl_kernel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/lwl.h"
#include "sim/rng.h"

using namespace scaffold::core;

namespace {
struct Data {
  ObsMatrix Z;
  ActMatrix A;
};
Data randomData(std::size_t n, std::uint64_t seed) {
  scaffold::sim::Rng rng(seed);
  Data d{ObsMatrix(static_cast<Eigen::Index>(n), kObsDim), ActMatrix(static_cast<Eigen::Index>(n), kActDim)};
  for (Eigen::Index i = 0; i < d.Z.rows(); ++i) {
    for (int k = 0; k < kObsDim; ++k) d.Z(i, k) = rng.normal(1.0);
    d.A(i, 0) = rng.normal(1.0), d.A(i, 1) = rng.normal(1.0);
  }
  return d;
}
// Plain long-double reference of the kernel sums (no pruning, libm exp).
void reference(const Data& d, const Obs& q, const InvBandwidth& s, long double out[3], double& dmin, Eigen::Index& imin) {
  std::vector<double> dist(static_cast<std::size_t>(d.Z.rows()));
  dmin = HUGE_VAL, imin = -1;
  for (Eigen::Index i = 0; i < d.Z.rows(); ++i) {
    double acc = 0;
    for (int k = 0; k < kObsDim; ++k) acc += s[k] * (d.Z(i, k) - q[k]) * (d.Z(i, k) - q[k]);
    dist[static_cast<std::size_t>(i)] = acc;
    if (acc < dmin) dmin = acc, imin = i;
  }
  out[0] = out[1] = out[2] = 0;
  for (Eigen::Index i = 0; i < d.Z.rows(); ++i) {
    const long double w = std::exp(static_cast<long double>(dmin) - dist[static_cast<std::size_t>(i)]);
    out[0] += w, out[1] += w * d.A(i, 0), out[2] += w * d.A(i, 1);
  }
}
struct IsaGuard {
  kernel::Isa saved = kernel::activeIsa();
  ~IsaGuard() { kernel::setIsa(saved); }
};
}  // namespace

TEST(LwlKernel, ExpMatchesLibmToTwoUlps) {
  for (double x = -708; x <= 0; x += 0.0137) {
    const double got = kernel::kernelExp(x), want = std::exp(x);
    EXPECT_NEAR(got, want, 4.5e-16 * want) << x;
  }
  EXPECT_EQ(kernel::kernelExp(0.0), 1.0);
  EXPECT_EQ(kernel::kernelExp(-800.0), 0.0);
  EXPECT_EQ(kernel::kernelExp(-HUGE_VAL), 0.0);
}

TEST(LwlKernel, SumsMatchALongDoubleReferenceOnEveryIsa) {
  IsaGuard guard;
  for (const std::size_t n : {1u, 7u, 8u, 9u, 1000u, 5003u}) {
    const Data d = randomData(n, 3 + n);
    const kernel::Columns c = columnsOf(d.Z, &d.A);
    const Obs q = Obs::Constant(0.2);
    const InvBandwidth s = InvBandwidth::Constant(1.7);
    long double want[3];
    double dmin;
    Eigen::Index imin;
    reference(d, q, s, want, dmin, imin);
    for (const auto isa : {kernel::Isa::Base, kernel::Isa::Avx2, kernel::Isa::Avx512}) {
      if (!kernel::setIsa(isa)) continue;
      std::vector<double> buf(n);
      const kernel::Nearest nn = kernel::distances(c, q.data(), s.data(), buf.data());
      EXPECT_EQ(nn.i, imin) << kernel::isaName(isa) << " n=" << n;
      EXPECT_NEAR(nn.d, dmin, 1e-14 * std::max(1.0, dmin));
      double got[3];
      kernel::weightedSums(c, buf.data(), nn.d, got);
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(got[k], static_cast<double>(want[k]), 1e-13 * static_cast<double>(std::abs(want[0])))
            << kernel::isaName(isa) << " n=" << n << " k=" << k;
    }
  }
}

TEST(LwlKernel, Avx2AndAvx512AreBitIdentical) {
  IsaGuard guard;
  if (!kernel::setIsa(kernel::Isa::Avx512)) GTEST_SKIP() << "this CPU has no AVX-512";
  const Data d = randomData(4099, 8);
  LwlModel m;
  m.build(d.Z, d.A, InvBandwidth::Constant(2.5));
  std::vector<LwlPrediction> a;
  for (int j = 0; j < 20; ++j) a.push_back(m.predict(Obs::Constant(0.05 * j - 0.5)));
  ASSERT_TRUE(kernel::setIsa(kernel::Isa::Avx2));
  for (int j = 0; j < 20; ++j) {
    const LwlPrediction p = m.predict(Obs::Constant(0.05 * j - 0.5));
    EXPECT_EQ(p.a[0], a[static_cast<std::size_t>(j)].a[0]);
    EXPECT_EQ(p.a[1], a[static_cast<std::size_t>(j)].a[1]);
    EXPECT_EQ(p.nn_index, a[static_cast<std::size_t>(j)].nn_index);
  }
}

TEST(LwlKernel, HeldOutRangeAndPruning) {
  const Data d = randomData(100, 2);
  const kernel::Columns c = columnsOf(d.Z, &d.A);
  std::vector<double> buf(100);
  const Obs q = d.Z.row(40).transpose();  // row 40 is at distance 0
  const InvBandwidth s = InvBandwidth::Ones();
  EXPECT_EQ(kernel::distances(c, q.data(), s.data(), buf.data()).i, 40);
  const kernel::Nearest held = kernel::distances(c, q.data(), s.data(), buf.data(), 30, 50);
  EXPECT_TRUE(held.i < 30 || held.i >= 50);
  for (int i = 30; i < 50; ++i) EXPECT_EQ(buf[static_cast<std::size_t>(i)], HUGE_VAL);
  // A far cluster beyond the margin contributes nothing; a near one does.
  std::vector<double> far(16, 0.0);
  for (int i = 8; i < 16; ++i) far[static_cast<std::size_t>(i)] = kernel::pruneMargin(16) + 1.0;
  ObsMatrix Z = ObsMatrix::Zero(16, kObsDim);
  ActMatrix A = ActMatrix::Ones(16, kActDim);
  const kernel::Columns c16 = columnsOf(Z, &A);
  double out[3];
  kernel::weightedSums(c16, far.data(), 0.0, out);
  EXPECT_EQ(out[0], 8.0);  // the 8 rows at the minimum, each weight exactly 1
}

TEST(LwlKernel, AHeldOutRangeIsInfiniteAndEveryOtherRowKeepsItsDistanceOnEveryIsa) {
  IsaGuard guard;
  const InvBandwidth s = (InvBandwidth() << 1, 2, 0.5, 3, 1, 0.25).finished();
  for (std::size_t n : {5u, 8u, 37u, 64u, 100u}) {
    const Data d = randomData(n, 3 + n);
    const kernel::Columns c = columnsOf(d.Z, &d.A);
    const Obs q = d.Z.row(static_cast<Eigen::Index>(n / 2)).transpose() * 0.9;
    for (int isa = 0; isa <= static_cast<int>(kernel::bestIsa()); ++isa) {
      ASSERT_TRUE(kernel::setIsa(static_cast<kernel::Isa>(isa)));
      std::vector<double> all(n), held(n + 8, -1.0);  // past n: must stay untouched
      kernel::distances(c, q.data(), s.data(), all.data());
      for (std::size_t b = 0; b <= n; b += 3)
        for (std::size_t e = b + 1; e <= n + 2; e += 5) {
          const kernel::Nearest got = kernel::distances(c, q.data(), s.data(), held.data(), b, e);
          kernel::Nearest want{HUGE_VAL, -1};
          for (std::size_t i = 0; i < n; ++i) {
            if (i >= b && i < e) {
              EXPECT_EQ(held[i], HUGE_VAL) << n << " " << b << " " << e << " " << i;
              continue;
            }
            EXPECT_EQ(held[i], all[i]) << n << " " << b << " " << e << " " << i;
            if (all[i] < want.d) want = {all[i], static_cast<std::ptrdiff_t>(i)};
          }
          for (std::size_t i = n; i < n + 8; ++i) EXPECT_EQ(held[i], -1.0) << n << " " << b << " " << e;
          EXPECT_EQ(got.d, want.d) << n << " " << b << " " << e;
          EXPECT_EQ(got.i, want.i) << n << " " << b << " " << e;
        }
    }
  }
}

TEST(LwlKernel, BlocksBeyondTheMarginAddExactlyNothingWhereverTheyFallOnEveryIsa) {
  // The weights pass works on groups of four blocks of 8 rows and on single blocks after them;
  // a block whose rows all lie beyond the margin is left out. So the sums of some blocks must
  // not change, to the bit, when far blocks (with huge actions, which would show) are put
  // between them: the near blocks then fall in other groups, other places in a group, or the
  // single-block part.
  IsaGuard guard;
  const Data near = randomData(75, 21);  // 9 blocks and 3 rows
  const kernel::Columns cn = columnsOf(near.Z, &near.A);
  const Obs q = Obs::Constant(0.1);
  const InvBandwidth s = InvBandwidth::Constant(0.5);
  for (int isa = 0; isa <= static_cast<int>(kernel::bestIsa()); ++isa) {
    ASSERT_TRUE(kernel::setIsa(static_cast<kernel::Isa>(isa)));
    std::vector<double> dn(75);
    const double dmin = kernel::distances(cn, q.data(), s.data(), dn.data()).d;
    double want[3];
    kernel::weightedSums(cn, dn.data(), dmin, want);
    for (const std::vector<int>& far_before : {std::vector<int>{1, 0, 2, 0, 0, 3, 1, 0, 0, 1}, {0, 0, 0, 4, 0, 0, 0, 0, 0, 5},
                                               {3, 1, 1, 1, 1, 1, 1, 1, 1, 0}}) {
      // far_before[b]: far blocks put before near block b (b = 9: before the last 3 rows).
      std::vector<double> d, a0, a1;
      std::size_t far_blocks = 0;
      for (int v : far_before) far_blocks += static_cast<std::size_t>(v);
      const double far = dmin + kernel::pruneMargin(75 + 8 * far_blocks) + 0.5;  // beyond it, above -708
      for (std::size_t b = 0; b < far_before.size(); ++b) {
        for (int f = 0; f < far_before[b] * 8; ++f) d.push_back(far), a0.push_back(1e12), a1.push_back(-1e12);
        for (std::size_t i = 8 * b; i < std::min<std::size_t>(75, 8 * b + 8); ++i)
          d.push_back(dn[i]), a0.push_back(near.A(static_cast<Eigen::Index>(i), 0)), a1.push_back(near.A(static_cast<Eigen::Index>(i), 1));
      }
      ASSERT_EQ(d.size(), 75 + 8 * far_blocks);
      kernel::Columns c;
      c.n = d.size();
      c.a[0] = a0.data(), c.a[1] = a1.data();
      double got[3];
      kernel::weightedSums(c, d.data(), dmin, got);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(got[k], want[k]) << kernel::isaName(static_cast<kernel::Isa>(isa)) << " " << k;
    }
  }
}

TEST(LwlKernel, TheNearestOfEqualRowsIsTheFirstOnEveryIsa) {
  IsaGuard guard;
  Data d = randomData(100, 22);
  const InvBandwidth s = InvBandwidth::Constant(1.0);
  for (int i : {9, 50, 90, 97}) d.Z.row(i) = d.Z.row(70);  // rows in each of the four trackers and the tail
  const kernel::Columns c = columnsOf(d.Z, &d.A);
  const Obs q = d.Z.row(70).transpose();
  std::vector<double> buf(100);
  for (int isa = 0; isa <= static_cast<int>(kernel::bestIsa()); ++isa) {
    ASSERT_TRUE(kernel::setIsa(static_cast<kernel::Isa>(isa)));
    EXPECT_EQ(kernel::distances(c, q.data(), s.data(), buf.data()).i, 9);
    EXPECT_EQ(kernel::distances(c, q.data(), s.data(), buf.data(), 0, 10).i, 50);
    EXPECT_EQ(kernel::distances(c, q.data(), s.data(), buf.data(), 5, 60).i, 70);
    EXPECT_EQ(kernel::distances(c, q.data(), s.data(), buf.data(), 0, 95).i, 97);
    EXPECT_EQ(kernel::distances(c, q.data(), s.data(), buf.data(), 40, 100).i, 9);
  }
}

TEST(LwlKernel, SmallestKAreTheKSmallestDistancesBitForBitOnEveryIsa) {
  // The k smallest found in one scan (with blocks left out by their first terms' sum) must be
  // exactly the k smallest of every row's distance. Random rows, and rows laid in laps (a
  // trajectory passing the query again and again, each pass nearer: many candidates).
  IsaGuard guard;
  scaffold::sim::Rng rng(11);
  for (const kernel::Isa isa : {kernel::Isa::Base, kernel::Isa::Avx2, kernel::Isa::Avx512}) {
    if (!kernel::setIsa(isa)) continue;
    for (const std::size_t n : {1u, 7u, 31u, 32u, 33u, 100u, 1000u, 4099u}) {
      for (const bool laps : {false, true}) {
        Data d = randomData(n, 100 + n);
        if (laps)
          for (Eigen::Index i = 0; i < d.Z.rows(); ++i) {
            const double t = 0.05 * static_cast<double>(i), lap = static_cast<double>(i / 97);
            d.Z(i, 0) = std::cos(t) / (1 + lap), d.Z(i, 1) = std::sin(t), d.Z(i, 2) = 0.01 * lap;
          }
        const kernel::Columns c = columnsOf(d.Z, nullptr);
        InvBandwidth s;
        for (int k = 0; k < kObsDim; ++k) s[k] = std::exp2(rng.uniform(-4.0, 8.0));
        const Obs q = laps ? Obs(d.Z.row(static_cast<Eigen::Index>(n / 2)).transpose() * 0.999) : Obs(Obs::Constant(0.2));
        std::vector<double> all(n);
        for (const auto& [skip_b, skip_e] : {std::pair<std::size_t, std::size_t>{0, 0}, {n / 3, n / 2}}) {
          kernel::distances(c, q.data(), s.data(), all.data(), skip_b, skip_e);
          std::vector<double> sorted;
          for (std::size_t i = 0; i < n; ++i)
            if (i < skip_b || i >= skip_e) sorted.push_back(all[i]);
          std::sort(sorted.begin(), sorted.end());
          for (const int k : {1, 5, 64}) {
            double best[64];
            const int m = kernel::smallestK(c, q.data(), s.data(), k, best, skip_b, skip_e);
            ASSERT_EQ(static_cast<std::size_t>(m), std::min<std::size_t>(static_cast<std::size_t>(k), sorted.size()));
            for (int j = 0; j < m; ++j)
              ASSERT_EQ(best[j], sorted[static_cast<std::size_t>(j)])
                  << kernel::isaName(isa) << " n " << n << (laps ? " laps" : " random") << " k " << k << " rank " << j;
          }
        }
      }
    }
  }
}

TEST(LwlKernel, ASearchStartedFromABoundFindsWhatTheFullSearchFindsOnEveryIsa) {
  // Any start bound, tight, loose, below the k-th smallest (too few rows under it: searched
  // again without it) or at zero, gives the k smallest of every row's distance bit for bit,
  // and the rows returned are rows at those distances.
  IsaGuard guard;
  scaffold::sim::Rng rng(12);
  for (const kernel::Isa isa : {kernel::Isa::Base, kernel::Isa::Avx2, kernel::Isa::Avx512}) {
    if (!kernel::setIsa(isa)) continue;
    for (const std::size_t n : {3u, 40u, 1000u, 4099u}) {
      Data d = randomData(n, 300 + n);
      for (Eigen::Index i = 0; i < d.Z.rows(); ++i) {  // laps: many rows come nearer in turn
        const double t = 0.05 * static_cast<double>(i), lap = static_cast<double>(i / 97);
        d.Z(i, 0) = std::cos(t) / (1 + lap), d.Z(i, 1) = std::sin(t);
      }
      const kernel::Columns c = columnsOf(d.Z, nullptr);
      InvBandwidth s;
      for (int k = 0; k < kObsDim; ++k) s[k] = std::exp2(rng.uniform(-2.0, 4.0));
      const Obs q = d.Z.row(static_cast<Eigen::Index>(n / 2)).transpose() * 0.999;
      std::vector<double> all(n);
      kernel::distances(c, q.data(), s.data(), all.data());
      std::vector<double> sorted = all;
      std::sort(sorted.begin(), sorted.end());
      for (const int k : {1, 5}) {
        const std::size_t want = std::min<std::size_t>(static_cast<std::size_t>(k), n);
        const double kth = sorted[want - 1];
        for (const double bound : {std::nextafter(kth, HUGE_VAL), kth, 0.5 * kth, 2 * kth + 1, 0.0, sorted.back() * 4}) {
          double best[64];
          std::size_t rows[64];
          const int m = kernel::smallestK(c, q.data(), s.data(), k, best, 0, 0, bound, rows);
          ASSERT_EQ(static_cast<std::size_t>(m), want) << kernel::isaName(isa) << " n " << n << " bound " << bound;
          for (int j = 0; j < m; ++j) {
            ASSERT_EQ(best[j], sorted[static_cast<std::size_t>(j)]) << kernel::isaName(isa) << " n " << n << " bound " << bound;
            ASSERT_LT(rows[j], n);
            ASSERT_EQ(all[rows[j]], best[j]);
          }
        }
      }
    }
  }
}
