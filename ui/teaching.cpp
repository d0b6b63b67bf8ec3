#include "ui/teaching.h"

#include <stdexcept>

#include "core/selection.h"
#include "sim/policy.h"

namespace scaffold::ui {

std::unique_ptr<Teaching> Teaching::fromTrack(const std::string& track_path) {
  auto t = std::make_unique<Teaching>();
  t->track_ = std::make_unique<sim::Track>(sim::Track::load(track_path));
  t->session_.track = t->track_->json();
  t->session_.track_file = track_path;
  t->learner_ = std::make_unique<core::Learner>(t->session_.primitives, t->session_.config);
  core::storeLearner(*t->learner_, t->session_);
  t->camera_ = std::make_unique<sim::Camera>(*t->track_);
  return t;
}

std::unique_ptr<Teaching> Teaching::fromSession(const std::string& path) {
  auto t = std::make_unique<Teaching>();
  t->session_ = core::loadSession(path);
  t->track_ = std::make_unique<sim::Track>(sim::Track::fromJson(t->session_.track, path + " (track)"));
  t->learner_ = std::make_unique<core::Learner>(core::makeLearner(t->session_));
  t->camera_ = std::make_unique<sim::Camera>(*t->track_);
  return t;
}

sim::Course Teaching::course(const std::string& name) const { return sim::courseFor(*track_, name == "full" ? "" : name); }

int Teaching::coursePolicy(const std::string& name) const { return name == "full" ? -1 : learner_->indexOf(name); }

void Teaching::beginDemo(const std::string& c, std::uint64_t seed) {
  demo_course_ = c;
  demo_seed_ = seed;
  teleop_.reset();
  demo_ = std::make_unique<sim::Episode>(*track_, *camera_, course(c), seed);
}

std::size_t Teaching::keepDemo() {
  if (!demo_) return 0;
  const int id = session_.next_id++;
  std::size_t added = 0;
  const int j = coursePolicy(demo_course_);
  std::vector<std::vector<core::DataPoint>> add(static_cast<std::size_t>(learner_->datasetCount()));
  for (const auto& st : demo_->trace()) {
    int target = j;
    if (j < 0) {  // full track: route as FPS routes feedback
      const core::PolicyOutput o = learner_->scaffold(st.z);
      if (o.dataset < 0) continue;
      target = core::routeTarget(o.dataset, o.strong, learner_->primitiveCount(), 2);
    }
    add[static_cast<std::size_t>(target)].push_back({st.z, st.a, {core::OriginKind::Demo, -1, -1, id}});
    ++added;
  }
  std::vector<bool> touched(add.size(), false);
  for (std::size_t k = 0; k < add.size(); ++k)
    if (!add[k].empty()) learner_->addPoints(static_cast<int>(k), add[k]), touched[k] = true;
  core::RunRecord r;
  r.id = id, r.kind = "demo", r.phase = j < 0 ? 2 : 1, r.policy = j < 0 ? "scaffold" : demo_course_;
  r.region = demo_course_ == "full" ? "" : demo_course_;
  r.seed = demo_seed_, r.outcome = demo_->outcome();
  const sim::Metrics m = demo_->metrics();
  r.completion = m.completion, r.duration = m.time, r.speed_mean = m.speed_mean, r.trace = demo_->trace();
  session_.addRun(std::move(r));
  demo_.reset();
  rederive(touched);
  return added;
}

const core::RunRecord& Teaching::practice(const std::string& c, std::uint64_t seed) {
  const int j = coursePolicy(c);
  if (j >= 0 && learner_->dataset(j).empty())
    throw std::runtime_error("the " + c + " primitive has no data yet: demonstrate it first");
  bool any = false;
  for (int k = 0; k < learner_->datasetCount(); ++k) any = any || !learner_->dataset(k).empty();
  if (!any) throw std::runtime_error("no dataset has data yet: demonstrate the primitives first");
  sim::DatasetPolicy dp(*learner_, j);
  sim::ScaffoldPolicy sp(*learner_);
  sim::Controller& ctl = j < 0 ? static_cast<sim::Controller&>(sp) : static_cast<sim::Controller&>(dp);
  const sim::Course co = course(c);
  const auto res = sim::runEpisode(*track_, *camera_, co, ctl, seed);
  core::RunRecord r;
  r.id = session_.next_id++;
  r.kind = "practice", r.phase = j < 0 ? 2 : 1, r.policy = j < 0 ? "scaffold" : c, r.region = co.region, r.seed = seed;
  r.outcome = res.outcome, r.completion = res.metrics.completion, r.duration = res.metrics.time;
  r.speed_mean = res.metrics.speed_mean, r.trace = res.trace;
  if (j < 0) session_.phase = 2;
  session_.addRun(std::move(r));
  return session_.history.back();
}

core::RunRecord* Teaching::currentRun() {
  for (auto it = session_.history.rbegin(); it != session_.history.rend(); ++it)
    if (it->kind == "practice" && it->full_trace) return &*it;
  return nullptr;
}

core::RouteCounts Teaching::applyFeedback(const core::FeedbackItem& item) {
  core::RunRecord* r = currentRun();
  if (!r) throw std::runtime_error("no practice run to give feedback on");
  const core::RouteCounts added = learner_->applyFeedback(r->trace, item, r->phase, r->id);
  r->feedback.push_back({item, added});
  return added;
}

void Teaching::rederive(const std::vector<bool>& touched) {
  bool any = false;
  for (int j = 0; j < learner_->datasetCount(); ++j)
    if (touched[static_cast<std::size_t>(j)]) learner_->rederive(j), any = true;
  if (any) learner_->rederiveSelection();
  core::storeLearner(*learner_, session_);
}

void Teaching::rederiveAll() {
  learner_->rederiveAll();
  core::storeLearner(*learner_, session_);
}

Snapshot Teaching::snapshot() const {
  Snapshot s;
  for (int j = 0; j < learner_->datasetCount(); ++j)
    s.datasets.push_back(learner_->dataset(j)), s.bandwidths.push_back(learner_->bandwidth(j));
  s.selection = learner_->selectionBandwidth();
  s.history = session_.history;
  s.next_id = session_.next_id;
  s.phase = session_.phase;
  return s;
}

void Teaching::restore(const Snapshot& s) {
  for (int j = 0; j < learner_->datasetCount(); ++j) {
    learner_->setDataset(j, s.datasets[static_cast<std::size_t>(j)]);
    learner_->setBandwidth(j, s.bandwidths[static_cast<std::size_t>(j)]);
  }
  learner_->setSelectionBandwidth(s.selection);
  session_.history = s.history;
  session_.next_id = s.next_id;
  session_.phase = s.phase;
}

}  // namespace scaffold::ui
