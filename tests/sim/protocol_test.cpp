// The paper's protocol on a tiny budget: its bookkeeping (runs, ids, seeds, datapoints) checked
// against the sessions it returns; the figures themselves are the reproduction's business.
#include "sim/protocol.h"

#include <gtest/gtest.h>

#include <numeric>

#include "sim/teaching.h"
#include "test_util.h"

using namespace scaffold;

namespace {
sim::ProtocolConfig tiny(int jobs) {
  sim::ProtocolConfig c = sim::ProtocolConfig::quickConfig(5);
  c.demos = 1;
  c.phase1_budget = 2;
  c.phase2_budget = 3;
  c.eval_runs = 2;
  c.curve_every = 2;
  c.curve_runs = 1;
  c.jobs = jobs;
  return c;
}

const sim::ProtocolResult& result() {
  static const sim::ProtocolResult r = sim::runProtocol(test::paperTrack(), tiny(2));
  return r;
}

std::size_t points(const core::Session& s) {
  std::size_t n = 0;
  for (const auto& d : s.datasets) n += d.size();
  return n;
}

std::vector<const core::RunRecord*> runs(const core::Session& s, core::RunKind kind, int phase, const std::string& course) {
  std::vector<const core::RunRecord*> out;
  for (const auto& r : s.history)
    if (r.kind == kind && r.phase == phase && r.course.name() == course) out.push_back(&r);
  return out;
}
}  // namespace

TEST(Protocol, BothArmsStartFromTheSameDemonstrations) {
  const auto& r = result();
  const char* prims[] = {"left", "straight", "right"};
  for (const core::Session* s : {&r.session, &r.demo_session}) {
    ASSERT_GE(s->history.size(), 3u);
    for (int j = 0; j < 3; ++j) {
      const core::RunRecord& d = s->history[static_cast<std::size_t>(j)];
      EXPECT_EQ(d.id, j + 1);
      EXPECT_EQ(d.kind, core::RunKind::Demo);
      EXPECT_EQ(d.course.name(), prims[j]);
      EXPECT_EQ(d.seed, sim::seeds::demo(5, j, 0));
    }
  }
  for (int j = 0; j < 3; ++j)
    EXPECT_TRUE(r.session.history[static_cast<std::size_t>(j)] == r.demo_session.history[static_cast<std::size_t>(j)]);
  // Ids are unique and increasing in each history; next_id is past the last.
  for (const core::Session* s : {&r.session, &r.demo_session}) {
    for (std::size_t i = 1; i < s->history.size(); ++i) EXPECT_LT(s->history[i - 1].id, s->history[i].id);
    EXPECT_EQ(s->next_id, s->history.back().id + 1);
    EXPECT_EQ(s->phase, 2);
  }
}

TEST(Protocol, PracticeRunsAndDatapointsAreAccountedFor) {
  const auto& r = result();
  const char* prims[] = {"left", "straight", "right"};
  std::size_t demo_points = 0;
  for (int j = 0; j < 3; ++j) demo_points += r.session.history[static_cast<std::size_t>(j)].trace.size();
  std::size_t fps_added = 0;
  for (int j = 0; j < 3; ++j) {
    const auto& fb = r.development.at(std::string("PF_F.") + prims[j]);
    const auto practice = runs(r.session, core::RunKind::Practice, 1, prims[j]);
    EXPECT_EQ(static_cast<int>(practice.size()), fb.practice_runs);
    EXPECT_LE(fb.practice_runs, 2);
    std::size_t added = 0;
    for (const auto* p : practice) {
      EXPECT_EQ(p->policy, prims[j]);
      for (const auto& f : p->feedback) added += std::accumulate(f.added.begin(), f.added.end(), std::size_t{0});
    }
    EXPECT_EQ(added, fb.datapoints) << prims[j];
    fps_added += added;
    // The baseline practises from the same seeds and answers with demonstrations of the region.
    const auto md = runs(r.demo_session, core::RunKind::Practice, 1, prims[j]);
    const auto& dv = r.development.at(std::string("PD_F.") + prims[j]);
    ASSERT_EQ(static_cast<int>(md.size()), dv.practice_runs);
    for (std::size_t i = 0; i < std::min(md.size(), practice.size()); ++i) EXPECT_EQ(md[i]->seed, practice[i]->seed);
    std::size_t demo_added = 0;
    for (const auto* d : runs(r.demo_session, core::RunKind::Demo, 1, prims[j])) demo_added += d->trace.size();
    EXPECT_EQ(demo_added - r.demo_session.history[static_cast<std::size_t>(j)].trace.size(), dv.datapoints);
  }
  // Phase 2 on the full track, FPS: every point of the final session came from a
  // demonstration of PD_I or from the feedback counted in the development.
  const auto full = runs(r.session, core::RunKind::Practice, 2, "full");
  EXPECT_EQ(static_cast<int>(full.size()), r.development.at("SF_F").practice_runs);
  for (const auto* p : full) EXPECT_EQ(p->policy, "scaffold");
  EXPECT_EQ(points(r.session), demo_points + fps_added + r.development.at("SF_F").datapoints);
  // Both arms after the same number n* of full-track practice runs, the smaller of the two.
  const int n_star = std::min(r.development.at("SF_F").practice_runs, r.development.at("SD_F").practice_runs);
  EXPECT_EQ(r.development.at("SF_STAR").practice_runs, n_star);
  EXPECT_EQ(r.development.at("SD_STAR").practice_runs, n_star);
  EXPECT_LE(r.development.at("SF_STAR").datapoints, r.development.at("SF_F").datapoints);
  EXPECT_LE(r.development.at("SD_STAR").datapoints, r.development.at("SD_F").datapoints);
  // The baseline answers a full-track run with demonstrations of the stretches the teacher
  // criticised (seconds, not the whole track), every point of them routed.
  std::size_t sd_points = 0;
  for (const auto* d : runs(r.demo_session, core::RunKind::Demo, 2, "full")) {
    EXPECT_LT(d->trace.size(), 300u);
    sd_points += d->trace.size();
  }
  EXPECT_EQ(sd_points, r.development.at("SD_F").datapoints);
}

TEST(Protocol, EvaluatesEveryPolicyOnItsCourse) {
  const auto& r = result();
  const std::vector<std::pair<std::string, std::string>> want = {
      {"PD_I.left", "left"}, {"PD_I.straight", "straight"}, {"PD_I.right", "right"}, {"PF_F.left", "left"},
      {"PF_F.straight", "straight"}, {"PF_F.right", "right"}, {"PD_F.left", "left"}, {"PD_F.straight", "straight"},
      {"PD_F.right", "right"}, {"SF_I", "full"}, {"SF_STAR", "full"}, {"SF_F", "full"}, {"SD_I", "full"}, {"SD_STAR", "full"},
      {"SD_F", "full"}};
  ASSERT_EQ(r.evaluations.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(r.evaluations[i].name, want[i].first);
    EXPECT_EQ(r.evaluations[i].course, want[i].second);
    ASSERT_EQ(r.evaluations[i].runs.size(), 2u);
    // The same seeded starts for every policy.
    EXPECT_EQ(r.evaluations[i].runs[1].seed, r.evaluations[0].runs[1].seed);
  }
  ASSERT_FALSE(r.learning_curve.empty());
  EXPECT_EQ(r.learning_curve.front().practice_runs, 0);
  EXPECT_EQ(r.learning_curve.back().practice_runs, r.development.at("SF_F").practice_runs);
  EXPECT_EQ(r.selection_runs.size(), 2u);
}

TEST(Protocol, SessionsDoNotDependOnTheNumberOfThreads) {
  const sim::ProtocolResult one = sim::runProtocol(test::paperTrack(), tiny(1));
  EXPECT_EQ(core::sessionToText(one.session), core::sessionToText(result().session));
  EXPECT_EQ(core::sessionToText(one.demo_session), core::sessionToText(result().demo_session));
}

namespace {
const sim::ProtocolResult& allMethods() {
  static const sim::ProtocolResult r = [] {
    sim::ProtocolConfig c = tiny(2);
    c.methods = {sim::Method::Fps, sim::Method::Demo, sim::Method::Dagger, sim::Method::HgDagger, sim::Method::Coach};
    return sim::runProtocol(test::paperTrack(), c);
  }();
  return r;
}
}  // namespace

TEST(Protocol, EveryMethodIsTaughtAndEvaluatedWithItsOwnNames) {
  const auto& r = allMethods();
  ASSERT_EQ(r.methods.size(), 5u);
  const char* finals[] = {"SF_F", "SD_F", "SA_F", "SH_F", "SC_F"};
  for (std::size_t m = 0; m < 5; ++m) {
    EXPECT_EQ(r.methods[m].final_policy, finals[m]);
    EXPECT_EQ(r.development.at(finals[m]).practice_runs, r.methods[m].curve.back().practice_runs);
  }
  for (const char* name : {"PA_F.left", "PA_F.straight", "PA_F.right", "SA_I", "SA_F", "PH_F.left", "SH_I", "SH_F", "PC_F.right", "SC_I", "SC_F"}) {
    bool found = false;
    for (const auto& e : r.evaluations) found |= e.name == name;
    EXPECT_TRUE(found) << name;
  }
  // The paper's arms are what they are without the other methods.
  EXPECT_EQ(core::sessionToText(r.session), core::sessionToText(result().session));
  EXPECT_EQ(r.development.at("SD_F").datapoints, result().development.at("SD_F").datapoints);
}

TEST(Protocol, EachMethodCostsTheTeacherItsOwnKindOfEffort) {
  const auto& r = allMethods();
  const sim::TeacherEffort& pdi = r.development.at("PD_I").effort;
  EXPECT_EQ(pdi.demonstrations, 3);  // tiny(): one per primitive
  EXPECT_GT(pdi.key_presses, 0);
  EXPECT_GT(pdi.driven_seconds, 1.0);
  std::size_t demo_steps = 0;
  for (int j = 0; j < 3; ++j) demo_steps += r.session.history[static_cast<std::size_t>(j)].trace.size();
  EXPECT_EQ(pdi.datapoints, demo_steps);
  for (const auto& m : r.methods) {
    const sim::TeacherEffort& e = m.effort;
    // Every method's total starts with the same demonstrations and sums its developments.
    int runs = 0;
    std::size_t points = pdi.datapoints;
    for (const auto& [name, d] : r.development)
      if (name != "PD_I" && name[1] == sim::methodLetter(m.method) && name.find("STAR") == std::string::npos)
        runs += d.practice_runs, points += d.datapoints;
    EXPECT_EQ(e.practice_runs, runs) << sim::methodName(m.method);
    EXPECT_EQ(e.datapoints, points) << sim::methodName(m.method);
    EXPECT_GT(e.watched_seconds, 0.0);
    EXPECT_EQ(m.curve.back().effort.seconds(), e.seconds());
    switch (m.method) {
      case sim::Method::Fps:
        EXPECT_GT(e.feedback_items, 0);
        EXPECT_EQ(e.labels + e.takeovers + e.stretches, 0);
        break;
      case sim::Method::Demo:
        EXPECT_GT(e.stretches, 0);
        EXPECT_EQ(e.demonstrations, 3 + e.stretches);
        EXPECT_EQ(e.labels + e.takeovers + e.feedback_items, 0);
        break;
      case sim::Method::Dagger:
        EXPECT_GT(e.labels, 0);
        EXPECT_EQ(e.feedback_items + e.takeovers + e.stretches, 0);
        EXPECT_EQ(e.datapoints - pdi.datapoints, static_cast<std::size_t>(e.labels));  // each label one point
        break;
      case sim::Method::HgDagger:
        EXPECT_EQ(e.feedback_items + e.labels + e.stretches, 0);
        break;
      case sim::Method::Coach:
        // Keys, not feedback items: each key one point (one step), beyond the demonstrations' keys.
        EXPECT_GT(e.key_presses, pdi.key_presses);
        EXPECT_EQ(e.feedback_items + e.labels + e.takeovers + e.stretches, 0);
        EXPECT_EQ(e.datapoints - pdi.datapoints, static_cast<std::size_t>(e.key_presses - pdi.key_presses));
        break;
    }
  }
}

TEST(Protocol, HgDaggerTakeOversAreTheOnlyDataItAdds) {
  const auto& r = allMethods();
  const sim::MethodResult& hg = r.methods[3];
  ASSERT_EQ(hg.method, sim::Method::HgDagger);
  // Driven seconds are the take-over steps; each step became one point (dt = 1/30 s).
  const std::size_t added = hg.effort.datapoints - r.development.at("PD_I").effort.datapoints;
  EXPECT_NEAR(hg.effort.driven_seconds - r.development.at("PD_I").effort.driven_seconds, static_cast<double>(added) / 30.0,
              1e-9);
  EXPECT_EQ(hg.effort.takeovers > 0, added > 0);
  // Its session: every take-over step of every run is in the history, and one point each.
  ASSERT_EQ(r.method_sessions.size(), 3u);
  EXPECT_EQ(r.method_sessions[0].first, sim::Method::Dagger);
  const core::Session& s = r.method_sessions[1].second;
  ASSERT_EQ(r.method_sessions[1].first, sim::Method::HgDagger);
  std::size_t driven = 0, points = 0;
  for (const auto& run : s.history)
    for (const auto& st : run.trace) driven += st.mode == core::ActionMode::Intervention;
  for (const auto& d : s.datasets) points += core::breakdown(d).intervention;
  EXPECT_EQ(driven, added);
  EXPECT_EQ(points, added);
  // DAgger's session holds its labels as points of their own origin.
  std::size_t labels = 0;
  for (const auto& d : r.method_sessions[0].second.datasets) labels += core::breakdown(d).label;
  EXPECT_EQ(labels, static_cast<std::size_t>(r.methods[2].effort.labels));
}

// COACH's session holds each key as a one-step operator 0 or 1 on the run it was pressed in,
// with its one point of operator origin; the seconds charged are the runs watched (and the
// demonstrations driven), nothing per key: the keys are pressed while watching.
TEST(Protocol, CoachKeysAreOneStepOperatorsOnTheRunsTheyWerePressedIn) {
  const auto& r = allMethods();
  ASSERT_EQ(r.method_sessions[2].first, sim::Method::Coach);
  const core::Session& s = r.method_sessions[2].second;
  const sim::TeacherEffort& e = r.methods[4].effort;
  const sim::TeacherEffort& pdi = r.development.at("PD_I").effort;
  std::size_t keys = 0, operator_points = 0;
  for (const auto& run : s.history)
    for (const auto& f : run.feedback) {
      ++keys;
      EXPECT_EQ(f.item.first, f.item.last);
      EXPECT_TRUE(f.item.op == 0 || f.item.op == 1) << f.item.op;
      EXPECT_FALSE(f.item.credit);
    }
  for (const auto& d : s.datasets) {
    const core::OriginBreakdown b = core::breakdown(d);
    operator_points += b.op[0] + b.op[1];
    for (int op = 2; op < 9; ++op) EXPECT_EQ(b.op[static_cast<std::size_t>(op)], 0u) << op;
    EXPECT_EQ(b.credit + b.label + b.intervention, 0u);
  }
  EXPECT_EQ(keys, static_cast<std::size_t>(e.key_presses - pdi.key_presses));
  EXPECT_EQ(operator_points, keys);
  EXPECT_DOUBLE_EQ(e.seconds(), e.watched_seconds + e.driven_seconds + sim::EffortModel{}.per_demonstration * e.demonstrations);
}

// COACH's teacher wants the critic's good speed (up to 3 m/s): it says "faster" far more often
// than one wanting the demonstrator's 1.0 m/s cruise (CoachConfig::critic_speed false), from
// the same demonstrations and seeds.
TEST(Protocol, CoachsTeacherWantsTheCriticsSpeed) {
  const auto faster = [](const sim::ProtocolResult& r) {
    std::size_t n = 0;
    for (const auto& run : r.method_sessions.back().second.history)
      for (const auto& f : run.feedback) n += f.item.op == 1 && f.item.param == core::parameterIndex(1, "inc");
    return n;
  };
  sim::ProtocolConfig c = tiny(2);
  c.methods = {sim::Method::Fps, sim::Method::Demo, sim::Method::Coach};
  c.coach.critic_speed = false;
  const std::size_t cruise = faster(sim::runProtocol(test::paperTrack(), c));
  const std::size_t critic = faster(allMethods());
  EXPECT_GT(critic, 2 * cruise + 10) << critic << " against " << cruise;
}

TEST(Protocol, EveryMethodIsTheSameForAnyNumberOfThreads) {
  sim::ProtocolConfig c = tiny(1);
  c.methods = {sim::Method::Fps, sim::Method::Demo, sim::Method::Dagger, sim::Method::HgDagger, sim::Method::Coach};
  const sim::ProtocolResult one = sim::runProtocol(test::paperTrack(), c);
  const auto& two = allMethods();  // jobs 2
  ASSERT_EQ(one.method_sessions.size(), two.method_sessions.size());
  for (std::size_t i = 0; i < one.method_sessions.size(); ++i)
    EXPECT_EQ(core::sessionToText(one.method_sessions[i].second), core::sessionToText(two.method_sessions[i].second));
  for (std::size_t m = 0; m < one.methods.size(); ++m) {
    EXPECT_EQ(one.methods[m].effort.seconds(), two.methods[m].effort.seconds());
    ASSERT_EQ(one.methods[m].curve.size(), two.methods[m].curve.size());
    EXPECT_EQ(one.methods[m].curve.back().summary.completion_mean, two.methods[m].curve.back().summary.completion_mean);
  }
}

// An answer taken back leaves no trace in the data: the learner is as before it, so every
// point of each arm's final session is still accounted for by the answers its history keeps,
// and the development's datapoints count only those. A teacher who checks against the one run
// before and anywhere on the course takes answers back often enough to test it on few runs.
TEST(Protocol, AnswersTakenBackLeaveNoPointsBehind) {
  sim::ProtocolConfig c = tiny(2);
  c.phase1_budget = 6;
  c.phase2_budget = 10;
  c.teacher.take_back_runs = 1;
  c.teacher.take_back_margin = 0;
  c.teacher.take_back_before = c.teacher.take_back_after = 1e6;  // m: anywhere
  const sim::ProtocolResult r = sim::runProtocol(test::paperTrack(), c);
  int fps_back = 0, demo_back = 0;
  std::size_t fps_counted = 0, demo_counted = 0;
  for (const auto& [name, d] : r.development) {
    if (name.starts_with("PF_F.") || name == "SF_F") fps_back += d.effort.taken_back, fps_counted += d.datapoints;
    if (name.starts_with("PD_F.") || name == "SD_F") demo_back += d.effort.taken_back, demo_counted += d.datapoints;
  }
  EXPECT_GT(fps_back, 0);
  EXPECT_GT(demo_back, 0);
  std::size_t demo_points = 0, kept_feedback = 0;
  for (int j = 0; j < 3; ++j) demo_points += r.session.history[static_cast<std::size_t>(j)].trace.size();
  for (const auto& run : r.session.history)
    for (const auto& f : run.feedback) kept_feedback += std::accumulate(f.added.begin(), f.added.end(), std::size_t{0});
  EXPECT_EQ(points(r.session), demo_points + kept_feedback);
  EXPECT_EQ(kept_feedback, fps_counted);
  // The baseline: the demonstrations its history keeps are all its data.
  std::size_t demo_arm = 0;
  for (const auto& run : r.demo_session.history)
    if (run.kind == core::RunKind::Demo) demo_arm += run.trace.size();
  EXPECT_EQ(points(r.demo_session), demo_arm);
  EXPECT_EQ(demo_arm, demo_points + demo_counted);
}
