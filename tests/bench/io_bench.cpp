// Loader and saver benchmarks (docs/reliability.md): linear-time loading of large and
// pathological files, the import of identical rows, and the JSON parsers compared.
#include <benchmark/benchmark.h>
#include <simdjson.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/json_lexer.h"
#include "core/json_stream.h"
#include "core/session.h"
#include "sim/track.h"

using namespace scaffold;
namespace fs = std::filesystem;

namespace {
fs::path benchDir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("scaffold_io_bench_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

// A track of n real segments (straight 1 m, then +-10 degree arcs of radius 5 m): 34 MB for
// n = 10^6, refused (more than 10,000 segments) as soon as segment 10,001 arrives.
const std::string& trackFile(std::size_t n) {
  static std::map<std::size_t, std::string> files;
  auto& f = files[n];
  if (f.empty()) {
    f = (benchDir() / ("track_" + std::to_string(n) + ".json")).string();
    std::ofstream o(f);
    o << R"({"format": "scaffold-track", "version": 1, "width": 1.5, "robot_radius": 0.3,)"
      << R"( "start": {"x": 0, "y": 0, "heading_deg": 0}, "segments": [)";
    for (std::size_t i = 0; i < n; ++i)
      o << (i ? "," : "")
        << (i % 2 == 0 ? R"({"type":"straight","length":1.0})"
                       : (i % 4 == 1 ? R"({"type":"arc","radius":5.0,"angle_deg":10.0})"
                                     : R"({"type":"arc","radius":5.0,"angle_deg":-10.0})"));
    o << "]}";
  }
  return f;
}

// A session as Scaffold writes it with `points` points over three datasets: about 34 MB for
// 130,000 points.
const std::string& sessionText(std::size_t points) {
  static std::map<std::size_t, std::string> texts;
  auto& t = texts[points];
  if (t.empty()) {
    core::Session s;
    s.track = {{"format", "scaffold-track"}};
    std::mt19937_64 rng(5);
    std::normal_distribution<double> nd(0, 1);
    s.datasets.resize(6);
    s.bandwidths.resize(6);
    for (std::size_t j = 0; j < 6; ++j) s.datasets[j].name = j < 3 ? s.primitives[j] : s.primitives[j - 3] + ".feedback";
    for (std::size_t i = 0; i < points; ++i) {
      core::DataPoint p;
      for (int k = 0; k < core::kObsDim; ++k) p.z[k] = nd(rng);
      p.a = core::Act(nd(rng), nd(rng));
      p.origin.run = 0;
      s.datasets[i % 3].points.push_back(p);
    }
    t = core::sessionToText(s);
  }
  return t;
}
}  // namespace

static void BM_LoadTrack(benchmark::State& st) {
  const std::string& f = trackFile(static_cast<std::size_t>(st.range(0)));
  for (auto _ : st) {
    try {
      benchmark::DoNotOptimize(sim::Track::load(f));
    } catch (const std::runtime_error&) {
    }
  }
  st.counters["MB"] = static_cast<double>(fs::file_size(f)) / 1e6;
}
BENCHMARK(BM_LoadTrack)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond);

static void BM_LoadSession(benchmark::State& st) {
  const std::string& text = sessionText(static_cast<std::size_t>(st.range(0)));
  const std::string f = (benchDir() / "session.json").string();
  core::writeFileAtomic(f, text);
  for (auto _ : st) benchmark::DoNotOptimize(core::loadSession(f));
  st.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_LoadSession)->Arg(10000)->Arg(30000)->Arg(130000)->Arg(200000)->Unit(benchmark::kMillisecond);

// The import of n identical rows: read the CSV, derive the policies (tuning, support), write
// the session text and check it with the loader, as `scaffold import` does.
static void BM_ImportIdentical(benchmark::State& st) {
  std::string csv = "v,omega,a,b,c,d,target_v,target_omega\n";
  for (int i = 0; i < st.range(0); ++i) csv += "0.5,0.1,0.01,0.2,-0.3,-0.75,0.5,0.1\n";
  for (auto _ : st) {
    std::istringstream in(csv);
    const core::Session defaults;
    core::Learner l(defaults.primitives, defaults.config);
    l.setDataset(0, core::readDatasetCsv(in, "identical.csv", "left", 0));
    l.update();
    core::History h;
    h.next_id = 1;
    const core::Session s = core::sessionImage(l, h, {{"format", "scaffold-track"}}, "");
    benchmark::DoNotOptimize(core::sessionFromText(core::sessionToText(s)));
  }
}
BENCHMARK(BM_ImportIdentical)->Arg(150000)->Unit(benchmark::kMillisecond);

// The parsers compared on the 34 MB session text, each visiting every value: nlohmann's DOM
// parse, nlohmann's SAX, core/json_lexer (what the loaders use) and simdjson's On-Demand API.
namespace {
struct CountingSax : nlohmann::json_sax<nlohmann::json> {
  std::size_t n = 0;
  bool null() override { return ++n; }
  bool boolean(bool) override { return ++n; }
  bool number_integer(number_integer_t) override { return ++n; }
  bool number_unsigned(number_unsigned_t) override { return ++n; }
  bool number_float(number_float_t, const string_t&) override { return ++n; }
  bool string(string_t&) override { return ++n; }
  bool binary(binary_t&) override { return ++n; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
};
std::size_t visit(simdjson::ondemand::value v) {
  using simdjson::ondemand::json_type;
  std::size_t n = 0;
  switch (v.type()) {
    case json_type::array:
      for (auto e : v.get_array()) n += visit(e.value());
      break;
    case json_type::object:
      for (auto f : v.get_object()) n += visit(f.value());
      break;
    case json_type::number: benchmark::DoNotOptimize(v.get_double()), ++n; break;
    case json_type::string: benchmark::DoNotOptimize(v.get_string()), ++n; break;
    default: ++n;
  }
  return n;
}
}  // namespace

static void BM_ParseNlohmannDom(benchmark::State& st) {
  const std::string& text = sessionText(130000);
  for (auto _ : st) benchmark::DoNotOptimize(nlohmann::json::parse(text));
  st.SetBytesProcessed(static_cast<std::int64_t>(text.size() * st.iterations()));
}
BENCHMARK(BM_ParseNlohmannDom)->Unit(benchmark::kMillisecond);

static void BM_ParseNlohmannSax(benchmark::State& st) {
  const std::string& text = sessionText(130000);
  for (auto _ : st) {
    CountingSax h;
    nlohmann::json::sax_parse(text, &h);
    benchmark::DoNotOptimize(h.n);
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(text.size() * st.iterations()));
}
BENCHMARK(BM_ParseNlohmannSax)->Unit(benchmark::kMillisecond);

static void BM_ParseScaffold(benchmark::State& st) {
  const std::string& text = sessionText(130000);
  for (auto _ : st) {
    CountingSax h;
    core::parseJson(std::string_view(text), h);
    benchmark::DoNotOptimize(h.n);
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(text.size() * st.iterations()));
}
BENCHMARK(BM_ParseScaffold)->Unit(benchmark::kMillisecond);

static void BM_ParseSimdjsonOnDemand(benchmark::State& st) {
  const simdjson::padded_string text(sessionText(130000));
  simdjson::ondemand::parser parser;
  for (auto _ : st) {
    auto doc = parser.iterate(text);
    benchmark::DoNotOptimize(visit(doc.get_value()));
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(text.size() * st.iterations()));
}
BENCHMARK(BM_ParseSimdjsonOnDemand)->Unit(benchmark::kMillisecond);
