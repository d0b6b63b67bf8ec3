// The teaching workstation's main window. It arranges: the F3MRP world view in the centre,
// the docks (feedback palette, playback, datasets, run history, the analysis views), the
// menus made from the shortcut table, and the session file's lifecycle. What a teaching step
// does is sim::Teaching's; the window calls it, re-derives on a background task (the window
// stays responsive and the step can be cancelled) and makes each step undoable.
#pragma once
#include <QFileInfo>
#include <QMainWindow>
#include <QUndoStack>
#include <map>
#include <memory>

#include "core/study_log.h"
#include "sim/teaching.h"
#include "ui/shortcuts.h"

class QDockWidget;
class QLabel;

namespace scaffold::ui {

class BackgroundTask;
class CameraPanel;
class DatasetsDock;
class DemoBar;
class EvaluateView;
class FeedbackDock;
class HistoryDock;
class LearningCurveView;
class PlaybackDock;
class RecentFiles;
class RunPresenter;
class SelectionView;
class StudyRecorder;
class TeachingCommands;
class TeachingToolbar;
class TeleopLoop;
class ViewToolbar;
class WorldView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow(std::unique_ptr<sim::Teaching> t, const QString& session_path, QWidget* parent = nullptr);
  ~MainWindow() override;
  // The session shown was recovered from the autosave after a crash: it is unsaved work (the
  // title has "*", Quit and New ask) until it is saved, and the status bar says so. The
  // recovery file is written again at once, so a second crash does not lose it.
  void markRecovered();
  // What the 60 s timer does: unsaved work is written to recoveryPath(); with none (saved, or
  // undone back to what the file holds) the recovery file goes, so it never offers back a
  // state that is not the window's.
  bool autosave();  // true when the recovery file holds the unsaved work (or none is needed)
  // Ended from outside (a logout, a shutdown, kill: `signal` names it), where no question can
  // be asked: unsaved work goes to the recovery file, which the next start offers back, and
  // the study log gets its closing line. The caller then ends the event loop.
  void endFromOutside(const char* signal);
  bool endedFromOutside() const { return ended_; }
  bool closedByPerson() const { return closed_; }  // closed after its question (or with none needed)
  // Where the settings say whose work a recovery file holds and when it was written
  // ("recovery/recovery-1" + "/path", "/time"): each window's file has its own.
  static QString recoverySettingsKey(const QString& recovery_file) {
    return "recovery/" + QFileInfo(recovery_file).completeBaseName();
  }

  sim::Teaching& teaching() { return *t_; }
  QUndoStack& undoStack() { return undo_; }
  WorldView* worldView() { return view_; }
  FeedbackDock* feedbackDock() { return feedback_; }
  RunPresenter* presenter() { return shown_; }
  TeachingCommands* commands() { return commands_; }
  TeleopLoop* teleop() { return teleop_; }
  TeachingToolbar* toolbar() { return toolbar_; }
  DemoBar* demoBar() { return demo_bar_; }
  EvaluateView* evaluateView() { return eval_; }
  LearningCurveView* learningCurveView() { return curve_; }
  SelectionView* selectionView() { return selview_; }
  CameraPanel* cameraPanel() { return camera_; }
  HistoryDock* historyDock() { return history_; }
  // From now on what the person does is noted in `log` (a permanent line in the status bar
  // says so); a log that stops (a full disk) is said once, and teaching goes on.
  void setStudyLog(std::unique_ptr<core::StudyLog> log);
  StudyRecorder* studyRecorder() { return study_; }
  // The dock holding a view ("evaluate", "learning", "selection", "camera"), or nullptr.
  QDockWidget* dock(const QString& view) const;
  QAction* action(Command c) const { return actions_.at(c); }
  // Shows history run `id` with the playback at step k (-1: the last step); false if no such run.
  bool showRunId(int id, int step = -1);
  // The support map of the scaffolded policy along the centreline at `speed` m/s.
  void setSupportMap(bool on, double speed);
  // Writes the shown run as a video (the File menu's action, without the dialogs).
  bool exportVideo(const QString& path);
  bool busy() const;
  static QString recoveryPath();

  // Teaching commands (also used by tests).
  void setCourse(const core::CourseId& c);
  void highlightCourse();  // tints the chosen course's region on the track
  void practice();
  void applyFeedback(const core::FeedbackItem& item);
  // false: error shown, current session kept. With confirm_discard, unsaved work is asked
  // about once the file has opened.
  bool openSession(const QString& path, bool confirm_discard = false);
  // The example session, as an untitled copy (Save asks where): the file the build made
  // (RecentFiles::examplePath()), or with none (empty), the same session taught here by the
  // scripted teacher. false: the error is shown, the current session kept.
  bool openExample();
  bool openExample(const QString& prebuilt);
  bool saveSessionTo(const QString& path);
  void waitIdle();  // for tests: until the background task is done

 protected:
  void closeEvent(QCloseEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  // A modal dialog over the window holds a demonstration or live practice run being driven:
  // no key can steer it while the dialog is up.
  bool event(QEvent* e) override;

 private:
  void keepOnScreen();  // the restored window moved within the screen if it is not
  // Saved dock layouts of another version are ignored (4: the view toolbar; datasets and
  // camera beside playback).
  static constexpr int kLayoutVersion = 4;
  static constexpr double kZoomStep = 1.25;  // one Zoom in / Zoom out
  static constexpr const char* kUntitledName = "session.json";  // what Save and Save As offer a new session
  void showOpened(const QString& path);  // the status bar's words on what an opened session shows
  QString layoutKey(const char* what) const;  // QSettings key of the saved layout for this screen size
  void buildActions();
  void buildDocks();
  void connectCommands();
  void setTeaching(std::unique_ptr<sim::Teaching> t, const QString& path);
  void refreshAll();
  void updateTitle();
  void updateSupportMap();
  // Asks about unsaved work before the window will `going` ("quit", "open another session"):
  // true to go on.
  bool confirmDiscard(const QString& going);
  bool save();
  void setBusy(bool busy);
  void updateActions();  // what can be done now: busy, demonstrating, a demonstration to keep
  void updateToolbarRows();
  int sideDockWidth(const QDockWidget* d) const;  // the Feedback or Run history dock's width at first start
  int bottomDockHeight() const;                    // the bottom docks' height at first start
  void showShortcuts();

  std::unique_ptr<sim::Teaching> t_;
  QString path_;
  bool example_ = false;  // an untitled copy of the example session
  bool recovered_ = false;  // the autosave of a session that was not closed cleanly
  QUndoStack undo_;
  // Evaluations are saved with the session but are not teaching, so not on the undo stack:
  // one added or cleared since the last save is unsaved work of its own.
  bool evaluations_changed_ = false;
  // The recovery file is this window's: removed when its work is saved, undone or discarded,
  // and only then (one the window could not read at its start, or a person declined, stays).
  bool wrote_recovery_ = false;
  bool ended_ = false;  // endFromOutside ran: no question is asked and none decides anything
  bool closed_ = false;  // closeEvent accepted
  void removeRecovery();
  bool unsaved() const { return !undo_.isClean() || evaluations_changed_; }
  std::map<Command, QAction*> actions_;
  WorldView* view_ = nullptr;
  FeedbackDock* feedback_ = nullptr;
  PlaybackDock* playback_ = nullptr;
  DatasetsDock* datasets_ = nullptr;
  HistoryDock* history_ = nullptr;
  EvaluateView* eval_ = nullptr;
  LearningCurveView* curve_ = nullptr;
  SelectionView* selview_ = nullptr;
  CameraPanel* camera_ = nullptr;
  QDockWidget *eval_dock_ = nullptr, *curve_dock_ = nullptr, *sel_dock_ = nullptr, *camera_dock_ = nullptr;
  TeachingToolbar* toolbar_ = nullptr;
  ViewToolbar* view_bar_ = nullptr;
  DemoBar* demo_bar_ = nullptr;
  BackgroundTask* task_ = nullptr;
  TeachingCommands* commands_ = nullptr;
  TeleopLoop* teleop_ = nullptr;
  RecentFiles* recent_ = nullptr;
  RunPresenter* shown_ = nullptr;
  StudyRecorder* study_ = nullptr;  // none: no study log
  void study(const std::string& event, const core::StudyLog::Fields& fields = core::StudyLog::Fields::object());
  void noteSessionShown();
  void warnAboutStudyLog(const QString& text);  // a dialog now, or once no run is being driven
  QString study_warning_;                       // held back while a run is driven
};

}  // namespace scaffold::ui
