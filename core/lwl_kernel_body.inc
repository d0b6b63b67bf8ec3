// The kernel bodies (core/lwl_kernel.cpp includes this once per instruction set, each time
// in its own namespace under its own `#pragma GCC target`). Generic vector code only.
constexpr int kLanes = 8;
typedef double v8d __attribute__((vector_size(64)));
typedef long long v8l __attribute__((vector_size(64)));
typedef double v8du __attribute__((vector_size(64), aligned(8)));  // unaligned loads and stores

[[gnu::always_inline]] inline v8d load(const double* p) { return *reinterpret_cast<const v8du*>(p); }
[[gnu::always_inline]] inline void store(double* p, v8d v) { *reinterpret_cast<v8du*>(p) = v; }
[[gnu::always_inline]] inline v8d splat(double x) { return v8d{} + x; }

// exp(x) for x in [-708, 0]: x = n ln2 + r with |r| <= ln2 / 2 (ln2 split in a high part with
// zero low bits and a low part, so n * hi is exact), e^r by its Taylor series to r^12 in
// Horner form (truncation < 0.35^13 / 13! = 1.7e-16), times 2^n built in the exponent bits.
[[gnu::always_inline]] inline v8d expNonPositive(v8d x) {
  const v8d lo = splat(-708.0);
  x = x < lo ? lo : x;
  const v8d magic = splat(0x1.8p52);  // adding it rounds to an integer in the low mantissa bits
  const v8d t = x * splat(1.4426950408889634) + magic;
  const v8d n = t - magic;
  const v8d r = (x - n * splat(0.693145751953125)) - n * splat(1.4286068203094172321e-6);
  v8d p = splat(1.0 / 479001600.0);  // 1/12!
  p = p * r + splat(1.0 / 39916800.0);
  p = p * r + splat(1.0 / 3628800.0);
  p = p * r + splat(1.0 / 362880.0);
  p = p * r + splat(1.0 / 40320.0);
  p = p * r + splat(1.0 / 5040.0);
  p = p * r + splat(1.0 / 720.0);
  p = p * r + splat(1.0 / 120.0);
  p = p * r + splat(1.0 / 24.0);
  p = p * r + splat(1.0 / 6.0);
  p = p * r + splat(0.5);
  p = p * r + splat(1.0);
  p = p * r + splat(1.0);
  // 2^n: n + 1023 in the exponent field (n >= -1022 here, so always a normal number).
  const v8l bits = ((v8l)t - (v8l)magic + 1023) << 52;  // vector casts reinterpret the bits
  return p * (v8d)bits;
}

// expNonPositive of J vectors, step by step across them: the same operations on every lane,
// so the same bits, but J independent chains side by side in the instruction stream. A core
// that has to find independent work in one vector's 12-deep multiply-add chain holds few of
// them in flight; interleaved, every step has J ready multiply-adds.
template <int J>
[[gnu::always_inline]] inline void expNonPositiveN(const v8d* xin, v8d* out) {
  const v8d lo = splat(-708.0), magic = splat(0x1.8p52);
  v8d x[J], t[J], r[J], p[J];
  for (int j = 0; j < J; ++j) x[j] = xin[j] < lo ? lo : xin[j];
  for (int j = 0; j < J; ++j) t[j] = x[j] * splat(1.4426950408889634) + magic;
  for (int j = 0; j < J; ++j) {
    const v8d n = t[j] - magic;
    r[j] = (x[j] - n * splat(0.693145751953125)) - n * splat(1.4286068203094172321e-6);
  }
  for (int j = 0; j < J; ++j) p[j] = splat(1.0 / 479001600.0);
  constexpr double kCoef[12] = {1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0, 1.0 / 40320.0, 1.0 / 5040.0, 1.0 / 720.0,
                                1.0 / 120.0,      1.0 / 24.0,      1.0 / 6.0,      0.5,          1.0,          1.0};
  for (double c : kCoef)
    for (int j = 0; j < J; ++j) p[j] = p[j] * r[j] + splat(c);
  for (int j = 0; j < J; ++j) out[j] = p[j] * (v8d)(((v8l)t[j] - (v8l)magic + 1023) << 52);
}

[[gnu::always_inline]] inline double sumLanes(v8d v) { return ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7])); }

// The terms k in [from, to) of d for one block of 8 rows (8 contiguous values per column),
// added to acc in order. Each term is >= 0, so with rounding to nearest the sum never
// decreases as terms are added: a partial sum already at a threshold says the whole one is.
[[gnu::always_inline]] inline v8d addTerms(const double* const* z, std::size_t b, const v8d* q, const v8d* s, int from,
                                           int to, v8d acc) {
  for (int k = from; k < to; ++k) {
    const v8d t = load(z[k] + b) - q[k];
    acc = acc + s[k] * (t * t);
  }
  return acc;
}

[[gnu::always_inline]] inline v8d firstTerm(const double* const* z, std::size_t b, const v8d* q, const v8d* s) {
  const v8d t = load(z[0] + b) - q[0];
  return s[0] * (t * t);
}

// d for one block of 8 rows: s_k (z_k - q_k)^2 summed over k in order (as multiply-adds where
// the copy has FMA).
[[gnu::always_inline]] inline v8d blockDistances(const double* const* z, std::size_t b, const v8d* q, const v8d* s) {
  return addTerms(z, b, q, s, 1, kObsDim, firstTerm(z, b, q, s));
}

Nearest distances(const Columns& c, const double* qp, const double* sp, double* d, std::size_t skip_begin,
                  std::size_t skip_end) {
  const std::size_t n = c.n, full = n / kLanes * kLanes;
  // Broadcast once: d does not alias q or s, but the compiler cannot know that.
  v8d q[kObsDim], s[kObsDim];
  for (int k = 0; k < kObsDim; ++k) q[k] = splat(qp[k]), s[k] = splat(sp[k]);
  const v8d inf = splat(HUGE_VAL), lane = v8d{0, 1, 2, 3, 4, 5, 6, 7};
  const v8d lo = splat(static_cast<double>(skip_begin)), hi = splat(static_cast<double>(skip_end));
  const bool skipping = skip_end > skip_begin;
  // The nearest row so far, per lane, in four trackers that take blocks in turn: one tracker's
  // compare-and-select chain per block would bound the loop. Each keeps its first minimum
  // (strict <); the merge below takes the lowest distance, ties to the lowest row.
  v8d best[4], best_i[4];
  for (int j = 0; j < 4; ++j) best[j] = inf, best_i[j] = splat(-1.0);
  auto take = [&](int j, v8d acc, v8d idx) __attribute__((always_inline)) {
    const auto better = acc < best[j];
    best[j] = better ? acc : best[j];
    best_i[j] = better ? idx : best_i[j];
  };
  // Blocks clear of the held-out range, four at a time.
  auto clear = [&](std::size_t b0, std::size_t b1) __attribute__((always_inline)) {
    std::size_t b = b0;
    for (; b + 4 * kLanes <= b1; b += 4 * kLanes) {
      v8d acc[4];
      for (int j = 0; j < 4; ++j) acc[j] = blockDistances(c.z, b + j * kLanes, q, s);
      for (int j = 0; j < 4; ++j) {
        store(d + b + j * kLanes, acc[j]);
        take(j, acc[j], lane + static_cast<double>(b + j * kLanes));
      }
    }
    for (; b < b1; b += kLanes) {
      const v8d acc = blockDistances(c.z, b, q, s);
      store(d + b, acc);
      take(0, acc, lane + static_cast<double>(b));
    }
  };
  // Blocks at the ends of the held-out range: its lanes are +inf and left out of the minimum.
  auto edge = [&](std::size_t b0, std::size_t b1) __attribute__((always_inline)) {
    for (std::size_t b = b0; b < b1; b += kLanes) {
      const v8d idx = lane + static_cast<double>(b);
      const v8d acc = ((idx >= lo) & (idx < hi)) ? inf : blockDistances(c.z, b, q, s);
      store(d + b, acc);
      take(0, acc, idx);
    }
  };
  if (!skipping) {
    clear(0, full);
  } else {
    // [0, e0) clear, [e0, in_b) edge, [in_b, in_e) inside (+inf, not computed), [in_e, e1)
    // edge, [e1, full) clear; all multiples of 8 within [0, full].
    const std::size_t e0 = std::min(full, skip_begin / kLanes * kLanes);
    const std::size_t in_b = std::min(full, (skip_begin + kLanes - 1) / kLanes * kLanes);
    const std::size_t in_e = std::max(in_b, std::min(full, skip_end / kLanes * kLanes));
    const std::size_t e1 = std::max(in_e, std::min(full, (skip_end + kLanes - 1) / kLanes * kLanes));
    clear(0, e0);
    edge(e0, in_b);
    for (std::size_t b = in_b; b < in_e; b += kLanes) store(d + b, inf);
    edge(in_e, e1);
    clear(e1, full);
  }
  if (full < n) {  // the last rows, through zero-padded copies; padding lanes get +inf
    const std::size_t rem = n - full;
    alignas(64) double tail[kObsDim][kLanes] = {};
    const double* z[kObsDim];
    for (int k = 0; k < kObsDim; ++k) std::memcpy(tail[k], c.z[k] + full, rem * sizeof(double)), z[k] = tail[k];
    const v8d idx = lane + static_cast<double>(full);
    v8d acc = lane < splat(static_cast<double>(rem)) ? blockDistances(z, 0, q, s) : inf;
    if (skipping) acc = ((idx >= lo) & (idx < hi)) ? inf : acc;
    take(0, acc, idx);
    for (std::size_t i = 0; i < rem; ++i) d[full + i] = acc[i];
  }
  Nearest r{HUGE_VAL, -1};
  // Lowest distance, ties to the lowest row: the first nearest row, as a scan would find.
  for (int j = 0; j < 4; ++j)
    for (int l = 0; l < kLanes; ++l) {
      const double bd = best[j][l], bi = best_i[j][l];
      if (bi >= 0 && bd < HUGE_VAL && (bd < r.d || (bd == r.d && bi < static_cast<double>(r.i))))
        r.d = bd, r.i = static_cast<std::ptrdiff_t>(bi);
    }
  return r;
}

// Any lane set, by OR-folding halves (stays in vector registers on every ISA).
[[gnu::always_inline]] inline bool anyLane(v8l m) {
  m |= SCAFFOLD_SHUFFLE(m, 4, 5, 6, 7, 0, 1, 2, 3);
  m |= SCAFFOLD_SHUFFLE(m, 2, 3, 0, 1, 6, 7, 4, 5);
  m |= SCAFFOLD_SHUFFLE(m, 1, 0, 3, 2, 5, 4, 7, 6);
  return m[0] != 0;
}

// Whether a < b, or a >= b, in any lane (false for NaN, as the comparisons are). With AVX-512
// one comparison into a mask register and a test of it; otherwise the comparison's lanes folded.
[[gnu::always_inline]] inline bool anyLess(v8d a, v8d b) {
#if defined(SCAFFOLD_KERNEL_MASKS)
  return _mm512_cmp_pd_mask(reinterpret_cast<__m512d>(a), reinterpret_cast<__m512d>(b), _CMP_LT_OQ) != 0;
#else
  return anyLane(a < b);
#endif
}
[[gnu::always_inline]] inline bool anyAtLeast(v8d a, v8d b) {
#if defined(SCAFFOLD_KERNEL_MASKS)
  return _mm512_cmp_pd_mask(reinterpret_cast<__m512d>(a), reinterpret_cast<__m512d>(b), _CMP_GE_OQ) != 0;
#else
  return anyLane(a >= b);
#endif
}

void weightedSums(const Columns& c, const double* d, double dmin, double out[3]) {
  const std::size_t n = c.n;
  const v8d lim = splat(-pruneMargin(n)), under = splat(-708.0), dm = splat(dmin), zero = splat(0.0);
  v8d w_acc = zero, a0_acc = zero, a1_acc = zero;
  const std::size_t full = n / kLanes * kLanes;
  auto block = [&](v8d db, const double* a0p, const double* a1p) __attribute__((always_inline)) {
    const v8d x = dm - db;
    if (!anyAtLeast(x, lim)) return;  // all 8 rows below e^-margin of the nearest: provably negligible
    v8d w = expNonPositive(x);
    w = x >= under ? w : zero;
    w_acc += w;
    a0_acc += w * load(a0p);
    a1_acc += w * load(a1p);
  };
  // Four blocks at a time: their exps are independent chains of dependent multiply-adds,
  // written side by side so the core can overlap them (one block's chain alone leaves most
  // of the FP units idle). Each block's sums are still added in block order, and a block all
  // below the margin is still not added, so the result is that of one block at a time.
  const std::size_t full4 = n / (4 * kLanes) * (4 * kLanes);
  std::size_t b = 0;
  for (; b < full4; b += 4 * kLanes) {
    v8d x[4], w[4];
    bool keep[4];
    for (int j = 0; j < 4; ++j) x[j] = dm - load(d + b + j * kLanes), keep[j] = anyAtLeast(x[j], lim);
    if (!(keep[0] || keep[1] || keep[2] || keep[3])) continue;
    expNonPositiveN<4>(x, w);
    for (int j = 0; j < 4; ++j) {
      // A block left out adds w = +0: with finite actions every sum stays exactly as it was
      // (the sums start at +0 and so are never -0). Adding zeros instead of branching keeps
      // the four exps side by side.
      const v8d wj = (x[j] >= under) & (keep[j] ? v8l{} - 1 : v8l{}) ? w[j] : zero;
      w_acc += wj;
      a0_acc += wj * load(c.a[0] + b + j * kLanes);
      a1_acc += wj * load(c.a[1] + b + j * kLanes);
    }
  }
  for (; b < full; b += kLanes) block(load(d + b), c.a[0] + b, c.a[1] + b);
  if (full < n) {  // padding lanes: +inf distance and zero action add exactly nothing
    const std::size_t rem = n - full;
    alignas(64) double dt[kLanes], a0[kLanes] = {}, a1[kLanes] = {};
    for (std::size_t i = 0; i < kLanes; ++i) dt[i] = i < rem ? d[full + i] : HUGE_VAL;
    std::memcpy(a0, c.a[0] + full, rem * sizeof(double));
    std::memcpy(a1, c.a[1] + full, rem * sizeof(double));
    block(load(dt), a0, a1);
  }
  out[0] = sumLanes(w_acc), out[1] = sumLanes(a0_acc), out[2] = sumLanes(a1_acc);
}

// The k smallest distances, ascending, into best[0..k) (k <= 64), and their rows into rows[]
// when given; returns how many were found. Rows in [skip_begin, skip_end) are left out. Only
// rows below start_bound are taken: the caller retries without it when fewer than k were.
// A block is looked at row by row only when one of its rows beats the current k-th smallest,
// so most of the work stays in vector registers. Rows are offered in row order, so the result
// is that of a sequential scan.
int smallestK(const Columns& c, const double* qp, const double* sp, int k, double* best, std::size_t skip_begin,
              std::size_t skip_end, double start_bound, std::size_t* rows) {
  const std::size_t n = c.n, full = n / kLanes * kLanes;
  v8d q[kObsDim], s[kObsDim];
  for (int j = 0; j < kObsDim; ++j) q[j] = splat(qp[j]), s[j] = splat(sp[j]);
  const v8d inf = splat(HUGE_VAL), lane = v8d{0, 1, 2, 3, 4, 5, 6, 7};
  const v8d lo = splat(static_cast<double>(skip_begin)), hi = splat(static_cast<double>(skip_end));
  const bool skipping = skip_end > skip_begin;
  int m = 0;
  double thr = HUGE_VAL;  // the k-th smallest so far (until k are held: +inf, or the bound)
  std::size_t held[64];   // the row of each best[] entry
  auto offer = [&](v8d acc, std::size_t b) __attribute__((always_inline)) {
    if (skipping) {
      const v8d idx = lane + static_cast<double>(b);
      acc = ((idx >= lo) & (idx < hi)) ? inf : acc;
    }
    if (!anyLess(acc, splat(thr))) return;
    for (int l = 0; l < kLanes; ++l) {
      const double x = acc[l];
      if (!(x < thr)) continue;
      int j = m < k ? m++ : m - 1;
      while (j > 0 && best[j - 1] > x) best[j] = best[j - 1], held[j] = held[j - 1], --j;
      best[j] = x, held[j] = b + static_cast<std::size_t>(l);
      if (m == k) thr = best[k - 1];
    }
  };
  // The result does not depend on the order rows are offered in. Rows recorded along a path
  // come nearer to the query pass after pass, and each comes in as a new k-th smallest; so
  // first every 16th block is offered, and the k-th smallest of those (a bound: k rows lie
  // within it) starts the scan, which takes every row up to that bound and then tightens it.
  // A caller's bound (k rows lie below it) takes the place of the sample.
  constexpr std::size_t kSampleStride = 16 * kLanes;
  if (start_bound < HUGE_VAL) {
    thr = start_bound;
  } else if (full >= 4 * kSampleStride) {
    for (std::size_t b = 0; b < full; b += kSampleStride) offer(blockDistances(c.z, b, q, s), b);
    thr = m == k ? std::nextafter(thr, HUGE_VAL) : HUGE_VAL;
    m = 0;
  }
  // Four blocks at a time: one test of their lane-wise minimum against the threshold, so the
  // horizontal test (a serial chain) is paid once per 32 rows. The test is made first on the
  // sums of the first kPartial terms: once k rows are held most blocks are already beyond
  // the k-th smallest there, and the other columns are not read.
  constexpr int kPartial = 3;
  const auto below = [&](v8d a, v8d b2, v8d c2, v8d d2) __attribute__((always_inline)) {
    const v8d m01 = a < b2 ? a : b2, m23 = c2 < d2 ? c2 : d2;
    return anyLess(m01 < m23 ? m01 : m23, splat(thr));
  };
  const std::size_t full4 = skipping ? 0 : n / (4 * kLanes) * (4 * kLanes);
  for (std::size_t b = 0; b < full4; b += 4 * kLanes) {
    v8d d0 = addTerms(c.z, b, q, s, 1, kPartial, firstTerm(c.z, b, q, s));
    v8d d1 = addTerms(c.z, b + kLanes, q, s, 1, kPartial, firstTerm(c.z, b + kLanes, q, s));
    v8d d2 = addTerms(c.z, b + 2 * kLanes, q, s, 1, kPartial, firstTerm(c.z, b + 2 * kLanes, q, s));
    v8d d3 = addTerms(c.z, b + 3 * kLanes, q, s, 1, kPartial, firstTerm(c.z, b + 3 * kLanes, q, s));
    if (!below(d0, d1, d2, d3)) continue;
    d0 = addTerms(c.z, b, q, s, kPartial, kObsDim, d0);
    d1 = addTerms(c.z, b + kLanes, q, s, kPartial, kObsDim, d1);
    d2 = addTerms(c.z, b + 2 * kLanes, q, s, kPartial, kObsDim, d2);
    d3 = addTerms(c.z, b + 3 * kLanes, q, s, kPartial, kObsDim, d3);
    if (!below(d0, d1, d2, d3)) continue;
    offer(d0, b), offer(d1, b + kLanes), offer(d2, b + 2 * kLanes), offer(d3, b + 3 * kLanes);
  }
  for (std::size_t b = full4; b < full; b += kLanes) offer(blockDistances(c.z, b, q, s), b);
  if (full < n) {
    const std::size_t rem = n - full;
    alignas(64) double tail[kObsDim][kLanes] = {};
    const double* z[kObsDim];
    for (int j = 0; j < kObsDim; ++j) std::memcpy(tail[j], c.z[j] + full, rem * sizeof(double)), z[j] = tail[j];
    const v8d acc = blockDistances(z, 0, q, s);
    offer(lane < splat(static_cast<double>(rem)) ? acc : inf, full);
  }
  if (rows)
    for (int j = 0; j < m; ++j) rows[j] = held[j];
  return m;
}
