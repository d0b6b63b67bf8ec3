#include "app/report.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/report_figures.h"
#include "app/report_methods.h"
#include "core/atomic_file.h"
#include "core/atomic_folder.h"

namespace scaffold::app {

namespace {

// The paper's figures (Tables 3-6).
struct PaperPrim {
  const char* name;
  double comp, comp_sd, speed, speed_sd, eff, eff_sd;  // eff < 0: none
};
const std::map<std::string, PaperPrim> kPaperPrim = {
    {"PD_I.left", {"Baseline, left", 99.2, 1.3, 1.0, 0.0, 2.8, 0.0}},
    {"PF_F.left", {"Feedback, left", 91.3, 19.3, 1.5, 0.4, 1.8, 0.4}},
    {"PD_F.left", {"More Demo, left", 43.8, 8.2, 0.6, 0.0, -1, 0}},
    {"PD_I.straight", {"Baseline, straight", 100.0, 0.0, 0.6, 0.0, 5.7, 0.1}},
    {"PF_F.straight", {"Feedback, straight", 100.0, 0.0, 2.7, 0.1, 1.3, 0.0}},
    {"PD_F.straight", {"More Demo, straight", 100.0, 0.0, 1.7, 0.3, 3.1, 0.6}},
    {"PD_I.right", {"Baseline, right", 48.0, 1.4, 0.6, 0.0, -1, 0}},
    {"PF_F.right", {"Feedback, right", 97.6, 12.0, 1.7, 0.0, 1.9, 0.1}},
    {"PD_F.right", {"More Demo, right", 51.8, 8.5, 0.7, 0.0, -1, 0}},
};
struct PaperFull {
  const char* name;
  double comp, comp_sd, speed, speed_sd, vmax, vmax_sd, rot, rot_sd;
};
const std::map<std::string, PaperFull> kPaperFull = {
    {"SF_I", {"Feedback Initial", 6.3, 1.7, 0.4, 0.2, 1.5, 0.4, 0.9, 0.3}},
    {"SF_STAR", {"Feedback*", 63.3, 28.5, 2.2, 0.2, 3.0, 0.2, 2.1, 0.2}},
    {"SF_F", {"Feedback Final", 97.5, 7.9, 2.3, 0.0, 3.1, 0.0, 2.6, 0.1}},
    {"SD_I", {"Demo Initial", 5.9, 0.2, 0.6, 0.0, 0.7, 0.1, 0.1, 0.1}},
    {"SD_F", {"Demo Final", 13.7, 2.4, 1.0, 0.1, 1.5, 0.6, 1.0, 0.2}},
};
const std::map<std::string, std::pair<int, int>> kPaperDev = {
    {"PF_F.left", {8, 252}},   {"PF_F.straight", {27, 426}}, {"PF_F.right", {23, 561}}, {"PD_F.left", {12, 965}},
    {"PD_F.straight", {36, 1630}}, {"PD_F.right", {36, 2846}}, {"SF_F", {159, 4503}}, {"SF_STAR", {74, 2448}},
    {"SD_F", {74, 8520}}};

std::string pm(double m, double s, int prec = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f ± %.*f", prec, m, prec, s);
  return buf;
}
std::string pm(double m) {  // a mean without a spread (one value)
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", m);
  return buf;
}


}  // namespace

nlohmann::json resultsJson(const ReportInput& in) {
  nlohmann::json pol = nlohmann::json::object();
  for (const auto& e : in.res.evaluations) {
    nlohmann::json p = core::evalSummaryJson(e.summary);
    p.update({{"course", e.course}, {"track", e.track}, {"max_curvature", e.max_curvature}});
    pol[e.name] = std::move(p);
  }
  nlohmann::json dev = nlohmann::json::object();
  for (const auto& [name, d] : in.res.development)
    dev[name] = {{"practice_runs", d.practice_runs}, {"datapoints", d.datapoints}, {"stop_reason", d.stop_reason},
                 {"teacher", effortJson(d.effort, in.cfg.effort)}};
  nlohmann::json curve = nlohmann::json::array();
  for (const auto& c : in.res.learning_curve)
    curve.push_back({{"practice_runs", c.practice_runs}, {"completion_mean", c.summary.completion_mean},
                     {"completion_std", c.summary.completion_std}, {"speed_mean", c.summary.speed_mean}});
  return {{"seed", in.cfg.seed}, {"track", in.track.name()}, {"quick", in.cfg.quick}, {"policies", pol},
          {"development", dev}, {"learning_curve", curve}, {"methods", methodsJson(in.res, in.cfg.effort, in.cfg.coach)},
          {"effort_model", effortModelJson(in.cfg.effort)}, {"teacher_settings", teacherSettingsJson(in.cfg.teacher)}};
}

std::string orderingText(double demo_final, double feedback_star, double feedback_final) {
  // A tie of Feedback* and Feedback Final (both at 100 %, or FPS stopped first, so that Feedback*
  // is Feedback Final) is said as a tie: "does not hold" read as if Feedback* were ahead.
  if (!(demo_final < feedback_star)) return "does not hold";
  if (feedback_star < feedback_final) return "holds";
  if (feedback_star == feedback_final) return "holds but for a tie: Feedback* completes as much as Feedback Final";
  return "does not hold";
}

std::string reportMarkdown(const ReportInput& in) {
  const auto& r = in.res;
  std::ostringstream o;
  o << "# Reproduction of Argall, Browning & Veloso (2011)\n\n";
  std::error_code ec;
  std::string shown = std::filesystem::relative(in.track_path, std::filesystem::current_path(), ec).string();
  if (ec || shown.empty() || shown.rfind("..", 0) == 0) shown = in.track_path;
  o << "Track `" << in.track.name() << "` (" << shown << "), seed " << in.cfg.seed
    << (in.cfg.quick ? ", **quick mode** (few practice runs, " : ", full protocol (")
    << in.cfg.eval_runs << " evaluation executions per policy). Teacher: the scripted teacher (docs/teacher.md"
    << [&] {
         const std::string changed = teacherChangesText(teacherSettingsJson(in.cfg.teacher));
         return changed.empty() ? std::string() : ", with " + changed;
       }()
    << "); the paper's teacher was its first author. Figures are as they came out.\n\n";
  o << "## Table 3: primitive policies on their regions\n\n";
  o << "| policy | completion % (ours) | paper | speed mean m/s (ours) | paper | efficiency s (ours) | paper |\n";
  o << "|---|---|---|---|---|---|---|\n";
  for (const std::string& p : sim::kPrimitives)
    for (const char* set : {"PD_I", "PF_F", "PD_F"}) {
      const std::string key = std::string(set) + "." + p;
      const auto* e = r.evaluation(key);
      if (!e) continue;
      const auto& pp = kPaperPrim.at(key);
      const auto& s = e->summary;
      o << "| " << pp.name << " (" << key << ") | " << pm(s.completion_mean, s.completion_std) << " | "
        << pm(pp.comp, pp.comp_sd) << " | " << pm(s.speed_mean, s.speed_mean_std) << " | " << pm(pp.speed, pp.speed_sd)
        << " | " << (!s.efficiency_mean  ? std::string("–")
                   : s.efficiency_std ? pm(*s.efficiency_mean, *s.efficiency_std)
                                      : pm(*s.efficiency_mean) + " (1 run)") << " | "
        << (pp.eff >= 0 ? pm(pp.eff, pp.eff_sd) : "–") << " |\n";
    }
  o << "\n## Table 4: practice runs and new datapoints, primitives\n\n";
  o << "| | Feedback right | straight | left | total | More Demo right | straight | left | total |\n|---|---|---|---|---|---|---|---|---|\n";
  for (int row = 0; row < 2; ++row) {
    o << (row == 0 ? "| practice runs (ours)" : "| new datapoints (ours)");
    for (const char* set : {"PF_F", "PD_F"}) {
      long total = 0;
      for (const char* p : {"right", "straight", "left"}) {
        const auto& d = r.development.at(std::string(set) + "." + p);
        const long v = row == 0 ? d.practice_runs : static_cast<long>(d.datapoints);
        total += v;
        o << " | " << v;
      }
      o << " | " << total;
    }
    o << " |\n" << (row == 0 ? "| practice runs (paper) | 23 | 27 | 8 | 58 | 36 | 36 | 12 | 84 |\n"
                             : "| new datapoints (paper) | 561 | 426 | 252 | 1239 | 2846 | 1630 | 965 | 5441 |\n");
  }
  o << "\n## Table 5: scaffolded policies on the full track\n\n";
  o << "| policy | completion % (ours) | paper | speed mean (ours) | paper | speed max (ours) | paper | rot. max rad/s (ours) | paper |\n";
  o << "|---|---|---|---|---|---|---|---|---|\n";
  for (const char* k : {"SF_I", "SF_STAR", "SF_F", "SD_I", "SD_STAR", "SD_F"}) {
    const auto* e = r.evaluation(k);
    const auto& s = e->summary;
    const auto it = kPaperFull.find(k);
    const std::string name = it != kPaperFull.end() ? it->second.name : std::string("Demo* (equal practice)");
    const auto paper = [&](double PaperFull::*m, double PaperFull::*sd) {
      return it != kPaperFull.end() ? pm(it->second.*m, it->second.*sd) : std::string("–");
    };
    o << "| " << name << " (" << k << ") | " << pm(s.completion_mean, s.completion_std) << " | "
      << paper(&PaperFull::comp, &PaperFull::comp_sd) << " | " << pm(s.speed_mean, s.speed_mean_std) << " | "
      << paper(&PaperFull::speed, &PaperFull::speed_sd) << " | " << pm(s.speed_max, s.speed_max_std) << " | "
      << paper(&PaperFull::vmax, &PaperFull::vmax_sd) << " | " << pm(s.rot_max, s.rot_max_std) << " | "
      << paper(&PaperFull::rot, &PaperFull::rot_sd) << " |\n";
  }
  o << "\nSF_STAR and SD_STAR are both arms after the same number of practice runs n* (the smaller of the two "
       "arms' counts), rebuilt from each arm's datasets and bandwidths as they were after n* runs.\n";
  o << "\n## Table 6: practice runs and datapoints, scaffolded policies\n\n"
       "| | Feedback Final | Feedback* | Demo* | Demo Final |\n|---|---|---|---|---|\n";
  o << "| practice runs (ours) | " << r.development.at("SF_F").practice_runs << " | " << r.development.at("SF_STAR").practice_runs
    << " | " << r.development.at("SD_STAR").practice_runs << " | " << r.development.at("SD_F").practice_runs
    << " |\n| practice runs (paper) | 159 | 74 | – | 74 |\n";
  o << "| datapoints (ours) | " << r.development.at("SF_F").datapoints << " | " << r.development.at("SF_STAR").datapoints << " | "
    << r.development.at("SD_STAR").datapoints << " | " << r.development.at("SD_F").datapoints
    << " |\n| datapoints (paper) | 4503 | 2448 | – | 8520 |\n\n";
  bool any_gen = false;
  for (const auto& e : r.evaluations)
    if (e.name.rfind("SF_F@", 0) == 0) {
      if (!any_gen) {
        char train[120];
        std::snprintf(train, sizeof train, "The training track's sharpest turn has a radius of %.2f m.",
                      in.track.maxCurvature() > 0 ? 1 / in.track.maxCurvature() : 0.0);
        o << "## Generalisation: SF_F on other tracks, no further teaching\n\n" << train
          << "\n\n| track | sharpest turn radius m | completion % | speed mean m/s | complete |\n|---|---|---|---|---|\n";
      }
      any_gen = true;
      char radius[32];
      std::snprintf(radius, sizeof radius, "%.2f", e.max_curvature > 0 ? 1 / e.max_curvature : 0.0);
      o << "| " << e.track << " | " << radius << " | " << pm(e.summary.completion_mean, e.summary.completion_std) << " | "
        << pm(e.summary.speed_mean, e.summary.speed_mean_std, 2) << " | " << e.summary.complete << "/" << e.summary.runs << " |\n";
    }
  if (any_gen) o << "\n";
  o << methodsMarkdown(r, in.cfg.effort);
  o << "Stop reasons: ";
  bool first = true;
  for (const auto& [name, d] : r.development)
    if (!d.stop_reason.empty()) o << (first ? "" : ", ") << name << " " << d.stop_reason, first = false;
  o << ".\n\n" << reportFiguresMarkdown(in);
  // A reading generated from the figures: every statement is a comparison of numbers above.
  o << "## Reading\n\n";
  const auto& sff = r.evaluation("SF_F")->summary;
  const auto& star = r.evaluation("SF_STAR")->summary;
  const auto& sdf = r.evaluation("SD_F")->summary;
  const auto& sfi = r.evaluation("SF_I")->summary;
  const auto& dF = r.development.at("SF_F");
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "- Goal (SF_F completion >= 97.5%%, mean speed >= 2.3 m/s, <= 159 practice runs, <= 4503 datapoints): "
                "completion %.1f%% (%s), speed %.2f m/s (%s), %d runs (%s), %zu points (%s).\n",
                sff.completion_mean, sff.completion_mean >= 97.5 ? "met" : "not met", sff.speed_mean,
                sff.speed_mean >= 2.3 ? "met" : "not met", dF.practice_runs, dF.practice_runs <= 159 ? "met" : "not met",
                dF.datapoints, dF.datapoints <= 4503 ? "met" : "not met");
  o << buf;
  const auto& sdstar = r.evaluation("SD_STAR")->summary;
  std::snprintf(buf, sizeof buf, "- At equal practice (%d runs): Demo* %.1f%% vs Feedback* %.1f%% — %s; datapoints %zu vs %zu (ratio %.2f; paper 8520 / 4503 = 1.89 at their final counts).\n",
                r.development.at("SF_STAR").practice_runs, sdstar.completion_mean, star.completion_mean,
                sdstar.completion_mean < star.completion_mean ? "feedback ahead" : "feedback not ahead",
                r.development.at("SD_STAR").datapoints, r.development.at("SF_STAR").datapoints,
                static_cast<double>(r.development.at("SD_STAR").datapoints) /
                    static_cast<double>(std::max<std::size_t>(1, r.development.at("SF_STAR").datapoints)));
  o << buf;
  std::snprintf(buf, sizeof buf, "- Ordering Demo Final < Feedback* < Feedback Final in completion: %.1f, %.1f, %.1f — %s.\n",
                sdf.completion_mean, star.completion_mean, sff.completion_mean,
                orderingText(sdf.completion_mean, star.completion_mean, sff.completion_mean).c_str());
  o << buf;
  std::snprintf(buf, sizeof buf, "- Feedback on the full track %s completion over the initial scaffolded policy (SF_I %.1f%% -> SF_F %.1f%%); the paper went from 6.3%% to 97.5%%.\n",
                sff.completion_mean > sfi.completion_mean ? "raised" : "did not raise", sfi.completion_mean, sff.completion_mean);
  o << buf;
  for (const std::string& p : sim::kPrimitives) {
    const auto& b = r.evaluation(std::string("PD_I.") + p)->summary;
    const auto& f = r.evaluation(std::string("PF_F.") + p)->summary;
    const auto& m = r.evaluation(std::string("PD_F.") + p)->summary;
    std::snprintf(buf, sizeof buf,
                  "- %s: feedback changed speed %.2f -> %.2f m/s and completion %.1f -> %.1f%%; more demonstrations gave %.2f m/s and %.1f%%.\n",
                  p.c_str(), b.speed_mean, f.speed_mean, b.completion_mean, f.completion_mean, m.speed_mean,
                  m.completion_mean);
    o << buf;
  }
  o << "- Differences from the paper have known sources: the teacher is a script with fixed rules, not the author; "
       "our track, camera and features are our own reconstruction of the paper's; the paper's teacher decided "
       "segment lengths and operators by eye.\n";
  return o.str();
}

const std::vector<std::string>& outputNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"results.json",       "report.md",    "evaluations.csv",  "learning_curve.csv",
                                  "methods_curve.csv", "session.json", "session_demo.json",
                                  "session_dagger.json", "session_hgdagger.json", "session_coach.json"};
    for (const auto& f : reportFigureStems()) n.push_back(f + ".png"), n.push_back(f + ".svg");
    return n;
  }();
  return names;
}

void writeStagedOutputs(const ReportInput& in, const core::StagedFolder& folder) {
  // A failure is named in the folder asked for (a full disk read ".rep.scaffold-tmp-E2RRr4/...").
  folder.writeInto([&] { writeOutputs(in, folder.path()); });
}

void writeOutputs(const ReportInput& in, const std::string& dir) {
  namespace fs = std::filesystem;
  const auto& r = in.res;
  const auto path = [&](const std::string& f) { return (fs::path(dir) / f).string(); };
  core::writeFileAtomic(path("results.json"), resultsJson(in).dump(2) + "\n");
  core::writeFileAtomic(path("report.md"), reportMarkdown(in));
  // Every evaluation run.
  std::ostringstream csv;
  csv << "policy,course,run,seed,outcome,completion,speed_mean,speed_max,rot_max,time,steps\n";
  csv.precision(17);  // every value reads back exactly: results.json's means are these rows' means
  for (const auto& e : r.evaluations)
    for (const auto& run : e.runs)
      csv << e.name << "," << e.course << "," << run.index << "," << run.seed << "," << core::outcomeName(run.outcome) << ","
          << run.metrics.completion << "," << run.metrics.speed_mean << "," << run.metrics.speed_max << ","
          << run.metrics.rot_max << "," << run.metrics.time << "," << run.metrics.steps << "\n";
  core::writeFileAtomic(path("evaluations.csv"), csv.str());
  std::ostringstream lc;
  lc << "practice_runs,completion_mean,completion_std,speed_mean\n";
  for (const auto& c : r.learning_curve)
    lc << c.practice_runs << "," << c.summary.completion_mean << "," << c.summary.completion_std << "," << c.summary.speed_mean << "\n";
  core::writeFileAtomic(path("learning_curve.csv"), lc.str());
  core::writeFileAtomic(path("methods_curve.csv"), methodsCurveCsv(r, in.cfg.effort));
  core::Session fps = r.session, md = r.demo_session;
  fps.track_file = md.track_file = in.track_path;
  core::saveSession(path("session.json"), fps);
  core::saveSession(path("session_demo.json"), md);
  for (auto [m, s] : r.method_sessions) {
    s.track_file = in.track_path;
    core::saveSession(path("session_" + sim::methodName(m) + ".json"), s);
  }

  writeReportFigures(in, dir);
}

}  // namespace scaffold::app
