// scaffold import: a session from CSV datasets.
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli_common.h"
#include "core/csv.h"

namespace scaffold::app {

int cmdImport(const QStringList& args) {
  QCommandLineParser p;
  p.addOption({"track", "Track file (default: the paper track).", "FILE"});
  p.addOption({"dataset", "Dataset to load, NAME=FILE.csv (repeatable). Names: left, straight, right, and NAME.feedback.",
               "NAME=FILE"});
  p.addOption({"inv-bandwidth", "Fix the inverse bandwidth diagonal s0,...,s5 for every dataset instead of tuning it.",
               "S"});
  p.addOption({"out", "Session file to write.", "SESSION"});
  if (!parseOrHelp(p, args, "Build a session from CSV datasets (columns v,omega,a,b,c,d,target_v,target_omega)."))
    return kExitOk;
  const std::string out = required(p, "out");
  const std::string track_path = p.isSet("track") ? str(p.value("track")) : defaultTrackPath();
  const sim::Track track = loadTrackOrThrow(track_path);
  if (!p.isSet("dataset")) throw UsageError("give at least one --dataset NAME=FILE.csv");

  const core::Session defaults;  // the default primitives and settings
  core::Learner l(defaults.primitives, defaults.config);
  int demo_id = 0;
  for (const QString& spec : p.values("dataset")) {
    const int eq = spec.indexOf('=');
    if (eq <= 0) throw UsageError("--dataset needs NAME=FILE.csv, got \"" + str(spec) + "\"");
    const std::string name = str(spec.left(eq)), file = str(spec.mid(eq + 1));
    const int j = datasetIndexOrThrow(l, name);
    std::ifstream in(file);
    if (!in) throw UsageError(file + ": cannot open file");
    core::Dataset d;
    try {
      d = core::readDatasetCsv(in, file, name, demo_id++);
    } catch (const core::CsvError& e) {
      throw UsageError(e.what());
    }
    core::Dataset merged = l.dataset(j);
    merged.points.insert(merged.points.end(), d.points.begin(), d.points.end());
    l.setDataset(j, std::move(merged));
  }
  if (p.isSet("inv-bandwidth")) {
    const QStringList parts = p.value("inv-bandwidth").split(',');
    if (parts.size() != core::kObsDim) throw UsageError("--inv-bandwidth needs 6 comma-separated numbers");
    core::BandwidthState b;
    for (int k = 0; k < core::kObsDim; ++k) {
      bool ok = false;
      b.s[k] = parts[k].toDouble(&ok);
      if (!ok || !(b.s[k] > 0) || !std::isfinite(b.s[k]))
        throw UsageError("--inv-bandwidth: \"" + str(parts[k]) + "\" is not a positive number");
    }
    b.fixed = true;
    for (int j = 0; j < l.datasetCount(); ++j) l.setBandwidth(j, b);
    l.setSelectionBandwidth(b);
  }
  l.update();
  core::History h;
  for (int j = l.primitiveCount(); j < l.datasetCount(); ++j)
    if (!l.dataset(j).empty()) h.phase = 2;
  h.next_id = demo_id + 1;
  const core::Session s = core::sessionImage(l, h, track.json(), track_path);
  core::saveSession(out, s);
  std::size_t total = 0;
  for (const auto& d : s.datasets) total += d.size();
  std::cerr << "wrote " << out << ": " << total << " points in " << s.datasets.size() << " datasets\n";
  return kExitOk;
}

}  // namespace scaffold::app
