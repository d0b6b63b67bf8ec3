#include "sim/protocol.h"

#include <chrono>
#include <cstdio>

#include "sim/teaching.h"

namespace scaffold::sim {

ProtocolConfig ProtocolConfig::quickConfig(std::uint64_t seed) {
  ProtocolConfig c;
  c.seed = seed;
  c.quick = true;
  c.phase1_budget = 8;
  c.phase2_budget = 60;
  c.eval_runs = 10;
  c.curve_runs = 5;
  return c;
}

namespace {

const std::vector<std::string> kPrimitives = {"left", "straight", "right"};

core::CourseId regionOf(int j) { return core::CourseId::region(kPrimitives[static_cast<std::size_t>(j)]); }

// The learner after a given number of phase-2 practice runs, recoverable from the final one:
// phase 2 only appends points, so the learner back then is every dataset's prefix with the
// bandwidths it had (set as they were, so that nothing is re-tuned when it is rebuilt).
struct Checkpoint {
  std::vector<std::size_t> sizes;
  std::vector<core::BandwidthState> bandwidths;
  core::BandwidthState selection;
};
Checkpoint checkpointOf(const core::Learner& l) {
  Checkpoint c;
  for (int j = 0; j < l.datasetCount(); ++j) c.sizes.push_back(l.dataset(j).size()), c.bandwidths.push_back(l.bandwidth(j));
  c.selection = l.selectionBandwidth();
  return c;
}
core::Learner rebuild(const core::Learner& final_learner, const Checkpoint& c) {
  core::Learner l = final_learner;
  for (int j = 0; j < l.datasetCount(); ++j) {
    const auto u = static_cast<std::size_t>(j);
    core::Dataset d = l.dataset(j);
    d.points.resize(c.sizes[u]);
    l.setDataset(j, std::move(d));
    l.setBandwidth(j, c.bandwidths[u]);
  }
  l.setSelectionBandwidth(c.selection);
  l.update();
  return l;
}

class Runner {
 public:
  Runner(const Track& t, const ProtocolConfig& c, const Progress& p)
      : cfg_(c), progress_(p), arena_(t, c.episode), teacher_(arena_.track(), c.teacher) {}

  void say(const std::string& m) const {
    if (progress_) progress_(m);
  }

  // A scripted demonstration of course c, kept in `t`.
  const core::RunRecord& demonstrate(Teaching& t, const core::CourseId& c, std::uint64_t seed,
                                     core::RouteCounts* added = nullptr) {
    Demonstrator hands(arena_.track(), arena_.course(c), seed, cfg_.demonstrator);
    return t.demonstrate(c, seed, hands, added);
  }

  PolicyEvaluation evaluate(const std::string& name, const core::Learner& l, core::PolicyId policy,
                            const core::CourseId& c, int runs, std::uint64_t seed,
                            std::vector<std::vector<core::TraceStep>>* traces = nullptr, const Track* on = nullptr) {
    PolicyEvaluation e;
    e.name = name;
    e.course = c.name();
    const Track& track = on ? *on : arena_.track();
    e.track = track.name();
    e.runs = evaluatePolicy(track, l, policy, courseFor(track, c), runs, seed, cfg_.jobs, arena_.episode(), traces);
    e.summary = summarize(e.runs);
    char buf[160];
    std::snprintf(buf, sizeof buf, "evaluate %-16s %3d runs: completion %5.1f%%, speed %.2f m/s", name.c_str(), runs,
                  e.summary.completion_mean, e.summary.speed_mean);
    say(buf);
    return e;
  }

  // The answer to a practice run that did not end practice. FPS: the teacher's feedback items.
  // The baseline: for each item, a demonstration of its stretch from where the robot was.
  // Returns the points added.
  std::size_t answer(Teaching& t, const core::RunRecord& run, const View& view, bool feedback, int j, int i) {
    std::size_t added = 0;
    const std::vector<core::FeedbackItem> items = teacher_.critique(view);
    if (feedback) {
      for (const auto& item : items)
        for (auto n : t.giveFeedback(item)) added += n;
      return added;
    }
    std::vector<Stretch> stretches;  // made first: keeping a demonstration adds to the history
    for (const auto& item : items) stretches.push_back(t.stretchOf(run, item.first, item.last));
    for (std::size_t k = 0; k < stretches.size(); ++k) {
      const std::uint64_t seed = seeds::stretchDemo(cfg_.seed, j < 0 ? 2 : 1, j, i, static_cast<int>(k));
      Demonstrator hands(arena_.track(), stretches[k].along, seed, cfg_.demonstrator);
      hands.setStartTarget(stretches[k].target);
      core::RouteCounts n;
      // Full-track demonstrations are routed by the scaffolded policy: it must be up to date
      // for the next one (as in the workstation, which re-derives after each).
      if (t.demonstrateStretch(stretches[k], seed, hands, &n) && j < 0 && k + 1 < stretches.size()) t.update();
      for (auto x : n) added += x;
    }
    return added;
  }

  // Phase 1 on primitive j's region: practice runs judged by the teacher until it stops; each
  // run that does not stop it is answered (see answer), then policy j is re-derived. Both
  // methods share these runs' seeds.
  Development phase1(Teaching& t, int j, bool feedback) {
    const core::CourseId c = regionOf(j);
    const core::PolicyId policy = core::PolicyId::dataset(j);
    PracticeJudge judge(teacher_, arena_.course(c), cfg_.phase1_budget);
    Development dev;
    for (int i = 0;; ++i) {
      const core::RunRecord& run = t.practise(policy, c, seeds::practice(cfg_.seed, j, i));
      const View view = t.view(run);
      const bool stop = judge.record(view, run.completion, run.speed_mean);
      char buf[160];
      std::snprintf(buf, sizeof buf, "phase 1 %s %-8s run %2d: %-9s %5.1f%% %.2f m/s", feedback ? "feedback" : "more-demo",
                    kPrimitives[static_cast<std::size_t>(j)].c_str(), i + 1, core::outcomeName(run.outcome).c_str(),
                    run.completion, run.speed_mean);
      if (!stop) {
        dev.datapoints += answer(t, run, view, feedback, j, i);
        t.update(policy);
      }
      say(buf);
      if (stop) break;
    }
    dev.practice_runs = judge.runs();
    dev.stop_reason = judge.reason();
    return dev;
  }

  // Phase 2 for both methods (the baseline's demonstrated points routed by the FPS rule).
  // tape[k]: the learner after k practice runs.
  Development phase2(Teaching& t, bool feedback, std::vector<Checkpoint>& tape, std::vector<CurvePoint>* curve) {
    const core::CourseId c = core::CourseId::full();
    const core::PolicyId policy = core::PolicyId::scaffold();
    PracticeJudge judge(teacher_, arena_.course(c), cfg_.phase2_budget);
    Development dev;
    const char* label = feedback ? "feedback" : "more-demo";
    tape.assign(1, checkpointOf(t.learner()));
    for (int i = 0;; ++i) {
      if (curve && i % cfg_.curve_every == 0) {
        curve->push_back({i, curvePoint(t.learner())});
        char buf[120];
        std::snprintf(buf, sizeof buf, "learning curve at %d practice runs: completion %.1f%%", i, curve->back().summary.completion_mean);
        say(buf);
      }
      const core::RunRecord& run = t.practise(policy, c, seeds::fullPractice(cfg_.seed, i));
      const View view = t.view(run);
      const bool stop = judge.record(view, run.completion, run.speed_mean);
      char buf[160];
      std::snprintf(buf, sizeof buf, "phase 2 %-9s run %3d: %-9s %5.1f%% %.2f m/s", label, i + 1,
                    core::outcomeName(run.outcome).c_str(), run.completion, run.speed_mean);
      if (!stop) {
        dev.datapoints += answer(t, run, view, feedback, -1, i);
        t.update();
      }
      tape.push_back(checkpointOf(t.learner()));
      say(buf);
      if (stop) break;
    }
    dev.practice_runs = judge.runs();
    dev.stop_reason = judge.reason();
    if (curve && (curve->empty() || curve->back().practice_runs != dev.practice_runs))
      curve->push_back({dev.practice_runs, curvePoint(t.learner())});
    return dev;
  }

  Summary curvePoint(const core::Learner& l) {
    return summarize(evaluatePolicy(arena_.track(), l, core::PolicyId::scaffold(), arena_.course(core::CourseId::full()),
                                    cfg_.curve_runs, seeds::curve(cfg_.seed), cfg_.jobs, arena_.episode()));
  }

  // PD_I: cfg.demos demonstrations of each primitive on its region, into a new learner whose
  // primitive policies are then derived (the selection is left to the caller).
  TeachingState initialDemonstrations(bool report) {
    Teaching t(arena_, {core::Learner(kPrimitives, cfg_.learner), {}});
    for (int j = 0; j < static_cast<int>(kPrimitives.size()); ++j) {
      for (int k = 0; k < cfg_.demos; ++k) {
        const core::RunRecord& run = demonstrate(t, regionOf(j), seeds::demo(cfg_.seed, j, k));
        if (!report) continue;
        char buf[120];
        std::snprintf(buf, sizeof buf, "demonstration %-8s %d: %s, %zu points", kPrimitives[static_cast<std::size_t>(j)].c_str(),
                      k + 1, core::outcomeName(run.outcome).c_str(), run.trace.size());
        say(buf);
      }
      t.update(core::PolicyId::dataset(j));
    }
    return t.state();
  }

  core::Session soak(int runs, const SoakCallback& after_run) {
    Teaching fps(arena_, initialDemonstrations(false));
    for (int j = 0; j < static_cast<int>(kPrimitives.size()); ++j) phase1(fps, j, true);
    fps.update();
    fps.setPhase(2);
    const core::CourseId c = core::CourseId::full();
    for (int i = 0; i < runs; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const core::RunRecord& run = fps.practise(core::PolicyId::scaffold(), c, seeds::fullPractice(cfg_.seed, i));
      for (const auto& item : teacher_.critique(fps.view(run))) fps.giveFeedback(item);
      fps.update();
      std::size_t steps = 0;
      for (const auto& h : fps.history().runs) steps += h.trace.size();
      if (after_run)
        after_run(i, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                  fps.learner().totalPoints(), steps);
    }
    return fps.image();
  }

  ProtocolResult run() {
    ProtocolResult res;
    const auto N = static_cast<int>(kPrimitives.size());
    // PD_I, then the two arms from the same demonstrations (and the same history of them).
    Teaching fps(arena_, initialDemonstrations(true));
    fps.update();
    Teaching md(arena_, fps.state());
    const core::Learner pdi = fps.learner();

    // Phase 1, both methods; then the selection over the primitives' datasets.
    for (int j = 0; j < N; ++j) {
      res.development["PF_F." + kPrimitives[static_cast<std::size_t>(j)]] = phase1(fps, j, true);
      res.development["PD_F." + kPrimitives[static_cast<std::size_t>(j)]] = phase1(md, j, false);
    }
    fps.update();
    md.update();

    // Phase 2, both methods; then both after the same number of practice runs n*.
    fps.setPhase(2);
    md.setPhase(2);
    const core::Learner sdi = md.learner(), sfi = fps.learner();  // also PD_F and PF_F
    std::vector<Checkpoint> md_tape, fps_tape;
    res.development["SD_F"] = phase2(md, false, md_tape, nullptr);
    res.development["SF_F"] = phase2(fps, true, fps_tape, &res.learning_curve);
    const int n_star = std::min(res.development["SD_F"].practice_runs, res.development["SF_F"].practice_runs);
    const core::Learner star = rebuild(fps.learner(), fps_tape[static_cast<std::size_t>(n_star)]);
    const core::Learner sd_star = rebuild(md.learner(), md_tape[static_cast<std::size_t>(n_star)]);
    res.development["SF_STAR"] = {n_star, star.totalPoints() - sfi.totalPoints(), ""};
    res.development["SD_STAR"] = {n_star, sd_star.totalPoints() - sdi.totalPoints(), ""};

    // Evaluation: primitives on their regions, scaffolded policies on the full track, all on
    // the same seeded starts.
    const std::uint64_t es = seeds::evaluation(cfg_.seed);
    for (const char* set : {"PD_I", "PF_F", "PD_F"}) {
      const core::Learner& l = std::string(set) == "PD_I" ? pdi : std::string(set) == "PF_F" ? sfi : sdi;
      for (int j = 0; j < N; ++j)
        res.evaluations.push_back(evaluate(std::string(set) + "." + kPrimitives[static_cast<std::size_t>(j)], l,
                                           core::PolicyId::dataset(j), regionOf(j), cfg_.eval_runs, es));
    }
    const core::CourseId full = core::CourseId::full();
    const core::PolicyId scaffold = core::PolicyId::scaffold();
    res.evaluations.push_back(evaluate("SF_I", sfi, scaffold, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SF_STAR", star, scaffold, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SF_F", fps.learner(), scaffold, full, cfg_.eval_runs, es, &res.selection_runs));
    res.evaluations.push_back(evaluate("SD_I", sdi, scaffold, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SD_STAR", sd_star, scaffold, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SD_F", md.learner(), scaffold, full, cfg_.eval_runs, es));
    if (res.selection_runs.size() > 5) res.selection_runs.resize(5);
    for (const Track& g : cfg_.generalisation)
      res.evaluations.push_back(evaluate("SF_F@" + g.name(), fps.learner(), scaffold, full, cfg_.eval_runs, es, nullptr, &g));

    res.session = fps.image();
    res.demo_session = md.image();
    return res;
  }

 private:
  ProtocolConfig cfg_;
  Progress progress_;
  Arena arena_;
  Teacher teacher_;
};

}  // namespace

ProtocolResult runProtocol(const Track& track, const ProtocolConfig& cfg, const Progress& progress) {
  Runner r(track, cfg, progress);
  return r.run();
}

core::Session runSoak(const Track& track, const ProtocolConfig& cfg, int runs, const SoakCallback& after_run,
                      const Progress& progress) {
  Runner r(track, cfg, progress);
  return r.soak(runs, after_run);
}

}  // namespace scaffold::sim
