#include "ui/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTextBrowser>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "ui/save_dialog.h"
#include "ui/status_line.h"
#include "ui/analysis_dock.h"
#include "ui/background_task.h"
#include "ui/drive_keys.h"
#include "ui/user_guide.h"
#include "ui/camera_panel.h"
#include "ui/datasets_dock.h"
#include "ui/demo_bar.h"
#include "ui/evaluate_view.h"
#include "ui/feedback_dock.h"
#include "ui/history_dock.h"
#include "ui/learning_curve_view.h"
#include "ui/playback_dock.h"
#include "ui/recent_files.h"
#include "ui/run_presenter.h"
#include "ui/selection_view.h"
#include "ui/study_recorder.h"
#include "ui/teaching_commands.h"
#include "ui/teaching_toolbar.h"
#include "ui/teleop_loop.h"
#include "ui/video_export.h"
#include "ui/world_view.h"

namespace scaffold::ui {


QString MainWindow::recoveryPath() { return RecentFiles::recoveryPath(); }

MainWindow::MainWindow(std::unique_ptr<sim::Teaching> t, const QString& path, QWidget* parent)
    : QMainWindow(parent), t_(std::move(t)), path_(path) {
  setObjectName("MainWindow");
  task_ = new BackgroundTask(this);
  teleop_ = new TeleopLoop(this);
  buildActions();
  // The centre: the demonstration bar above the world view (it never covers the track).
  auto* centre = new QWidget(this);
  auto* cl = new QVBoxLayout(centre);
  cl->setContentsMargins(0, 0, 0, 0);
  cl->setSpacing(0);
  demo_bar_ = new DemoBar(action(Command::KeepDemo), action(Command::DiscardDemo), centre);
  view_ = new WorldView(centre);
  cl->addWidget(demo_bar_);
  cl->addWidget(view_, 1);
  setCentralWidget(centre);
  setStatusBar(new StatusLine(this));
  buildDocks();
  connectCommands();
  new DriveKeys(this, view_, [this] { return teleop_->active(); });
  statusBar()->addPermanentWidget(new TaskIndicator(task_, this));
  auto* autosave_timer = new QTimer(this);
  autosave_timer->setInterval(60'000);
  connect(autosave_timer, &QTimer::timeout, this, &MainWindow::autosave);
  autosave_timer->start();
  connect(task_, &BackgroundTask::runningChanged, this, &MainWindow::setBusy);
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
  connect(&undo_, &QUndoStack::indexChanged, this, [this] {
    updateTitle();
    refreshAll();
  });
  QSettings s;
  const bool placed = restoreGeometry(s.value(layoutKey("geometry")).toByteArray());
  if (!placed) {
    // 1280x820, or the screen's available area if smaller (a 900x600 screen gets all of it).
    const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1280, 820);
    resize(std::min(1280, avail.width()), std::min(820, avail.height()));
  }
  // The docks' layout once the window is shown at its size: restored before, the docks' sizes
  // were lost (Qt gave them their defaults, squeezing the world view), and saved so again.
  const QByteArray state = s.value(layoutKey("state")).toByteArray();
  const QRect restored = placed ? geometry() : QRect();
  QTimer::singleShot(0, this, [this, state, restored] {
    // Only the restored place is corrected: a size the caller set since (`scaffold screenshot
    // --size`) is kept as it is.
    if (restored.isValid() && size() == restored.size()) keepOnScreen();
    if (restoreState(state, kLayoutVersion)) return;
    // First start: most of the window for the world view, docks in proportion to the window
    // so that a small one keeps a usable view.
    resizeDocks({playback_}, {bottomDockHeight()}, Qt::Vertical);
    resizeDocks({feedback_, history_}, {sideDockWidth(feedback_), sideDockWidth(history_)}, Qt::Horizontal);
  });
  const QString opened = path_;  // the example's is not kept (setTeaching)
  setTeaching(std::move(t_), opened);
  // The first words for a newcomer: where to start, or what the opened session shows.
  if (!opened.isEmpty() && !t_->history().runs.empty()) showOpened(opened);
  else if (t_->history().runs.empty())
    statusBar()->showMessage(tr("New here? File > Open example shows a taught robot. Or pick a course and Demonstrate "
                                "(Ctrl+D). F1 lists the keys."));
}

// Clearing the undo stack on destruction emits its signals: nothing of the window may react then.
MainWindow::~MainWindow() {
  waitIdle();
  undo_.disconnect(this);
  // Its last lines before the views and the commands that note through it go.
  commands_->setNote({});
  delete study_;
  study_ = nullptr;
}

void MainWindow::waitIdle() { task_->wait(); }

// A restored position that leaves part of the window off the screen (without a window manager
// the window came back 20 px lower each time, its status bar below the screen's edge) is moved,
// and if need be shrunk, to lie within the screen's available area.
void MainWindow::keepOnScreen() {
  if (!screen() || isMaximized() || isFullScreen()) return;
  const QRect avail = screen()->availableGeometry(), frame = frameGeometry();
  if (avail.contains(frame)) return;
  const QSize margins = frame.size() - size();
  resize(std::min(width(), avail.width() - margins.width()), std::min(height(), avail.height() - margins.height()));
  const QRect f = frameGeometry();
  move(std::clamp(f.x(), avail.left(), avail.right() + 1 - f.width()), std::clamp(f.y(), avail.top(), avail.bottom() + 1 - f.height()));
}

bool MainWindow::busy() const { return task_->running(); }

namespace {
// A menu shows only an action's first key; one with more (Redo: Ctrl+Shift+Z and Ctrl+Y, the
// zoom keys) would hide keys that work and that F1 lists. Text after a tab is what a menu
// shows in the key column instead. The undo stack rewrites Redo's text after every step
// ("Redo Practice run"), so the keys are put back whenever the text changes.
void showAllKeysInMenu(QAction* a, const QList<QKeySequence>& keys) {
  if (keys.size() < 2) return;
  QStringList names;
  for (const QKeySequence& k : keys) names << k.toString(QKeySequence::NativeText);
  const QString column = names.join(", ");
  auto put = [a, column] {
    if (!a->text().contains('\t')) a->setText(a->text() + '\t' + column);
  };
  QObject::connect(a, &QAction::changed, a, put);
  put();
}
}  // namespace

// The menus' actions from the shortcut table; the toolbar shows the teaching ones.
void MainWindow::buildActions() {
  std::map<std::string, QMenu*> menus;
  for (const char* m : {"File", "Edit", "Teach", "View", "Help"}) menus[m] = menuBar()->addMenu(tr("&%1").arg(tr(m)));
  menus["View"]->setObjectName("ViewMenu");
  for (const Shortcut& s : shortcutTable()) {
    if (!s.command || !s.menu) continue;
    QAction* a = *s.command == Command::Undo   ? undo_.createUndoAction(this, tr(s.text))
                 : *s.command == Command::Redo ? undo_.createRedoAction(this, tr(s.text))
                                               : new QAction(tr(s.text), this);
    a->setShortcuts(s.keys);
    showAllKeysInMenu(a, s.keys);
    a->setToolTip(QString("%1 (%2)").arg(tr(s.help), s.keys.value(0).toString(QKeySequence::NativeText)));
    a->setObjectName(QString("Action%1").arg(static_cast<int>(*s.command)));
    const Command c = *s.command;
    if (c == Command::Quit || c == Command::ExportVideo || c == Command::KeepDemo || c == Command::Practice ||
        c == Command::SuggestFeedback)
      menus[s.menu]->addSeparator();
    menus[s.menu]->addAction(a);
    actions_[c] = a;
  }
  menus["View"]->addSeparator();
  auto* recent = new QMenu(tr("Open &Recent"), this);
  menus["File"]->insertMenu(action(Command::Save), recent);
  recent_ = new RecentFiles(recent, this);
  toolbar_ = new TeachingToolbar(
      {action(Command::Demonstrate), action(Command::Practice), action(Command::PractiseLive), action(Command::PlayPause)}, this);
  view_bar_ = new ViewToolbar(action(Command::FollowRobot), action(Command::SupportMap), this);
  addToolBar(toolbar_);
  addToolBar(view_bar_);
  // The course chosen is tinted on the track: where the next demonstration or practice run
  // goes (a newcomer could not tell where "left turn region" was until one started).
  connect(toolbar_, &TeachingToolbar::courseChanged, this, &MainWindow::highlightCourse);
  connect(toolbar_, &TeachingToolbar::courseChanged, this, [this] { eval_->chooseCourse(toolbar_->course()); });
  // A longer count widens the teaching toolbar: look again at whether one row holds both,
  // once the label's new size has reached the toolbar's layout.
  connect(toolbar_, &TeachingToolbar::counterChanged, this,
          [this] { QMetaObject::invokeMethod(this, &MainWindow::updateToolbarRows, Qt::QueuedConnection); });
}

void MainWindow::buildDocks() {
  feedback_ = new FeedbackDock(action(Command::SuggestFeedback), this);
  auto* here = new QToolButton;  // text, enabled state and tooltip follow the action
  here->setDefaultAction(action(Command::DemonstrateHere));
  feedback_->addSegmentAction(here);
  playback_ = new PlaybackDock(this);
  datasets_ = new DatasetsDock(this);
  history_ = new HistoryDock(this);
  addDockWidget(Qt::RightDockWidgetArea, feedback_);
  addDockWidget(Qt::BottomDockWidgetArea, playback_);
  addDockWidget(Qt::LeftDockWidgetArea, history_);
  // The right column is the feedback palette's alone (its suggestions need the height); the
  // datasets, the camera and the analysis views are tabs beside playback at the bottom, so
  // the world view keeps most of the window.
  eval_ = new EvaluateView(this);
  curve_ = new LearningCurveView(this);
  selview_ = new SelectionView(this);
  camera_ = new CameraPanel(this);
  eval_dock_ = new AnalysisDock(eval_, tr("Evaluate"), "EvaluateDock", this);
  curve_dock_ = new AnalysisDock(curve_, tr("Learning curve"), "LearningCurveDock", this);
  sel_dock_ = new AnalysisDock(selview_, tr("Selection"), "SelectionDock", this);
  camera_dock_ = new AnalysisDock(camera_, tr("Camera"), "CameraDock", this);
  addDockWidget(Qt::BottomDockWidgetArea, eval_dock_);
  for (QDockWidget* d : {eval_dock_, curve_dock_, sel_dock_, static_cast<QDockWidget*>(datasets_), camera_dock_})
    tabifyDockWidget(playback_, d);
  playback_->raise();
  QMenu* views = menuBar()->findChild<QMenu*>("ViewMenu");
  for (QDockWidget* d : findChildren<QDockWidget*>()) views->addAction(d->toggleViewAction());
  shown_ = new RunPresenter({view_, playback_, feedback_, history_, selview_, camera_, camera_dock_}, this);
  commands_ = new TeachingCommands({this, &undo_, task_, shown_, teleop_, toolbar_, demo_bar_}, this);
}

void MainWindow::connectCommands() {
  auto on = [this](Command c, auto slot) { connect(action(c), &QAction::triggered, this, slot); };
  on(Command::New, [this] {
    if (!confirmDiscard(tr("start a new session"))) return;
    // The track the session carries, not its file read again: the file may have moved, or be
    // named relative to wherever the session was made (the example names the shipped track
    // "resources/tracks/paper.json"), and a new session on the same track needs neither.
    const sim::Arena& a = t_->arena();
    setTeaching(sim::Teaching::onTrack(a.track(), a.trackFile()), {});
  });
  on(Command::Open, [this] {
    const QString p = askOpenFileName(this, tr("Open session"), tr("Sessions (*.json)"));
    if (!p.isEmpty()) openSession(p, true);
  });
  on(Command::OpenExample, [this] {
    if (confirmDiscard(tr("open the example"))) openExample();
  });
  on(Command::Save, [this] { save(); });
  on(Command::SaveAs, [this] {
    // An untitled session is offered the name Save offers it.
    const QString p = askSaveFileName(this, tr("Save session as"), path_.isEmpty() ? kUntitledName : path_,
                                      tr("Sessions (*.json)"), "json");
    if (!p.isEmpty()) saveSessionTo(p);
  });
  on(Command::ExportVideo, [this] {
    const core::RunRecord* r = shown_->shownRun();
    if (!r)
      return statusBar()->showMessage(t_->history().runs.empty()
                                          ? tr("No run to export yet: demonstrate (Ctrl+D) or make a practice run (Ctrl+P) first.")
                                          : tr("Pick a run in the history first."),
                                      4000);
    const QString p = askSaveFileName(this, tr("Export video"), QString("run%1.mp4").arg(r->id), tr("Videos (*.mp4 *.avi)"), "mp4");
    if (!p.isEmpty()) exportVideo(p);
  });
  on(Command::Quit, [this] { close(); });
  on(Command::Demonstrate, [this] {
    if (commands_->demonstrating()) return statusBar()->showMessage(commands_->finishFirst(), 4000);
    playback_->stop();
    commands_->demonstrate();
  });
  on(Command::DemonstrateHere, [this] {
    if (commands_->demonstrating()) return statusBar()->showMessage(commands_->finishFirst(), 4000);
    const auto [first, last] = shown_->selection();
    const core::RunRecord* run = shown_->shownRun();
    if (!run || first < 0) return statusBar()->showMessage(tr("Select a segment of a run first (drag along its path)."), 4000);
    playback_->stop();
    commands_->demonstrateFrom(*run, first, last);
  });
  on(Command::KeepDemo, [this] { commands_->keepDemo(); });
  on(Command::DiscardDemo, [this] { commands_->discardDemo(); });
  on(Command::Practice, [this] { commands_->practice(); });
  on(Command::PractiseLive, [this] {
    playback_->stop();
    commands_->practiseLive();
  });
  // Half-speed driving, a preference of the person's (kept across sessions and starts).
  QAction* half = action(Command::HalfSpeed);
  half->setCheckable(true);
  half->setChecked(QSettings().value("teach/half_speed", false).toBool());
  teleop_->setHalfSpeed(half->isChecked());
  connect(half, &QAction::toggled, this,
          [this](bool on) { teleop_->setHalfSpeed(on), QSettings().setValue("teach/half_speed", on), commands_->refreshBar(); });
  QAction* coach = action(Command::CoachKeys);  // correcting keys in live practice, a preference too
  coach->setCheckable(true);
  coach->setChecked(QSettings().value("teach/coach_keys", false).toBool());
  teleop_->setCoachKeys(coach->isChecked());
  connect(coach, &QAction::toggled, this,
          [this](bool on) { QSettings().setValue("teach/coach_keys", on), commands_->setCoachKeys(on); });
  on(Command::PlayPause, [this] { playback_->togglePlay(); });
  on(Command::PlaybackStart, [this] { playback_->seek(0); });
  on(Command::PlaybackEnd, [this] { playback_->seek(-1); });
  on(Command::SuggestFeedback, [this] { shown_->suggest(true); });
  on(Command::ToggleColouring, [this] { view_bar_->setColouring(!shown_->bySelection()); });
  // Following is a preference too: a person who turned it off found it on again after reopening.
  action(Command::FollowRobot)->setChecked(QSettings().value("view/follow", true).toBool());
  view_->setFollowEnabled(action(Command::FollowRobot)->isChecked());
  on(Command::FollowRobot, [this] {
    view_->setFollowEnabled(action(Command::FollowRobot)->isChecked());
    QSettings().setValue("view/follow", action(Command::FollowRobot)->isChecked());
  });
  on(Command::FitView, [this] { view_->endReview(), view_->fitView(); });
  on(Command::ZoomIn, [this] { view_->zoomBy(kZoomStep); });
  on(Command::ZoomOut, [this] { view_->zoomBy(1 / kZoomStep); });
  on(Command::SupportMap, [this] {
    // Switched on: at the current speed, i.e. the shown run's commanded speed at the playback step.
    const core::RunRecord* r = shown_->shownRun();
    const int k = playback_->step();
    if (action(Command::SupportMap)->isChecked() && r && r->full_trace && k >= 0 && k < static_cast<int>(r->trace.size())) {
      view_bar_->setSupportSpeed(std::clamp(r->trace[static_cast<std::size_t>(k)].a[0], 0.1, 3.0));
    }
    updateSupportMap();
  });
  on(Command::Shortcuts, [this] { showShortcuts(); });
  // Beside the window, not modal: a person follows it while teaching. One at a time.
  on(Command::UserGuide, [this] {
    auto* guide = findChild<UserGuide*>();
    if (!guide) {
      guide = new UserGuide(this);
      guide->setAttribute(Qt::WA_DeleteOnClose);
    }
    guide->show();
    guide->raise();
  });
  // Undo and redo say what they did (the stack has already moved when these run).
  on(Command::Undo, [this] {
    const QUndoCommand* c = undo_.command(undo_.index());
    QStringList redo;
    for (const QKeySequence& k : action(Command::Redo)->shortcuts()) redo << k.toString(QKeySequence::NativeText);
    if (c) statusBar()->showMessage(tr("Undone: %1. Redo: %2.").arg(c->text(), redo.join(tr(" or "))), 5000);
  });
  on(Command::Redo, [this] {
    const QUndoCommand* c = undo_.command(undo_.index() - 1);
    if (c) statusBar()->showMessage(tr("Redone: %1.").arg(c->text()), 5000);
  });
  connect(recent_, &RecentFiles::openRequested, this, [this](const QString& p) { openSession(p, true); });
  connect(view_bar_, &ViewToolbar::colouringChanged, shown_, &RunPresenter::setColouring);
  connect(view_bar_, &ViewToolbar::supportSpeedChanged, this, [this] { updateSupportMap(); });
  // A speed typed and entered (Return) hands the keyboard back to the world view: left in the
  // box, it took the window's keys (Ctrl+Z undid the typing, Ctrl+E moved to the line's end).
  // Not when the box lost the focus to something else: that keeps it.
  if (auto* box = view_bar_->findChild<QDoubleSpinBox*>("SupportSpeed"))
    connect(box, &QDoubleSpinBox::editingFinished, this, [this, box] {
      if (box->hasFocus()) view_->setFocus();
    });
  // The driving keys drive; Esc with nothing driven lets go of the selected segment.
  connect(view_, &WorldView::teleopKey, this, [this](int k) {
    if (!teleop_->key(k) && k == Qt::Key_Escape && !commands_->demonstrating()) shown_->deselect();
  });
  connect(commands_, &TeachingCommands::demoChanged, this, &MainWindow::updateActions);
  connect(shown_, &RunPresenter::selectionChanged, this, &MainWindow::updateActions);
  connect(feedback_, &FeedbackDock::applyRequested, this, [this] {
    QString why;
    const auto item = shown_->applicableItem(&why);
    if (!item) return statusBar()->showMessage(why, 5000);
    commands_->applyFeedback(*item, shown_->isLoadedSuggestion(*item));
    // Applied: the choice is spent, so a reflex Return on the next segment applies nothing
    // until a correction is chosen for it.
    feedback_->setOperator(FeedbackDock::kNoChoice);
  });
  auto show = [this](const QString& m, int ms) { statusBar()->showMessage(m, ms); };
  connect(datasets_, &DatasetsDock::message, this, [show](const QString& m) { show(m, 4000); });
  connect(eval_, &EvaluateView::message, this, [show](const QString& m) { show(m, 10000); });
  connect(eval_, &EvaluateView::resultsChanged, this, [this] {
    evaluations_changed_ = true;
    updateTitle();
  });
  connect(shown_, &RunPresenter::message, this, show);
  connect(commands_, &TeachingCommands::message, this, show);
  connect(commands_, &TeachingCommands::restored, this, &MainWindow::refreshAll);
  connect(history_, &HistoryDock::runChosen, this, [this](int id) {
    // While a demonstration or a live run is driven (or waits to be kept) the playback and the
    // views are its own: another run is not shown, and the list goes back to where it was.
    if (commands_->demonstrating()) {
      // After the click is done with the list (which sets its current row once more after
      // telling), not from within.
      QTimer::singleShot(0, this, [this] { history_->select(shown_->lastShown()); });
      return statusBar()->showMessage(commands_->finishFirst(), 4000);
    }
    // A message about the run shown before ("Practice run #28 is shown: ...") would now
    // describe the wrong run.
    if (!shown_->shownRun() || shown_->shownRun()->id != id) statusBar()->clearMessage();
    shown_->show(t_->history().find(id));
  });
  connect(history_, &HistoryDock::deleteRequested, commands_, &TeachingCommands::deleteDemonstration);
}

QDockWidget* MainWindow::dock(const QString& v) const {
  const std::map<QString, QDockWidget*> docks = {
      {"evaluate", eval_dock_}, {"learning", curve_dock_}, {"selection", sel_dock_}, {"camera", camera_dock_}};
  const auto it = docks.find(v);
  return it == docks.end() ? nullptr : it->second;
}

void MainWindow::setCourse(const core::CourseId& c) { toolbar_->setCourse(c); }

void MainWindow::highlightCourse() {
  view_->scene().highlight_region = toolbar_->course().region();  // "" for the full track: none
  // The course chosen comes into sight: a view zoomed on another run had hidden where a
  // newcomer was about to demonstrate.
  const sim::Track& track = t_->arena().track();
  const sim::Region* r = track.region(view_->scene().highlight_region);
  if (r && !commands_->demonstrating()) {
    bool seen = true;
    for (double s = r->from; s <= r->to + 1e-9 && seen; s += std::max(0.5, (r->to - r->from) / 8)) {
      const sim::Pose p = track.poseAt(std::min(s, r->to));
      seen = view_->inSight(p.x, p.y);
    }
    if (!seen) view_->fitView();
  }
  view_->redraw();
}


// ---- teaching commands ----------------------------------------------------------------

void MainWindow::setBusy(bool on) {
  shown_->setBusy(on);
  eval_->setLearnerBusy(on);
  updateActions();
}

void MainWindow::updateActions() {
  const bool busy = task_->running(), demo = commands_->demonstrating(), pending = commands_->demoPending();
  action(Command::Demonstrate)->setEnabled(!busy && !demo);
  action(Command::Practice)->setEnabled(!busy && !demo);
  action(Command::PractiseLive)->setEnabled(!busy && !demo);
  action(Command::DemonstrateHere)->setEnabled(!busy && !demo && shown_->selection().first >= 0);  // a segment to take over at
  // The playback is the demonstration's while one is driven or waits: K had started playing
  // the run shown before under it, and the view stopped following the robot.
  for (Command c : {Command::PlayPause, Command::PlaybackStart, Command::PlaybackEnd, Command::SuggestFeedback})
    action(c)->setEnabled(!demo);
  action(Command::KeepDemo)->setEnabled(pending && !busy);
  action(Command::DiscardDemo)->setEnabled(pending);
  toolbar_->setCourseEnabled(!demo);
  history_->setDeleteAllowed(!busy && !demo);
  if (busy || demo) {
    action(Command::Undo)->setEnabled(false);
    action(Command::Redo)->setEnabled(false);
  } else {
    action(Command::Undo)->setEnabled(undo_.canUndo());
    action(Command::Redo)->setEnabled(undo_.canRedo());
  }
}

void MainWindow::showShortcuts() {
  // A scrolling list that fits the screen (a message box would not, on a small one).
  QDialog d(this);
  d.setWindowTitle(tr("Keyboard shortcuts"));
  auto* l = new QVBoxLayout(&d);
  auto* text = new QTextBrowser(&d);
  text->setHtml(shortcutListHtml());
  auto* ok = new QDialogButtonBox(QDialogButtonBox::Ok, &d);
  connect(ok, &QDialogButtonBox::accepted, &d, &QDialog::accept);
  l->addWidget(text);
  l->addWidget(ok);
  const QRect screen = this->screen() ? this->screen()->availableGeometry() : QRect(0, 0, 900, 600);
  d.resize(std::min(640, screen.width() - 40), std::min(620, screen.height() - 60));
  d.exec();
}

void MainWindow::practice() { commands_->practice(); }

void MainWindow::applyFeedback(const core::FeedbackItem& item) { commands_->applyFeedback(item); }

// ---- display --------------------------------------------------------------------------

void MainWindow::refreshAll() {
  const core::History& h = t_->history();
  datasets_->refresh(t_->learner());
  history_->refresh(h, shown_->shownRun() ? shown_->shownRun()->id : -1);
  toolbar_->showCounts(h);
  curve_->setHistory(h.runs);
  shown_->refresh();
}

bool MainWindow::showRunId(int id, int step) {
  const core::RunRecord* r = t_->history().find(id);
  shown_->show(r, step);
  return r != nullptr;
}

void MainWindow::setSupportMap(bool on, double speed) {
  view_bar_->setSupportSpeed(speed);
  action(Command::SupportMap)->setChecked(on);
  updateSupportMap();
}

void MainWindow::updateSupportMap() {
  shown_->setSupportMap(action(Command::SupportMap)->isChecked() && !busy(), view_bar_->supportSpeed());
}

}  // namespace scaffold::ui
