// Cost curves (docs/performance.md): how the time of the learner's operations, of evaluation,
// of a sweep, of opening a session and of a world-view frame grows with the work. Each is a
// family BM_<name>/<n>; `make bench` keeps the JSON and tools/plot_bench.py draws the curves.
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/atomic_file.h"
#include "core/learner.h"
#include "core/session.h"
#include "core/support.h"
#include "core/tuning.h"
#include "sim/evaluation.h"
#include "sim/rng.h"

using namespace scaffold;
namespace fs = std::filesystem;

namespace {
// n points like a robot's trajectories in feature space: runs of 300 steps, each a smooth
// random walk (so neighbouring rows are near, as in real datasets), with a little noise.
core::Dataset trajectoryDataset(std::size_t n, std::uint64_t seed) {
  sim::Rng rng(seed);
  core::Dataset d;
  core::Obs z = core::Obs::Zero(), drift = core::Obs::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 300 == 0)
      for (int k = 0; k < core::kObsDim; ++k) z[k] = rng.normal(1.0), drift[k] = rng.normal(0.02);
    core::DataPoint p;
    for (int k = 0; k < core::kObsDim; ++k) {
      drift[k] = 0.98 * drift[k] + rng.normal(0.005);
      z[k] += drift[k];
      p.z[k] = z[k] + rng.normal(0.01);
    }
    p.a = core::Act(std::sin(p.z[0]) + p.z[2], std::cos(p.z[1]) - p.z[3]);
    d.points.push_back(p);
  }
  return d;
}

// A learner of 3 primitives whose 6 datasets hold n points together, bandwidths fixed (the
// cost of a query, not of tuning).
core::Learner learnerOf(std::size_t n) {
  core::Learner l({"a", "b", "c"}, {});
  for (int j = 0; j < 6; ++j) {
    l.setDataset(j, trajectoryDataset(n / 6, 40 + static_cast<std::uint64_t>(j)));
    l.setBandwidth(j, {core::InvBandwidth::Constant(2.0), n / 6, true});
  }
  l.setSelectionBandwidth({core::InvBandwidth::Constant(2.0), n, true});
  l.update();
  return l;
}

core::Obs query(std::size_t i) {
  core::Obs z;
  for (int k = 0; k < core::kObsDim; ++k) z[k] = std::sin(0.7 * static_cast<double>(i) + k);
  return z;
}

// Peak resident memory (bytes) of `scaffold ARGS...` run as its own process (0 if it failed),
// as GNU time reports it. Not the rusage of a child forked from here: a forked child's peak
// starts from this process's own resident pages (copied at the fork, kept across the exec), so
// it counted the benchmark's memory, tens of MB of session texts, as the binary's.
double binaryPeakBytes(const std::vector<std::string>& args) {
  char report[] = "/tmp/scaffold_bench_peak_XXXXXX";
  const int fd = mkstemp(report);
  if (fd < 0) return 0;
  close(fd);
  const pid_t pid = fork();
  if (pid < 0) return 0;
  if (pid == 0) {
    std::vector<std::string> all = {"time", "-f", "%M", "-o", report, SCAFFOLD_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!std::freopen("/dev/null", "w", stdout)) _exit(127);
    execv("/usr/bin/time", argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  double kb = 0;
  std::ifstream in(report);
  in >> kb;
  std::remove(report);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? kb * 1024.0 : 0.0;
}

const std::vector<std::int64_t> kSizes = {1000, 5000, 20000, 100000, 500000};
}  // namespace

// One LWL prediction (distances, kernel weights, sums) over n points of trajectories.
static void BM_PredictTrajectories(benchmark::State& st) {
  core::LwlModel m;
  m.build(trajectoryDataset(static_cast<std::size_t>(st.range(0)), 7), core::InvBandwidth::Constant(2.0));
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(m.predict(query(i++)));
  st.SetComplexityN(st.range(0));
}
BENCHMARK(BM_PredictTrajectories)->ArgsProduct({kSizes})->Complexity(benchmark::oN);

// Selection among the 6 datasets of n points together (k = 5 nearest of each).
static void BM_Select(benchmark::State& st) {
  const core::Learner l = learnerOf(static_cast<std::size_t>(st.range(0)));
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(l.select(query(i++)));
  st.SetComplexityN(st.range(0));
}
BENCHMARK(BM_Select)->ArgsProduct({kSizes})->Complexity(benchmark::oN);

// The support model of an n-point dataset: every point's exact nearest neighbour (kd-tree,
// both cores) and the Poisson fit. Re-derived whenever the dataset changes.
static void BM_SupportFit(benchmark::State& st) {
  const core::LwlModel m = [&] {
    core::LwlModel x;
    x.build(trajectoryDataset(static_cast<std::size_t>(st.range(0)), 8), core::InvBandwidth::Constant(2.0));
    return x;
  }();
  for (auto _ : st)
    benchmark::DoNotOptimize(core::fitSupport(core::nearestNeighbourDistances(m.observations(), m.invBandwidth()), {}));
  st.SetComplexityN(st.range(0));
}
BENCHMARK(BM_SupportFit)->ArgsProduct({kSizes})->Complexity(benchmark::oNLogN)->Unit(benchmark::kMillisecond);

// One cross-validation of one bandwidth candidate as the tuning runs it: at most 1000
// held-out queries (evenly strided) against the n points, both cores.
static void BM_CrossValidateAsTuned(benchmark::State& st) {
  const auto d = trajectoryDataset(static_cast<std::size_t>(st.range(0)), 11);
  const core::ObsMatrix Z = core::observationMatrix(d);
  const core::ActMatrix A = core::actionMatrix(d);
  const core::InvBandwidth s = core::baseInvBandwidth(Z);
  const core::TuningConfig cfg;
  for (auto _ : st) benchmark::DoNotOptimize(core::cvRegressionError(Z, A, s, cfg.folds, 2, cfg.max_points));
  st.SetComplexityN(st.range(0));
}
BENCHMARK(BM_CrossValidateAsTuned)->Arg(1000)->Arg(5000)->Arg(20000)->Complexity(benchmark::oN)->Unit(benchmark::kMillisecond);

// Full-track evaluations of the reproduction's final policy: runs x jobs.
static void BM_Evaluate(benchmark::State& st) {
  const char* env = std::getenv("SCAFFOLD_BENCH_SESSION");
  const std::string path = env ? env : std::string(SCAFFOLD_SOURCE_DIR) + "/out/reproduce/session.json";
  if (!fs::exists(path)) return st.SkipWithError("no session: run `make reproduce` or set SCAFFOLD_BENCH_SESSION");
  const core::Session s = core::loadSession(path);
  core::Learner l = core::learnerOf(s);
  l.update();
  const sim::Track t = sim::Track::fromJson(s.track, path);
  const int runs = static_cast<int>(st.range(0)), jobs = static_cast<int>(st.range(1));
  double simulated = 0;
  for (auto _ : st) {
    const auto r = sim::evaluatePolicy(t, l, core::PolicyId::scaffold(), sim::courseFor(t, core::CourseId::full()), runs, 1, jobs);
    simulated = sim::summarize(r).sim_seconds;
  }
  st.counters["sim_s"] = simulated;
  st.counters["realtime_x"] = benchmark::Counter(simulated * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Evaluate)->ArgsProduct({{10, 50, 200}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);

// `scaffold sweep` of the full protocol (FPS and the baseline) over seeds 1..S with J jobs, as
// a user runs it (the binary, start-up included).
static void BM_Sweep(benchmark::State& st) {
  const fs::path out = fs::temp_directory_path() / ("scaffold_bench_sweep_" + std::to_string(::getpid()));
  const std::string cmd = std::string(SCAFFOLD_BINARY) + " sweep --seeds 1-" + std::to_string(st.range(0)) +
                          " --jobs " + std::to_string(st.range(1)) + " --out " + out.string() + " >/dev/null 2>&1";
  for (auto _ : st) {
    fs::remove_all(out);
    if (std::system(cmd.c_str()) != 0) return st.SkipWithError("the sweep failed");
  }
  fs::remove_all(out);
}
BENCHMARK(BM_Sweep)->ArgsProduct({{1, 2, 4}, {1, 2}})->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

// Opening a saved session of n points (read, check, derive: the support models; bandwidths
// are stored, so nothing is re-tuned), with the file's size and the peak memory of
// `scaffold inspect` on it.
static void BM_OpenSession(benchmark::State& st) {
  const std::size_t n = static_cast<std::size_t>(st.range(0));
  core::Learner l = learnerOf(n);
  for (int j = 0; j < 6; ++j) l.setBandwidth(j, {core::InvBandwidth::Constant(2.0), n / 6, false});
  l.setSelectionBandwidth({core::InvBandwidth::Constant(2.0), n, false});
  core::History h;
  h.next_id = 1;
  nlohmann::json track = nlohmann::json::parse(std::ifstream(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json"));
  const std::string text = core::sessionToText(core::sessionImage(l, h, track, ""));
  const fs::path f = fs::temp_directory_path() / ("scaffold_bench_open_" + std::to_string(::getpid()) + ".json");
  core::writeFileAtomic(f.string(), text);
  auto open = [&] {
    core::Learner o = core::learnerOf(core::loadSession(f.string()));
    o.update();
    return o.totalPoints();
  };
  for (auto _ : st) benchmark::DoNotOptimize(open());
  st.counters["MB"] = static_cast<double>(text.size()) / 1e6;
  // The peak of `scaffold inspect` on the file: a process that opens it and nothing else.
  st.counters["inspect_peak_MB"] = binaryPeakBytes({"inspect", f.string()}) / 1e6;
  fs::remove(f);
}
BENCHMARK(BM_OpenSession)->Arg(10000)->Arg(30000)->Arg(60000)->Arg(130000)->Arg(200000)->UseRealTime()->Unit(benchmark::kMillisecond);
