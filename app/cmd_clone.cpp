// scaffold clone: behaviour cloning of the reference controller with the FPS learner, as a
// table over the number of runs cloned (docs/learner.md).
#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/cli_common.h"
#include "app/sweep.h"
#include "sim/cloning.h"

namespace scaffold::app {

int cmdClone(const QStringList& args) {
  QCommandLineParser p;
  p.addOption({"track", "Track the reference controller drives and the clone learns on (default: the paper track).", "FILE"});
  p.addOption({"eval-track", "Track the clone is evaluated on (repeatable; default: the training track).", "FILE"});
  p.addOption({"runs", "Numbers of reference runs to clone (default 1,2,3,5,10,20).", "LIST"});
  p.addOption({"eval-runs", "Evaluation executions per seed (default 50).", "N"});
  p.addOption({"eval-seeds", "Evaluation seeds (default 1,2,3).", "LIST"});
  p.addOption({"train-seed", "Seed of the cloned runs (default 100).", "S"});
  p.addOption({"jobs", "Threads (default 1); results are the same for any value.", "J"});
  p.addOption({"json", "Print JSON instead of a Markdown table."});
  if (!parseOrHelp(p, args,
                   "Clone N runs of the reference controller into one dataset, tune its bandwidth as the learner "
                   "does, and evaluate the cloned policy on the full track: a table over N.", {0, {"eval-track"}}))
    return kExitOk;
  const std::string train_path = p.isSet("track") ? str(p.value("track")) : defaultTrackPath();
  const sim::Track train = loadTrackOrThrow(train_path);
  std::vector<std::string> eval_paths;
  for (const QString& e : p.values("eval-track")) eval_paths.push_back(str(e));
  if (eval_paths.empty()) eval_paths.push_back(train_path);
  std::vector<sim::Track> evals;
  for (const auto& e : eval_paths) evals.push_back(loadTrackOrThrow(e));
  const auto sizes = parseSeeds(p.isSet("runs") ? str(p.value("runs")) : "1,2,3,5,10,20", "runs");
  const auto eval_seeds = parseSeeds(p.isSet("eval-seeds") ? str(p.value("eval-seeds")) : "1,2,3", "eval-seeds");
  sim::CloneConfig cfg;
  cfg.eval_runs = static_cast<int>(integerOption(p, "eval-runs", 50, 1, 100000));
  cfg.train_seed = seedOption(p, "train-seed", 100);
  cfg.jobs = static_cast<int>(integerOption(p, "jobs", 1, 1, 256));
  nlohmann::json out = nlohmann::json::array();
  std::ostringstream md;
  md << "| runs cloned | points |";
  for (const auto& t : evals) md << " " << t.name() << ": complete per seed | completion % | speed m/s |";
  md << " tuned inverse bandwidth (v, ω, a, b, c, d) |\n|---|---|";
  for (std::size_t i = 0; i < evals.size(); ++i) md << "---|---|---|";
  md << "---|\n";
  for (const std::uint64_t n : sizes) {
    if (n < 1 || n > 1000) throw UsageError("--runs: each number must be in 1..1000");
    cfg.runs = static_cast<int>(n);
    sim::Summary ref;
    const core::Learner l = sim::cloneLearner(train, cfg, &ref);
    nlohmann::json row = {{"runs", n}, {"points", l.dataset(1).size()}, {"reference_complete", ref.complete}};
    std::vector<double> s(l.bandwidth(1).s.data(), l.bandwidth(1).s.data() + core::kObsDim);
    row["inv_bandwidth"] = s;
    md << "| " << n << " | " << l.dataset(1).size() << " |";
    for (std::size_t t = 0; t < evals.size(); ++t) {
      std::string complete;
      double comp = 0, speed = 0;
      nlohmann::json per = nlohmann::json::array();
      for (const std::uint64_t es : eval_seeds) {
        const sim::Summary sm = sim::summarize(sim::evaluatePolicy(evals[t], l, core::PolicyId::dataset(1), sim::courseFor(evals[t], core::CourseId::full()), cfg.eval_runs, es, cfg.jobs));
        complete += (complete.empty() ? "" : ", ") + std::to_string(sm.complete);
        comp += sm.completion_mean / static_cast<double>(eval_seeds.size());
        speed += sm.speed_mean / static_cast<double>(eval_seeds.size());
        per.push_back({{"seed", es}, {"complete", sm.complete}, {"runs", sm.runs}, {"completion_mean", sm.completion_mean},
                       {"speed_mean", sm.speed_mean}});
      }
      row["eval"][evals[t].name()] = per;
      char buf[128];
      std::snprintf(buf, sizeof buf, " %s | %.1f | %.2f |", complete.c_str(), comp, speed);
      md << buf;
    }
    md << " ";
    for (int k = 0; k < core::kObsDim; ++k) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.3g", k ? ", " : "", s[static_cast<std::size_t>(k)]);
      md << buf;
    }
    md << " |\n";
    out.push_back(row);
    if (!p.isSet("json")) std::cerr << "cloned " << n << " runs\n";
  }
  if (p.isSet("json")) std::cout << out.dump(2) << "\n";
  else std::cout << md.str();
  return kExitOk;
}

}  // namespace scaffold::app
