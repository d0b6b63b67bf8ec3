// The main window's session files: opening, saving, the title, closing with unsaved work,
// autosave and video export (the rest of MainWindow is in main_window.cpp).
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

#include "core/json_util.h"
#include "core/session.h"
#include "sim/example.h"
#include "sim/resources.h"
#include "ui/save_dialog.h"
#include "ui/background_task.h"
#include "ui/evaluate_view.h"
#include "ui/history_dock.h"
#include "ui/main_window.h"

#include <iostream>
#include <utility>
#include "ui/playback_dock.h"
#include "ui/recent_files.h"
#include "ui/run_presenter.h"
#include "ui/study_recorder.h"
#include "ui/teaching_commands.h"
#include "ui/teaching_toolbar.h"
#include "ui/teleop_loop.h"
#include "ui/video_export.h"

namespace scaffold::ui {

// ---- files ----------------------------------------------------------------------------

void MainWindow::setTeaching(std::unique_ptr<sim::Teaching> t, const QString& path) {
  if (busy()) waitIdle();  // the worker may be re-deriving the teaching about to be replaced
  playback_->stop();
  // The old teaching lives until every view has let go of it: clearing the undo stack
  // refreshes the views, so that comes after they have the new one.
  const std::unique_ptr<sim::Teaching> old = std::move(t_);
  t_ = std::move(t);
  // Runs and feedback given here carry the time they were given (UTC), for studies of teaching.
  t_->setClock(utcNow);
  // The session before was saved or discarded (confirmDiscard asked): its autosave is no
  // longer work to recover, and offering it after a crash would bring back what was thrown
  // away instead of the session then open.
  removeRecovery();
  // The shipped example opens as an untitled copy however it is opened (the command line,
  // Open, a recent file), so that Save asks for a name and never writes over the example.
  example_ = RecentFiles::isExample(path);
  path_ = example_ ? QString() : path;
  recovered_ = false;
  shown_->setTeaching(t_.get());
  commands_->setTeaching(t_.get());
  eval_->setTeaching(t_.get());
  undo_.clear();
  evaluations_changed_ = false;
  if (!path.isEmpty()) recent_->add(path);
  statusBar()->clearMessage();  // words about the session before (a take-over, a run) no longer hold
  refreshAll();
  shown_->show(t_->history().latestPractice(), -1);  // the whole run
  // Where teaching was; with no practice run yet, the first primitive's region (a new session
  // is in phase 1, whose courses are the regions).
  if (const core::RunRecord* r = t_->history().latestPractice()) toolbar_->setCourse(r->course);
  else if (!t_->learner().primitives().empty()) toolbar_->setCourse(core::CourseId::region(t_->learner().primitives().front()));
  if (!t_->history().latestPractice()) highlightCourse();  // no run to show: where teaching starts
  noteSessionShown();
  // The course being taught is the one evaluated (a course set unchanged gave no signal).
  eval_->chooseCourse(toolbar_->course());
  if (const std::string note = t_->learner().budgetNote(); !note.empty()) {
    // Said once the window is up, without blocking: the session is usable meanwhile.
    const QString text = (path.isEmpty() ? tr("This session") : QFileInfo(path).fileName()) + ": " +
                         QString::fromStdString(note) + ".";
    QTimer::singleShot(0, this, [this, text] {
      auto* box = new QMessageBox(QMessageBox::Information, tr("Tuning cut short"), text, QMessageBox::Ok, this);
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->open();
    });
  }
  updateTitle();
  updateActions();
}

bool MainWindow::openSession(const QString& p, bool confirm_discard) {
  std::unique_ptr<sim::Teaching> t;
  try {
    t = sim::Teaching::open(p.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot open session"), QString::fromStdString(e.what()) + tr("\n\nThe current session is kept."));
    return false;
  }
  // Asked only once the file is known to open: a broken file never costs the current work.
  if (confirm_discard && !confirmDiscard(tr("open another session"))) return false;
  setTeaching(std::move(t), p);
  showOpened(p);
  return true;
}

void MainWindow::showOpened(const QString& p) {
  const core::RunRecord* r = t_->history().latestPractice();
  statusBar()->showMessage(r ? tr("Opened %1. Practice run #%2 is shown: drag along its path to correct it, or Suggest "
                                  "feedback (Ctrl+T).").arg(QFileInfo(p).fileName()).arg(r->id)
                             : tr("Opened %1.").arg(QFileInfo(p).fileName()),
                           0);
}

QString MainWindow::layoutKey(const char* what) const {
  // One layout per screen size: a layout arranged on a small screen is not forced onto a
  // larger one (nor the reverse); each size keeps its own.
  const QSize avail = screen() ? screen()->availableGeometry().size() : QSize();
  return QString("window/%1x%2/%3").arg(avail.width()).arg(avail.height()).arg(what);
}

bool MainWindow::openExample() { return openExample(RecentFiles::examplePath()); }

bool MainWindow::openExample(const QString& p) {
  try {
    std::unique_ptr<sim::Teaching> t;
    if (!p.isEmpty()) {
      t = sim::Teaching::open(p.toStdString());
    } else {
      // No example beside the binary (a copy run from elsewhere, or not built): taught here by
      // the same scripted teacher and seed as `scaffold example`, the same session, in about
      // a second.
      QApplication::setOverrideCursor(Qt::WaitCursor);
      struct Restore {
        ~Restore() { QApplication::restoreOverrideCursor(); }
      } restore;
      const sim::Track track = sim::Track::load(sim::defaultTrackPath());
      t = sim::Teaching::fromSession(sim::teachExample(track, sim::kDefaultTrackFile), "the example session");
    }
    // An untitled copy: Save asks where, so the example itself stays as it is.
    setTeaching(std::move(t), {});
    example_ = true;
    updateTitle();
    statusBar()->showMessage(tr("The example session. Its last run is yours to correct: drag along the path, or "
                                "Suggest feedback (Ctrl+T)."),
                             0);
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot open the example"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::save() {
  if (!path_.isEmpty()) return saveSessionTo(path_);
  const QString p = askSaveFileName(this, tr("Save session"), kUntitledName, tr("Sessions (*.json)"), "json");
  return !p.isEmpty() && saveSessionTo(p);
}

bool MainWindow::saveSessionTo(const QString& p) {
  // Never over the shipped example, whatever name the file question was given: a Save As onto
  // its path had made it the session's file, and every Ctrl+S after wrote over it.
  if (RecentFiles::isExample(p)) {
    QMessageBox::warning(this, tr("Save session"),
                         tr("%1 is the example session Scaffold ships; it is not written over. Save your session under "
                            "another name.").arg(p));
    return false;
  }
  if (busy()) waitIdle();  // the image is made from the learner the worker may be re-deriving
  try {
    core::saveSession(p.toStdString(), t_->image());
    path_ = p;
    undo_.setClean();
    evaluations_changed_ = false;
    recovered_ = false;  // saved: the file's own work now
    recent_->add(p);
    updateTitle();
    removeRecovery();
    study("session_saved", {{"file", p.toStdString()}});
    if (study_) study_->sync();
    statusBar()->showMessage(tr("Saved %1").arg(p), 4000);
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot save session"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::markRecovered() {
  recovered_ = true;
  study("session_recovered", {{"file", path_.toStdString()}});
  undo_.resetClean();  // nothing on the stack, but not what any file holds
  updateTitle();
  autosave();
  statusBar()->showMessage(tr("Recovered the session autosaved before Scaffold last closed without saving. It is not "
                              "saved yet: Save (Ctrl+S) keeps it."),
                           0);
}

void MainWindow::updateTitle() {
  const QString name = !path_.isEmpty() ? (recovered_ ? tr("%1 (recovered)") : QString("%1")).arg(QFileInfo(path_).fileName())
                       : example_         ? tr("example (a copy)")
                       : recovered_       ? tr("recovered session")
                                          : tr("untitled");
  setWindowTitle(tr("Scaffold — %1 [*]").arg(name));
  setWindowModified(unsaved());
}

bool MainWindow::confirmDiscard(const QString& going) {
  // A demonstration or live practice run being driven, or a demonstration not yet kept, is not
  // in the session: saving cannot keep it, so it is named on its own, with what keeps it.
  const bool driving = commands_->demonstrating();
  if (!unsaved() && !driving) return true;
  const QString name = commands_->demoName();
  const QString what =
      !driving                      ? QString()
      : commands_->practisingLive()
          ? tr("The live practice run has not ended: if you %1 now, it is lost. To keep it, choose Cancel, then end "
               "it (Esc) and keep it (Ctrl+K if you drove some of it).").arg(going)
      : commands_->demoPending()
          ? tr("The %1 has ended but has not been kept: if you %2 now, it is lost. To keep it, choose Cancel, "
               "then Keep (Ctrl+K).").arg(name, going)
          : tr("The %1 is still being driven: if you %2 now, it is lost. To keep it, choose Cancel, end it (Esc), "
               "then Keep (Ctrl+K).").arg(name, going);
  if (!unsaved()) {
    const auto b = QMessageBox::question(this, tr("Unsaved work"), what, QMessageBox::Discard | QMessageBox::Cancel,
                                         QMessageBox::Cancel);
    return !ended_ && b == QMessageBox::Discard;
  }
  const QString text = tr("The session has unsaved changes. Save them first?");
  const auto b = QMessageBox::question(this, tr("Unsaved work"), driving ? what + "\n\n" + text : text,
                                       QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  // Only an answer decides: no button (the window ended from outside while the question was up,
  // which ends its event loop) is Cancel; it had been taken for Save.
  if (ended_ || (b != QMessageBox::Save && b != QMessageBox::Discard)) return false;
  return b == QMessageBox::Discard || save();
}

bool MainWindow::event(QEvent* e) {
  if (e->type() == QEvent::WindowBlocked) teleop_->hold(true);
  if (e->type() == QEvent::WindowUnblocked) {
    teleop_->hold(false);
    // A dialog closed. Without a window manager to hand the keyboard back (a bare X server, some
    // kiosk set-ups) it went to no window, and the keys that drive and teach did nothing.
    QTimer::singleShot(0, this, [this] {
      if (!QApplication::activeWindow() && isVisible() && !QApplication::activeModalWidget()) activateWindow();
    });
  }
  return QMainWindow::event(e);
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (busy()) waitIdle();
  if (!confirmDiscard(tr("quit"))) return e->ignore();
  QSettings s;
  s.setValue(layoutKey("geometry"), saveGeometry());
  s.setValue(layoutKey("state"), saveState(kLayoutVersion));
  removeRecovery();
  // A demonstration or live run being driven, or waiting for Keep, goes with the window.
  study("window_closed", {{"unsaved_discarded", unsaved()}, {"demonstration_dropped", commands_->demonstrating()}});
  closed_ = true;  // the person's choice is made: a signal before the process ends changes nothing
  e->accept();
}

void MainWindow::endFromOutside(const char* signal) {
  if (closed_ || std::exchange(ended_, true)) return;
  if (busy()) waitIdle();
  const bool unsaved_work = unsaved();
  const bool kept = autosave();  // or, with nothing unsaved, the recovery file goes
  QSettings s;
  s.setValue(layoutKey("geometry"), saveGeometry());
  s.setValue(layoutKey("state"), saveState(kLayoutVersion));
  // For the next start's question: not a crash, an end from outside; and, when this last
  // autosave failed, that the file holds older work (an earlier autosave's), if any.
  const QString key = recoverySettingsKey(recoveryPath());
  if (unsaved_work) s.setValue(key + "/ended", QString(signal));
  if (unsaved_work && !kept) {
    s.setValue(key + "/stale", true);
    // No dialog can say it now: the terminal it was started from is told.
    std::cerr << "scaffold: ended by " << signal << "; the unsaved work could not be kept for recovery ("
              << recoveryPath().toStdString() << ")\n";
  }
  study("window_ended", {{"signal", signal},
                         {"unsaved_kept_for_recovery", unsaved_work && kept},
                         {"demonstration_dropped", commands_->demonstrating()}});
  if (study_) study_->sync();
  if (study_ && study_->log().stopped())
    std::cerr << "scaffold: the study log could not be closed: " << core::lineForTerminal(study_->log().problem()) << "\n";
}

void MainWindow::noteSessionShown() {
  study("session_shown", {{"file", path_.toStdString()},
                          {"example", example_},
                          {"runs", static_cast<long long>(t_->history().runs.size())},
                          {"next_run", t_->history().next_id},
                          {"course", toolbar_->course().name()}});
}

void MainWindow::study(const std::string& event, const core::StudyLog::Fields& fields) {
  if (study_) study_->note(event, fields);
}

void MainWindow::setStudyLog(std::unique_ptr<core::StudyLog> log) {
  delete study_;
  study_ = new StudyRecorder(std::move(log), this);
  study_->watch(*this);
  commands_->setNote([this](const std::string& e, const core::StudyLog::Fields& f) { study(e, f); });
  noteSessionShown();  // where the log starts: the session and course on screen
  // Said for as long as it records: a participant knows, and a researcher sees it is on.
  auto* line = new QLabel(tr("● Study log: %1").arg(QFileInfo(QString::fromStdString(study_->log().path())).fileName()), this);
  line->setObjectName("StudyLogLine");
  line->setToolTip(tr("What is done in this window is written to %1 (docs/workstation.md, \"Study logs\").")
                       .arg(QString::fromStdString(study_->log().path())));
  statusBar()->addPermanentWidget(line);
  connect(study_, &StudyRecorder::moved, this, [this, line](const QString& notice) {
    line->setText(tr("● Study log: %1").arg(QFileInfo(QString::fromStdString(study_->log().path())).fileName()));
    warnAboutStudyLog(notice + ".");
  });
  connect(study_, &StudyRecorder::stopped, this, [this, line](const QString& problem) {
    line->setText(tr("⚠ Study log stopped"));
    line->setToolTip(problem);
    warnAboutStudyLog(tr("%1\n\nTeaching goes on; nothing of the session is lost, but no more events are written to "
                         "the log.").arg(problem));
  });
  // Held back while a run is driven: a dialog then took the driving keys (and its time counted
  // as demonstrating); said once the demonstration or live run has been kept or discarded.
  connect(commands_, &TeachingCommands::demoChanged, this, [this] {
    if (commands_->demonstrating() || study_warning_.isEmpty()) return;
    warnAboutStudyLog(std::exchange(study_warning_, {}));
  });
}

void MainWindow::warnAboutStudyLog(const QString& text) {
  if (ended_) return;  // ending from outside: no dialog would be answered (it held the process)
  if (commands_->demonstrating()) {
    study_warning_ += (study_warning_.isEmpty() ? "" : "\n\n") + text;
    return;
  }
  // After the event that failed has finished (a dialog inside a key press would hold it).
  QTimer::singleShot(0, this, [this, text] {
    if (!ended_) QMessageBox::warning(this, tr("Study log"), text);
  });
}

void MainWindow::removeRecovery() {
  if (wrote_recovery_) QFile::remove(recoveryPath());
  wrote_recovery_ = false;
}

bool MainWindow::autosave() {
  if (busy()) return false;
  if (!unsaved()) return removeRecovery(), true;
  try {
    // Which file it is the work of, and when, for the question after a crash.
    QSettings settings;
    const QString key = recoverySettingsKey(recoveryPath());
    core::saveSession(recoveryPath().toStdString(), t_->image());
    // Absolute: the next start may be in another folder (a relative name had saved the
    // recovered work over another folder's file of that name).
    settings.setValue(key + "/path", path_.isEmpty() ? QString() : QFileInfo(path_).absoluteFilePath());
    settings.setValue(key + "/time", QDateTime::currentDateTime());
    settings.remove(key + "/ended");
    settings.remove(key + "/stale");
    wrote_recovery_ = true;
    return true;
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 5000);
    return false;
  }
}

bool MainWindow::exportVideo(const QString& path) {
  const core::RunRecord* r = shown_->shownRun();
  if (!r) return false;
  QString message;
  const bool ok = ui::exportRunVideo(this, path, *t_, *r, shown_->bySelection(), &message);
  statusBar()->showMessage(message, 5000);
  return ok;
}

}  // namespace scaffold::ui
