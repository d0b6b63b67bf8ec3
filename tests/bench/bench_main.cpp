// Google Benchmark targets (make bench). Names are fixed so results compare over time.
#include <benchmark/benchmark.h>

#include "core/learner.h"
#include "core/selection.h"
#include "sim/episode.h"
#include "sim/rng.h"

using namespace scaffold;

namespace {
core::Dataset randomDataset(std::size_t n, std::uint64_t seed) {
  sim::Rng rng(seed);
  core::Dataset d;
  for (std::size_t i = 0; i < n; ++i) {
    core::DataPoint p;
    for (int k = 0; k < core::kObsDim; ++k) p.z[k] = rng.normal(1.0);
    p.a = core::Act(std::sin(p.z[0]) + p.z[2], std::cos(p.z[1]) - p.z[3]);
    d.points.push_back(p);
  }
  return d;
}

// Plain scalar reference: one pass per point, no vectorisation-friendly layout.
core::Act scalarPredict(const core::Dataset& d, const core::Obs& z, const core::InvBandwidth& s) {
  double dmin = 1e300;
  std::vector<double> dist(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    double acc = 0;
    for (int k = 0; k < core::kObsDim; ++k) acc += s[k] * (d.points[i].z[k] - z[k]) * (d.points[i].z[k] - z[k]);
    dist[i] = acc;
    dmin = std::min(dmin, acc);
  }
  double w = 0, a0 = 0, a1 = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double e = std::exp(dmin - dist[i]);
    w += e, a0 += e * d.points[i].a[0], a1 += e * d.points[i].a[1];
  }
  return core::Act(a0 / w, a1 / w);
}
}  // namespace

static void BM_LwlPredict(benchmark::State& st) {
  const auto d = randomDataset(static_cast<std::size_t>(st.range(0)), 7);
  core::LwlModel m;
  m.build(d, core::InvBandwidth::Constant(2.0));
  core::Obs z = core::Obs::Constant(0.1);
  for (auto _ : st) {
    benchmark::DoNotOptimize(m.predict(z));
    z[0] += 1e-9;
  }
}
BENCHMARK(BM_LwlPredict)->Arg(1000)->Arg(5000)->Arg(20000);

static void BM_LwlPredictScalar(benchmark::State& st) {
  const auto d = randomDataset(static_cast<std::size_t>(st.range(0)), 7);
  core::Obs z = core::Obs::Constant(0.1);
  const core::InvBandwidth s = core::InvBandwidth::Constant(2.0);
  for (auto _ : st) {
    benchmark::DoNotOptimize(scalarPredict(d, z, s));
    z[0] += 1e-9;
  }
}
BENCHMARK(BM_LwlPredictScalar)->Arg(1000)->Arg(5000)->Arg(20000);

BENCHMARK_MAIN();
