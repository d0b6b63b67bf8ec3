#include "core/lwl_kernel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define SCAFFOLD_X86 1
#endif

namespace scaffold::core::kernel {

#ifdef __clang__
#define SCAFFOLD_SHUFFLE(v, ...) __builtin_shufflevector(v, v, __VA_ARGS__)
#else
#define SCAFFOLD_SHUFFLE(v, ...) __builtin_shuffle(v, v8l{__VA_ARGS__})
#endif

// One copy per instruction set. FMA contraction (-ffp-contract=fast, GCC's default) happens in
// the AVX2 and AVX-512 copies, which both have FMA and see the same expressions, so they
// round identically; the baseline copy has no FMA and can differ in the last bits.
// Clang (the fuzz build) ignores the pragmas: its three copies are the same generic code.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,fma")
// Clang ignores the target pragmas, so it cannot compile AVX-512 intrinsics here.
#if defined(SCAFFOLD_X86) && !defined(__clang__)
#define SCAFFOLD_KERNEL_MASKS 1
#endif
namespace isa_avx512 {
#include "core/lwl_kernel_body.inc"
}
#undef SCAFFOLD_KERNEL_MASKS
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace isa_avx2 {
#include "core/lwl_kernel_body.inc"
}
#pragma GCC pop_options
namespace isa_base {
#include "core/lwl_kernel_body.inc"
}

namespace {
Isa detect() {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("fma"))
    return Isa::Avx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return Isa::Avx2;
#endif
  return Isa::Base;
}
std::atomic<Isa>& current() {
  static std::atomic<Isa> isa{detect()};
  return isa;
}
}  // namespace

Isa bestIsa() {
  static const Isa best = detect();
  return best;
}
Isa activeIsa() { return current().load(std::memory_order_relaxed); }
bool setIsa(Isa isa) {
  if (static_cast<int>(isa) > static_cast<int>(bestIsa())) return false;
  current().store(isa);
  return true;
}
const char* isaName(Isa isa) { return isa == Isa::Avx512 ? "avx512" : isa == Isa::Avx2 ? "avx2+fma" : "baseline"; }

Nearest distances(const Columns& c, const double* q, const double* s, double* d, std::size_t skip_begin,
                  std::size_t skip_end) {
  switch (activeIsa()) {
    case Isa::Avx512: return isa_avx512::distances(c, q, s, d, skip_begin, skip_end);
    case Isa::Avx2: return isa_avx2::distances(c, q, s, d, skip_begin, skip_end);
    default: return isa_base::distances(c, q, s, d, skip_begin, skip_end);
  }
}

int smallestK(const Columns& c, const double* q, const double* s, int k, double* best, std::size_t skip_begin,
              std::size_t skip_end, double start_bound, std::size_t* rows) {
  k = k < 1 ? 1 : k > 64 ? 64 : k;
  const auto run = [&](double bound) {
    switch (activeIsa()) {
      case Isa::Avx512: return isa_avx512::smallestK(c, q, s, k, best, skip_begin, skip_end, bound, rows);
      case Isa::Avx2: return isa_avx2::smallestK(c, q, s, k, best, skip_begin, skip_end, bound, rows);
      default: return isa_base::smallestK(c, q, s, k, best, skip_begin, skip_end, bound, rows);
    }
  };
  // NaN counts as no bound.
  const bool bounded = start_bound < HUGE_VAL;
  const int m = run(bounded ? start_bound : HUGE_VAL);
  return bounded && m < k ? run(HUGE_VAL) : m;
}

void weightedSums(const Columns& c, const double* d, double dmin, double out[3]) {
  switch (activeIsa()) {
    case Isa::Avx512: return isa_avx512::weightedSums(c, d, dmin, out);
    case Isa::Avx2: return isa_avx2::weightedSums(c, d, dmin, out);
    default: return isa_base::weightedSums(c, d, dmin, out);
  }
}

double pruneMargin(std::size_t n) { return std::log(static_cast<double>(n < 1 ? 1 : n)) + 27.631021115928547; }

double kernelExp(double x) {
  const isa_base::v8d v = isa_base::expNonPositive(isa_base::splat(x));
  return x >= -708.0 ? v[0] : 0.0;
}

}  // namespace scaffold::core::kernel
