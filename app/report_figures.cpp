#include "app/report_figures.h"

#include <filesystem>
#include <sstream>

#include "app/figures.h"

namespace scaffold::app {

namespace {

const sim::Summary& summary(const sim::ProtocolResult& r, const std::string& name) {
  if (const auto* e = r.evaluation(name)) return e->summary;
  throw std::logic_error("report figures: no evaluation " + name);
}


// Figs. 4 and 5: the primitives on their regions, grouped by region.
figures::BarChart primitives(const sim::ProtocolResult& r, bool speed) {
  figures::BarChart c;
  c.title = speed ? "Fig. 5: mean translational speed, primitive policies" : "Fig. 4: completion, primitive policies";
  c.x_title = "region";
  c.y.title = speed ? "speed (m/s)" : "completion (%)";
  c.y.percent = !speed;
  c.groups = {"left", "straight", "right"};
  const std::pair<const char*, const char*> sets[] = {
      {"PD_I", "Baseline (PD_I)"}, {"PF_F", "Feedback (PF_F)"}, {"PD_F", "More Demo (PD_F)"}};
  for (const auto& [set, name] : sets) {
    figures::BarSet b{name, {}, {}};
    for (const std::string& p : sim::kPrimitives) {
      const auto& s = summary(r, std::string(set) + "." + p);
      b.value.push_back(speed ? s.speed_mean : s.completion_mean);
      b.err.push_back(speed ? s.speed_mean_std : s.completion_std);
    }
    c.sets.push_back(b);
  }
  return c;
}

}  // namespace

const std::vector<std::string>& reportFigureStems() {
  static const std::vector<std::string> stems = {"fig3_selection",          "fig4_completion_primitives",
                                                 "fig5_speed_primitives",   "fig6_learning_curve",
                                                 "fig7_completion_scaffolded", "fig8_speed_scaffolded",
                                                 "fig9_methods_by_runs",    "fig10_methods_by_effort"};
  return stems;
}

std::string reportFiguresMarkdown(const ReportInput& in) {
  std::ostringstream o;
  o << "## Figures\n\n";
  if (!figures::writer()) {
    o << figures::kNotDrawn << ".\n\n";
    return o.str();
  }
  o << "Each as SVG (shown) and PNG beside it.\n\n";
  o << "![Fig. 4](fig4_completion_primitives.svg)\n![Fig. 5](fig5_speed_primitives.svg)\n"
       "![Fig. 6](fig6_learning_curve.svg)\n![Fig. 7](fig7_completion_scaffolded.svg)\n"
       "![Fig. 8](fig8_speed_scaffolded.svg)\n![Fig. 9](fig9_methods_by_runs.svg)\n"
       "![Fig. 10](fig10_methods_by_effort.svg)\n";
  if (!in.res.selection_runs.empty()) o << "![Fig. 3](fig3_selection.svg)\n";
  o << "\n";
  return o.str();
}

void writeReportFigures(const ReportInput& in, const std::string& dir) {
  figures::FigureWriter* w = figures::writer();
  if (!w) return;
  const auto& r = in.res;
  const auto stem = [&](const char* f) { return (std::filesystem::path(dir) / f).string(); };
  w->bars(primitives(r, false), stem("fig4_completion_primitives"), {});
  w->bars(primitives(r, true), stem("fig5_speed_primitives"), {});
  // Fig. 6: the learning curve, each point an evaluation of the policy after that many runs.
  figures::LineChart lc;
  lc.title = "Fig. 6: full-track completion during practice (FPS)";
  lc.x.title = "practice runs";
  lc.y.title = "completion (%)";
  lc.y.percent = true;
  figures::Series s{"", {}, {}, {}};
  for (const auto& c : r.learning_curve)
    s.x.push_back(c.practice_runs), s.y.push_back(c.summary.completion_mean), s.err.push_back(c.summary.completion_std);
  lc.series.push_back(s);
  w->line(lc, stem("fig6_learning_curve"), {});
  // Figs. 7 and 8: the full-track policies.
  const std::vector<std::pair<std::string, std::string>> full = {{"SF_I", "Feedback Initial"}, {"SF_STAR", "Feedback*"},
                                                                 {"SF_F", "Feedback Final"},   {"SD_I", "Demo Initial"},
                                                                 {"SD_F", "Demo Final"}};
  figures::BarChart c7;
  c7.title = "Fig. 7: completion, full-track policies";
  c7.y.title = "completion (%)";
  c7.y.percent = true;
  c7.sets = {{"", {}, {}}};
  figures::BarChart c8;
  c8.title = "Fig. 8: speeds, full-track policies";
  c8.y.title = "m/s, rad/s";
  c8.sets = {{"mean transl. (m/s)", {}, {}}, {"max transl. (m/s)", {}, {}}, {"max rot. (rad/s)", {}, {}}};
  for (const auto& [key, name] : full) {
    const auto& s = summary(r, key);
    c7.groups.push_back(name), c8.groups.push_back(name);
    c7.sets[0].value.push_back(s.completion_mean), c7.sets[0].err.push_back(s.completion_std);
    c8.sets[0].value.push_back(s.speed_mean), c8.sets[0].err.push_back(s.speed_mean_std);
    c8.sets[1].value.push_back(s.speed_max), c8.sets[1].err.push_back(s.speed_max_std);
    c8.sets[2].value.push_back(s.rot_max), c8.sets[2].err.push_back(s.rot_max_std);
  }
  w->bars(c7, stem("fig7_completion_scaffolded"), {});
  w->bars(c8, stem("fig8_speed_scaffolded"), {});
  // Figs. 9 and 10: every method's learning curve against full-track practice runs and
  // against the teacher's time (docs/methods.md).
  for (const bool effort : {false, true}) {
    figures::LineChart mc;
    mc.title = effort ? "Fig. 10: completion against teacher time, every method"
                      : "Fig. 9: completion during full-track practice, every method";
    mc.x.title = effort ? "teacher minutes (from the first demonstration)" : "full-track practice runs";
    mc.y.title = "completion (%)";
    mc.y.percent = true;
    for (const auto& m : r.methods) {
      figures::Series s{sim::methodName(m.method) + " (" + m.final_policy + ")", {}, {}, {}};
      for (const auto& c : m.curve)
        s.x.push_back(effort ? c.effort.seconds(in.cfg.effort) / 60.0 : c.practice_runs),
            s.y.push_back(c.summary.completion_mean);
      mc.series.push_back(s);
    }
    w->line(mc, stem(effort ? "fig10_methods_by_effort" : "fig9_methods_by_runs"), {});
  }
  // Fig. 3: primitive selection along five SF_F runs.
  if (!r.selection_runs.empty()) {
    figures::SelectionPanels p;
    p.title = "Fig. 3: primitive selection in SF_F runs A-E";
    p.track = &in.track;
    p.runs = r.selection_runs;
    for (std::size_t i = 0; i < p.runs.size(); ++i) p.run_names.push_back(std::string(1, static_cast<char>('A' + i % 26)));
    p.primitives = sim::kPrimitives;
    w->selection(p, stem("fig3_selection"), 300);
  }
}

}  // namespace scaffold::app
