// scaffold evaluate: N executions of a policy with the paper's metrics.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli_common.h"
#include "sim/evaluation.h"
#include "sim/teaching.h"

namespace scaffold::app {

int cmdEvaluate(const QStringList& args) {
  QCommandLineParser p;
  p.addPositionalArgument("session", "Session file.");
  p.addOption({"policy", "Dataset name, or \"scaffold\" (default).", "NAME"});
  p.addOption({"track", "Evaluate on this track file instead of the session's.", "FILE"});
  p.addOption({"region", "Region to drive (default: the primitive's own region for a dataset policy when the track "
                         "has it, else the full track; \"full\" for the full track).", "R"});
  p.addOption({"runs", "Number of executions (default 50).", "N"});
  p.addOption({"seed", "Seed (default 1).", "S"});
  p.addOption({"protocol-seed", "Use the starts `scaffold reproduce --seed N` evaluated its policies on (instead of "
                                "--seed): with --runs as in its results.json (50; 10 for a --quick reproduction), the "
                                "figures come out the same.", "N"});
  p.addOption({"jobs", "Threads (default 1); results are the same for any value.", "J"});
  p.addOption({"json", "Print JSON."});
  if (!parseOrHelp(p, args, "Run N executions of a policy from seeded random starts and print completion, speeds and "
                            "efficiency (mean and standard deviation).", {1, {}}))
    return kExitOk;
  if (p.positionalArguments().size() != 1) throw UsageError("give one SESSION file");
  const core::Session s = loadSessionOrThrow(str(p.positionalArguments()[0]));
  const sim::Track track =
      p.isSet("track") ? loadTrackOrThrow(str(p.value("track"))) : trackOf(s, str(p.positionalArguments()[0]));
  const core::Learner l = derivedLearner(s);
  const core::PolicyId policy = policyOption(p, l);
  core::CourseId where = core::CourseId::full();
  if (p.isSet("region")) {
    where = core::CourseId::parse(str(p.value("region")));
  } else if (!policy.isScaffold()) {
    const std::string prim = l.primitives()[static_cast<std::size_t>(policy.dataset() % l.primitiveCount())];
    if (track.region(prim)) where = core::CourseId::region(prim);
  }
  sim::Course course;
  try {
    course = sim::courseFor(track, where);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  const int runs = static_cast<int>(integerOption(p, "runs", 50, 1, 1'000'000));
  const int jobs = static_cast<int>(integerOption(p, "jobs", 1, 1, 256));
  if (p.isSet("seed") && p.isSet("protocol-seed")) throw UsageError("give --seed or --protocol-seed, not both");
  // The reproduction draws its evaluation starts from a stream of its seed (sim/teaching.h).
  const std::uint64_t seed =
      p.isSet("protocol-seed") ? sim::seeds::evaluation(seedOption(p, "protocol-seed", 1)) : seedOption(p, "seed", 1);
  const auto t0 = std::chrono::steady_clock::now();
  const auto results = sim::evaluatePolicy(track, l, policy, course, runs, seed, jobs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const sim::Summary sum = sim::summarize(results);
  for (double v : {sum.completion_mean, sum.completion_std, sum.speed_mean, sum.speed_mean_std, sum.speed_max,
                   sum.speed_max_std, sum.rot_max, sum.rot_max_std})
    if (!std::isfinite(v)) throw std::runtime_error("an evaluation metric is not finite");  // never printed
  if (p.isSet("json")) {
    nlohmann::json out = core::evalSummaryJson(sum);
    out["policy"] = l.policyName(policy), out["track"] = track.name(), out["region"] = where.name();
    out["seed"] = seed, out["steps"] = sum.steps, out["sim_seconds"] = sum.sim_seconds, out["wall_seconds"] = wall;
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::printf("policy %s on %s (%s), %d runs, seed %llu\n", l.policyName(policy).c_str(), track.name().c_str(),
              where.isFull() ? "full track" : where.region().c_str(), runs, static_cast<unsigned long long>(seed));
  std::printf("  completion      %6.1f +/- %5.1f %%   (%d of %d complete)\n", sum.completion_mean, sum.completion_std,
              sum.complete, sum.runs);
  std::printf("  speed mean      %6.2f +/- %5.2f m/s\n", sum.speed_mean, sum.speed_mean_std);
  std::printf("  speed max       %6.2f +/- %5.2f m/s\n", sum.speed_max, sum.speed_max_std);
  std::printf("  rot. speed max  %6.2f +/- %5.2f rad/s\n", sum.rot_max, sum.rot_max_std);
  if (sum.efficiency_std)
    std::printf("  efficiency      %6.2f +/- %5.2f s\n", *sum.efficiency_mean, *sum.efficiency_std);
  else if (sum.efficiency_mean)
    std::printf("  efficiency      %6.2f s (one complete run: no spread)\n", *sum.efficiency_mean);
  else
    std::printf("  efficiency      n/a (no complete run)\n");
  std::printf("  %lld steps, %.1f s simulated in %.2f s\n", sum.steps, sum.sim_seconds, wall);
  return kExitOk;
}

}  // namespace scaffold::app
