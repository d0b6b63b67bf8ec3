// scaffold inspect: datasets, bandwidths and support thresholds of a session.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "app/cli_common.h"
#include "core/operators.h"

namespace scaffold::app {

namespace {
nlohmann::json vecJson(const core::InvBandwidth& s) {
  nlohmann::json a = nlohmann::json::array();
  for (int k = 0; k < core::kObsDim; ++k) a.push_back(s[k]);
  return a;
}
// A support value in its 9-character column: 4 decimals while that fits, else 3 significant
// digits with an exponent (fixed bandwidths of 1e100 give distances of 1e50, 50 digits long).
std::string supportColumn(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, std::fabs(x) < 1e4 ? "%9.4f" : "%9.3g", x);
  return buf;
}
}  // namespace

int cmdInspect(const QStringList& args) {
  QCommandLineParser p;
  p.addPositionalArgument("session", "Session file.");
  p.addOption({"json", "Print JSON."});
  if (!parseOrHelp(p, args, "Show each dataset's size, origins, inverse bandwidth and data-support thresholds.", {1, {}}))
    return kExitOk;
  if (p.positionalArguments().size() != 1) throw UsageError("give one SESSION file");
  const std::string path = str(p.positionalArguments()[0]);
  const core::Session s = loadSessionOrThrow(path);
  const core::Learner l = derivedLearner(s);
  nlohmann::json out = {{"session", path}, {"track", trackOf(s, path).name()}, {"phase", s.phase},
                        {"runs", s.history.size()}, {"selection_inv_bandwidth", vecJson(l.selectionBandwidth().s)}};
  // What origins.operators counts, by index: the operators' names (the paper's Table 1).
  nlohmann::json names = nlohmann::json::array();
  for (const auto& o : core::operatorTable()) names.push_back(o.name);
  out["operator_names"] = names;
  nlohmann::json ds = nlohmann::json::array();
  for (int j = 0; j < l.datasetCount(); ++j) {
    const auto& sup = l.support(j);
    for (double v : {sup.lambda, sup.bin_width, sup.mu, sup.sigma})
      if (!std::isfinite(v)) throw std::runtime_error("a support value of " + l.dataset(j).name + " is not finite");
    const auto b = core::breakdown(l.dataset(j));
    nlohmann::json th = nlohmann::json::object();
    for (double k : sup.kappas) {
      char key[32];
      std::snprintf(key, sizeof key, "%g", k);
      th[key] = sup.threshold(k);
    }
    ds.push_back({{"name", l.dataset(j).name},
                  {"size", l.dataset(j).size()},
                  {"origins", {{"demo", b.demo}, {"credit", b.credit}, {"operators", b.op}, {"label", b.label},
                               {"intervention", b.intervention}}},
                  {"inv_bandwidth", vecJson(l.bandwidth(j).s)},
                  {"bandwidth_fixed", l.bandwidth(j).fixed},
                  {"support", {{"lambda", sup.lambda}, {"bin_width", sup.bin_width}, {"mu", sup.mu}, {"sigma", sup.sigma},
                               {"strong_kappa", sup.strong_kappa}, {"thresholds", th}}}});
  }
  out["datasets"] = ds;
  // The feedback given: how much, how much of it the teacher's suggestions taken as suggested,
  // and when (the window's UTC stamps; none in sessions of the scripted teacher).
  std::size_t items = 0, runs_with = 0, suggested = 0;
  std::string first_at, last_at;
  for (const auto& r : s.history) {
    runs_with += !r.feedback.empty();
    for (const auto& f : r.feedback) {
      ++items, suggested += f.suggested;
      if (!f.given_at.empty() && (first_at.empty() || f.given_at < first_at)) first_at = f.given_at;
      if (!f.given_at.empty() && f.given_at > last_at) last_at = f.given_at;
    }
  }
  out["feedback"] = {{"items", items}, {"runs", runs_with}, {"suggested", suggested},
                     {"first_given_at", first_at.empty() ? nlohmann::json(nullptr) : nlohmann::json(first_at)},
                     {"last_given_at", last_at.empty() ? nlohmann::json(nullptr) : nlohmann::json(last_at)}};
  nlohmann::json evals = nlohmann::json::array();
  for (const auto& e : s.evaluations) evals.push_back(core::evaluationJson(e));
  out["evaluations"] = evals;
  if (p.isSet("json")) {
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::printf("%s: track %s, phase %d, %zu runs in history\n", path.c_str(), trackOf(s, path).name().c_str(), s.phase,
              s.history.size());
  std::printf("%-20s %7s %9s %9s %9s  inverse bandwidth\n", "dataset", "points", "mu", "sigma", "tau(5)");
  for (int j = 0; j < l.datasetCount(); ++j) {
    const auto& sup = l.support(j);
    const auto& bw = l.bandwidth(j).s;
    std::printf("%-20s %7zu %s %s %s  %.3g %.3g %.3g %.3g %.3g %.3g\n", l.dataset(j).name.c_str(), l.dataset(j).size(),
                supportColumn(sup.mu).c_str(), supportColumn(sup.sigma).c_str(),
                supportColumn(sup.threshold(sup.strong_kappa)).c_str(), bw[0], bw[1], bw[2], bw[3], bw[4], bw[5]);
  }
  // Where each dataset's points came from: demonstrations, credit, each advice-operator (by
  // id, as the Feedback dock lists them), DAgger's labels, take-overs.
  std::printf("\n%-20s origins of the points\n", "dataset");
  for (int j = 0; j < l.datasetCount(); ++j) {
    const auto b = core::breakdown(l.dataset(j));
    std::string o;
    const auto add = [&o](const std::string& what, std::size_t n) {
      if (n) o += (o.empty() ? "" : " · ") + what + " " + std::to_string(n);
    };
    add("demonstrated", b.demo);
    add("credit", b.credit);
    for (std::size_t k = 0; k < b.op.size(); ++k) add("operator " + std::to_string(k), b.op[k]);
    add("labelled", b.label);
    add("taken over", b.intervention);
    std::printf("%-20s %s\n", l.dataset(j).name.c_str(), o.empty() ? "(empty)" : o.c_str());
  }
  std::printf("\nfeedback: %zu item%s on %zu run%s, %zu of them the teacher's suggestions taken as suggested", items,
              items == 1 ? "" : "s", runs_with, runs_with == 1 ? "" : "s", suggested);
  if (!first_at.empty()) std::printf("; given from %s to %s (UTC)", first_at.c_str(), last_at.c_str());
  std::printf("\n(export --format feedback lists every item)\n");
  // The evaluations taken in the window (its Evaluate table), in order.
  if (!s.evaluations.empty())
    std::printf("\n%zu evaluation%s: complete/N, completion %% mean, speed m/s mean\n", s.evaluations.size(),
                s.evaluations.size() == 1 ? "" : "s");
  for (const auto& e : s.evaluations)
    std::printf("%d/%d %6.1f %5.2f  %s\n", e.summary.complete, e.summary.runs, e.summary.completion_mean,
                e.summary.speed_mean, e.label.c_str());
  return kExitOk;
}

}  // namespace scaffold::app
