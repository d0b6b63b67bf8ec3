// scaffold sweep: the reproduction for many seeds, and the summary over them.
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>

#include "app/cli_common.h"
#include "app/figures.h"
#include "app/report.h"
#include "app/sweep.h"
#include "core/atomic_folder.h"
#include "core/input_file.h"
#include "core/json_util.h"
#include "sim/protocol.h"

namespace scaffold::app {

namespace fs = std::filesystem;

namespace {

// Writes one seed's reproduction into dir/seed-<N>, staged beside it (core/atomic_folder.h):
// a seed folder is complete or absent, and one holding anything but a reproduction's outputs is
// refused before the seed runs.
void runSeed(const sim::Track& track, const std::string& track_path, sim::ProtocolConfig cfg, const fs::path& dir,
             const std::function<void(const std::string&)>& say) {
  core::StagedFolder folder((dir / ("seed-" + std::to_string(cfg.seed))).string(), outputNames());
  const sim::ProtocolResult res = sim::runProtocol(track, cfg, say);
  writeStagedOutputs(ReportInput{track, track_path, cfg, res}, folder);
  folder.commit();
}

}  // namespace

int cmdSweep(const QStringList& args) {
  QCommandLineParser p;
  p.addOption({"seeds", "Seeds: a range A-B, a list A,B,C, or both (1-3,7).", "SEEDS"});
  addProtocolOptions(p);
  p.addOption({"jobs", "Seeds run side by side (default 1); results are the same for any value.", "J"});
  p.addOption({"out", "Output folder: seed-<N>/ per seed (as scaffold reproduce writes it), sweep.json, sweep.md.", "DIR"});
  p.addOption({"collect", "Only build sweep.json and sweep.md from the seed-<N>/ folders already in DIR.", "DIR"});
  if (!parseOrHelp(p, args,
                   "Run the paper's protocol for each seed and summarise the results over seeds (median, spread, "
                   "Wilson intervals); or collect seed folders made elsewhere (GNU parallel, a Slurm array).", {0, {"generalise", "teacher"}}))
    return kExitOk;
  if (p.isSet("collect")) {
    if (p.isSet("seeds") || p.isSet("out")) throw UsageError("--collect takes only the folder");
    const std::string dir = str(p.value("collect"));
    writeSweepSummary(dir);
    std::cerr << "wrote " << core::lineForTerminal(dir) << "/sweep.json, sweep.md" << (figures::writer() ? " and sweep_spread.png, .svg" : "")
              << "\n";
    return kExitOk;
  }
  const std::vector<std::uint64_t> seeds = parseSeeds(required(p, "seeds"));
  const std::string out = required(p, "out");
  const ProtocolSetup setup = protocolSetup(p);
  const sim::Track& track = *setup.track;
  const std::string& track_path = setup.track_path;
  const int jobs = static_cast<int>(integerOption(p, "jobs", 1, 1, 256));  // before anything is made
  if (out.empty()) throw UsageError("--out: the output folder's path is empty");
  // What the sweep replaces: each seed's folder whole, and the summary's files (sweep.json,
  // sweep.md and the figures, all named sweep*) beside them. An input there would be lost.
  for (const std::uint64_t seed : seeds)
    core::refuseInputsInside((fs::path(out) / ("seed-" + std::to_string(seed))).string(), setup.input_files);
  for (const std::string& in : setup.input_files) {
    std::error_code e1, e2;
    const fs::path f = fs::weakly_canonical(fs::absolute(in, e1), e1), d = fs::weakly_canonical(fs::absolute(out, e2), e2);
    if (!e1 && !e2 && f.parent_path() == d && f.filename().string().rfind("sweep", 0) == 0)
      throw UsageError(in + ": is an input inside " + out + " under a name the sweep's summary uses (sweep*); move it "
                       "elsewhere or choose another output folder");
  }
  std::error_code ec;
  // Something else at the name is said as it is ("Not a directory" named no file type).
  if (struct stat st {}; ::stat(out.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
    throw UsageError(out + ": is " + (S_ISREG(st.st_mode) ? std::string("a file") : core::describeFileType(st.st_mode)) + ", not a folder");
  fs::create_directories(out, ec);
  if (ec) throw UsageError(out + ": cannot create folder: " + ec.message());
  // Every seed's folder is checked before any seed runs: one holding something else than a
  // reproduction's outputs is refused now, not after the seeds before it have run for minutes.
  checkSeedFoldersToWrite(out, seeds);
  for (const std::uint64_t seed : seeds) {
    const core::StagedFolder check((fs::path(out) / ("seed-" + std::to_string(seed))).string(), outputNames());
  }
  const int workers = std::min<int>(jobs, static_cast<int>(seeds.size()));
  const int per_seed_jobs = std::max(1, jobs / workers);
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex io;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t i = next++; i < seeds.size(); i = next++) {
      const std::uint64_t seed = seeds[i];
      const sim::ProtocolConfig cfg = setup.config(seed, per_seed_jobs);
      const auto say = [&](const std::string& m) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::lock_guard<std::mutex> lock(io);
        std::fprintf(stderr, "[%7.1f s] seed %llu: %s\n", t, static_cast<unsigned long long>(seed), m.c_str());
      };
      try {
        runSeed(track, track_path, cfg, out, say);
        say("wrote " + core::lineForTerminal(out) + "/seed-" + std::to_string(seed));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(io);
        if (!failure) failure = std::current_exception();
        next = seeds.size();
      }
    }
  };
  // The seeds' figures are drawn on this thread while the workers run (app/figures.h).
  figures::runConcurrently(workers, worker);
  if (failure) std::rethrow_exception(failure);
  // The summary is of the seeds asked for: seed folders an earlier sweep left in the folder
  // are named, not summarised (they were, under a heading that counted them as this sweep's).
  std::vector<std::string> left_out;
  writeSweepSummary(out, &seeds, &left_out);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "[%7.1f s] wrote %s/sweep.json, sweep.md%s (%zu seed%s)\n", t, core::lineForTerminal(out).c_str(),
               figures::writer() ? " and sweep_spread.png, .svg" : "", seeds.size(), seeds.size() == 1 ? "" : "s");
  if (!left_out.empty()) {
    std::string names;
    for (const std::string& n : left_out) names += (names.empty() ? "" : ", ") + n;
    std::fprintf(stderr, "note: %s also holds %s from before, not in this summary (`scaffold sweep --collect %s` "
                 "summarises every seed folder)\n",
                 core::lineForTerminal(out).c_str(), core::lineForTerminal(names).c_str(), core::lineForTerminal(out).c_str());
  }
  return kExitOk;
}

}  // namespace scaffold::app
