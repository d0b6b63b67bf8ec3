// scaffold reproduce: the paper's whole protocol with the scripted teacher.
#include <chrono>
#include <iostream>

#include "app/cli_common.h"
#include "app/report.h"
#include "core/atomic_folder.h"
#include "core/json_util.h"
#include "sim/protocol.h"

namespace scaffold::app {

int cmdReproduce(const QStringList& args) {
  QCommandLineParser p;
  addProtocolOptions(p);
  p.addOption({"seed", "Seed (default 1).", "N"});
  p.addOption({"out", "Output folder (default: out/reproduce).", "DIR"});
  p.addOption({"jobs", "Threads for evaluations (default 1); results are the same for any value.", "J"});
  if (!parseOrHelp(p, args,
                   "Run the paper's protocol (PD_I, PF_F, PD_F, SF_I, SF_F, Feedback*, SD_I, SD_F) with the scripted "
                   "teacher, evaluate every policy and write results.json, report.md, plots, CSVs and session.json.", {0, {"generalise", "teacher"}}))
    return kExitOk;
  const std::uint64_t seed = seedOption(p, "seed", 1);
  const ProtocolSetup setup = protocolSetup(p);
  const sim::Track& track = *setup.track;
  const std::string& track_path = setup.track_path;
  const std::string out = p.isSet("out") ? str(p.value("out")) : "out/reproduce";
  // Written beside the target and put in its place at the end (core/atomic_folder.h): the
  // folder is complete or absent; checked now, so a folder holding other files is refused
  // before the hour of work.
  core::refuseInputsInside(out, setup.input_files);
  core::StagedFolder folder(out, outputNames());
  const sim::ProtocolConfig cfg = setup.config(seed, static_cast<int>(integerOption(p, "jobs", 1, 1, 256)));
  const auto t0 = std::chrono::steady_clock::now();
  const sim::ProtocolResult res = sim::runProtocol(track, cfg, [&](const std::string& m) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "[%6.1f s] %s\n", t, m.c_str());
  });
  ReportInput in{track, track_path, cfg, res};
  writeStagedOutputs(in, folder);
  folder.commit();
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "[%6.1f s] wrote %s/results.json, report.md, plots, CSVs and session.json\n", t, core::lineForTerminal(out).c_str());
  return kExitOk;
}

}  // namespace scaffold::app
