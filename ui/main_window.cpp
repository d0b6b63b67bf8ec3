#include "ui/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

#include "ui/analysis_dock.h"
#include "ui/background_task.h"
#include "ui/camera_panel.h"
#include "ui/datasets_dock.h"
#include "ui/evaluate_view.h"
#include "ui/feedback_dock.h"
#include "ui/history_dock.h"
#include "ui/learning_curve_view.h"
#include "ui/playback_dock.h"
#include "ui/recent_files.h"
#include "ui/run_presenter.h"
#include "ui/selection_view.h"
#include "ui/teaching_commands.h"
#include "ui/teaching_toolbar.h"
#include "ui/teleop_loop.h"
#include "ui/video_export.h"
#include "ui/world_view.h"

namespace scaffold::ui {

// Saved dock layouts of another version are ignored (3: the playback rate moved into its dock).
constexpr int kLayoutVersion = 3;

QString MainWindow::recoveryPath() { return RecentFiles::recoveryPath(); }

MainWindow::MainWindow(std::unique_ptr<sim::Teaching> t, const QString& path, QWidget* parent)
    : QMainWindow(parent), t_(std::move(t)), path_(path) {
  setObjectName("MainWindow");
  view_ = new WorldView(this);
  setCentralWidget(view_);
  task_ = new BackgroundTask(this);
  teleop_ = new TeleopLoop(this);
  buildActions();
  buildDocks();
  connectCommands();
  statusBar()->addPermanentWidget(new TaskIndicator(task_, this));
  hud_ = new QLabel(this);
  statusBar()->addPermanentWidget(hud_);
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
  if (!restoreGeometry(s.value("window/geometry").toByteArray())) resize(1280, 820);
  if (!restoreState(s.value("window/state").toByteArray(), kLayoutVersion)) {
    // First start: most of the window for the world view (once the window is laid out).
    QTimer::singleShot(0, this, [this] {
      resizeDocks({playback_}, {230}, Qt::Vertical);
      resizeDocks({feedback_, history_}, {380, 260}, Qt::Horizontal);
    });
  }
  setTeaching(std::move(t_), path_);
  statusBar()->showMessage(tr("Pick a course, then Demonstrate (Ctrl+D) or Practice (Ctrl+P). F1 lists the shortcuts."));
}

MainWindow::~MainWindow() { waitIdle(); }

void MainWindow::waitIdle() { task_->wait(); }

bool MainWindow::busy() const { return task_->running(); }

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
    a->setShortcut(s.key);
    if (*s.command == Command::Quit || *s.command == Command::ExportVideo) menus[s.menu]->addSeparator();
    menus[s.menu]->addAction(a);
    actions_[*s.command] = a;
  }
  auto* recent = new QMenu(tr("Open &Recent"), this);
  menus["File"]->insertMenu(action(Command::Save), recent);
  recent_ = new RecentFiles(recent, this);
  toolbar_ = new TeachingToolbar({action(Command::Demonstrate), action(Command::Practice), action(Command::PlayPause)},
                                 action(Command::SupportMap), this);
  addToolBar(toolbar_);
}

void MainWindow::buildDocks() {
  feedback_ = new FeedbackDock(this);
  playback_ = new PlaybackDock(this);
  datasets_ = new DatasetsDock(this);
  history_ = new HistoryDock(this);
  addDockWidget(Qt::RightDockWidgetArea, feedback_);
  addDockWidget(Qt::BottomDockWidgetArea, playback_);
  addDockWidget(Qt::RightDockWidgetArea, datasets_);
  addDockWidget(Qt::LeftDockWidgetArea, history_);
  // Analysis: evaluate, learning curve and selection are tabs beside playback at the bottom,
  // so the world view keeps most of the window; the camera panel is a tab beside the datasets.
  eval_ = new EvaluateView(this);
  curve_ = new LearningCurveView(this);
  selview_ = new SelectionView(this);
  camera_ = new CameraPanel(this);
  eval_dock_ = new AnalysisDock(eval_, tr("Evaluate"), "EvaluateDock", this);
  curve_dock_ = new AnalysisDock(curve_, tr("Learning curve"), "LearningCurveDock", this);
  sel_dock_ = new AnalysisDock(selview_, tr("Selection"), "SelectionDock", this);
  camera_dock_ = new AnalysisDock(camera_, tr("Camera"), "CameraDock", this);
  addDockWidget(Qt::BottomDockWidgetArea, eval_dock_);
  for (QDockWidget* d : {eval_dock_, curve_dock_, sel_dock_}) tabifyDockWidget(playback_, d);
  playback_->raise();
  addDockWidget(Qt::RightDockWidgetArea, camera_dock_);
  tabifyDockWidget(datasets_, camera_dock_);
  camera_dock_->raise();
  QMenu* views = menuBar()->findChild<QMenu*>("ViewMenu");
  for (QDockWidget* d : findChildren<QDockWidget*>()) views->addAction(d->toggleViewAction());
  shown_ = new RunPresenter({view_, playback_, feedback_, history_, selview_, camera_, camera_dock_}, this);
  commands_ = new TeachingCommands({this, &undo_, task_, shown_, teleop_, toolbar_}, this);
}

void MainWindow::connectCommands() {
  auto on = [this](Command c, auto slot) { connect(action(c), &QAction::triggered, this, slot); };
  on(Command::New, [this] {
    if (!confirmDiscard()) return;
    try {
      const std::string& f = t_->arena().trackFile();
      setTeaching(sim::Teaching::onTrack(f.empty() ? "resources/tracks/paper.json" : f), {});
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("New session"), QString::fromStdString(e.what()));
    }
  });
  on(Command::Open, [this] {
    if (!confirmDiscard()) return;
    const QString p = QFileDialog::getOpenFileName(this, tr("Open session"), {}, tr("Sessions (*.json)"));
    if (!p.isEmpty()) openSession(p);
  });
  on(Command::Save, [this] { save(); });
  on(Command::SaveAs, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save session as"), path_, tr("Sessions (*.json)"));
    if (!p.isEmpty()) saveSessionTo(p);
  });
  on(Command::ExportVideo, [this] {
    const core::RunRecord* r = shown_->shownRun();
    if (!r) return statusBar()->showMessage(tr("Pick a run in the history first."), 4000);
    const QString p = QFileDialog::getSaveFileName(this, tr("Export video"), QString("run%1.mp4").arg(r->id),
                                                   tr("Videos (*.mp4 *.avi)"));
    if (!p.isEmpty()) exportVideo(p);
  });
  on(Command::Quit, [this] { close(); });
  on(Command::Demonstrate, [this] {
    playback_->stop();
    commands_->demonstrate();
  });
  on(Command::Practice, [this] { commands_->practice(); });
  on(Command::PlayPause, [this] { playback_->togglePlay(); });
  on(Command::ToggleColouring, [this] { toolbar_->setColouring(!shown_->bySelection()); });
  on(Command::FitView, [this] { view_->fitView(); });
  on(Command::SupportMap, [this] {
    // Switched on: at the current speed, i.e. the shown run's commanded speed at the playback step.
    const core::RunRecord* r = shown_->shownRun();
    const int k = playback_->step();
    if (action(Command::SupportMap)->isChecked() && r && r->full_trace && k >= 0 && k < static_cast<int>(r->trace.size())) {
      toolbar_->setSupportSpeed(std::clamp(r->trace[static_cast<std::size_t>(k)].a[0], 0.1, 3.0));
    }
    updateSupportMap();
  });
  on(Command::Shortcuts, [this] { QMessageBox::information(this, tr("Keyboard shortcuts"), shortcutListHtml()); });
  connect(recent_, &RecentFiles::openRequested, this, [this](const QString& p) {
    if (confirmDiscard()) openSession(p);
  });
  connect(toolbar_, &TeachingToolbar::colouringChanged, shown_, &RunPresenter::setColouring);
  connect(toolbar_, &TeachingToolbar::supportSpeedChanged, this, [this] { updateSupportMap(); });
  connect(view_, &WorldView::teleopKey, teleop_, &TeleopLoop::key);
  connect(teleop_, &TeleopLoop::stepped, this, [this] {
    const sim::Episode& e = *teleop_->episode();
    shown_->demoStepped(e);
    const core::Act& a = teleop_->teleop().target();
    hud_->setText(tr("target v %1 m/s   ω %2 rad/s   t %3 s").arg(a[0], 0, 'f', 2).arg(a[1], 0, 'f', 2).arg(e.time(), 0, 'f', 1));
  });
  connect(feedback_, &FeedbackDock::applyRequested, this, [this] {
    const auto item = shown_->selectedItem();
    if (!item) return statusBar()->showMessage(tr("Select a segment of the path first."), 4000);
    commands_->applyFeedback(*item);
  });
  auto show = [this](const QString& m, int ms) { statusBar()->showMessage(m, ms); };
  connect(datasets_, &DatasetsDock::message, this, [show](const QString& m) { show(m, 4000); });
  connect(shown_, &RunPresenter::message, this, show);
  connect(commands_, &TeachingCommands::message, this, show);
  connect(commands_, &TeachingCommands::restored, this, &MainWindow::refreshAll);
  connect(history_, &HistoryDock::runChosen, this, [this](int id) { shown_->show(t_->history().find(id)); });
  connect(history_, &HistoryDock::deleteRequested, commands_, &TeachingCommands::deleteDemonstration);
}

QDockWidget* MainWindow::dock(const QString& v) const {
  const std::map<QString, QDockWidget*> docks = {
      {"evaluate", eval_dock_}, {"learning", curve_dock_}, {"selection", sel_dock_}, {"camera", camera_dock_}};
  const auto it = docks.find(v);
  return it == docks.end() ? nullptr : it->second;
}

void MainWindow::setCourse(const core::CourseId& c) { toolbar_->setCourse(c); }


// ---- files ----------------------------------------------------------------------------

void MainWindow::setTeaching(std::unique_ptr<sim::Teaching> t, const QString& path) {
  if (busy()) waitIdle();  // the worker may be re-deriving the teaching about to be replaced
  playback_->stop();
  teleop_->discard();
  t_ = std::move(t);
  path_ = path;
  undo_.clear();
  shown_->setTeaching(t_.get());
  commands_->setTeaching(t_.get());
  eval_->setTeaching(t_.get());
  if (!path.isEmpty()) recent_->add(path);
  refreshAll();
  shown_->show(t_->history().latestPractice());
  updateTitle();
}

bool MainWindow::openSession(const QString& p) {
  try {
    setTeaching(sim::Teaching::open(p.toStdString()), p);
    statusBar()->showMessage(tr("Opened %1").arg(p), 4000);
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot open session"), QString::fromStdString(e.what()) + tr("\n\nThe current session is kept."));
    return false;
  }
}

bool MainWindow::save() {
  if (!path_.isEmpty()) return saveSessionTo(path_);
  const QString p = QFileDialog::getSaveFileName(this, tr("Save session"), "session.json", tr("Sessions (*.json)"));
  return !p.isEmpty() && saveSessionTo(p);
}

bool MainWindow::saveSessionTo(const QString& p) {
  if (busy()) waitIdle();  // the image is made from the learner the worker may be re-deriving
  try {
    core::saveSession(p.toStdString(), t_->image());
    path_ = p;
    undo_.setClean();
    recent_->add(p);
    updateTitle();
    QFile::remove(recoveryPath());
    statusBar()->showMessage(tr("Saved %1").arg(p), 4000);
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot save session"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::updateTitle() {
  const QString name = path_.isEmpty() ? tr("untitled") : QFileInfo(path_).fileName();
  setWindowTitle(tr("Scaffold — %1 [*]").arg(name));
  setWindowModified(!undo_.isClean());
}

bool MainWindow::confirmDiscard() {
  if (undo_.isClean()) return true;
  const auto b = QMessageBox::question(this, tr("Unsaved work"), tr("The session has unsaved changes. Save them first?"),
                                       QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (b == QMessageBox::Cancel) return false;
  return b == QMessageBox::Discard || save();
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (busy()) waitIdle();
  if (!confirmDiscard()) return e->ignore();
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState(kLayoutVersion));
  QFile::remove(recoveryPath());
  e->accept();
}

void MainWindow::autosave() {
  if (undo_.isClean() || busy()) return;
  try {
    core::saveSession(recoveryPath().toStdString(), t_->image());
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 5000);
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

// ---- teaching commands ----------------------------------------------------------------

void MainWindow::setBusy(bool on) {
  for (Command c : {Command::Undo, Command::Redo, Command::Demonstrate, Command::Practice}) action(c)->setEnabled(!on);
  feedback_->setApplyEnabled(!on);
  eval_->setLearnerBusy(on);
}

void MainWindow::practice() { commands_->practice(); }

void MainWindow::applyFeedback(const core::FeedbackItem& item) { commands_->applyFeedback(item); }

// ---- display --------------------------------------------------------------------------

void MainWindow::refreshAll() {
  const core::History& h = t_->history();
  datasets_->refresh(t_->learner());
  history_->refresh(h, shown_->shownRun() ? shown_->shownRun()->id : -1);
  const auto practice = std::count_if(h.runs.begin(), h.runs.end(), [](const auto& r) { return r.kind == core::RunKind::Practice; });
  toolbar_->showCounts(h.phase, static_cast<int>(practice));
  curve_->setHistory(h.runs);
  shown_->refresh();
}

bool MainWindow::showRunId(int id, int step) {
  const core::RunRecord* r = t_->history().find(id);
  shown_->show(r, step);
  return r != nullptr;
}

void MainWindow::setSupportMap(bool on, double speed) {
  toolbar_->setSupportSpeed(speed);
  action(Command::SupportMap)->setChecked(on);
  updateSupportMap();
}

void MainWindow::updateSupportMap() {
  shown_->setSupportMap(action(Command::SupportMap)->isChecked() && !busy(), toolbar_->supportSpeed());
}

}  // namespace scaffold::ui
