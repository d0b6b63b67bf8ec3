// scaffold render: the world view of a session's run, drawn headless through OSMesa.
#include <iostream>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/json_util.h"
#include "ui/media.h"
#include "ui/osmesa_render.h"

namespace scaffold::app {

namespace {
void writePng(const std::string& path, const cv::Mat& img) {
  const std::vector<unsigned char> buf = ui::media::encodePng(path, img);
  core::writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}
}  // namespace

int cmdRender(const QStringList& args) {
  QCommandLineParser p;
  p.addPositionalArgument("session", "Session file.");
  p.addOption({"out", "PNG file to write.", "FILE.png"});
  p.addOption({"size", "Image size (default 1200x900).", "WxH"});
  p.addOption({"run", "History id of the run to draw (default: the latest run with a path).", "K"});
  p.addOption({"colour", "Path colouring: support (default) or selection.", "MODE"});
  if (!parseOrHelp(p, args, "Draw the world view (track, run K's path, robot) with the workstation's renderer in an "
                            "OSMesa context: no display needed.", {1, {}}))
    return kExitOk;
  if (p.positionalArguments().size() != 1) throw UsageError("give one SESSION file");
  const std::string out = required(p, "out");
  const core::Session s = loadSessionOrThrow(str(p.positionalArguments()[0]));
  const sim::Track track = trackOf(s, str(p.positionalArguments()[0]));
  const auto [w, h] = sizeOption(p, 1200, 900);
  const std::string colour = p.isSet("colour") ? str(p.value("colour")) : "support";
  if (colour != "support" && colour != "selection") throw UsageError("--colour must be support or selection");
  const core::RunRecord* run = runOption(p, s);
  ui::Scene scene;
  scene.track = &track;
  if (run) ui::setRunPath(scene, *run, colour == "selection", static_cast<int>(s.primitives.size()),
                          static_cast<int>(s.config.support.kappas.size()));
  core::checkSaveTarget(out, {str(p.positionalArguments()[0])});  // a FIFO, device, folder, read-only place or the input
  cv::Mat img;
  try {
    ui::OffscreenRenderer r(w, h);
    img = r.render(scene, ui::ViewTransform::fit(track, w, h));
  } catch (const std::exception& e) {
    std::cerr << "scaffold render: internal error: " << core::lineForTerminal(e.what()) << "\n";
    return 1;
  }
  writePng(out, img);  // atomic; a full disk is a WriteError (exit 2)
  std::cerr << "wrote " << core::lineForTerminal(out) << (run ? " (run " + std::to_string(run->id) + ")" : " (track only)") << "\n";
  return kExitOk;
}

}  // namespace scaffold::app
