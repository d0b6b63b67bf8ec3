// scaffold reference: runs of the reference controller (sim/reference.h), written in the
// dataset CSV format so that `import` can clone them.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/csv.h"
#include "sim/evaluation.h"
#include "sim/reference.h"

namespace scaffold::app {

int cmdReference(const QStringList& args) {
  QCommandLineParser p;
  p.addOption({"track", "Track file (default: the paper track).", "FILE"});
  p.addOption({"region", "Drive this region instead of the full track.", "R"});
  p.addOption({"runs", "Number of runs (default 10).", "N"});
  p.addOption({"seed", "Seed of the start poses and noise (default 1); run i uses the seed an evaluation's run i uses.",
               "S"});
  p.addOption({"jobs", "Threads (default 1); results are the same for any value.", "J"});
  p.addOption({"out", "CSV file to write (columns v,omega,a,b,c,d,target_v,target_omega); optional.", "FILE"});
  if (!parseOrHelp(p, args,
                   "Drive the track with the reference controller, a pursuit controller that reads only the "
                   "observation z (docs/learner.md), print its completion and speed, and write its runs as a dataset CSV."))
    return kExitOk;
  const std::string track_path = p.isSet("track") ? str(p.value("track")) : defaultTrackPath();
  const sim::Track track = loadTrackOrThrow(track_path);
  sim::Course course;
  try {
    course = sim::courseFor(track, core::CourseId::parse(p.isSet("region") ? str(p.value("region")) : ""));
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  const int runs = static_cast<int>(integerOption(p, "runs", 10, 1, 100'000));
  const int jobs = static_cast<int>(integerOption(p, "jobs", 1, 1, 256));
  const std::uint64_t seed = seedOption(p, "seed", 1);
  std::vector<std::vector<core::TraceStep>> traces;
  if (p.isSet("out")) core::checkSaveTarget(str(p.value("out")), {track_path});  // before the runs, not after them
  const sim::ControllerFactory make = [&] { return std::make_unique<sim::ReferenceController>(track.width()); };
  const auto results = sim::evaluateController(track, make, course, runs, seed, jobs, {}, &traces);
  const sim::Summary sum = sim::summarize(results);
  if (p.isSet("out")) {
    std::ostringstream os;
    os.precision(17);
    const auto h = core::datasetCsvHeader();
    for (std::size_t i = 0; i < h.size(); ++i) os << (i ? "," : "") << h[i];
    os << "\n";
    for (std::size_t r = 0; r < traces.size(); ++r) {
      os << "# run " << r << " seed " << results[r].seed << ": " << core::outcomeName(results[r].outcome) << ", "
         << results[r].metrics.completion << "% of the course\n";
      for (const auto& st : traces[r]) {
        for (int k = 0; k < core::kObsDim; ++k) os << st.z[k] << ",";
        os << st.a[0] << "," << st.a[1] << "\n";
      }
    }
    try {
      core::writeFileAtomic(str(p.value("out")), os.str());
    } catch (const std::exception& e) {
      throw UsageError(e.what());
    }
  }
  std::printf("reference controller on %s (%s), %d runs, seed %llu: %d complete, completion %.1f +/- %.1f %%, "
              "speed %.2f m/s\n",
              track.name().c_str(), course.id.isFull() ? "full track" : course.id.region().c_str(), runs,
              static_cast<unsigned long long>(seed), sum.complete, sum.completion_mean, sum.completion_std,
              sum.speed_mean);
  return kExitOk;
}

}  // namespace scaffold::app
