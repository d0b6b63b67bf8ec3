// scaffold soak: many full-track practice runs with the scripted teacher's feedback, with
// resident memory and time per practice run recorded (docs/reliability.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/session.h"
#include "sim/protocol.h"

namespace scaffold::app {

namespace {
// VmRSS and VmHWM of this process in kB (Linux /proc).
std::pair<long, long> memoryKb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  long rss = -1, hwm = -1;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) rss = std::stol(line.substr(6));
    if (line.rfind("VmHWM:", 0) == 0) hwm = std::stol(line.substr(6));
  }
  return {rss, hwm};
}
}  // namespace

int cmdSoak(const QStringList& args) {
  QCommandLineParser p;
  p.addOption({"runs", "Full-track practice runs (default 500).", "N"});
  p.addOption({"seed", "Seed (default 1).", "N"});
  p.addOption({"out", "CSV of run, seconds, rss_kb, peak_rss_kb, datapoints, history_steps, explained_kb (default: soak.csv).", "FILE"});
  p.addOption({"session", "Also save the final session here.", "FILE"});
  if (!parseOrHelp(p, args, "Soak test: phase 2 practice runs with the scripted teacher, recording memory and time per run."))
    return kExitOk;
  const int runs = static_cast<int>(integerOption(p, "runs", 500, 1, 1'000'000));
  sim::ProtocolConfig cfg = sim::ProtocolConfig::quickConfig(seedOption(p, "seed", 1));
  const sim::Track track = loadTrackOrThrow(defaultTrackPath());
  // Both outputs are checked before the runs, and both are written before either replaces
  // anything, so a full disk leaves both files as they were.
  const std::string out = p.isSet("out") ? str(p.value("out")) : "soak.csv";
  const std::string out_target = core::checkSaveTarget(out);
  if (p.isSet("session")) {
    const std::string session = str(p.value("session"));
    const std::string target = core::checkSaveTarget(session);
    std::error_code e1, e2, e3;
    const auto a = std::filesystem::weakly_canonical(target, e1), b = std::filesystem::weakly_canonical(out_target, e2);
    if ((!e1 && !e2 && a == b) || std::filesystem::equivalent(target, out_target, e3))
      throw UsageError("--session: " + session + " is the file --out writes (" + out +
                       "); the second save would replace the first: give two files");
  }
  std::ostringstream csv;
  csv << "run,seconds,rss_kb,peak_rss_kb,datapoints,history_steps,explained_kb\n";
  // Memory the data itself needs: each dataset point lives in the dataset, the regression
  // model and the selection matrix; each history step is one TraceStep.
  const double point_bytes = sizeof(core::DataPoint) + (core::kObsDim + core::kActDim + core::kObsDim) * sizeof(double);
  const core::Session s = sim::runSoak(track, cfg, runs, [&](int i, double sec, std::size_t pts, std::size_t steps) {
    const auto [rss, hwm] = memoryKb();
    const double explained = (static_cast<double>(pts) * point_bytes + static_cast<double>(steps) * sizeof(core::TraceStep)) / 1024;
    csv << i + 1 << "," << sec << "," << rss << "," << hwm << "," << pts << "," << steps << "," << static_cast<long>(explained) << "\n";
    if ((i + 1) % 25 == 0 || i == 0)
      std::fprintf(stderr, "soak run %d: %.3f s, RSS %ld kB (peak %ld kB), %zu datapoints\n", i + 1, sec, rss, hwm, pts);
  });
  core::AtomicFile csv_file(out);
  csv_file.write(csv.str());
  std::unique_ptr<core::AtomicFile> session_file;
  if (p.isSet("session")) {
    session_file = std::make_unique<core::AtomicFile>(str(p.value("session")));
    session_file->write(core::sessionToText(s));
  }
  csv_file.commit();
  if (session_file) session_file->commit();
  return kExitOk;
}

}  // namespace scaffold::app
