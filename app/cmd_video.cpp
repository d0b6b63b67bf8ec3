// scaffold video: a run played back at real time as an .mp4 or .avi, headless (OSMesa).
#include <filesystem>
#include <iostream>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/json_util.h"
#include "ui/video.h"

namespace scaffold::app {

int cmdVideo(const QStringList& args) {
  QCommandLineParser p;
  p.addPositionalArgument("session", "Session file.");
  p.addOption({"out", "Video file to write: .mp4 (MPEG-4) or .avi (Motion JPEG).", "FILE"});
  p.addOption({"run", "History id of the run (default: the latest run with a path).", "K"});
  p.addOption({"size", "Frame size (default 960x720; rounded down to even numbers).", "WxH"});
  p.addOption({"colour", "Path colouring: support (default) or selection.", "MODE"});
  if (!parseOrHelp(p, args, "Play run K back at real time (one frame per 30 Hz step) with its path growing, drawn by "
                            "the workstation's renderer through OSMesa: no display needed.", {1, {}}))
    return kExitOk;
  if (p.positionalArguments().size() != 1) throw UsageError("give one SESSION file");
  const std::string out = required(p, "out");
  // As the encoder is chosen (ui/video.cpp): by the file name's extension, so ".mp4" alone is a
  // name without one.
  const QString ext = QString::fromStdString(std::filesystem::path(out).extension().string()).toLower();
  if (ext != ".mp4" && ext != ".avi")
    throw UsageError("--out must be a file name ending in .mp4 or .avi, got \"" + out + "\"");
  core::checkSaveTarget(out, {str(p.positionalArguments()[0])});
  const core::Session s = loadSessionOrThrow(str(p.positionalArguments()[0]));
  const sim::Track track = trackOf(s, str(p.positionalArguments()[0]));
  ui::VideoOptions opt;
  std::tie(opt.width, opt.height) = sizeOption(p, 960, 720);
  const std::string colour = p.isSet("colour") ? str(p.value("colour")) : "support";
  if (colour != "support" && colour != "selection") throw UsageError("--colour must be support or selection");
  opt.by_selection = colour == "selection";
  const core::RunRecord* run = runOption(p, s);
  if (!run) throw UsageError("the session has no run with a path");
  if (run->trace.empty()) throw UsageError("run " + std::to_string(run->id) + " has no steps (its trace is empty): no path to play");
  const int frames = ui::writeRunVideo(out, s, track, *run, opt);
  std::cerr << "wrote " << core::lineForTerminal(out) << ": run " << run->id << ", " << frames << " frames at " << opt.fps << " fps ("
            << frames / opt.fps << " s)\n";
  return kExitOk;
}

}  // namespace scaffold::app
