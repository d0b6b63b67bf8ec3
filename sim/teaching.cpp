#include "sim/teaching.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/live_practice.h"
#include "sim/policy.h"

namespace scaffold::sim {

Arena::Arena(Track track, EpisodeConfig cfg, std::string track_file)
    : track_(std::move(track)), cfg_(std::move(cfg)), camera_(track_, cfg_.camera), track_file_(std::move(track_file)) {}

std::unique_ptr<Episode> Arena::begin(const core::CourseId& c, std::uint64_t seed) const {
  return std::make_unique<Episode>(track_, camera_, course(c), seed, cfg_);
}

EpisodeResult Arena::run(const core::CourseId& c, Controller& controller, std::uint64_t seed) const {
  return runEpisode(track_, camera_, course(c), controller, seed, cfg_);
}

std::unique_ptr<Episode> Arena::begin(const Course& c, std::uint64_t seed, const std::optional<StartState>& start) const {
  return std::make_unique<Episode>(track_, camera_, c, seed, cfg_, start);
}

EpisodeResult Arena::run(const Course& c, Controller& controller, std::uint64_t seed,
                         const std::optional<StartState>& start) const {
  return runEpisode(track_, camera_, c, controller, seed, cfg_, start);
}

namespace seeds {
std::uint64_t demo(std::uint64_t s, int prim, int k) {
  return streamSeed(s, 10000 + 100 * static_cast<std::uint64_t>(prim) + static_cast<std::uint64_t>(k));
}
std::uint64_t practice(std::uint64_t s, int prim, int i) {
  return streamSeed(s, 20000 + 1000 * static_cast<std::uint64_t>(prim + 1) + static_cast<std::uint64_t>(i));
}
std::uint64_t fullPractice(std::uint64_t s, int i) { return streamSeed(s, 50000 + static_cast<std::uint64_t>(i)); }
std::uint64_t fullDemo(std::uint64_t s, int i) { return streamSeed(s, 60000 + static_cast<std::uint64_t>(i)); }
std::uint64_t curve(std::uint64_t s) { return streamSeed(s, 80000); }
std::uint64_t stretchDemo(std::uint64_t s, int phase, int j, int i, int k) {
  return streamSeed(s, 100000 + 100000 * static_cast<std::uint64_t>(phase) + 10000 * static_cast<std::uint64_t>(j + 1) +
                           10 * static_cast<std::uint64_t>(i) + static_cast<std::uint64_t>(k));
}
std::uint64_t takeover(std::uint64_t s, int phase, int j, int i) {
  return streamSeed(s, 400000 + 100000 * static_cast<std::uint64_t>(phase) + 10000 * static_cast<std::uint64_t>(j + 1) +
                           static_cast<std::uint64_t>(i));
}
std::uint64_t evaluation(std::uint64_t s) { return streamSeed(s, 90000); }
std::uint64_t workstation(core::RunKind kind, std::uint64_t n, int next_id) {
  // Distinct multipliers keep a demonstration's start apart from a practice run's.
  return n * (kind == core::RunKind::Demo ? 7919 : 104729) + static_cast<std::uint64_t>(next_id);
}
}  // namespace seeds

std::vector<int> segmentPolicies(const core::RunRecord& run, int first, int last) {
  std::vector<int> out;
  for (int i = std::max(first, 0); i <= last && i < static_cast<int>(run.trace.size()); ++i) {
    const int j = run.trace[static_cast<std::size_t>(i)].selected;
    if (std::find(out.begin(), out.end(), j) == out.end()) out.push_back(j);
  }
  return out;
}

std::vector<Vec2> drivenPath(const Pose& start, const std::vector<core::Act>& actions, double dt) {
  std::vector<Vec2> path;
  path.reserve(actions.size() + 1);
  double x = start.x, y = start.y, th = start.theta;
  path.push_back({x, y});
  for (const core::Act& a : actions) {
    x += a[0] * std::cos(th) * dt, y += a[0] * std::sin(th) * dt, th += a[1] * dt;
    path.push_back({x, y});
  }
  return path;
}

Teaching::Teaching(const Arena& arena, TeachingState state) : arena_(&arena), s_(std::move(state)) {}

std::unique_ptr<Teaching> Teaching::onTrack(const std::string& track_path) { return onTrack(Track::load(track_path), track_path); }

std::unique_ptr<Teaching> Teaching::onTrack(Track track, std::string track_file) {
  auto arena = std::make_unique<Arena>(std::move(track), EpisodeConfig{}, std::move(track_file));
  const core::Session defaults;  // the default primitives and settings
  auto t = std::make_unique<Teaching>(*arena, TeachingState{core::Learner(defaults.primitives, defaults.config), {}});
  t->own_arena_ = std::move(arena);
  return t;
}

std::unique_ptr<Teaching> Teaching::open(const std::string& path) { return fromSession(core::loadSession(path), path); }

std::unique_ptr<Teaching> Teaching::fromSession(const core::Session& s, const std::string& source) {
  auto arena = std::make_unique<Arena>(Track::fromJson(s.track, source, {}, "/track"), EpisodeConfig{}, s.track_file);
  core::Learner l = core::learnerOf(s);
  l.update();
  auto t = std::make_unique<Teaching>(*arena, TeachingState{std::move(l), core::historyOf(s)});
  t->own_arena_ = std::move(arena);
  t->evaluations_ = s.evaluations;
  return t;
}

core::Session Teaching::image() const {
  core::Session s = core::sessionImage(s_.learner, s_.history, arena_->track().json(), arena_->trackFile());
  s.evaluations = evaluations_;
  return s;
}

core::PolicyId Teaching::policyFor(const core::CourseId& c) const {
  if (c.isFull()) return core::PolicyId::scaffold();
  const int j = s_.learner.indexOf(c.region());
  if (j < 0 || j >= s_.learner.primitiveCount())
    throw std::invalid_argument("the learner has no primitive \"" + c.region() + "\" to teach on that region");
  return core::PolicyId::dataset(j);
}

core::RunRecord& Teaching::record(int id, core::RunKind kind, core::PolicyId policy, const core::CourseId& c,
                                  std::uint64_t seed, const EpisodeResult& r) {
  core::RunRecord rec;
  rec.id = id, rec.kind = kind, rec.phase = policy.isScaffold() ? 2 : 1, rec.policy = s_.learner.policyName(policy);
  rec.course = c, rec.seed = seed, rec.outcome = r.outcome, rec.completion = r.metrics.completion;
  rec.duration = r.metrics.time, rec.speed_mean = r.metrics.speed_mean, rec.trace = r.trace;
  rec.recorded_at = now();
  return s_.history.add(std::move(rec));
}

const core::RunRecord& Teaching::keepDemonstration(const core::CourseId& c, std::uint64_t seed,
                                                   const EpisodeResult& episode, core::RouteCounts* added,
                                                   const Stretch* stretch) {
  const core::PolicyId into = policyFor(c);
  const int id = s_.history.takeId();
  const core::RouteCounts n = s_.learner.addDemonstration(episode.trace, into, id);
  if (added) *added = n;
  core::RunRecord& r = record(id, core::RunKind::Demo, into, c, seed, episode);
  if (stretch) r.stretch_run = stretch->run, r.stretch_step = stretch->first;
  return r;
}

const core::RunRecord& Teaching::demonstrate(const core::CourseId& c, std::uint64_t seed, Controller& hands,
                                             core::RouteCounts* added) {
  return keepDemonstration(c, seed, arena_->run(c, hands, seed), added);
}

Stretch Teaching::stretchOf(const core::RunRecord& run, int first, int last) const {
  const int n = static_cast<int>(run.trace.size());
  if (!run.full_trace || first < 0 || last < first || last >= n)
    throw std::invalid_argument("stretch [" + std::to_string(first) + ", " + std::to_string(last) + "] is not within run " +
                                std::to_string(run.id) + "'s " + std::to_string(n) + " steps");
  const Track& t = arena_->track();
  const Course c = arena_->course(run.course);
  // Arc lengths by projection near the progress the run had made (a course may pass near itself).
  const auto arcAt = [&](const core::TraceStep& st) {
    Track::Projection hint;
    const auto& sm = t.samples();
    const double guess = c.s_start + st.progress;
    hint.index = static_cast<std::size_t>(
        std::lower_bound(sm.begin(), sm.end(), guess, [](const TrackSample& a, double x) { return a.s < x; }) - sm.begin());
    hint.index = std::min(hint.index, sm.size() - 1);
    return t.project(st.x, st.y, &hint).s;
  };
  const core::TraceStep& a = run.trace[static_cast<std::size_t>(first)];
  const core::TraceStep& b = run.trace[static_cast<std::size_t>(last)];
  Stretch s;
  s.course = run.course;
  s.along.id = run.course;
  s.along.s_start = std::clamp(arcAt(a), c.s_start, c.s_end);
  s.along.s_end = std::min(c.s_end, std::max(arcAt(b), s.along.s_start + 0.5));
  s.start.pose = {a.x, a.y, a.theta};
  s.start.velocity = core::Act(a.z[0], a.z[1]);
  s.target = a.a;
  s.run = run.id, s.first = first, s.last = last;
  return s;
}

const core::RunRecord* Teaching::demonstrateStretch(const Stretch& s, std::uint64_t seed, Controller& hands,
                                                    core::RouteCounts* added, double* driven) {
  const EpisodeResult r = arena_->run(s.along, hands, seed, s.start);
  if (driven) *driven = r.metrics.time;
  if (added) *added = core::RouteCounts(static_cast<std::size_t>(s_.learner.datasetCount()), 0);
  if (r.outcome == core::Outcome::OffTrack) return nullptr;
  return &keepDemonstration(s.course, seed, r, added, &s);
}

const core::RunRecord& Teaching::practise(const core::CourseId& c, std::uint64_t seed) {
  return practise(policyFor(c), c, seed);
}

namespace {
void requireData(const core::Learner& l, core::PolicyId policy) {
  if (!l.hasData(policy))
    throw std::runtime_error(policy.isScaffold() ? "no dataset has data yet: demonstrate the primitives first"
                                                 : "the " + l.policyName(policy) + " primitive has no data yet: demonstrate it first");
}
}  // namespace

const core::RunRecord& Teaching::practise(core::PolicyId policy, const core::CourseId& c, std::uint64_t seed) {
  requireData(s_.learner, policy);
  LearnedPolicy driver(s_.learner, policy);
  return recordPractice(policy, c, seed, arena_->run(c, driver, seed));
}

const core::RunRecord& Teaching::recordPractice(core::PolicyId policy, const core::CourseId& c, std::uint64_t seed,
                                                const EpisodeResult& r, core::RouteCounts* added) {
  requireData(s_.learner, policy);
  const int id = s_.history.takeId();
  std::vector<std::pair<int, core::Act>> driven;
  for (std::size_t i = 0; i < r.trace.size(); ++i)
    if (isTakeoverData(r.trace[i])) driven.emplace_back(static_cast<int>(i), r.trace[i].a);
  const core::RouteCounts n =
      s_.learner.addTeacherPoints(r.trace, driven, policy, {core::OriginKind::Intervention, -1, -1, id});
  if (added) *added = n;
  if (policy.isScaffold()) s_.history.phase = 2;
  return record(id, core::RunKind::Practice, policy, c, seed, r);
}

View Teaching::view(const core::RunRecord& run) const { return viewOf(run.trace, run.outcome, arena_->course(run.course)); }

core::RouteCounts Teaching::giveFeedback(const core::FeedbackItem& item, bool suggested) {
  core::RunRecord* r = s_.history.latestPractice();
  if (!r) throw std::runtime_error("no practice run to give feedback on");
  const core::RouteCounts added = s_.learner.applyFeedback(r->trace, item, r->phase, r->id);
  r->feedback.push_back({item, added, suggested, now()});
  return added;
}

core::RouteCounts Teaching::giveLabels(const std::vector<std::pair<int, core::Act>>& labels) {
  core::RunRecord* r = s_.history.latestPractice();
  if (!r) throw std::runtime_error("no practice run to label");
  core::PolicyId into = core::PolicyId::scaffold();
  if (r->phase == 1 && !s_.learner.policyNamed(r->policy, into))
    throw std::runtime_error("run " + std::to_string(r->id) + " names an unknown policy \"" + r->policy + "\"");
  return s_.learner.addTeacherPoints(r->trace, labels, r->phase == 1 ? into : core::PolicyId::scaffold(),
                                     {core::OriginKind::Label, -1, -1, r->id});
}

CorrectionPreview Teaching::preview(const core::RunRecord& run, const core::FeedbackItem& item) const {
  if (!run.full_trace) throw std::invalid_argument("run " + std::to_string(run.id) + " keeps only its path");
  CorrectionPreview p;
  p.corrected = s_.learner.correctedActions(run.trace, item);
  for (int i = item.first; i <= item.last; ++i) {
    p.executed.push_back(run.trace[static_cast<std::size_t>(i)].a);
    p.executed_mean += p.executed.back();
  }
  p.policies = segmentPolicies(run, item.first, item.last);
  for (const auto& a : p.corrected) p.corrected_mean += a;
  const double n = static_cast<double>(p.corrected.size());
  p.executed_mean /= n, p.corrected_mean /= n;
  const core::TraceStep& s0 = run.trace[static_cast<std::size_t>(item.first)];
  p.ghost = drivenPath({s0.x, s0.y, s0.theta}, p.corrected, arena_->episode().world.dt);
  return p;
}

std::size_t Teaching::deleteDemonstration(int id) {
  const core::RunRecord* r = s_.history.find(id);
  if (!r || r->kind != core::RunKind::Demo) throw std::invalid_argument("run " + std::to_string(id) + " is not a demonstration");
  const std::size_t n = s_.learner.removeDemonstration(id);
  s_.history.remove(id);
  return n;
}

std::size_t Teaching::takeBackFeedback(int run) {
  core::RunRecord* r = s_.history.find(run);
  if (!r || r->feedback.empty()) throw std::invalid_argument("run " + std::to_string(run) + " has no feedback to take back");
  r->feedback.clear();
  return s_.learner.removeFeedback(run);
}

void Teaching::takeBack(core::Learner before, int run, int first_added, int end_added) {
  core::RunRecord* r = s_.history.find(run);
  if (!r) throw std::invalid_argument("takeBack: run #" + std::to_string(run) + " is not in the history");
  r->feedback.clear();
  for (int id = first_added; id < end_added; ++id) s_.history.remove(id);
  s_.learner = std::move(before);
}

}  // namespace scaffold::sim
