#include "sim/protocol.h"

#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>

#include "core/selection.h"
#include "sim/policy.h"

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

// Seeds of the protocol's random streams (same for FPS and the baseline).
std::uint64_t demoSeed(std::uint64_t s, int prim, int k) { return streamSeed(s, 10000 + 100 * static_cast<std::uint64_t>(prim) + static_cast<std::uint64_t>(k)); }
std::uint64_t practiceSeed(std::uint64_t s, int prim, int i) {
  return streamSeed(s, 20000 + 1000 * static_cast<std::uint64_t>(prim + 1) + static_cast<std::uint64_t>(i));
}
std::uint64_t fullDemoSeed(std::uint64_t s, int i) { return streamSeed(s, 60000 + static_cast<std::uint64_t>(i)); }
std::uint64_t evalSeed(std::uint64_t s) { return streamSeed(s, 90000); }  // common to every policy

class Runner {
 public:
  Runner(const Track& t, const ProtocolConfig& c, const Progress& p)
      : track_(t), cfg_(c), progress_(p), camera_(t, c.episode.camera), teacher_(t, c.teacher) {}

  void say(const std::string& m) const {
    if (progress_) progress_(m);
  }

  std::vector<core::TraceStep> demonstrate(const Course& c, std::uint64_t seed, core::Outcome* out = nullptr,
                                          Metrics* metrics = nullptr) {
    Demonstrator d(track_, c, seed, cfg_.demonstrator);
    auto r = runEpisode(track_, camera_, c, d, seed, cfg_.episode);
    if (out) *out = r.outcome;
    if (metrics) *metrics = r.metrics;
    return std::move(r.trace);
  }

  static std::vector<core::DataPoint> demoPoints(const std::vector<core::TraceStep>& tr, int demo_id) {
    std::vector<core::DataPoint> pts;
    pts.reserve(tr.size());
    for (const auto& s : tr) pts.push_back({s.z, s.a, {core::OriginKind::Demo, -1, -1, demo_id}});
    return pts;
  }

  EpisodeResult practice(const core::Learner& l, int policy, const Course& c, std::uint64_t seed) {
    DatasetPolicy dp(l, policy);
    ScaffoldPolicy sp(l);
    Controller& ctl = policy < 0 ? static_cast<Controller&>(sp) : static_cast<Controller&>(dp);
    return runEpisode(track_, camera_, c, ctl, seed, cfg_.episode);
  }

  core::RunRecord record(core::Session& s, const char* kind, int phase, const std::string& policy, const Course& c,
                         std::uint64_t seed, const EpisodeResult& r) {
    core::RunRecord rec;
    rec.id = s.next_id++;
    rec.kind = kind, rec.phase = phase, rec.policy = policy, rec.region = c.region, rec.seed = seed;
    rec.outcome = r.outcome, rec.completion = r.metrics.completion, rec.duration = r.metrics.time;
    rec.speed_mean = r.metrics.speed_mean, rec.trace = r.trace;
    return rec;
  }

  PolicyEvaluation evaluate(const std::string& name, const core::Learner& l, int policy, const Course& c, int runs,
                            std::uint64_t seed, std::vector<std::vector<core::TraceStep>>* traces = nullptr) {
    PolicyEvaluation e;
    e.name = name;
    e.course = c.region.empty() ? "full" : c.region;
    e.runs = evaluatePolicy(track_, l, policy, c, runs, seed, cfg_.jobs, cfg_.episode, traces);
    e.summary = summarize(e.runs);
    char buf[160];
    std::snprintf(buf, sizeof buf, "evaluate %-16s %3d runs: completion %5.1f%%, speed %.2f m/s", name.c_str(), runs,
                  e.summary.completion_mean, e.summary.speed_mean);
    say(buf);
    return e;
  }

  // Phase 1 on primitive j's region: practice runs judged by the teacher until it stops; after
  // each run that does not stop it, `answer` teaches (and may return a run to record after it).
  // Both the FPS arm and the more-demonstration baseline share these runs' seeds.
  using Answer = std::function<std::optional<core::RunRecord>(int run, const EpisodeResult&, const View&,
                                                              core::RunRecord&, Development&)>;
  Development phase1(core::Learner& l, int j, core::Session& s, const char* label, const Answer& answer) {
    const std::string& name = kPrimitives[static_cast<std::size_t>(j)];
    const Course c = courseFor(track_, name);
    PracticeJudge judge(teacher_, c, cfg_.phase1_budget);
    Development dev;
    for (int i = 0;; ++i) {
      const std::uint64_t seed = practiceSeed(cfg_.seed, j, i);
      const EpisodeResult r = practice(l, j, c, seed);
      core::RunRecord rec = record(s, "practice", 1, name, c, seed, r);
      const View view = viewOf(r.trace, r.outcome, c);
      const bool stop = judge.record(view, r.metrics.completion, r.metrics.speed_mean);
      std::optional<core::RunRecord> extra;
      if (!stop) {
        extra = answer(i, r, view, rec, dev);
        l.rederive(j);
      }
      s.addRun(std::move(rec));
      if (extra) s.addRun(std::move(*extra));
      char buf[160];
      std::snprintf(buf, sizeof buf, "phase 1 %s %-8s run %2d: %-9s %5.1f%% %.2f m/s", label, name.c_str(), i + 1,
                    core::outcomeName(r.outcome).c_str(), r.metrics.completion, r.metrics.speed_mean);
      say(buf);
      if (stop) break;
    }
    dev.practice_runs = judge.runs();
    dev.stop_reason = judge.reason();
    return dev;
  }

  // Phase 1, FPS: the teacher's feedback on each run.
  Development phase1Feedback(core::Learner& l, int j, core::Session& s) {
    return phase1(l, j, s, "feedback", [&](int, const EpisodeResult& r, const View& view, core::RunRecord& rec, Development& dev) {
      for (const auto& item : teacher_.critique(view)) {
        const core::RouteCounts added = l.applyFeedback(r.trace, item, 1, rec.id);
        for (auto n : added) dev.datapoints += n;
        rec.feedback.push_back({item, added});
      }
      return std::optional<core::RunRecord>{};
    });
  }

  // Phase 1, baseline: each run answered by another demonstration of the region.
  Development phase1Demos(core::Learner& l, int j, core::Session& s) {
    return phase1(l, j, s, "more-demo", [&](int i, const EpisodeResult&, const View&, core::RunRecord&, Development& dev) {
      const Course c = courseFor(track_, kPrimitives[static_cast<std::size_t>(j)]);
      const std::uint64_t ds = demoSeed(cfg_.seed, j, cfg_.demos + i);
      core::Outcome out;
      Metrics dm;
      const auto tr = demonstrate(c, ds, &out, &dm);
      const int id = s.next_id;
      l.addPoints(j, demoPoints(tr, id));
      dev.datapoints += tr.size();
      return std::optional<core::RunRecord>{record(s, "demo", 1, kPrimitives[static_cast<std::size_t>(j)], c, ds, {out, tr, dm})};
    });
  }

  void rederiveTouched(core::Learner& l, const std::vector<bool>& touched) {
    bool any = false;
    for (int j = 0; j < l.datasetCount(); ++j)
      if (touched[static_cast<std::size_t>(j)]) l.rederive(j), any = true;
    if (any) l.rederiveSelection();
  }

  // Phase 2 for both methods. feedback=false: the baseline (a full-track demonstration after
  // each practice run, its points routed by the FPS rule).
  Development phase2(core::Learner& l, core::Session& s, bool feedback, int star_at, core::Learner* star,
                     std::vector<CurvePoint>* curve) {
    const Course c = courseFor(track_, "");
    PracticeJudge judge(teacher_, c, cfg_.phase2_budget);
    Development dev;
    const char* label = feedback ? "feedback" : "more-demo";
    for (int i = 0;; ++i) {
      if (star && i == star_at) *star = l;
      if (curve && i % cfg_.curve_every == 0) {
        const auto runs = evaluatePolicy(track_, l, -1, c, cfg_.curve_runs, streamSeed(cfg_.seed, 80000), cfg_.jobs, cfg_.episode);
        curve->push_back({i, summarize(runs)});
        char buf[120];
        std::snprintf(buf, sizeof buf, "learning curve at %d practice runs: completion %.1f%%", i, curve->back().summary.completion_mean);
        say(buf);
      }
      const std::uint64_t seed = streamSeed(cfg_.seed, 50000 + static_cast<std::uint64_t>(i));
      const EpisodeResult r = practice(l, -1, c, seed);
      core::RunRecord rec = record(s, "practice", 2, "scaffold", c, seed, r);
      const View view = viewOf(r.trace, r.outcome, c);
      const bool stop = judge.record(view, r.metrics.completion, r.metrics.speed_mean);
      std::vector<bool> touched(static_cast<std::size_t>(l.datasetCount()), false);
      if (!stop && feedback) {
        for (const auto& item : teacher_.critique(view)) {
          const core::RouteCounts added = l.applyFeedback(r.trace, item, 2, rec.id);
          for (std::size_t j = 0; j < added.size(); ++j) dev.datapoints += added[j], touched[j] = touched[j] || added[j] > 0;
          rec.feedback.push_back({item, added});
        }
      }
      s.addRun(std::move(rec));
      if (!stop && !feedback) {
        const std::uint64_t ds = fullDemoSeed(cfg_.seed, i);
        core::Outcome out;
        Metrics dm;
        const auto tr = demonstrate(c, ds, &out, &dm);
        const int id = s.next_id;
        // Route each demonstrated point as FPS routes feedback: by the policy the learner
        // would have selected there and that policy's support.
        std::vector<std::vector<core::DataPoint>> add(static_cast<std::size_t>(l.datasetCount()));
        for (const auto& st : tr) {
          const core::PolicyOutput o = l.scaffold(st.z);
          if (o.dataset < 0) continue;
          const int target = core::routeTarget(o.dataset, o.strong, l.primitiveCount(), 2);
          add[static_cast<std::size_t>(target)].push_back({st.z, st.a, {core::OriginKind::Demo, -1, -1, id}});
        }
        for (std::size_t j = 0; j < add.size(); ++j)
          if (!add[j].empty()) l.addPoints(static_cast<int>(j), add[j]), touched[j] = true, dev.datapoints += add[j].size();
        EpisodeResult dr{out, tr, dm};
        s.addRun(record(s, "demo", 2, "scaffold", c, ds, dr));
      }
      rederiveTouched(l, touched);
      char buf[160];
      std::snprintf(buf, sizeof buf, "phase 2 %-9s run %3d: %-9s %5.1f%% %.2f m/s", label, i + 1,
                    core::outcomeName(r.outcome).c_str(), r.metrics.completion, r.metrics.speed_mean);
      say(buf);
      if (stop) break;
    }
    dev.practice_runs = judge.runs();
    dev.stop_reason = judge.reason();
    if (curve && (curve->empty() || curve->back().practice_runs != dev.practice_runs)) {
      const auto runs = evaluatePolicy(track_, l, -1, c, cfg_.curve_runs, streamSeed(cfg_.seed, 80000), cfg_.jobs, cfg_.episode);
      curve->push_back({dev.practice_runs, summarize(runs)});
    }
    if (star && star_at >= dev.practice_runs) *star = l;  // FPS stopped before the baseline's count
    return dev;
  }

  core::Session soak(int runs, const SoakCallback& after_run) {
    const auto N = static_cast<int>(kPrimitives.size());
    core::Session fps;
    fps.track = track_.json();
    fps.config = cfg_.learner;
    fps.primitives = kPrimitives;
    core::Learner l(kPrimitives, cfg_.learner);
    for (int j = 0; j < N; ++j) {
      const Course c = courseFor(track_, kPrimitives[static_cast<std::size_t>(j)]);
      for (int k = 0; k < cfg_.demos; ++k) {
        const auto tr = demonstrate(c, demoSeed(cfg_.seed, j, k));
        l.addPoints(j, demoPoints(tr, fps.next_id++));
      }
      l.rederive(j);
    }
    for (int j = 0; j < N; ++j) phase1Feedback(l, j, fps);
    l.rederiveSelection();
    fps.phase = 2;
    const Course c = courseFor(track_, "");
    for (int i = 0; i < runs; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::uint64_t seed = streamSeed(cfg_.seed, 50000 + static_cast<std::uint64_t>(i));
      const EpisodeResult r = practice(l, -1, c, seed);
      core::RunRecord rec = record(fps, "practice", 2, "scaffold", c, seed, r);
      std::vector<bool> touched(static_cast<std::size_t>(l.datasetCount()), false);
      for (const auto& item : teacher_.critique(viewOf(r.trace, r.outcome, c))) {
        const core::RouteCounts added = l.applyFeedback(r.trace, item, 2, rec.id);
        for (std::size_t j = 0; j < added.size(); ++j) touched[j] = touched[j] || added[j] > 0;
        rec.feedback.push_back({item, added});
      }
      fps.addRun(std::move(rec));
      rederiveTouched(l, touched);
      std::size_t total = 0;
      for (int j = 0; j < l.datasetCount(); ++j) total += l.dataset(j).size();
      std::size_t steps = 0;
      for (const auto& h : fps.history) steps += h.trace.size();
      if (after_run) after_run(i, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), total, steps);
    }
    core::storeLearner(l, fps);
    return fps;
  }

  ProtocolResult run() {
    ProtocolResult res;
    const auto N = static_cast<int>(kPrimitives.size());
    core::Session fps, md;
    fps.track = md.track = track_.json();
    fps.config = md.config = cfg_.learner;
    fps.primitives = md.primitives = kPrimitives;

    // PD_I: three demonstrations of each primitive on its region.
    core::Learner pdi(kPrimitives, cfg_.learner);
    for (int j = 0; j < N; ++j) {
      const Course c = courseFor(track_, kPrimitives[static_cast<std::size_t>(j)]);
      for (int k = 0; k < cfg_.demos; ++k) {
        const std::uint64_t ds = demoSeed(cfg_.seed, j, k);
        core::Outcome out;
        Metrics dm;
        const auto tr = demonstrate(c, ds, &out, &dm);
        const int id = fps.next_id;
        pdi.addPoints(j, demoPoints(tr, id));
        EpisodeResult dr{out, tr, dm};
        const core::RunRecord rec = record(fps, "demo", 1, kPrimitives[static_cast<std::size_t>(j)], c, ds, dr);
        fps.addRun(rec);
        md.addRun(rec);
        char buf[120];
        std::snprintf(buf, sizeof buf, "demonstration %-8s %d: %s, %zu points", kPrimitives[static_cast<std::size_t>(j)].c_str(), k + 1,
                      core::outcomeName(out).c_str(), tr.size());
        say(buf);
      }
      pdi.rederive(j);
    }
    md.next_id = fps.next_id;
    pdi.rederiveSelection();

    // Phase 1, both methods.
    core::Learner pff = pdi, pdf = pdi;
    for (int j = 0; j < N; ++j) {
      res.development["PF_F." + kPrimitives[static_cast<std::size_t>(j)]] = phase1Feedback(pff, j, fps);
      res.development["PD_F." + kPrimitives[static_cast<std::size_t>(j)]] = phase1Demos(pdf, j, md);
    }
    pff.rederiveSelection();
    pdf.rederiveSelection();

    // Phase 2: baseline first, so that Feedback* can be taken at its practice-run count.
    fps.phase = md.phase = 2;
    const core::Learner sdi = pdf, sfi = pff;
    core::Learner sdf = sdi;
    res.development["SD_F"] = phase2(sdf, md, false, -1, nullptr, nullptr);
    core::Learner sff = sfi, star = sfi;
    res.development["SF_F"] = phase2(sff, fps, true, res.development["SD_F"].practice_runs, &star, &res.learning_curve);
    res.development["SF_STAR"] = {std::min(res.development["SD_F"].practice_runs, res.development["SF_F"].practice_runs), 0, ""};
    {
      // Datapoints of Feedback*: the feedback points SF had gathered by then.
      std::size_t a = 0, b = 0;
      for (int j = 0; j < star.datasetCount(); ++j) a += star.dataset(j).size(), b += sfi.dataset(j).size();
      res.development["SF_STAR"].datapoints = a - b;
    }

    // Evaluation: primitives on their regions, scaffolded policies on the full track, all on
    // the same seeded starts.
    const std::uint64_t es = evalSeed(cfg_.seed);
    for (const char* set : {"PD_I", "PF_F", "PD_F"}) {
      const core::Learner& l = std::string(set) == "PD_I" ? pdi : std::string(set) == "PF_F" ? pff : pdf;
      for (int j = 0; j < N; ++j)
        res.evaluations.push_back(evaluate(std::string(set) + "." + kPrimitives[static_cast<std::size_t>(j)], l, j,
                                           courseFor(track_, kPrimitives[static_cast<std::size_t>(j)]), cfg_.eval_runs, es));
    }
    const Course full = courseFor(track_, "");
    res.evaluations.push_back(evaluate("SF_I", sfi, -1, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SF_STAR", star, -1, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SF_F", sff, -1, full, cfg_.eval_runs, es, &res.selection_runs));
    res.evaluations.push_back(evaluate("SD_I", sdi, -1, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SD_F", sdf, -1, full, cfg_.eval_runs, es));
    if (res.selection_runs.size() > 5) res.selection_runs.resize(5);

    core::storeLearner(sff, fps);
    core::storeLearner(sdf, md);
    res.session = std::move(fps);
    res.demo_session = std::move(md);
    return res;
  }

 private:
  const Track& track_;
  ProtocolConfig cfg_;
  Progress progress_;
  Camera camera_;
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
