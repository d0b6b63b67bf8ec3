// scaffold predict: actions for observations read as CSV on stdin.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli_common.h"
#include "core/csv.h"

namespace scaffold::app {

int cmdPredict(const QStringList& args) {
  QCommandLineParser p;
  p.addPositionalArgument("session", "Session file.");
  p.addOption({"policy", "Dataset name, or \"scaffold\" to select among all non-empty datasets (default).", "NAME"});
  if (!parseOrHelp(p, args,
                   "Read observations v,omega,a,b,c,d (CSV, optional header) on stdin; write target_v,target_omega,"
                   "nn_distance,strongly_supported,selected for each.", {1, {}}))
    return kExitOk;
  if (p.positionalArguments().size() != 1) throw UsageError("give one SESSION file");
  const core::Session s = loadSessionOrThrow(str(p.positionalArguments()[0]));
  const core::Learner l = derivedLearner(s);
  const core::PolicyId policy = policyOption(p, l);
  // Queries are checked like dataset values (core/input_limits.h), so every prediction is
  // finite; all are read before any is printed, so a bad line prints nothing.
  std::vector<double> queries;
  std::vector<std::size_t> lines;
  try {
    core::readCsvRows(std::cin, "stdin", 6, {"v", "omega", "a", "b", "c", "d"}, 10'000'000,
                      [&](const double* r, std::size_t line) {
                        queries.insert(queries.end(), r, r + core::kObsDim);
                        lines.push_back(line);
                      });
  } catch (const core::CsvError& e) {
    throw UsageError(e.what());
  }
  std::string out = "target_v,target_omega,nn_distance,strongly_supported,selected\n";
  char buf[256];
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const core::Obs z = Eigen::Map<const core::Obs>(queries.data() + i * core::kObsDim);
    const core::PolicyOutput o = l.predict(policy, z);
    if (!std::isfinite(o.a[0]) || !std::isfinite(o.a[1]) || !std::isfinite(o.nn_distance))
      throw std::runtime_error("stdin:" + std::to_string(lines[i]) + ": the prediction is not finite");
    // 17 significant digits, as the exports: each value reads back as the same double.
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%d,%s\n", o.a[0], o.a[1], o.nn_distance, o.strong ? 1 : 0,
                  l.dataset(o.selected).name.c_str());
    out += buf;
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return kExitOk;
}

}  // namespace scaffold::app
