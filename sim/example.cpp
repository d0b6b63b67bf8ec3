#include "sim/example.h"

#include <cstdio>

#include "sim/teaching.h"

namespace scaffold::sim {

core::Session teachExample(const Track& track, const std::string& track_file, const ExampleConfig& cfg,
                           const std::function<void(const std::string&)>& progress) {
  const Arena arena(track, EpisodeConfig{}, track_file);
  const Teacher teacher(arena.track(), cfg.teacher);
  const core::Session defaults;  // the default primitives and learner settings, as a new session has
  core::History h;
  h.keep_full_traces = cfg.keep_full_traces;
  Teaching t(arena, {core::Learner(defaults.primitives, defaults.config), std::move(h)});
  const auto say = [&](const core::RunRecord& r, std::size_t items) {
    if (!progress) return;
    char buf[160];
    std::snprintf(buf, sizeof buf, "#%d %s %s: %s, %.0f%%, %zu feedback item%s", r.id, core::runKindName(r.kind).c_str(),
                  r.course.name().c_str(), core::outcomeName(r.outcome).c_str(), r.completion, items, items == 1 ? "" : "s");
    progress(buf);
  };
  const auto& prims = t.learner().primitives();
  for (int j = 0; j < static_cast<int>(prims.size()); ++j) {
    const core::CourseId c = core::CourseId::region(prims[static_cast<std::size_t>(j)]);
    for (int k = 0; k < cfg.demos; ++k) {
      const std::uint64_t seed = seeds::demo(cfg.seed, j, k);
      Demonstrator hands(arena.track(), arena.course(c), seed, cfg.demonstrator);
      say(t.demonstrate(c, seed, hands), 0);
    }
    t.update(core::PolicyId::dataset(j));
  }
  // Practice with feedback: the teacher's critique of each run, then the re-derivation.
  const auto practise = [&](const core::CourseId& c, std::uint64_t seed) {
    const core::RunRecord& run = t.practise(c, seed);
    const auto items = teacher.critique(t.view(run));
    for (const auto& item : items) t.giveFeedback(item);
    say(*t.history().latestPractice(), items.size());
    t.update();
  };
  for (int j = 0; j < static_cast<int>(prims.size()); ++j)
    for (int i = 0; i < cfg.region_runs; ++i)
      practise(core::CourseId::region(prims[static_cast<std::size_t>(j)]), seeds::practice(cfg.seed, j, i));
  // The full track runs the scaffolded policy, whose selection the demonstrations alone (no
  // region practice) left stale.
  t.update();
  for (int i = 0; i < cfg.full_runs; ++i) practise(core::CourseId::full(), seeds::fullPractice(cfg.seed, i));
  // The last run is the newcomer's to correct.
  say(t.practise(core::CourseId::full(), seeds::fullPractice(cfg.seed, cfg.full_runs)), 0);
  return t.image();
}

}  // namespace scaffold::sim
