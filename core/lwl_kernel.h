// The inner loops of LWL prediction, cross-validation and selection, written once with GCC
// vector extensions over blocks of 8 rows and compiled three times: for AVX-512 (+FMA), for
// AVX2+FMA and for baseline x86-64. The best the CPU supports is picked at the first call, so
// the portable binary (no -march) runs vector code where the machine has it. Each copy does
// the same operations per lane in the same order and reduces lanes in a fixed order; the
// AVX-512 and AVX2 copies give bit-identical results (tested), the baseline copy (no FMA) can
// differ from them in the last bits.
//
// Exactness: the kernel weight exp(dmin - d_i) uses its own exp (Cody-Waite reduction and a
// degree-12 polynomial; within 4.5e-16 of libm over [-708, 0], tested). A block of 8 rows is skipped only when every
// one of its rows has d_i - dmin > ln(n) + ln(1e12): the nearest row has weight 1, so all the
// skipped rows together hold less than 1e-12 of the kernel mass.
#pragma once
#include <cmath>
#include <cstddef>

#include "core/types.h"

namespace scaffold::core::kernel {

enum class Isa { Base = 0, Avx2 = 1, Avx512 = 2 };
Isa bestIsa();                  // what this CPU supports
Isa activeIsa();                // what the kernels use (bestIsa() unless changed)
bool setIsa(Isa isa);           // for tests and benchmarks; false if the CPU lacks it
const char* isaName(Isa isa);

struct Columns {
  const double* z[kObsDim];  // observation columns, n doubles each
  const double* a[kActDim];  // action columns (may be null for distances only)
  std::size_t n = 0;
};

struct Nearest {
  double d = 0;          // smallest distance (+inf when every row was skipped)
  std::ptrdiff_t i = -1;  // its first row
};

// d[i] = sum_k s_k (z_k[i] - q_k)^2 for every row; rows in [skip_begin, skip_end) get +inf
// (a held-out fold). Returns the nearest row.
Nearest distances(const Columns& c, const double* q, const double* s, double* d, std::size_t skip_begin = 0,
                  std::size_t skip_end = 0);

// out = {sum w_i, sum w_i a0_i, sum w_i a1_i} with w_i = exp(dmin - d_i), pruned as above.
void weightedSums(const Columns& c, const double* d, double dmin, double out[3]);

// The k smallest distances (1 <= k <= 64, clamped), ascending, into best[0..k); returns how
// many rows there were to hold (min(k, rows outside the skipped range)). Exact: the same values
// distances() computes, offered in row order. rows (optional, k entries): the row of each value
// (of equal values, any of their rows).
//
// Rows and the query must be finite (the loaders refuse other values; tuning keeps s finite
// and positive): the block test takes lane-wise minima of 4 blocks, and a NaN distance there
// can hide a nearer row of the same 32.
//
// start_bound: a distance believed to exceed the k-th smallest, e.g. from the rows nearest a
// previous query close to this one; the search then starts from it instead of from a sample of
// the rows, which prunes more when it is tight. The result never depends on it: if fewer than
// k rows lie below it, the search is made again without it.
int smallestK(const Columns& c, const double* q, const double* s, int k, double* best, std::size_t skip_begin = 0,
              std::size_t skip_end = 0, double start_bound = HUGE_VAL, std::size_t* rows = nullptr);

// The pruning margin for n rows: ln(n) + ln(1e12).
double pruneMargin(std::size_t n);

// exp(x) for x <= 0 by the kernel's own exp (exposed for tests); 0 below -708.
double kernelExp(double x);

}  // namespace scaffold::core::kernel
