// scaffold example: the example session the workstation opens with File > Open example,
// taught by the scripted teacher (sim/example.h). The build writes
// build/resources/sessions/example.json with it (app/CMakeLists.txt).
#include <iostream>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/json_util.h"
#include "sim/example.h"

namespace scaffold::app {

int cmdExample(const QStringList& args) {
  QCommandLineParser p;
  p.addOption({"out", "Session file to write (e.g. example.json).", "FILE"});
  p.addOption({"seed", "Seed of the runs (default 1).", "N"});
  p.addOption({"track", "Track file (default: resources/tracks/paper.json).", "FILE"});
  p.addOption({"demos", "Demonstrations per primitive (default 3).", "N"});
  p.addOption({"region-runs", "Practice runs with feedback per region (default 4).", "N"});
  p.addOption({"full-runs", "Full-track practice runs with feedback (default 6).", "N"});
  addKeepTracesOption(p);
  if (!parseOrHelp(p, args,
                   "Make the example session: the scripted teacher demonstrates each primitive, practises on each "
                   "region and on the full track with its feedback, and leaves one last full-track practice run for "
                   "you to correct."))
    return kExitOk;
  const std::string out = required(p, "out");
  core::checkSaveTarget(out, {p.isSet("track") ? str(p.value("track")) : defaultTrackPath()});  // before the teaching
  sim::ExampleConfig cfg;
  cfg.seed = seedOption(p, "seed", 1);
  cfg.demos = static_cast<int>(integerOption(p, "demos", cfg.demos, 1, 100));
  cfg.region_runs = static_cast<int>(integerOption(p, "region-runs", cfg.region_runs, 0, 1000));
  cfg.full_runs = static_cast<int>(integerOption(p, "full-runs", cfg.full_runs, 0, 1000));
  if (const auto k = keepTracesOption(p)) cfg.keep_full_traces = *k;
  // The session names its track file as given (a relative name keeps the file free of this
  // machine's paths); the track itself is embedded in the session.
  const std::string track_file = p.isSet("track") ? str(p.value("track")) : std::string(sim::kDefaultTrackFile);
  const sim::Track track = loadTrackOrThrow(p.isSet("track") ? track_file : defaultTrackPath());
  checkPrimitiveRegions(track, track_file);
  const core::Session s =
      sim::teachExample(track, track_file, cfg, [](const std::string& line) { std::cerr << line << "\n"; });
  core::saveSession(out, s);
  std::cerr << "wrote " << core::lineForTerminal(out) << " (" << s.history.size() << " runs)\n";
  return kExitOk;
}

}  // namespace scaffold::app
