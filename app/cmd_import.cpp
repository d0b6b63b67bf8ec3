// scaffold import: a session from CSV datasets.
#include <sys/stat.h>

#include <cmath>
#include <iostream>
#include <set>
#include <utility>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/input_file.h"
#include "core/input_limits.h"
#include "core/json_util.h"

namespace scaffold::app {

namespace {
constexpr std::size_t kMaxCsvFileBytes = std::size_t(1) << 30;

// Target actions the robot cannot take are kept (data from another robot or a rescaled one
// is the importer's to judge), but said: the policy predicts them and every execution clamps
// them to the limits, so what it learned is not what it drives.
void noteActionsBeyondLimits(const core::Dataset& d, const std::string& file, const core::Limits& lim) {
  std::size_t beyond = 0, first = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const core::Act& a = d.points[i].a;
    if (a[0] >= lim.v_min && a[0] <= lim.v_max && a[1] >= lim.omega_min && a[1] <= lim.omega_max) continue;
    if (beyond++ == 0) first = i;
  }
  if (beyond == 0) return;
  std::cerr << "note: " << core::lineForTerminal(file) << ": " << beyond << (beyond == 1 ? " row asks" : " rows ask")
            << " for target actions beyond the robot's limits (target_v " << lim.v_min << " to " << lim.v_max
            << " m/s, target_omega " << lim.omega_min << " to " << lim.omega_max << " rad/s), the first its data row "
            << first + 1 << ": kept as given; the robot's actions are clamped to the limits when it drives\n";
}
// One --inv-bandwidth value, s0,...,s5, as a fixed bandwidth.
core::BandwidthState fixedBandwidth(const QString& text) {
  const QStringList parts = text.split(',');
  if (parts.size() != core::kObsDim) throw UsageError("--inv-bandwidth needs 6 comma-separated numbers, got \"" + str(text) + "\"");
  core::BandwidthState b;
  for (int k = 0; k < core::kObsDim; ++k) {
    bool ok = false;
    b.s[k] = parts[k].toDouble(&ok);
    if (!ok || !(b.s[k] >= core::kMinInvBandwidth && b.s[k] <= core::kMaxInvBandwidth))
      throw UsageError("--inv-bandwidth: \"" + str(parts[k]) + "\" is not a number in [1e-100, 1e100]");
  }
  b.fixed = true;
  return b;
}

// --inv-bandwidth values: S alone for every dataset and the selection metric, then NAME=S (a
// dataset's name, or "selection") for one, each at most once.
void fixBandwidths(const QStringList& values, core::Learner& l) {
  std::set<std::string> named;
  bool all = false;
  for (const QString& v : values) {
    if (v.contains('=')) continue;
    if (std::exchange(all, true)) throw UsageError("--inv-bandwidth without a name is given twice");
    const core::BandwidthState b = fixedBandwidth(v);
    for (int j = 0; j < l.datasetCount(); ++j) l.setBandwidth(j, b);
    l.setSelectionBandwidth(b);
  }
  for (const QString& v : values) {
    const qsizetype eq = v.indexOf('=');
    if (eq < 0) continue;
    const std::string name = str(v.left(eq).trimmed());
    if (!named.insert(name).second) throw UsageError("--inv-bandwidth " + name + "= is given twice");
    const core::BandwidthState b = fixedBandwidth(v.mid(eq + 1));
    if (name == "selection") l.setSelectionBandwidth(b);
    else l.setBandwidth(datasetIndexOrThrow(l, name), b);
  }
}
}  // namespace

int cmdImport(const QStringList& args) {
  QCommandLineParser p;
  p.addOption({"track", "Track file (default: the paper track).", "FILE"});
  p.addOption({"dataset", "Dataset to load, NAME=FILE.csv (repeatable; a NAME given again appends that file's rows). "
                          "Names: left, straight, right, and NAME.feedback.",
               "NAME=FILE"});
  p.addOption({"inv-bandwidth", "Fix an inverse bandwidth diagonal s0,...,s5 instead of tuning it: S alone for every "
                                  "dataset and selection's metric; NAME=S for one dataset, or selection=S for the metric "
                                  "(repeatable; a named one wins over S alone). With every dataset's and the metric's "
                                  "from `inspect --json`, the session predicts as the one exported.",
               "[NAME=]S"});
  p.addOption({"out", "Session file to write.", "SESSION"});
  if (!parseOrHelp(p, args, "Build a session from CSV datasets (columns v,omega,a,b,c,d,target_v,target_omega).",
                   {0, {"dataset", "inv-bandwidth"}}))
    return kExitOk;
  const std::string out = required(p, "out");
  const core::SessionLimits limits;
  const std::string track_path = p.isSet("track") ? str(p.value("track")) : defaultTrackPath();
  // A FIFO, device, folder, read-only place or one of the inputs is refused before any work.
  std::vector<std::string> inputs = {track_path};
  for (const QString& spec : p.values("dataset")) inputs.push_back(str(spec.mid(spec.indexOf('=') + 1)));
  core::checkSaveTarget(out, inputs);
  const sim::Track track = loadTrackOrThrow(track_path);
  if (!p.isSet("dataset")) throw UsageError("give at least one --dataset NAME=FILE.csv");

  // The learner lives only until the session image is made: its copy of the data is not
  // needed for writing, and peak memory is what bounds the largest import.
  core::Session s;
  {
    const core::Session defaults;  // the default primitives and settings
    core::Learner l(defaults.primitives, defaults.config);
    int demo_id = 0;
    std::size_t total_points = 0;
    std::set<std::pair<dev_t, ino_t>> seen;  // each file once: twice would double its points
    std::vector<std::string> empty;
    for (const QString& spec : p.values("dataset")) {
      const int eq = spec.indexOf('=');
      if (eq <= 0) throw UsageError("--dataset needs NAME=FILE.csv, got \"" + str(spec) + "\"");
      const std::string name = str(spec.left(eq)), file = str(spec.mid(eq + 1));
      const int j = datasetIndexOrThrow(l, name);
      // A regular file only (a FIFO would block, /dev/zero never end), rows and lines bounded
      // while read; the values range and row limit are the session loader's.
      core::InputFile f(file, kMaxCsvFileBytes);
      struct stat st {};
      if (::stat(file.c_str(), &st) == 0 && !seen.emplace(st.st_dev, st.st_ino).second)
        throw UsageError(file + ": given twice (its points would be in the session twice)");
      core::Dataset merged = l.dataset(j);
      core::Dataset d;
      try {
        d = core::readDatasetCsv(f.stream(), file, name, demo_id++, limits.max_points);
      } catch (const core::CsvError& e) {
        f.checkRead();
        throw UsageError(e.what());
      }
      f.checkRead();
      // A header alone, or nothing: said (an exported empty feedback dataset is one), and an
      // import in which every file is so is refused: it makes no session to teach from.
      if (d.empty()) empty.push_back(file);
      noteActionsBeyondLimits(d, file, defaults.config.limits);
      total_points += d.size();
      if (total_points > limits.max_points)
        throw UsageError(file + ": the session would hold " + std::to_string(total_points) +
                         " points, more than the limit of " + std::to_string(limits.max_points) + " (all datasets together)");
      merged.points.insert(merged.points.end(), d.points.begin(), d.points.end());
      l.setDataset(j, std::move(merged));
    }
    if (total_points == 0)
      throw UsageError(empty.front() + ": no data rows in any file given (expected a header line, then "
                       "v,omega,a,b,c,d,target_v,target_omega per row)");
    for (const std::string& e : empty) std::cerr << "note: " << core::lineForTerminal(e) << " has no data rows: its dataset stays empty\n";
    fixBandwidths(p.values("inv-bandwidth"), l);
    l.update();
    if (const std::string note = l.budgetNote(); !note.empty()) std::cerr << "note: " << note << "\n";
    core::History h;
    for (int j = l.primitiveCount(); j < l.datasetCount(); ++j)
      if (!l.dataset(j).empty()) h.phase = 2;
    h.next_id = demo_id + 1;
    s = core::sessionImage(l, h, track.json(), track_path);
  }
  // What is written is what the loader accepts: checked by the loader itself.
  const std::string text = core::sessionToText(s);
  std::size_t total = 0;
  for (const auto& d : s.datasets) total += d.size();
  const std::size_t datasets = s.datasets.size();
  s = core::Session{};  // the text holds it now
  try {
    (void)core::sessionFromText(text, limits);
  } catch (const core::LoadError& e) {
    throw std::runtime_error(std::string("the imported session fails the session checks: ") + e.what());
  }
  core::writeFileAtomic(out, text);
  std::cerr << "wrote " << core::lineForTerminal(out) << ": " << total << (total == 1 ? " point in " : " points in ") << datasets
            << (datasets == 1 ? " dataset\n" : " datasets\n");
  return kExitOk;
}

}  // namespace scaffold::app
