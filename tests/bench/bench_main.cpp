// Google Benchmark targets (make bench). Names are fixed so results compare over time.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "core/learner.h"
#include "core/selection.h"
#include "core/session.h"
#include "core/tuning.h"
#include "sim/evaluation.h"
#include "sim/policy.h"
#include "sim/rng.h"
#include "ui/osmesa_render.h"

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
BENCHMARK(BM_LwlPredict)->Arg(1000)->Arg(5000)->Arg(20000)->Arg(100000)->Arg(500000);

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

// One 10-fold CV evaluation of one bandwidth candidate over 5000 points (both cores).
static void BM_CrossValidate(benchmark::State& st) {
  const auto d = randomDataset(static_cast<std::size_t>(st.range(0)), 11);
  const core::ObsMatrix Z = core::observationMatrix(d);
  const core::ActMatrix A = core::actionMatrix(d);
  const core::InvBandwidth s = core::baseInvBandwidth(Z);
  for (auto _ : st) benchmark::DoNotOptimize(core::cvRegressionError(Z, A, s, 10, 2));
}
BENCHMARK(BM_CrossValidate)->Arg(5000)->Unit(benchmark::kMillisecond);

// The whole regression tuning of an n-point dataset (as the learner runs it, fresh: no warm
// start). Held-out queries stay at most 1000 and training points at most 20,000, so the cost
// grows linearly in n up to 20,000 and is flat beyond.
static void BM_TuneBandwidth(benchmark::State& st) {
  const auto d = randomDataset(static_cast<std::size_t>(st.range(0)), 12);
  core::TuningConfig cfg;
  for (auto _ : st) benchmark::DoNotOptimize(core::tuneRegression(d, cfg));
}
BENCHMARK(BM_TuneBandwidth)->Arg(1000)->Arg(5000)->Arg(20000)->Arg(40000)->Unit(benchmark::kMillisecond);

// Selection among 6 datasets of 1000 points (k = 5), with the support check of the winner.
static void BM_Select6(benchmark::State& st) {
  core::Learner l({"a", "b", "c"}, {});
  for (int j = 0; j < 6; ++j) l.setDataset(j, randomDataset(1000, 20 + static_cast<std::uint64_t>(j)));
  for (int j = 0; j < 6; ++j) l.setBandwidth(j, {core::InvBandwidth::Constant(2.0), 1000, true});
  l.setSelectionBandwidth({core::InvBandwidth::Constant(2.0), 6000, true});
  l.update();
  core::Obs z = core::Obs::Constant(0.1);
  for (auto _ : st) {
    const int j = l.select(z);
    benchmark::DoNotOptimize(l.support(j).strong(l.model(j).predict(z).nn_distance));
    z[0] += 1e-9;
  }
}
BENCHMARK(BM_Select6);

namespace {
const sim::Track& benchTrack() {
  static const sim::Track t = sim::Track::load(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json");
  return t;
}
// The session of a `scaffold reproduce` run: $SCAFFOLD_BENCH_SESSION, else out/reproduce/session.json.
const core::Session* benchSession() {
  static const std::unique_ptr<core::Session> s = []() -> std::unique_ptr<core::Session> {
    const char* env = std::getenv("SCAFFOLD_BENCH_SESSION");
    const std::string path = env ? env : std::string(SCAFFOLD_SOURCE_DIR) + "/out/reproduce/session.json";
    if (!std::filesystem::exists(path)) return nullptr;
    return std::make_unique<core::Session>(core::loadSession(path));
  }();
  return s.get();
}
}  // namespace

// One step of world, camera and features.
static void BM_SimStep(benchmark::State& st) {
  const sim::Track& t = benchTrack();
  const sim::Camera cam(t);
  const sim::Course c = sim::courseFor(t, core::CourseId::full());
  auto e = std::make_unique<sim::Episode>(t, cam, c, 1);
  sim::Decision d;
  d.a = core::Act(0.8, 0.0);
  for (auto _ : st) {
    if (e->done() || e->stepIndex() > 100) {
      st.PauseTiming();
      e = std::make_unique<sim::Episode>(t, cam, c, 1);
      st.ResumeTiming();
    }
    e->step(d);
  }
}
BENCHMARK(BM_SimStep);

// One full step of the final scaffolded policy: features, selection, support, prediction, world.
static void BM_PolicyStep(benchmark::State& st) {
  const core::Session* s = benchSession();
  if (!s) return st.SkipWithError("no session: run `make reproduce` or set SCAFFOLD_BENCH_SESSION");
  core::Learner l = core::learnerOf(*s);
  l.update();
  const sim::Track t = sim::Track::fromJson(s->track, "session");
  const sim::Camera cam(t);
  const sim::Course c = sim::courseFor(t, core::CourseId::full());
  sim::LearnedPolicy p(l, core::PolicyId::scaffold());
  auto e = std::make_unique<sim::Episode>(t, cam, c, 1);
  for (auto _ : st) {
    if (e->done()) {
      st.PauseTiming();
      e = std::make_unique<sim::Episode>(t, cam, c, 1);
      st.ResumeTiming();
    }
    e->step(p.decide(e->observation(), e->stepIndex(), e->pose()));
  }
}
BENCHMARK(BM_PolicyStep);

// 50 full-track executions of the final scaffolded policy (one thread).
static void BM_Evaluate50(benchmark::State& st) {
  const core::Session* s = benchSession();
  if (!s) return st.SkipWithError("no session: run `make reproduce` or set SCAFFOLD_BENCH_SESSION");
  core::Learner l = core::learnerOf(*s);
  l.update();
  const sim::Track t = sim::Track::fromJson(s->track, "session");
  for (auto _ : st) benchmark::DoNotOptimize(
      sim::evaluatePolicy(t, l, core::PolicyId::scaffold(), sim::courseFor(t, core::CourseId::full()), 50, 1, 1));
}
BENCHMARK(BM_Evaluate50)->Unit(benchmark::kMillisecond);

// One frame of the world view with an n-point path, headless (OSMesa, llvmpipe).
static void BM_RenderPath(benchmark::State& st) {
  const sim::Track& t = benchTrack();
  ui::Scene sc;
  sc.track = &t;
  const auto n = static_cast<std::size_t>(st.range(0));
  for (std::size_t i = 0; i < n; ++i) {
    const sim::Pose p = t.poseAt(t.length() * static_cast<double>(i) / static_cast<double>(n));
    sc.path.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.theta), ui::supportColour(static_cast<int>(i % 4), 3), false});
  }
  sc.robot = t.poseAt(t.length() / 2);
  ui::OffscreenRenderer r(1200, 900);
  const auto v = ui::ViewTransform::fit(t, 1200, 900);
  for (auto _ : st) r.draw(sc, v);
}
BENCHMARK(BM_RenderPath)->Arg(1000)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
