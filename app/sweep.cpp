#include "app/sweep.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include "app/cli_common.h"
#include "app/figures.h"
#include "app/report_methods.h"
#include "app/sweep_methods.h"
#include "app/sweep_read.h"
#include "core/atomic_file.h"
#include "core/atomic_folder.h"
#include "core/stats.h"

namespace scaffold::app {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::uint64_t> parseSeeds(const std::string& spec, const std::string& option) {
  std::vector<std::uint64_t> out;
  std::stringstream ss(spec);
  std::string part;
  const std::regex one("\\s*(\\d{1,9})\\s*"), range("\\s*(\\d{1,9})\\s*-\\s*(\\d{1,9})\\s*");
  while (std::getline(ss, part, ',')) {
    std::smatch m;
    if (std::regex_match(part, m, one)) {
      out.push_back(std::stoull(m[1]));
    } else if (std::regex_match(part, m, range)) {
      const std::uint64_t a = std::stoull(m[1]), b = std::stoull(m[2]);
      if (b < a || b - a >= 10000) throw UsageError("--" + option + ": bad range \"" + part + "\" (A-B with A <= B, at most 10000 seeds)");
      for (std::uint64_t s = a; s <= b; ++s) out.push_back(s);
    } else {
      throw UsageError("--" + option + ": \"" + part + "\" is not a seed or a range A-B (e.g. 1-10 or 1,3,5)");
    }
  }
  // getline drops a last empty part: "1," read as "1".
  const auto last = spec.find_last_not_of(" \t");
  if (last != std::string::npos && spec[last] == ',') throw UsageError("--" + option + ": \"" + spec + "\" ends with a comma");
  if (out.empty()) throw UsageError("--" + option + ": no seed given");
  std::sort(out.begin(), out.end());
  // "3,3" or "1-5,3" is a typo more often than a wish: said, not merged silently.
  const auto twice = std::adjacent_find(out.begin(), out.end());
  if (twice != out.end()) throw UsageError("--" + option + ": " + std::to_string(*twice) + " is given more than once");
  return out;
}

namespace {

json spread(const std::vector<double>& v) {
  const auto ms = core::meanStd(v);
  // The seeds as the sample: runs of one seed share its teaching, so this, not a pooled
  // interval over runs, is the uncertainty of a method's mean.
  const auto ci = core::meanInterval95(v);
  return {{"median", core::median(v)},
          {"min", *std::min_element(v.begin(), v.end())},
          {"max", *std::max_element(v.begin(), v.end())},
          {"mean", ms.mean},
          {"sd", v.size() >= 2 ? json(ms.std) : json(nullptr)},  // a sample sd needs two seeds
          {"ci95", ci ? json::array({ci->lo, ci->hi}) : json(nullptr)}};
}

// Completion's spread, its interval held within 0–100 % (a mean of percentages of the course
// can be neither below nor above them).
json completionSpread(const std::vector<double>& v) {
  json s = spread(v);
  if (s["ci95"].is_array()) s["ci95"] = {std::max(0.0, s["ci95"][0].get<double>()), std::min(100.0, s["ci95"][1].get<double>())};
  return s;
}

double num(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

}  // namespace

json sweepSummary(const std::vector<std::pair<std::uint64_t, json>>& seeds) {
  json seed_list = json::array();
  for (const auto& [s, j] : seeds) seed_list.push_back(s);
  // Policies and development entries in the order of the first seed, then any others.
  std::vector<std::string> pols, devs;
  for (const auto& [s, j] : seeds) {
    for (const auto& [k, v] : j["policies"].items())
      if (std::find(pols.begin(), pols.end(), k) == pols.end()) pols.push_back(k);
    for (const auto& [k, v] : j["development"].items())
      if (std::find(devs.begin(), devs.end(), k) == devs.end()) devs.push_back(k);
  }
  json policies = json::object();
  for (const auto& name : pols) {
    std::vector<double> comp, speed;
    json per_seed = json::array();
    std::size_t complete = 0, runs = 0;
    std::string course;
    double kmax = 0;  // 1/m: the sharpest turn of the track it was evaluated on (the same for every seed)
    for (const auto& [s, j] : seeds) {
      if (!j["policies"].contains(name)) continue;
      const json& p = j["policies"][name];
      if (p.contains("max_curvature") && p["max_curvature"].is_number()) kmax = std::max(kmax, num(p, "max_curvature"));
      comp.push_back(num(p, "completion_mean"));
      speed.push_back(num(p, "speed_mean"));
      complete += static_cast<std::size_t>(num(p, "complete"));
      runs += static_cast<std::size_t>(num(p, "runs"));
      if (p.contains("course") && p["course"].is_string()) course = p["course"];
      per_seed.push_back({{"seed", s}, {"completion", comp.back()}, {"speed", speed.back()}});
    }
    const core::Interval w = core::wilson(complete, runs);
    policies[name] = {{"course", course},
                      {"max_curvature", kmax},
                      {"seeds", per_seed},
                      {"completion", completionSpread(comp)},
                      {"speed", spread(speed)},
                      {"success", {{"complete", complete}, {"runs", runs},
                                   {"rate", runs ? static_cast<double>(complete) / static_cast<double>(runs) : 0.0},
                                   {"wilson95", {w.lo, w.hi}}}}};
  }
  json development = json::object();
  for (const auto& name : devs) {
    std::vector<double> runs, points;
    json per_seed = json::array();
    for (const auto& [s, j] : seeds) {
      if (!j["development"].contains(name)) continue;
      const json& d = j["development"][name];
      runs.push_back(num(d, "practice_runs"));
      points.push_back(num(d, "datapoints"));
      per_seed.push_back({{"seed", s}, {"practice_runs", runs.back()}, {"datapoints", points.back()},
                          {"stop_reason", d.value("stop_reason", "")}});
    }
    development[name] = {{"seeds", per_seed}, {"practice_runs", spread(runs)}, {"datapoints", spread(points)}};
  }
  const json& first = seeds.front().second;
  json out = {{"format", "scaffold-sweep"}, {"version", 1}, {"track", first.value("track", "")},
              {"quick", first.value("quick", false)}, {"seeds", seed_list}, {"policies", policies},
              {"development", development}, {"methods", methodsSummary(seeds, policies)}};
  // The teacher's settings, when every seed recorded the same (null when they differ).
  if (first.contains("teacher_settings")) {
    out["teacher_settings"] = first["teacher_settings"];
    for (const auto& [s, j] : seeds)
      if (j.value("teacher_settings", json()) != first["teacher_settings"]) out["teacher_settings"] = nullptr;
  }
  return out;
}

namespace {
// The paper's figures as goals over seeds (docs/sweeps.md), each line met or not met, as measured.
std::string goalsMarkdown(const json& sm) {
  const json& P = sm["policies"];
  const json& D = sm["development"];
  if (!P.contains("SF_F") || !D.contains("SF_F")) return "";
  std::ostringstream o;
  char buf[320];
  const auto line = [&](bool met, const char* text) { o << "- " << (met ? "met" : "**not met**") << ": " << text << "\n"; };
  const json &c = P["SF_F"]["completion"], &v = P["SF_F"]["speed"], &d = D["SF_F"];
  std::snprintf(buf, sizeof buf, "SF_F completion median %.1f %% (goal >= 97.5 %%)", c["median"].get<double>());
  line(c["median"].get<double>() >= 97.5, buf);
  std::snprintf(buf, sizeof buf, "SF_F completion on every seed >= 90 %% (lowest %.1f %%)", c["min"].get<double>());
  line(c["min"].get<double>() >= 90, buf);
  std::snprintf(buf, sizeof buf, "SF_F mean speed median %.2f m/s (goal >= 2.3)", v["median"].get<double>());
  line(v["median"].get<double>() >= 2.3, buf);
  std::snprintf(buf, sizeof buf, "phase-2 practice runs <= 159 on every seed (most %.0f; median %s, beyond the paper <= 100)",
                d["practice_runs"]["max"].get<double>(), countText(d["practice_runs"]["median"].get<double>()).c_str());
  line(d["practice_runs"]["max"].get<double>() <= 159, buf);
  std::snprintf(buf, sizeof buf, "phase-2 datapoints <= 4,503 on every seed (most %.0f; median %s, beyond the paper <= 3,000)",
                d["datapoints"]["max"].get<double>(), countText(d["datapoints"]["median"].get<double>()).c_str());
  line(d["datapoints"]["max"].get<double>() <= 4503, buf);
  // Per seed: the baseline below FPS, finally and at equal practice.
  for (const auto& [fb, md] : {std::pair<const char*, const char*>{"SF_F", "SD_F"}, {"SF_STAR", "SD_STAR"}}) {
    if (!P.contains(fb) || !P.contains(md)) continue;
    std::map<std::uint64_t, double> f;
    for (const auto& x : P[fb]["seeds"]) f[x["seed"].get<std::uint64_t>()] = x["completion"].get<double>();
    int below = 0, n = 0;
    for (const auto& x : P[md]["seeds"]) {
      const auto it = f.find(x["seed"].get<std::uint64_t>());
      if (it == f.end()) continue;
      ++n;
      below += x["completion"].get<double>() < it->second ? 1 : 0;
    }
    std::snprintf(buf, sizeof buf, "%s < %s in completion on every seed (%d of %d seeds)", md, fb, below, n);
    line(n > 0 && below == n, buf);
  }
  // Generalisation: the goal holds for a track whose turns are no sharper than the training
  // track's; a sharper one is reported without a goal (0.1 % for rounding of the samples).
  const double k_train = P["SF_F"].value("max_curvature", 0.0);
  for (const auto& [name, p] : P.items())
    if (name.rfind("SF_F@", 0) == 0) {
      const double k = p.value("max_curvature", 0.0), median = p["completion"]["median"].get<double>();
      if (k_train > 0 && k > k_train * 1.001) {
        std::snprintf(buf, sizeof buf,
                      "%s completion median %.1f %%: no goal, its sharpest turn (radius %.2f m) is sharper than the "
                      "training track's (radius %.2f m)",
                      name.c_str(), median, 1 / k, 1 / k_train);
        o << "- reported: " << buf << "\n";
        continue;
      }
      std::snprintf(buf, sizeof buf, "%s completion median %.1f %% (goal >= 90 %% where the track stays within the training track's curvatures)",
                    name.c_str(), median);
      line(median >= 90, buf);
    }
  return "## Goals\n\n" + o.str() + "\n";
}
}  // namespace

std::string sweepMarkdown(const json& sm) {
  std::ostringstream o;
  std::string seeds;
  for (const auto& s : sm["seeds"]) seeds += (seeds.empty() ? "" : ", ") + std::to_string(s.get<std::uint64_t>());
  o << "# Sweep over seeds\n\nTrack `" << sm["track"].get<std::string>() << "`, "
    << (sm["quick"].get<bool>() ? "quick mode" : "full protocol") << ", " << sm["seeds"].size()
    << (sm["seeds"].size() == 1 ? " seed (" : " seeds (") << seeds << "). Each seed is one whole reproduction (`seed-<N>/report.md`).\n\n";
  // Which teacher made the seeds (results.json files before the settings were recorded say nothing).
  if (sm.contains("teacher_settings")) {
    if (sm["teacher_settings"].is_null()) o << "Teacher: **the seeds' teacher settings differ** (each seed's results.json).\n\n";
    else if (const std::string c = teacherChangesText(sm["teacher_settings"]); c.empty())
      o << "Teacher: the scripted teacher with the defaults of docs/teacher.md.\n\n";
    else o << "Teacher: the scripted teacher of docs/teacher.md with **" << c << "**.\n\n";
  }
  o << goalsMarkdown(sm);
  o << methodsSweepMarkdown(sm);
  o << "## Policies\n\nCompletion and mean speed: the median over seeds [min, max], and mean ± sd with the 95 % "
       "interval of the mean over seeds (Student's t: the seeds are the sample). Success: complete runs over every "
       "evaluation run of every seed, with the Wilson 95 % interval, which takes the runs as independent; they are "
       "not (a seed's runs share its teaching), so for how reliably a method teaches read the spread over seeds.\n\n";
  o << "| policy | course | completion % median [min, max] | mean ± sd [95 % CI] | speed m/s median [min, max] | success | Wilson 95 % |\n";
  o << "|---|---|---|---|---|---|---|\n";
  char buf[512];
  for (const auto& [name, p] : sm["policies"].items()) {
    const json &c = p["completion"], &v = p["speed"], &s = p["success"];
    char mean[64];
    if (c["sd"].is_null()) std::snprintf(mean, sizeof mean, "%.1f (one seed)", c["mean"].get<double>());
    else if (c["ci95"].is_array())
      std::snprintf(mean, sizeof mean, "%.1f ± %.1f [%.1f, %.1f]", c["mean"].get<double>(), c["sd"].get<double>(),
                    c["ci95"][0].get<double>(), c["ci95"][1].get<double>());
    else std::snprintf(mean, sizeof mean, "%.1f ± %.1f", c["mean"].get<double>(), c["sd"].get<double>());
    std::snprintf(buf, sizeof buf, "| %s | %s | %.1f [%.1f, %.1f] | %s | %.2f [%.2f, %.2f] | %lld/%lld | %.1f–%.1f %% |\n",
                  name.c_str(), p["course"].get<std::string>().c_str(), c["median"].get<double>(), c["min"].get<double>(),
                  c["max"].get<double>(), mean, v["median"].get<double>(),
                  v["min"].get<double>(), v["max"].get<double>(), s["complete"].get<long long>(), s["runs"].get<long long>(),
                  100 * s["wilson95"][0].get<double>(), 100 * s["wilson95"][1].get<double>());
    o << buf;
  }
  o << "\n## Development\n\nPractice runs and new datapoints: median [min, max] over seeds.\n\n";
  o << "| | practice runs | datapoints | stop reasons |\n|---|---|---|---|\n";
  for (const auto& [name, d] : sm["development"].items()) {
    std::map<std::string, int> reasons;
    for (const auto& s : d["seeds"])
      if (!s["stop_reason"].get<std::string>().empty()) ++reasons[s["stop_reason"].get<std::string>()];
    std::string rs;
    for (const auto& [r, n] : reasons) rs += (rs.empty() ? "" : ", ") + r + " " + std::to_string(n);
    const json &r = d["practice_runs"], &p = d["datapoints"];
    std::snprintf(buf, sizeof buf, "| %s | %s [%.0f, %.0f] | %s [%.0f, %.0f] | %s |\n", name.c_str(),
                  countText(r["median"].get<double>()).c_str(), r["min"].get<double>(), r["max"].get<double>(),
                  countText(p["median"].get<double>()).c_str(), p["min"].get<double>(), p["max"].get<double>(), rs.c_str());
    o << buf;
  }
  o << "\n## Per seed\n\n| policy |";
  for (const auto& s : sm["seeds"]) o << " " << s.get<std::uint64_t>() << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < sm["seeds"].size(); ++i) o << "---|";
  o << "\n";
  for (const auto& [name, p] : sm["policies"].items()) {
    o << "| " << name << " |";
    std::map<std::uint64_t, std::pair<double, double>> by;
    for (const auto& s : p["seeds"]) by[s["seed"].get<std::uint64_t>()] = {s["completion"].get<double>(), s["speed"].get<double>()};
    for (const auto& s : sm["seeds"]) {
      const auto it = by.find(s.get<std::uint64_t>());
      if (it == by.end()) o << " – |";
      else std::snprintf(buf, sizeof buf, " %.1f %% %.2f |", it->second.first, it->second.second), o << buf;
    }
    o << "\n";
  }
  if (figures::writer()) o << "\n![per-seed spread](sweep_spread.svg)\n";
  else o << "\n" << figures::kNotDrawn << ".\n";
  return o.str();
}

void writeSweepSummary(const std::string& dir, const std::vector<std::uint64_t>* only, std::vector<std::string>* left_out) {
  const auto seeds = readSeedResults(dir, only, left_out);
  const json sm = sweepSummary(seeds);
  // Every output is written (and flushed) into a locked staging folder in dir first, so a full
  // disk or a failing figure leaves the previous summary as it was; only then do renames,
  // which need no space, put them in place: the figures, sweep.md, and sweep.json last.
  core::StagedFolder staged((fs::path(dir) / "sweep-summary").string());
  const auto path = [&](const char* f) { return staged.file(f); };
  // A failure names the file in dir, where it goes, not in the hidden staging folder.
  staged.writeInto([&] {
    core::writeFileAtomic(path("sweep.json"), sm.dump(2) + "\n");
    core::writeFileAtomic(path("sweep.md"), sweepMarkdown(sm));
    if (figures::FigureWriter* w = figures::writer()) {
      writeMethodsFigures(sm, staged.path());
      figures::StripChart c;
      // Which dot is which seed: the seeds in the sweep's order, left to right in every column.
      const json& sl = sm["seeds"];
      const std::string first = sl.empty() ? "" : std::to_string(sl.front().get<std::uint64_t>());
      const std::string last = sl.empty() ? "" : std::to_string(sl.back().get<std::uint64_t>());
      c.title = sl.size() < 2 ? "Completion per seed (the bar at the median)"
                              : "Completion per seed (seeds " + first + " to " + last +
                                    " from left to right in each column; the bar at the median)";
      c.y.title = "completion (%)";
      c.y.percent = true;
      for (const auto& [name, p] : sm["policies"].items()) {
        figures::Strip g{name, {}};
        for (const auto& s : p["seeds"]) g.values.push_back(s["completion"].get<double>());
        c.groups.push_back(g);
      }
      w->strips(c, path("sweep_spread"), {1100, 560});
    }
  }, dir);
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(staged.path(), ec), end; !ec && it != end; it.increment(ec))
    names.push_back(it->path().filename().string());
  if (ec) throw core::WriteError(staged.path() + ": cannot list the staged summary: " + ec.message());
  const auto rank = [](const std::string& n) { return n == "sweep.json" ? 2 : n == "sweep.md" ? 1 : 0; };
  std::sort(names.begin(), names.end(), [&](const auto& a, const auto& b) { return std::pair(rank(a), a) < std::pair(rank(b), b); });
  // Where each goes (through symbolic links, as a single save), refused before anything moves.
  // Never onto a file the summary was read from (a link named sweep.json to a seed's
  // results.json, or a hard link to it, had replaced that seed's results).
  std::vector<std::string> inputs;
  for (const auto& sr : seeds) inputs.push_back((fs::path(dir) / ("seed-" + std::to_string(sr.first)) / "results.json").string());
  std::vector<std::string> targets;
  struct stat staging {};
  if (::stat(staged.path().c_str(), &staging) != 0)
    throw core::WriteError(staged.path() + ": cannot check the staged summary: " + std::strerror(errno));
  for (const auto& n : names) {
    const std::string asked = (fs::path(dir) / n).string();
    targets.push_back(core::resolveSaveTarget(asked));
    struct stat out {};
    if (::stat(targets.back().c_str(), &out) == 0)
      for (const std::string& in : inputs) {
        struct stat st {};
        if (::stat(in.c_str(), &st) == 0 && st.st_dev == out.st_dev && st.st_ino == out.st_ino)
          throw core::WriteError(asked + ": is the input " + in + "; refusing to replace a file the summary is read from; nothing was replaced");
      }
    // A rename cannot cross file systems: a link to a file elsewhere (or into a missing
    // folder) is refused here, before any of the summary's files is replaced.
    const fs::path t(targets.back());
    const std::string parent = t.has_parent_path() ? t.parent_path().string() : ".";
    struct stat at {};
    if (::stat(parent.c_str(), &at) != 0)
      throw core::WriteError(asked + ": cannot put the summary there: " + parent + ": " + std::strerror(errno));
    if (at.st_dev != staging.st_dev)
      throw core::WriteError(asked + ": leads to another file system (" + targets.back() +
                             "); the summary's files are put in place together by renames, which cannot cross "
                             "file systems; nothing was replaced");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string from = staged.file(names[i]);
    struct stat old {};
    if (::stat(targets[i].c_str(), &old) == 0) ::chmod(from.c_str(), old.st_mode & 07777);  // keep its permissions
    if (::rename(from.c_str(), targets[i].c_str()) != 0)
      throw core::WriteError(targets[i] + ": cannot put it in place: " + std::strerror(errno) +
                             " (" + std::to_string(i) + " of the summary's " + std::to_string(names.size()) +
                             " files were replaced before it, sweep.json is replaced last)");
  }
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) ::fsync(fd), ::close(fd);
}

}  // namespace scaffold::app
