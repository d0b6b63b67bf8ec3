// scaffold: the one binary. Headless subcommands need no display and no GUI code.
#include <QCoreApplication>
#include <cerrno>
#include <cstdio>
#include <csignal>
#include <cstring>
#include <iostream>
#include <map>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/input_file.h"
#include "core/json_util.h"
#include "ui/media.h"

using namespace scaffold::app;

namespace {
const std::map<std::string, std::pair<int (*)(const QStringList&), const char*>>& commands() {
  static const std::map<std::string, std::pair<int (*)(const QStringList&), const char*>> c = {
      {"import", {cmdImport, "build a session from CSV datasets"}},
      {"inspect", {cmdInspect, "show a session's datasets, bandwidths and support thresholds"}},
      {"predict", {cmdPredict, "predict actions for CSV observations read on stdin"}},
      {"export", {cmdExport, "write a dataset as CSV, every run's steps as CSV, or the session as robomimic HDF5"}},
      {"evaluate", {cmdEvaluate, "run N executions of a policy and print the paper's metrics"}},
      {"reproduce", {cmdReproduce, "run the paper's whole protocol with the scripted teacher"}},
      {"render", {cmdRender, "draw a run over the track to PNG, headless (OSMesa)"}},
      {"video", {cmdVideo, "play a run back at real time into an .mp4 or .avi, headless (OSMesa)"}},
      {"screenshot", {nullptr, "the workstation window or one view to PNG, headless (offscreen Qt + OSMesa)"}},
      {"reference", {cmdReference, "drive a track with the reference pursuit controller and write its runs as CSV"}},
      {"sweep", {cmdSweep, "run the protocol for many seeds and summarise over them (or --collect seed folders)"}},
      {"clone", {cmdClone, "clone the reference controller with the learner: completion over the number of runs"}},
      {"example", {cmdExample, "make the example session (File > Open example in the workstation)"}},
      {"soak", {cmdSoak, "many full-track practice runs, recording memory and time per run"}},
      {"study-summary", {cmdStudySummary, "one CSV row per study log (scaffold --study-log): time, demonstrations, feedback, undos"}},
  };
  return c;
}

void usage(std::ostream& os) {
  os << "Usage: scaffold [SESSION.json]       the teaching workstation (needs a display)\n"
        "       scaffold --study-log LOG.jsonl [SESSION.json]\n"
        "                                     the same, noting what is done in it to LOG (docs/workstation.md)\n"
        "       scaffold COMMAND [options]     headless (scaffold COMMAND --help for each)\n\nCommands:\n";
  for (const auto& [name, c] : commands()) os << "  " << name << std::string(name.size() < 15 ? 15 - name.size() : 1, ' ') << c.second << "\n";
}
}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, which every save and the study
  // log handle as they do a full disk, instead of killing the process with its work unsaved.
  std::signal(SIGXFSZ, SIG_IGN);
  // No subcommand, or a session file: the workstation (needs a display). Everything else is
  // headless, on QCoreApplication, and never touches GUI code.
  if (argc >= 2 && !std::strcmp(argv[1], "screenshot")) return runScreenshot(argc, argv);
  if (argc < 2 || !std::strncmp(argv[1], "--study-log", 11) ||
      (commands().find(argv[1]) == commands().end() && std::strlen(argv[1]) > 5 &&
       !std::strcmp(argv[1] + std::strlen(argv[1]) - 5, ".json")))
    return runWorkstation(argc, argv);
  // reproduce and sweep draw the report's figures (QtCharts, in a build with the UI).
  const bool figures = !std::strcmp(argv[1], "reproduce") || !std::strcmp(argv[1], "sweep");
  const std::unique_ptr<QCoreApplication> app = headlessApplication(argc, argv, figures);
  QCoreApplication::setApplicationName("scaffold");
  QCoreApplication::setOrganizationName("Scaffold");
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(std::cout);
    std::cout.flush();
    if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
      std::cerr << "scaffold: cannot write to standard output: " << std::strerror(errno) << "\n";
      return kExitBadInput;
    }
    return kExitOk;
  }
  const std::string cmd = argv[1];
  const auto it = commands().find(cmd);
  if (it == commands().end()) {
    std::cerr << "scaffold: unknown command " << scaffold::core::quoteForMessage(cmd) << "\n";
    usage(std::cerr);
    return kExitBadInput;
  }
  QStringList args;
  args << QString("scaffold %1").arg(argv[1]);
  for (int i = 2; i < argc; ++i) args << argument(argv[i]);
  try {
    const int rc = it->second.first(args);
    // What went to stdout (export, predict, inspect, ...) is output too: a full disk or a
    // closed stream is an error, not a silently short file.
    std::cout.flush();
    if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
      // errno still holds the failed write's reason unless a later call failed otherwise.
      const int e = errno;
      const bool write_error = e == ENOSPC || e == EBADF || e == EPIPE || e == EIO || e == EFBIG || e == EDQUOT;
      std::cerr << "scaffold " << cmd << ": cannot write to standard output"
                << (write_error ? std::string(": ") + std::strerror(e) : std::string()) << "\n";
      return kExitBadInput;
    }
    return rc;
  } catch (const UsageError& e) {
    std::cerr << "scaffold " << cmd << ": " << scaffold::core::lineForTerminal(e.what()) << "\n";
    return kExitBadInput;
  } catch (const scaffold::core::WriteError& e) {  // an output that cannot be written
    std::cerr << "scaffold " << cmd << ": " << scaffold::core::lineForTerminal(e.what()) << "\n";
    return kExitBadInput;
  } catch (const scaffold::core::InputError& e) {
    std::cerr << "scaffold " << cmd << ": " << scaffold::core::lineForTerminal(e.what()) << "\n";
    return kExitBadInput;
  } catch (const scaffold::core::CsvError& e) {
    std::cerr << "scaffold " << cmd << ": " << scaffold::core::lineForTerminal(e.what()) << "\n";
    return kExitBadInput;
  } catch (const scaffold::ui::media::ModuleMissing& e) {  // the installation, not the input
    std::cerr << "scaffold " << cmd << ": " << scaffold::core::lineForTerminal(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "scaffold " << cmd << ": internal error: " << scaffold::core::lineForTerminal(e.what()) << "\n";
    return 1;
  }
}
