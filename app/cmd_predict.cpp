// scaffold predict: actions for observations read as CSV on stdin.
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
                   "nn_distance,strongly_supported,selected for each."))
    return kExitOk;
  if (p.positionalArguments().size() != 1) throw UsageError("give one SESSION file");
  const core::Session s = loadSessionOrThrow(str(p.positionalArguments()[0]));
  const core::Learner l = derivedLearner(s);
  const core::PolicyId policy = policyOption(p, l);
  core::CsvTable t;
  try {
    t = core::readCsv(std::cin, "stdin", 6, {"v", "omega", "a", "b", "c", "d"});
  } catch (const core::CsvError& e) {
    throw UsageError(e.what());
  }
  std::printf("target_v,target_omega,nn_distance,strongly_supported,selected\n");
  for (const auto& r : t.rows) {
    core::Obs z;
    for (int k = 0; k < core::kObsDim; ++k) z[k] = r[static_cast<std::size_t>(k)];
    const core::PolicyOutput o = l.predict(policy, z);
    std::printf("%.10g,%.10g,%.10g,%d,%s\n", o.a[0], o.a[1], o.nn_distance, o.strong ? 1 : 0,
                l.dataset(o.selected).name.c_str());
  }
  return kExitOk;
}

}  // namespace scaffold::app
