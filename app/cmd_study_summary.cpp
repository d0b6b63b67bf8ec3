// scaffold study-summary: one CSV row per study log (docs/workstation.md, "Study logs").
#include <sys/stat.h>

#include <iostream>
#include <set>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/input_file.h"
#include "core/json_util.h"
#include "core/study_summary.h"

namespace scaffold::app {

namespace {
// A participant's log grows by a few MB an hour of teaching; a day of it stays far below.
constexpr std::size_t kMaxStudyLogBytes = std::size_t(1) << 30;
}  // namespace

int cmdStudySummary(const QStringList& args) {
  QCommandLineParser p;
  p.addPositionalArgument("logs", "Study logs (scaffold --study-log LOG.jsonl), one row each.", "LOG.jsonl...");
  p.addOption({"out", "CSV file to write (default: standard output).", "FILE.csv"});
  if (!parseOrHelp(p, args,
                   "Summarise study logs: per log, the time in the window and teaching, and the counts of "
                   "demonstrations, keys, practice runs, feedback, suggestions, undos and saves.",
                   {1'000'000, {}}))
    return kExitOk;
  const QStringList logs = p.positionalArguments();
  if (logs.isEmpty()) throw UsageError("give one or more LOG.jsonl files");
  std::vector<std::string> inputs;
  for (const QString& l : logs) inputs.push_back(str(l));
  // Before reading: an --out that is one of the logs would replace it.
  if (p.isSet("out")) core::checkSaveTarget(required(p, "out"), inputs);
  std::vector<core::StudySummary> rows;
  std::set<std::pair<dev_t, ino_t>> seen;  // one log given twice (or by a link) would be two rows
  for (const std::string& path : inputs) {
    core::InputFile in(path, kMaxStudyLogBytes);
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !seen.insert({st.st_dev, st.st_ino}).second)
      throw UsageError(path + ": is a log given already (by this or another name); each log is one row");
    try {
      rows.push_back(core::summarizeStudyLog(in.stream(), path));
    } catch (const core::LoadError& e) {
      throw core::InputError(path + ": " + e.what());
    }
    in.checkRead();  // a read error or the size limit, not a short log
  }
  const std::string csv = core::studySummaryCsv(rows);
  if (p.isSet("out")) core::writeFileAtomic(required(p, "out"), csv);
  else std::cout << csv;
  return kExitOk;
}

}  // namespace scaffold::app
