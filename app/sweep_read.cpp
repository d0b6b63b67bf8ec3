#include "app/sweep_read.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>

#include "app/cli_common.h"
#include "core/input_file.h"
#include "core/input_limits.h"
#include "core/json_util.h"
#include "sim/teacher_settings.h"

namespace scaffold::app {

namespace fs = std::filesystem;
using core::Node;
using nlohmann::json;

namespace {

// Evaluation runs of one policy on one seed, and practice runs: a reproduction has tens and
// hundreds; the bounds keep every sum over seeds exact and the summary's learning curve (one
// sample every 10 practice runs up to the largest) short.
constexpr long long kMaxRuns = 1'000'000'000;
constexpr long long kMaxPracticeRuns = 100'000;
constexpr long long kMaxDatapoints = 1'000'000'000;
constexpr double kMaxSeconds = 1e12;  // teacher time, s
constexpr double kMaxCount = 1e12;    // any count of teacher effort
constexpr std::size_t kMaxMethods = 16, kMaxCurveSamples = 100'000;
// A reproduction writes 15 policies, one more per generalisation track (at most
// kMaxGeneralisationTracks) and per extra method; each becomes a column of the summary's
// figure, whose drawing grows faster than the number of columns (5,000 took a minute).
constexpr std::size_t kMaxPolicies = 15 + kMaxGeneralisationTracks + kMaxMethods;

json policy(const Node& p) {
  p.requireObject();
  json out = {{"completion_mean", p.at("completion_mean").number(0, 100)},
              {"speed_mean", p.at("speed_mean").number(-core::kMaxAbsValue, core::kMaxAbsValue)}};
  const long long runs = p.at("runs").integer(0, kMaxRuns);
  // Means of no runs are no figures: a policy evaluated on none has none to summarise.
  if (runs == 0) p.at("runs").fail("no evaluation runs, so its completion and speed are not figures");
  const Node c = p.at("complete");
  const long long complete = c.integer(0, kMaxRuns);
  if (complete > runs)
    c.fail("more complete runs (" + std::to_string(complete) + ") than runs (" + std::to_string(runs) + ")");
  out["complete"] = complete;
  out["runs"] = runs;
  if (p.has("course")) out["course"] = p.at("course").label();
  if (p.has("max_curvature")) out["max_curvature"] = p.at("max_curvature").number(0, core::kMaxAbsValue);  // 1/m
  return out;
}

json development(const Node& d) {
  d.requireObject();
  json out = {{"practice_runs", d.at("practice_runs").integer(0, kMaxPracticeRuns)},
              {"datapoints", d.at("datapoints").integer(0, kMaxDatapoints)}};
  if (d.has("stop_reason")) out["stop_reason"] = d.at("stop_reason").label(true);  // "" where nothing was practised
  return out;
}

// The teacher's settings (results.json's teacher_settings), each of the kind the teacher's table
// gives it and within what --teacher accepts (the same check); a name the table lacks is refused.
json teacherSettings(const Node& t) {
  t.requireObject();
  const std::vector<sim::TeacherSetting> known = sim::teacherSettings(sim::TeacherConfig{});
  json out = json::object();
  for (const auto& [k, v] : t.raw().items()) {
    const auto it = std::find_if(known.begin(), known.end(), [&](const sim::TeacherSetting& s) { return s.name == k; });
    const Node n = t.at(k);
    if (it == known.end()) n.fail("is not a setting of the scripted teacher (docs/teacher.md)");
    if (it->kind == sim::SettingKind::Flag) out[k] = n.boolean();
    else if (it->kind == sim::SettingKind::Integer) out[k] = n.integer(0, 1'000'000'000);
    else out[k] = n.number(-core::kMaxAbsValue, core::kMaxAbsValue);
    sim::TeacherConfig c;
    if (const std::string problem = sim::setTeacherSetting(c, k, out[k].dump()); !problem.empty()) n.fail(problem);
  }
  return out;
}

json method(const Node& m) {
  m.requireObject();
  json out = {{"method", m.at("method").label()}};
  if (m.has("final_policy")) out["final_policy"] = m.at("final_policy").label();
  const Node t = m.at("teacher");
  t.requireObject();
  json teacher = json::object();
  for (const auto& [k, v] : t.raw().items()) teacher[k] = t.at(k).number(0, std::max(kMaxCount, kMaxSeconds));
  out["teacher"] = std::move(teacher);
  if (m.has("curve")) {
    const Node c = m.at("curve");
    json curve = json::array();
    double last_runs = 0;
    for (std::size_t i = 0, n = c.arraySize(kMaxCurveSamples); i < n; ++i) {
      const Node s = c.at(i);
      s.requireObject();
      const Node r = s.at("practice_runs");
      const double runs = static_cast<double>(r.integer(0, kMaxPracticeRuns));
      if (runs < last_runs) r.fail("the curve's practice runs go down (from " + std::to_string(static_cast<long long>(last_runs)) + ")");
      last_runs = runs;
      curve.push_back({{"practice_runs", runs},
                       {"completion_mean", s.at("completion_mean").number(0, 100)},
                       {"teacher_seconds", s.at("teacher_seconds").number(0, kMaxSeconds)}});
    }
    out["curve"] = std::move(curve);
  }
  if (m.has("first_90") && !m.at("first_90").raw().is_null()) {
    const Node f = m.at("first_90");
    if (!f.raw().is_object()) f.fail(std::string("expected an object or null, found ") + f.raw().type_name());
    out["first_90"] = {{"practice_runs", f.at("practice_runs").integer(0, kMaxPracticeRuns)},
                       {"teacher_seconds", f.at("teacher_seconds").number(0, kMaxSeconds)}};
  }
  return out;
}

}  // namespace

json checkSeedResults(const json& results, std::uint64_t seed) {
  const Node r(results, "");
  r.requireObject();
  if (r.has("seed")) {
    const Node s = r.at("seed");
    if (s.unsignedInteger() != seed) s.fail("the results of seed " + s.raw().dump() + " in the folder of seed " + std::to_string(seed));
  }
  json out = json::object();
  out["track"] = r.has("track") ? r.at("track").label(true) : std::string();
  out["quick"] = r.has("quick") ? r.at("quick").boolean() : false;
  const Node pols = r.at("policies");
  pols.requireObject();
  if (pols.raw().size() > kMaxPolicies)
    pols.fail(std::to_string(pols.raw().size()) + " policies, more than a reproduction writes (at most " +
              std::to_string(kMaxPolicies) + ")");
  out["policies"] = json::object();
  for (const auto& [k, v] : pols.raw().items()) {
    if (const std::string problem = core::labelProblem(k); !problem.empty())
      pols.fail("the policy's name " + core::quoteForMessage(k) + " " + problem);
    out["policies"][k] = policy(pols.at(k));
  }
  const Node devs = r.at("development");
  devs.requireObject();
  out["development"] = json::object();
  for (const auto& [k, v] : devs.raw().items()) {
    if (const std::string problem = core::labelProblem(k); !problem.empty())
      devs.fail("the policy's name " + core::quoteForMessage(k) + " " + problem);
    out["development"][k] = development(devs.at(k));
  }
  // Every summary reads the final FPS policy: a seed without it was left out of the goals
  // silently while the heading counted it.
  static_cast<void>(pols.at("SF_F"));
  static_cast<void>(devs.at("SF_F"));
  if (r.has("methods")) {
    const Node ms = r.at("methods");
    out["methods"] = json::array();
    for (std::size_t i = 0, n = ms.arraySize(kMaxMethods); i < n; ++i) {
      json m = method(ms.at(i));
      for (const json& before : out["methods"])
        if (before["method"] == m["method"])  // counted twice in the summary's "of N seeds"
          ms.at(i).at("method").fail("method " + m["method"].dump() + " is listed twice");
      out["methods"].push_back(std::move(m));
    }
  }
  if (r.has("teacher_settings")) out["teacher_settings"] = teacherSettings(r.at("teacher_settings"));
  return out;
}

namespace {

std::string reason(int err) { return std::strerror(err); }

// A seed folder's name, "seed-<digits>".
const std::regex& seedFolderName() {
  static const std::regex r("seed-(\\d+)");
  return r;
}

// The seed the digits of a folder name give ("007": 7); none beyond the largest seed.
std::optional<std::uint64_t> parsedSeed(const std::string& digits) {
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), seed);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return seed;
}

// The seed a folder name gives ("seed-007": 7), or a UsageError beyond the largest seed.
std::uint64_t folderSeed(const fs::path& folder, const std::string& digits) {
  if (const auto seed = parsedSeed(digits)) return *seed;
  throw UsageError(folder.string() + ": seed " + digits + " is beyond the largest seed, " + std::to_string(UINT64_MAX));
}

json readOne(const fs::path& folder, std::uint64_t seed) {
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) throw UsageError(folder.string() + ": cannot open the seed folder: " + reason(errno));
  if (!S_ISDIR(st.st_mode)) {
    const std::string what = core::describeFileType(st.st_mode);
    throw UsageError(folder.string() + ": is " + (what.empty() ? "a regular file" : what) + ", not a seed folder");
  }
  const fs::path f = folder / "results.json";
  if (::lstat(f.c_str(), &st) != 0 && errno == ENOENT)
    throw UsageError(f.string() + ": cannot open file: " + reason(ENOENT) + " (an unfinished seed?)");
  try {
    return checkSeedResults(core::parseJsonFile(f.string(), kMaxResultsBytes, kMaxResultsElements, kMaxResultsValues), seed);
  } catch (const core::LoadError& e) {
    throw UsageError(f.string() + ": " + e.what());
  } catch (const std::runtime_error& e) {  // core::InputError and the parser's "FILE: /pointer: problem"
    throw UsageError(e.what());
  }
}

}  // namespace

void checkSeedFoldersToWrite(const std::string& dir, const std::vector<std::uint64_t>& seeds) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw UsageError(dir + ": cannot list the folder: " + ec.message());
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    std::smatch m;
    const std::string n = it->path().filename().string();
    if (!std::regex_match(n, m, seedFolderName())) continue;
    const auto parsed = parsedSeed(m[1]);
    if (!parsed || !std::binary_search(seeds.begin(), seeds.end(), *parsed)) continue;  // not a seed of this sweep
    const std::uint64_t seed = *parsed;
    const std::string own = "seed-" + std::to_string(seed);
    if (n != own)
      throw UsageError(dir + ": " + n + " is seed " + std::to_string(seed) + ", which this sweep writes as " + own +
                       "; rename or remove it (a summary cannot hold both)");
    // A link would send the seed's outputs out of the folder, and replace whatever is where it
    // points (or make that place, for a dangling one).
    if (it->is_symlink(ec))
      throw UsageError((it->path()).string() + ": is a symbolic link; a sweep writes its seed folders inside " + dir +
                       " (remove the link)");
  }
  if (ec) throw UsageError(dir + ": cannot list the folder: " + ec.message());
}

std::vector<std::pair<std::uint64_t, json>> readSeedResults(const std::string& dir, const std::vector<std::uint64_t>* only,
                                                             std::vector<std::string>* left_out) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) throw UsageError(dir + ": cannot open the folder: " + reason(errno));
  if (!S_ISDIR(st.st_mode)) throw UsageError(dir + ": not a folder");
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw UsageError(dir + ": cannot list the folder: " + ec.message());
  std::map<std::uint64_t, fs::path> folders;  // by seed
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    std::smatch m;
    const std::string n = it->path().filename().string();
    if (!std::regex_match(n, m, seedFolderName())) continue;
    if (only && !parsedSeed(m[1])) {  // a name beyond the largest seed is no seed of this sweep either
      if (left_out) left_out->push_back(n);
      continue;
    }
    const std::uint64_t seed = folderSeed(it->path(), m[1]);
    if (only && !std::binary_search(only->begin(), only->end(), seed)) {
      if (left_out) left_out->push_back(n);
      continue;
    }
    const auto [at, fresh] = folders.emplace(seed, it->path());
    if (!fresh) {
      const std::string other = at->second.filename().string();
      throw UsageError(dir + ": " + std::min(other, n) + " and " + std::max(other, n) + " are both seed " +
                       std::to_string(seed) + "; keep one");
    }
  }
  if (ec) throw UsageError(dir + ": cannot list the folder: " + ec.message());
  if (left_out) std::sort(left_out->begin(), left_out->end());
  if (folders.empty()) throw UsageError(dir + ": no seed-<N> folder with a results.json");
  std::vector<std::pair<std::uint64_t, json>> out;
  for (const auto& [seed, folder] : folders) {
    out.emplace_back(seed, readOne(folder, seed));
    const json &first = out.front().second, &j = out.back().second;
    for (const char* key : {"track", "quick"})
      if (j[key] != first[key])
        throw UsageError((folder / "results.json").string() + ": /" + key + ": " + j[key].dump() + ", but seed " +
                         std::to_string(out.front().first) + " has " + first[key].dump() +
                         " (a sweep summarises one track in one mode)");
  }
  return out;
}

}  // namespace scaffold::app
