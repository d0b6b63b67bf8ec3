#include "sim/protocol.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "sim/correction_check.h"
#include "sim/learner_tape.h"
#include "sim/policy.h"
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

const PolicyEvaluation* ProtocolResult::evaluation(const std::string& name) const {
  for (const auto& e : evaluations)
    if (e.name == name) return &e;
  return nullptr;
}

namespace {

core::CourseId regionOf(int j) { return core::CourseId::region(kPrimitives[static_cast<std::size_t>(j)]); }

class Runner {
 public:
  Runner(const Track& t, const ProtocolConfig& c, const Progress& p)
      : cfg_(c), progress_(p), arena_(t, c.episode), teacher_(arena_.track(), c.teacher) {}

  void say(const std::string& m) const {
    if (progress_) progress_(m);
  }

  // A scripted demonstration of course c, kept in `t`.
  const core::RunRecord& demonstrate(Teaching& t, const core::CourseId& c, std::uint64_t seed, TeacherEffort& e) {
    Demonstrator hands(arena_.track(), arena_.course(c), seed, cfg_.demonstrator);
    core::RouteCounts n;
    const core::RunRecord& run = t.demonstrate(c, seed, hands, &n);
    ++e.demonstrations;
    e.key_presses += hands.keysPressed();
    e.driven_seconds += run.duration;
    for (auto x : n) e.datapoints += x;
    return run;
  }

  PolicyEvaluation evaluate(const std::string& name, const core::Learner& l, core::PolicyId policy,
                            const core::CourseId& c, int runs, std::uint64_t seed,
                            std::vector<std::vector<core::TraceStep>>* traces = nullptr, const Track* on = nullptr) {
    PolicyEvaluation e;
    e.name = name;
    e.course = c.name();
    const Track& track = on ? *on : arena_.track();
    e.track = track.name();
    e.max_curvature = track.maxCurvature();
    e.runs = evaluatePolicy(track, l, policy, courseFor(track, c), runs, seed, cfg_.jobs, arena_.episode(), traces);
    e.summary = summarize(e.runs);
    char buf[160];
    std::snprintf(buf, sizeof buf, "evaluate %-16s %3d runs: completion %5.1f%%, speed %.2f m/s", name.c_str(), runs,
                  e.summary.completion_mean, e.summary.speed_mean);
    say(buf);
    return e;
  }

  // A practice run of `policy` on course c; hgdagger's is supervised by the teacher, who may
  // take over (its steps are then data). Adds the run's cost to `e`.
  const core::RunRecord& practise(Teaching& t, Method m, core::PolicyId policy, const core::CourseId& c,
                                  std::uint64_t seed, int phase, int j, int i, TeacherEffort& e, int* alone) {
    const core::RunRecord* run = nullptr;
    *alone = -1;
    if (m != Method::HgDagger) {
      run = &t.practise(policy, c, seed);
    } else {
      LearnedPolicy robot(t.learner(), policy);
      Demonstrator hands(arena_.track(), arena_.course(c), seeds::takeover(cfg_.seed, phase, j, i), cfg_.demonstrator);
      Supervisor gate(arena_.track(), robot, hands, cfg_.intervention);
      const EpisodeResult r = arena_.run(c, gate, seed);
      core::RouteCounts n;
      run = &t.recordPractice(policy, c, seed, r, &n);
      for (auto x : n) e.datapoints += x;
      e.takeovers += gate.takeovers(), e.key_presses += gate.keysPressed();
      e.driven_seconds += gate.interventionSteps() * arena_.episode().world.dt;
      *alone = gate.firstTakeoverStep();
    }
    ++e.practice_runs;
    int robot_steps = 0;
    for (const auto& st : run->trace) robot_steps += st.mode != core::ActionMode::Intervention;
    e.watched_seconds += robot_steps * arena_.episode().world.dt;
    return *run;
  }

  // The answer to a practice run that did not end practice. fps: the teacher's feedback
  // items. demo: for each item, a demonstration of its stretch from where the robot was.
  // dagger: labels of the visited observations. hgdagger: none (its take-overs were the
  // answer). coach: the keys pressed while the run was watched. Adds the cost to `e`.
  // Returns the teacher's items (fps and demo), none otherwise.
  std::vector<core::FeedbackItem> answer(Teaching& t, Method m, const core::RunRecord& run, const View& view, int j, int i,
                                         TeacherEffort& e) {
    if (m == Method::HgDagger) return {};
    if (m == Method::Coach) {
      // The keys were pressed as the run was watched; their points join after it, as every
      // method's answer does (the policies are re-derived between runs).
      // Its teacher judges speed as FPS's does (the critic's good speed), steering as DAgger's.
      std::function<double(double)> good;
      if (cfg_.coach.critic_speed) good = [this](double s) { return teacher_.goodSpeed(s); };
      const auto keys = coachKeys(arena_.track(), cfg_.demonstrator, t.learner().config().operators, run.trace, cfg_.coach,
                                  good);
      e.key_presses += static_cast<int>(keys.size());
      for (const auto& key : keys)
        for (auto n : t.giveFeedback(key)) e.datapoints += n;
      return {};
    }
    if (m == Method::Dagger) {
      const auto labels = daggerLabels(arena_.track(), cfg_.demonstrator, run.trace, cfg_.label_every);
      e.labels += static_cast<int>(labels.size());
      for (auto x : t.giveLabels(labels)) e.datapoints += x;
      return {};
    }
    const std::vector<core::FeedbackItem> items = teacher_.critique(view);
    if (m == Method::Fps) {
      e.feedback_items += static_cast<int>(items.size());
      for (const auto& item : items)
        for (auto n : t.giveFeedback(item)) e.datapoints += n;
      return items;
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
      double seconds = 0;
      const core::RunRecord* kept = t.demonstrateStretch(stretches[k], seed, hands, &n, &seconds);
      if (kept && j < 0 && k + 1 < stretches.size()) t.update();
      for (auto x : n) e.datapoints += x;
      ++e.stretches, ++e.demonstrations;
      e.key_presses += hands.keysPressed();
      e.driven_seconds += seconds;  // a discarded demonstration was driven too
    }
    return items;
  }

  // Practice with method m on primitive j's region (phase 1) or, for j < 0, on the full track
  // with the scaffolded policy (phase 2): runs judged by the teacher until it stops; each run
  // that does not stop it is answered (see answer), then the policies are re-derived. The
  // teacher's answers (fps, demo) are checked on the run after them and may be taken back
  // (CorrectionCheck); that run is then not answered. Every
  // method shares these runs' seeds. tape (phase 2): the learner after k practice runs;
  // curve (phase 2): samples with the method's effort so far, `before` being the effort
  // spent before this practice.
  Development practice(Teaching& t, Method m, int j, LearnerTape* tape, std::vector<CurvePoint>* curve,
                       const TeacherEffort& before) {
    const bool full = j < 0;
    const core::CourseId c = full ? core::CourseId::full() : regionOf(j);
    const core::PolicyId policy = full ? core::PolicyId::scaffold() : core::PolicyId::dataset(j);
    PracticeJudge judge(teacher_, arena_.course(c), full ? cfg_.phase2_budget : cfg_.phase1_budget);
    Development dev;
    TeacherEffort& e = dev.effort;
    const std::string label = methodName(m) + (full ? "" : " " + kPrimitives[static_cast<std::size_t>(j)]);
    if (tape) *tape = LearnerTape{}, tape->record(t.learner());
    const bool checked = m == Method::Fps || m == Method::Demo;
    CorrectionCheck check(teacher_.config(), arena_.course(c).length());
    struct Answer {
      core::Learner before;              // the learner before the answer
      int run, first_added, end_added;  // the answered run; the ids of the runs the answer added
    };
    std::optional<Answer> last;  // the latest answer, until the run after it has been judged
    for (int i = 0;; ++i) {
      if (curve && i % cfg_.curve_every == 0) sample(t, i, before, e, *curve);
      const std::uint64_t seed = full ? seeds::fullPractice(cfg_.seed, i) : seeds::practice(cfg_.seed, j, i);
      int alone = -1;
      const core::RunRecord& run = practise(t, m, policy, c, seed, full ? 2 : 1, j, i, e, &alone);
      View view = t.view(run);
      // A run the teacher had to take over is judged as far as the robot got alone.
      double completion = run.completion;
      if (alone >= 0) {
        view.outcome = core::Outcome::Aborted;
        completion = 100.0 * run.trace[static_cast<std::size_t>(alone)].progress / arena_.course(c).length();
      }
      const bool stop = judge.record(view, completion, run.speed_mean);
      char buf[200];
      std::snprintf(buf, sizeof buf, "phase %d %-16s run %3d: %-9s %5.1f%% %.2f m/s", full ? 2 : 1, label.c_str(), i + 1,
                    core::outcomeName(run.outcome).c_str(), run.completion, run.speed_mean);
      // `run` refers into the history, which a take-back or an answer's demonstrations change.
      const int run_id = run.id;
      const bool back = checked && check.ran(run.outcome, run.trace.empty() ? 0.0 : run.trace.back().progress);
      if (back && last) {
        e.datapoints -= t.learner().totalPoints() - last->before.totalPoints();
        t.takeBack(std::move(last->before), last->run, last->first_added, last->end_added);
        ++e.taken_back;
      }
      last.reset();
      // DAgger's labels are its definition (every state the learner visited), not a judgement
      // of the run: they are given whenever practice goes on; so are COACH's keys, pressed as
      // the run was watched.
      if (m == Method::Dagger || m == Method::Coach ? !stop : judge.answersLastRun() && !back) {
        // The learner before this answer, kept only when the next run will judge it (a copy per run).
        const bool judged = checked && check.judgesNext();
        std::optional<core::Learner> kept;
        if (judged) kept = t.learner();
        const int first_added = t.history().next_id;
        const std::vector<core::FeedbackItem> items = answer(t, m, run, view, j, i, e);
        if (judged) {
          const core::RunRecord& answered = *t.history().find(run_id);
          std::vector<AnsweredSpan> spans;
          for (const auto& it : items)
            spans.push_back({answered.trace[static_cast<std::size_t>(it.first)].progress,
                             answered.trace[static_cast<std::size_t>(it.last)].progress});
          check.answered(std::move(spans));
          last = Answer{std::move(*kept), run_id, first_added, t.history().next_id};
        }
      }
      if (full) t.update();
      else t.update(policy);
      if (tape) tape->record(t.learner());
      say(buf);
      if (stop) break;
    }
    dev.practice_runs = judge.runs();
    dev.datapoints = e.datapoints;
    dev.stop_reason = judge.reason();
    if (curve && (curve->empty() || curve->back().practice_runs != dev.practice_runs))
      sample(t, dev.practice_runs, before, e, *curve);
    return dev;
  }

  void sample(const Teaching& t, int runs, const TeacherEffort& before, const TeacherEffort& now,
              std::vector<CurvePoint>& curve) {
    TeacherEffort total = before;
    total += now;
    curve.push_back({runs, curvePoint(t.learner()), total});
    char buf[120];
    std::snprintf(buf, sizeof buf, "learning curve at %d practice runs: completion %.1f%%", runs,
                  curve.back().summary.completion_mean);
    say(buf);
  }

  Summary curvePoint(const core::Learner& l) {
    return summarize(evaluatePolicy(arena_.track(), l, core::PolicyId::scaffold(), arena_.course(core::CourseId::full()),
                                    cfg_.curve_runs, seeds::curve(cfg_.seed), cfg_.jobs, arena_.episode()));
  }

  // PD_I: cfg.demos demonstrations of each primitive on its region, into a new learner whose
  // primitive policies are then derived (the selection is left to the caller).
  TeachingState initialDemonstrations(bool report, TeacherEffort& e) {
    core::History h;
    h.keep_full_traces = cfg_.keep_full_traces;
    Teaching t(arena_, {core::Learner(kPrimitives, cfg_.learner), std::move(h)});
    for (int j = 0; j < static_cast<int>(kPrimitives.size()); ++j) {
      for (int k = 0; k < cfg_.demos; ++k) {
        const core::RunRecord& run = demonstrate(t, regionOf(j), seeds::demo(cfg_.seed, j, k), e);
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
    TeacherEffort e;
    Teaching fps(arena_, initialDemonstrations(false, e));
    for (int j = 0; j < static_cast<int>(kPrimitives.size()); ++j) practice(fps, Method::Fps, j, nullptr, nullptr, e);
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

  // One method from the shared demonstrations: phase 1 on every primitive, the selection,
  // phase 2; its developments and curve into res. Returns the teaching at its end, and sets
  // the learners after phase 1 (sfi) and the phase-2 tape for the STAR policies.
  std::unique_ptr<Teaching> teach(Method m, const TeachingState& pdi, const TeacherEffort& pdi_effort, ProtocolResult& res,
                                  core::Learner& after_phase1, LearnerTape& tape) {
    const auto N = static_cast<int>(kPrimitives.size());
    const char L = methodLetter(m);
    auto t = std::make_unique<Teaching>(arena_, pdi);
    MethodResult mr;
    mr.method = m;
    mr.final_policy = std::string("S") + L + "_F";
    mr.effort = pdi_effort;
    for (int j = 0; j < N; ++j) {
      Development d = practice(*t, m, j, nullptr, nullptr, mr.effort);
      mr.effort += d.effort;
      res.development[std::string("P") + L + "_F." + kPrimitives[static_cast<std::size_t>(j)]] = std::move(d);
    }
    t->update();
    t->setPhase(2);
    after_phase1 = t->learner();
    Development d = practice(*t, m, -1, &tape, &mr.curve, mr.effort);
    mr.effort += d.effort;
    res.development[mr.final_policy] = std::move(d);
    res.methods.push_back(std::move(mr));
    return t;
  }

  ProtocolResult run() {
    ProtocolResult res;
    const auto N = static_cast<int>(kPrimitives.size());
    // PD_I, then every method from the same demonstrations (and the same history of them).
    TeacherEffort pdi_effort;
    Teaching first(arena_, initialDemonstrations(true, pdi_effort));
    first.update();
    const TeachingState pdi_state = first.state();
    const core::Learner pdi = first.learner();
    res.development["PD_I"] = {0, pdi_effort.datapoints, "", pdi_effort};

    // Each method: phase 1, the selection over the primitives' datasets, phase 2.
    std::map<Method, core::Learner> phase1;
    std::map<Method, LearnerTape> tapes;
    std::map<Method, std::unique_ptr<Teaching>> arms;
    for (Method m : cfg_.methods) {
      core::Learner l = pdi;
      arms[m] = teach(m, pdi_state, pdi_effort, res, l, tapes[m]);
      phase1.emplace(m, std::move(l));
    }
    Teaching& fps = *arms.at(Method::Fps);
    Teaching& md = *arms.at(Method::Demo);
    res.learning_curve = res.methods.front().curve;
    // Both paper arms after the same number of practice runs n*.
    const core::Learner &sfi = phase1.at(Method::Fps), &sdi = phase1.at(Method::Demo);  // also PF_F and PD_F
    const int n_star = std::min(res.development["SD_F"].practice_runs, res.development["SF_F"].practice_runs);
    const core::Learner star = tapes.at(Method::Fps).rebuild(fps.learner(), static_cast<std::size_t>(n_star));
    const core::Learner sd_star = tapes.at(Method::Demo).rebuild(md.learner(), static_cast<std::size_t>(n_star));
    res.development["SF_STAR"] = {n_star, star.totalPoints() - sfi.totalPoints(), "", {}};
    res.development["SD_STAR"] = {n_star, sd_star.totalPoints() - sdi.totalPoints(), "", {}};

    // Evaluation: primitives on their regions, scaffolded policies on the full track, all on
    // the same seeded starts.
    const std::uint64_t es = seeds::evaluation(cfg_.seed);
    const auto primitives = [&](const std::string& set, const core::Learner& l) {
      for (int j = 0; j < N; ++j)
        res.evaluations.push_back(evaluate(set + "." + kPrimitives[static_cast<std::size_t>(j)], l,
                                           core::PolicyId::dataset(j), regionOf(j), cfg_.eval_runs, es));
    };
    primitives("PD_I", pdi);
    primitives("PF_F", sfi);
    primitives("PD_F", sdi);
    const core::CourseId full = core::CourseId::full();
    const core::PolicyId scaffold = core::PolicyId::scaffold();
    res.evaluations.push_back(evaluate("SF_I", sfi, scaffold, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SF_STAR", star, scaffold, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SF_F", fps.learner(), scaffold, full, cfg_.eval_runs, es, &res.selection_runs));
    res.evaluations.push_back(evaluate("SD_I", sdi, scaffold, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SD_STAR", sd_star, scaffold, full, cfg_.eval_runs, es));
    res.evaluations.push_back(evaluate("SD_F", md.learner(), scaffold, full, cfg_.eval_runs, es));
    if (res.selection_runs.size() > 5) res.selection_runs.resize(5);
    for (Method m : cfg_.methods) {
      if (m == Method::Fps || m == Method::Demo) continue;
      const char L = methodLetter(m);
      primitives(std::string("P") + L + "_F", phase1.at(m));
      res.evaluations.push_back(evaluate(std::string("S") + L + "_I", phase1.at(m), scaffold, full, cfg_.eval_runs, es));
      res.evaluations.push_back(evaluate(std::string("S") + L + "_F", arms.at(m)->learner(), scaffold, full, cfg_.eval_runs, es));
    }
    for (const Track& g : cfg_.generalisation)
      res.evaluations.push_back(evaluate("SF_F@" + g.name(), fps.learner(), scaffold, full, cfg_.eval_runs, es, nullptr, &g));

    res.session = fps.image();
    res.demo_session = md.image();
    for (Method m : cfg_.methods)
      if (m != Method::Fps && m != Method::Demo) res.method_sessions.emplace_back(m, arms.at(m)->image());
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
  const auto has = [&](Method m) { return std::find(cfg.methods.begin(), cfg.methods.end(), m) != cfg.methods.end(); };
  if (!has(Method::Fps) || !has(Method::Demo))
    throw std::invalid_argument("the methods must include fps and demo (the paper's comparison)");
  Runner r(track, cfg, progress);
  return r.run();
}

core::Session runSoak(const Track& track, const ProtocolConfig& cfg, int runs, const SoakCallback& after_run,
                      const Progress& progress) {
  Runner r(track, cfg, progress);
  return r.soak(runs, after_run);
}

}  // namespace scaffold::sim
