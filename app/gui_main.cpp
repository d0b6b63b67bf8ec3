// The workstation: `scaffold` with no subcommand, or with a session file.
#include <QApplication>
#include <QBuffer>
#include <QFileInfo>
#include <QMessageBox>
#include <QFile>
#include <QLocale>
#include <QDateTime>
#include <QSettings>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <pthread.h>

#include "app/cli_common.h"
#include "core/atomic_file.h"
#include "core/json_util.h"
#include "ui/main_window.h"
#include "ui/signal_watch.h"
#include "ui/study_recorder.h"
#include "ui/media.h"

namespace scaffold::app {

namespace {
// Qt warns on every start of a GUI application without XDG_RUNTIME_DIR (a batch job, a
// container, a root session) and then uses a folder of its own, which is all Scaffold needs:
// the line is only noise, in every log of a sweep and in the terminal the workstation was
// started from. Everything else passes to Qt's handler.
QtMessageHandler qt_handler = nullptr;
void quietRuntimeDir(QtMsgType type, const QMessageLogContext& ctx, const QString& msg) {
  if (type == QtWarningMsg && msg.startsWith("QStandardPaths: XDG_RUNTIME_DIR not set")) return;
  if (qt_handler) qt_handler(type, ctx, msg);
}

// Qt ends the process with abort() (exit 134) when no platform plugin can start, e.g. when
// the X display cannot be opened: say what happened and exit 2 instead.
void fatalExitsTwo(QtMsgType type, const QMessageLogContext& ctx, const QString& msg) {
  if (type == QtFatalMsg) {
    std::cerr << "scaffold: the workstation cannot start: " << msg.toStdString()
              << "\n(headless commands need no display: see scaffold --help)\n";
    std::_Exit(kExitBadInput);
  }
  quietRuntimeDir(type, ctx, msg);
}
}  // namespace

// The workstation, until its window closes or a signal ended it (ended_by: the signal, else 0).
static int workstation(int argc, char** argv, int& ended_by) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) {
    std::cerr << "scaffold: the workstation needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set\n"
                 "(headless commands need none: see scaffold --help)\n";
    return kExitBadInput;
  }
  qt_handler = qInstallMessageHandler(fatalExitsTwo);
  QApplication app(argc, argv);
  qInstallMessageHandler(quietRuntimeDir);
  QApplication::setApplicationName("scaffold");
  QApplication::setOrganizationName("Scaffold");
  // scaffold [--study-log LOG.jsonl] [SESSION.json] (Qt has taken its own options out of argv).
  QString session, study_log;
  bool study = false;
  for (int i = 1; i < argc; ++i) {
    const QString a = argument(argv[i]);
    if (a == "--study-log" || a.startsWith("--study-log=")) {
      if (study) return std::cerr << "scaffold: --study-log is given twice\n", kExitBadInput;
      study = true;
      if (a != "--study-log") study_log = a.mid(12);
      else if (++i < argc) study_log = argument(argv[i]);
      else return std::cerr << "scaffold: --study-log needs a file (LOG.jsonl)\n", kExitBadInput;
      // "--study-log --help" meant the help, not a log named --help (./--help names one).
      if (study_log.startsWith("--"))
        return std::cerr << "scaffold: --study-log needs a file (LOG.jsonl), not the option "
                         << core::quoteForMessage(str(study_log), 200) << "\n",
               kExitBadInput;
    } else if (a.startsWith("-")) {
      return std::cerr << "scaffold: unknown option " << core::quoteForMessage(str(a), 200) << " (see scaffold --help)\n",
             kExitBadInput;
    } else if (!session.isEmpty()) {
      return std::cerr << "scaffold: give one session file\n", kExitBadInput;
    } else {
      session = a;
    }
  }
  std::unique_ptr<sim::Teaching> t;
  QString path;
  try {
    if (!session.isEmpty()) {
      t = sim::Teaching::open(str(session));
      path = session;
    } else {
      t = sim::Teaching::onTrack(defaultTrackPath());
    }
  } catch (const std::exception& e) {
    std::cerr << "scaffold: " << core::lineForTerminal(e.what()) << "\n";
    return kExitBadInput;
  }
  // The log is opened before any window or question: one that cannot be written is said, and
  // nothing starts (a recovery question answered first would have been lost).
  std::unique_ptr<core::StudyLog> log;
  if (study) {
    try {
      log = ui::StudyRecorder::open(str(study_log), {{"session", str(session)}, {"scaffold", SCAFFOLD_VERSION}});
    } catch (const core::WriteError& e) {
      std::cerr << "scaffold: " << core::lineForTerminal(e.what()) << "\n";
      return kExitBadInput;
    }
  }
  // A logout, a shutdown or a closed terminal (SIGTERM, SIGHUP, SIGINT), from here on: the
  // window keeps its work for recovery and closes the study log; before the window, the log is
  // closed and nothing is decided. The process then ends by that signal (runWorkstation).
  // Once: `timeout` and a process group's kill deliver one signal twice.
  ui::SignalWatch watch;
  ui::MainWindow* window = nullptr;
  bool closing = false;  // the window has closed: a signal in the last moments changes nothing
  QObject::connect(&watch, &ui::SignalWatch::received, &app, [&](int signo) {
    // A window closed by the person (Discard, Save) is done: a signal in its last moments
    // changes nothing, not even the exit status (it had brought discarded work back).
    if (ended_by || closing || (window && window->closedByPerson())) return;
    ended_by = signo;
    if (window) {
      window->endFromOutside(ui::SignalWatch::name(signo));
    } else if (log) {
      log->record("window_ended", {{"signal", ui::SignalWatch::name(signo)},
                                   {"unsaved_kept_for_recovery", false},
                                   {"demonstration_dropped", false}});
      log->record("log_closed", {{"events", log->events() + 1}});
      log->sync();
    }
    QApplication::exit(128 + signo);
  });
  // A recovery file left by a crash: offer it, saying whose work it is and from when. Declined
  // or unreadable, it is set aside (not asked about again, not lost).
  const QString rec = ui::MainWindow::recoveryPath();
  bool recovered = false;
  if (QFileInfo::exists(rec)) {
    const QSettings settings;
    const QString key = ui::MainWindow::recoverySettingsKey(rec);
    const QString of = settings.value(key + "/path").toString();
    const QDateTime when = settings.value(key + "/time").toDateTime();
    // The file's name, and its folder: Save writes the recovered work there.
    const QString what = of.isEmpty() ? QString("an untitled session")
                                      : QString("%1 (in %2)").arg(QFileInfo(of).fileName(), QFileInfo(of).absolutePath());
    const QString at = when.isValid() ? QString(", autosaved %1").arg(QLocale().toString(when, QLocale::ShortFormat)) : QString();
    // The window wrote it as it was ended from outside (a logout, kill): not a crash.
    const QString ended = settings.value(key + "/ended").toString();
    const QString how = ended.isEmpty() ? QString("Scaffold did not close cleanly last time.")
                        : settings.value(key + "/stale").toBool()
                            ? QString("Scaffold was ended from outside (%1) last time, and its latest changes could not "
                                      "be kept; these are the ones autosaved before.").arg(ended)
                            : QString("Scaffold was ended from outside (%1) last time, with unsaved work.").arg(ended);
    const auto aside = [&rec](const char* why) {
      const QString to = QFileInfo(rec).path() + "/" + QFileInfo(rec).completeBaseName() + "." + why + ".json";
      QFile::remove(to);
      QFile::rename(rec, to);
      return to;
    };
    const auto answer = QMessageBox::question(nullptr, "Scaffold",
                                              QString("%1 Recover the unsaved changes to %2%3?").arg(how, what, at));
    // Ended while it was asked: nothing is decided, the file stays to be offered again.
    if (ended_by) return 128 + ended_by;
    if (answer == QMessageBox::Yes) {
      try {
        t = sim::Teaching::open(rec.toStdString());
        path = of;  // Save goes back to the file it was the work of
        recovered = true;
      } catch (const std::exception& e) {
        const QString to = aside("unreadable");
        QMessageBox::warning(nullptr, "Scaffold", QString("The recovery file cannot be read: %1\n\nIt was kept as %2.")
                                                      .arg(e.what(), to));
      }
    } else {
      aside("declined");
    }
  }
  if (ended_by) return 128 + ended_by;  // during a question above (the unreadable recovery file's)
  ui::MainWindow w(std::move(t), path);
  if (log) w.setStudyLog(std::move(log));
  if (recovered) w.markRecovered();
  window = &w;
  w.show();
  const int rc = app.exec();
  closing = true, window = nullptr;
  return rc;
}

int runWorkstation(int argc, char** argv) {
  int ended_by = 0;
  const int rc = workstation(argc, argv, ended_by);
  if (ended_by) {
    // Work kept and the log closed: end by the signal itself, so that a caller sees it as
    // such (a shell loop stops on a Ctrl+C only when its child died of SIGINT). The watch
    // left it ignored; its default action ends the process. 128 + N if it does not.
    std::cout.flush(), std::cerr.flush();
    std::signal(ended_by, SIG_DFL);
    sigset_t one;
    sigemptyset(&one), sigaddset(&one, ended_by);
    pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
    std::raise(ended_by);
    return 128 + ended_by;
  }
  return rc;
}

}  // namespace scaffold::app

// ---- scaffold screenshot ---------------------------------------------------------------

#include <QCommandLineParser>
#include <QDockWidget>

#include "ui/camera_panel.h"
#include "app/figures.h"
#include "ui/evaluate_view.h"
#include "ui/figure_writer.h"
#include "ui/learning_curve_view.h"
#include "ui/selection_view.h"

namespace scaffold::app {

namespace {
int screenshot(const QStringList& args) {
  QCommandLineParser p;
  p.addPositionalArgument("session", "Session file.");
  p.addOption({"out", "PNG file to write.", "FILE.png"});
  p.addOption({"view", "main (the whole window, default), evaluate, camera, selection or learning.", "VIEW"});
  p.addOption({"size", "Image size (default: 1600x1000 for main, a size per view otherwise).", "WxH"});
  p.addOption({"run", "History id of the run to show (default: the latest run with a path).", "K"});
  p.addOption({"step", "Playback step (default: the last for main, the middle for camera).", "S"});
  p.addOption({"runs", "evaluate: executions per policy (default 10).", "N"});
  p.addOption({"support-map", "main: show the support map at this speed (m/s).", "SPEED"});
  if (!parseOrHelp(p, args, "Take a screenshot of the workstation window or one of its views with no display: Qt's "
                            "offscreen platform, the world view drawn through OSMesa.", {1, {}}))
    return kExitOk;
  if (p.positionalArguments().size() != 1) throw UsageError("give one SESSION file");
  const std::string out = required(p, "out");
  const QString view = p.isSet("view") ? p.value("view") : "main";
  static const std::map<QString, std::pair<int, int>> sizes = {
      {"main", {1600, 1000}}, {"evaluate", {1400, 820}}, {"camera", {700, 380}}, {"selection", {1400, 440}}, {"learning", {1200, 680}}};
  if (!sizes.count(view)) throw UsageError("--view must be main, evaluate, camera, selection or learning");
  // An option the view does not use would be dropped without a word: refused instead.
  if (p.isSet("runs") && view != "evaluate") throw UsageError("--runs is for --view evaluate (executions per policy)");
  if (p.isSet("support-map") && view != "main") throw UsageError("--support-map is for --view main (the world view)");
  if ((p.isSet("run") || p.isSet("step")) && (view == "evaluate" || view == "learning"))
    throw UsageError("--run and --step are for the main, camera and selection views, not --view " + str(view));
  const auto [w, h] = sizeOption(p, sizes.at(view).first, sizes.at(view).second);
  const std::string path = str(p.positionalArguments()[0]);
  const core::Session s = loadSessionOrThrow(path);  // clear one-line error before any window
  const core::RunRecord* run = runOption(p, s);
  if (!run && p.isSet("step")) throw UsageError("--step needs a run with a path, and the session has none");
  const int steps = run ? static_cast<int>(run->trace.size()) : 0;
  const int step = static_cast<int>(integerOption(p, "step", view == "camera" ? steps / 2 : steps - 1, -1, 100'000'000));
  if (run && step >= steps)
    throw UsageError(steps == 0 ? "run " + std::to_string(run->id) + " has no steps (its trace is empty): the " +
                                      str(view) + " view has none to show"
                                : "--step must be below the run's " + std::to_string(steps) + " steps");
  const int runs = static_cast<int>(integerOption(p, "runs", 10, 1, 100'000));
  double speed = 0;
  if (p.isSet("support-map")) {
    bool ok = false;
    speed = p.value("support-map").toDouble(&ok);
    if (!ok || !(speed >= 0.1 && speed <= 3.0)) throw UsageError("--support-map must be a speed in 0.1..3 m/s");
  }

  // The output is checked before the window is built: a FIFO or device, or the session itself
  // (by any name), is refused now.
  core::checkSaveTarget(out, {path});
  ui::MainWindow win(sim::Teaching::open(path), QString::fromStdString(path));
  win.resize(w, h);
  if (run) win.showRunId(run->id, step);
  if (speed > 0) win.setSupportMap(true, speed);
  win.show();
  QApplication::processEvents();
  QWidget* target = &win;
  if (view != "main") {
    QDockWidget* d = win.dock(view);
    d->setFloating(true);
    d->show();
    d->raise();
    d->resize(w, h);
    target = view == "evaluate" ? static_cast<QWidget*>(win.evaluateView())
             : view == "learning" ? static_cast<QWidget*>(win.learningCurveView())
             : view == "selection" ? static_cast<QWidget*>(win.selectionView())
                                   : static_cast<QWidget*>(win.cameraPanel());
  }
  if (view == "evaluate") {
    ui::EvaluateView* ev = win.evaluateView();
    for (int i = 0; i < static_cast<int>(ev->targets().size()); ++i) {
      if (!ev->start(i, runs, 1)) continue;
      ev->waitIdle();
    }
  }
  if (view == "camera" && run) win.cameraPanel()->setStep(step);
  for (int i = 0; i < 5; ++i) QApplication::processEvents();
  const QImage img = target->grab().toImage();
  QByteArray png;
  QBuffer buf(&png);
  buf.open(QIODevice::WriteOnly);
  if (img.isNull() || !img.save(&buf, "PNG")) {
    std::cerr << "scaffold screenshot: the window could not be captured as a PNG image\n";
    return 1;
  }
  core::writeFileAtomic(out, std::string_view(png.constData(), static_cast<std::size_t>(png.size())));
  std::cerr << "wrote " << core::lineForTerminal(out) << " (" << img.width() << "x" << img.height() << ", view " << str(view) << ")\n";
  return kExitOk;
}

}  // namespace

std::unique_ptr<QCoreApplication> headlessApplication(int& argc, char** argv, bool figures) {
  if (!figures) return std::make_unique<QCoreApplication>(argc, argv);
  // Always offscreen: a report's figures never depend on, or open, a display.
  qputenv("QT_QPA_PLATFORM", "offscreen");
  qt_handler = qInstallMessageHandler(quietRuntimeDir);
  auto app = std::make_unique<QApplication>(argc, argv);
  static ui::ReportFigureWriter writer;  // draws on this (the main) thread
  figures::setWriter(&writer);
  return app;
}

int runScreenshot(int argc, char** argv) {
  // No display needed: Qt's offscreen platform unless the caller chose one.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  qt_handler = qInstallMessageHandler(quietRuntimeDir);
  QApplication app(argc, argv);
  QApplication::setApplicationName("scaffold-screenshot");  // its own settings: not the user's layout
  QApplication::setOrganizationName("Scaffold");
  QStringList args{"scaffold screenshot"};
  for (int i = 2; i < argc; ++i) args << argument(argv[i]);
  try {
    return screenshot(args);
  } catch (const UsageError& e) {
    std::cerr << "scaffold screenshot: " << core::lineForTerminal(e.what()) << "\n";
    return kExitBadInput;
  } catch (const core::WriteError& e) {
    std::cerr << "scaffold screenshot: " << core::lineForTerminal(e.what()) << "\n";
    return kExitBadInput;
  } catch (const ui::media::ModuleMissing& e) {  // the installation, not the input
    std::cerr << "scaffold screenshot: " << core::lineForTerminal(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "scaffold screenshot: internal error: " << core::lineForTerminal(e.what()) << "\n";
    return 1;
  }
}

}  // namespace scaffold::app
