// scaffold export: one dataset as CSV.
#include <iostream>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/csv.h"

namespace scaffold::app {

int cmdExport(const QStringList& args) {
  QCommandLineParser p;
  p.addPositionalArgument("session", "Session file.");
  p.addOption({"dataset", "Dataset name.", "NAME"});
  p.addOption({"out", "CSV file to write (default: stdout).", "FILE"});
  if (!parseOrHelp(p, args, "Write one dataset as CSV (v,omega,a,b,c,d,target_v,target_omega).")) return kExitOk;
  if (p.positionalArguments().size() != 1) throw UsageError("give one SESSION file");
  const core::Session s = loadSessionOrThrow(str(p.positionalArguments()[0]));
  const std::string name = required(p, "dataset");
  const core::Learner l(s.primitives, s.config);  // names only; no derivation needed
  const int j = datasetIndexOrThrow(l, name);
  const std::string csv = core::datasetToCsv(s.datasets.at(static_cast<std::size_t>(j)));
  if (p.isSet("out")) core::writeFileAtomic(str(p.value("out")), csv);
  else std::cout << csv;
  return kExitOk;
}

}  // namespace scaffold::app
