// scaffold export: one dataset as CSV (the default), every step of the runs as one long CSV
// (csv-runs), or the whole session in robomimic's HDF5 layout (robomimic). docs/export.md.
#include <algorithm>
#include <iostream>

#include "app/cli_common.h"
#include "app/export_csv_runs.h"
#include "app/export_feedback_csv.h"
#include "app/export_robomimic.h"
#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/json_util.h"

namespace scaffold::app {

namespace {
void writeOut(const QCommandLineParser& p, const std::string& text) {
  if (p.isSet("out")) core::writeFileAtomic(str(p.value("out")), text);
  else std::cout << text;
}
}  // namespace

int cmdExport(const QStringList& args) {
  QCommandLineParser p;
  p.addPositionalArgument("session", "Session file.");
  p.addOption({"format",
               "csv (one dataset: v,omega,a,b,c,d,target_v,target_omega; the default), csv-runs (one row per step "
               "of every run with a full trace), feedback (one row per feedback item: where, what, points, whether "
               "it was a suggestion, when) or robomimic (HDF5, docs/export.md).",
               "FORMAT"});
  p.addOption({"dataset", "Dataset name (--format csv).", "NAME"});
  p.addOption({"out", "File to write (default for the CSV formats: stdout; required for robomimic).", "FILE"});
  if (!parseOrHelp(p, args,
                   "Export a session: one dataset as CSV, every step of its runs as CSV, or the whole session as "
                   "robomimic-layout HDF5.", {1, {}}))
    return kExitOk;
  if (p.positionalArguments().size() != 1) throw UsageError("give one SESSION file");
  const std::string format = p.isSet("format") ? str(p.value("format")) : "csv";
  if (format != "csv" && format != "csv-runs" && format != "feedback" && format != "robomimic")
    throw UsageError("unknown --format \"" + format + "\": use csv, csv-runs, feedback or robomimic");
  if (format != "csv" && p.isSet("dataset"))
    throw UsageError("--dataset is for --format csv; --format " + format + " writes every run");
  const std::string out = format == "robomimic" ? required(p, "out") : "";
  const std::string path = str(p.positionalArguments()[0]);
  if (p.isSet("out")) core::checkSaveTarget(str(p.value("out")), {path});  // before the session is read
  const core::Session s = loadSessionOrThrow(path);
  if (format == "csv") {
    const std::string name = required(p, "dataset");
    const core::Learner l(s.primitives, s.config);  // names only; no derivation needed
    const int j = datasetIndexOrThrow(l, name);
    writeOut(p, core::datasetToCsv(s.datasets.at(static_cast<std::size_t>(j))));
  } else if (format == "feedback") {
    writeOut(p, feedbackCsv(s));
  } else if (format == "csv-runs") {
    std::string text;
    try {
      text = csvRuns(s);
    } catch (const std::invalid_argument& e) {
      throw UsageError(path + ": " + e.what());
    }
    writeOut(p, text);
    // Said as the robomimic export says it: a run that keeps only its path has no steps here.
    const auto without = std::count_if(s.history.begin(), s.history.end(), [](const core::RunRecord& r) { return !r.full_trace; });
    if (without > 0)
      std::cerr << "note: " << without << " of " << s.history.size()
                << " runs keep only their path and were left out (a session keeps the full trace of its latest runs; "
                   "`example`, `reproduce` and `sweep` keep more with --keep-traces)\n";
  } else {
    const RobomimicSummary sum = writeRobomimic(out, s);
    std::cerr << "wrote " << core::lineForTerminal(out) << ": " << sum.demos << " demos, " << sum.steps << " steps";
    if (!sum.left_out.empty())
      std::cerr << "; " << sum.left_out.size()
                << " runs keep only their path and were left out (data attribute runs_without_full_trace; `example`, "
                   "`reproduce` and `sweep` keep more with --keep-traces)";
    std::cerr << "\n";
  }
  return kExitOk;
}

}  // namespace scaffold::app
