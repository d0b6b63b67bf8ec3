#include "ui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QProgressDialog>
#include <QScrollArea>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>
#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/operators.h"
#include "sim/support_map.h"
#include "ui/camera_panel.h"
#include "ui/evaluate_view.h"
#include "ui/learning_curve_view.h"
#include "ui/selection_view.h"
#include "ui/speed_plot.h"
#include "ui/video.h"
#include "ui/world_view.h"

namespace scaffold::ui {

namespace {
// Saved dock layouts of another version are ignored (2: the analysis docks were added).
constexpr int kLayoutVersion = 2;

// An undoable step: the teaching state before and after it.
class SnapshotCommand : public QUndoCommand {
 public:
  SnapshotCommand(MainWindow* w, const QString& text, Snapshot before, Snapshot after)
      : QUndoCommand(text), w_(w), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { apply(before_); }
  void redo() override {
    if (first_) first_ = false;  // already applied when pushed
    else apply(after_);
  }

 private:
  void apply(const Snapshot& s) {
    w_->teaching().restore(s);
    w_->teaching().rederiveAll();
  }
  MainWindow* w_;
  Snapshot before_, after_;
  bool first_ = true;
};
}  // namespace

QString MainWindow::recoveryPath() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return dir + "/recovery.json";
}

MainWindow::MainWindow(std::unique_ptr<Teaching> t, const QString& path, QWidget* parent)
    : QMainWindow(parent), t_(std::move(t)), path_(path) {
  setObjectName("MainWindow");
  view_ = new WorldView(this);
  setCentralWidget(view_);
  buildActions();
  buildDocks();
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 0);
  progress_->setMaximumWidth(160);
  progress_->hide();
  statusBar()->addPermanentWidget(progress_);
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  cancel_button_->hide();
  statusBar()->addPermanentWidget(cancel_button_);
  connect(cancel_button_, &QPushButton::clicked, this, [this] { cancel_ = true; });
  hud_ = new QLabel(this);
  statusBar()->addPermanentWidget(hud_);
  teleop_timer_ = new QTimer(this);
  teleop_timer_->setInterval(33);  // 30 Hz
  connect(teleop_timer_, &QTimer::timeout, this, &MainWindow::teleopTick);
  play_timer_ = new QTimer(this);
  play_timer_->setInterval(33);
  connect(play_timer_, &QTimer::timeout, this, &MainWindow::playTick);
  autosave_timer_ = new QTimer(this);
  autosave_timer_->setInterval(60'000);
  connect(autosave_timer_, &QTimer::timeout, this, &MainWindow::autosave);
  autosave_timer_->start();
  connect(view_, &WorldView::selectionChanged, this, [this](int a, int b) {
    sel_first_ = a, sel_last_ = b;
    plot_->setSelection(a, b);
    updatePreview();
  });
  connect(plot_, &SpeedPlot::rangeSelected, this, [this](int a, int b) {
    sel_first_ = a, sel_last_ = b;
    view_->setSelection(a, b);
    plot_->setSelection(a, b);
    updatePreview();
  });
  connect(view_, &WorldView::teleopKey, this, &MainWindow::teleopKey);
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
  connect(&undo_, &QUndoStack::indexChanged, this, [this] {
    updateTitle();
    refreshAll();
  });
  connect(&watcher_, &QFutureWatcher<void>::finished, this, [this] {
    busy_ = false;
    progress_->hide();
    cancel_button_->hide();
    for (QAction* a : teach_actions_) a->setEnabled(true);
    apply_->setEnabled(true);
    if (on_done_) std::exchange(on_done_, nullptr)();
  });
  QSettings s;
  if (!restoreGeometry(s.value("window/geometry").toByteArray())) resize(1280, 820);
  if (!restoreState(s.value("window/state").toByteArray(), kLayoutVersion)) {
    // First start: most of the window for the world view (once the window is laid out).
    QTimer::singleShot(0, this, [this] {
      resizeDocks({findChild<QDockWidget*>("PlaybackDock")}, {230}, Qt::Vertical);
      resizeDocks({findChild<QDockWidget*>("FeedbackDock"), findChild<QDockWidget*>("HistoryDock")}, {380, 260}, Qt::Horizontal);
    });
  }
  setTeaching(std::move(t_), path_);
  statusBar()->showMessage(tr("Pick a course, then Demonstrate (Ctrl+D) or Practice (Ctrl+P). F1 lists the shortcuts."));
}

MainWindow::~MainWindow() { waitIdle(); }

void MainWindow::waitIdle() {
  watcher_.waitForFinished();
  QApplication::processEvents();
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  auto add = [&](QMenu* m, const QString& text, const QKeySequence& key, auto slot) {
    QAction* a = m->addAction(text);
    a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    return a;
  };
  add(file, tr("&New"), QKeySequence::New, [this] {
    if (!confirmDiscard()) return;
    try {
      setTeaching(Teaching::fromTrack(t_->session().track_file.empty() ? "resources/tracks/paper.json" : t_->session().track_file), {});
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("New session"), QString::fromStdString(e.what()));
    }
  });
  add(file, tr("&Open..."), QKeySequence::Open, [this] {
    if (!confirmDiscard()) return;
    const QString p = QFileDialog::getOpenFileName(this, tr("Open session"), {}, tr("Sessions (*.json)"));
    if (!p.isEmpty()) openSession(p);
  });
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  add(file, tr("&Save"), QKeySequence::Save, [this] {
    if (path_.isEmpty()) {
      const QString p = QFileDialog::getSaveFileName(this, tr("Save session"), "session.json", tr("Sessions (*.json)"));
      if (!p.isEmpty()) saveSessionTo(p);
    } else {
      saveSessionTo(path_);
    }
  });
  add(file, tr("Save &As..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save session as"), path_, tr("Sessions (*.json)"));
    if (!p.isEmpty()) saveSessionTo(p);
  });
  file->addSeparator();
  add(file, tr("Export run as &video..."), QKeySequence(Qt::CTRL | Qt::Key_E), [this] {
    if (!t_->session().findRun(shown_run_)) return statusBar()->showMessage(tr("Pick a run in the history first."), 4000);
    const QString p = QFileDialog::getSaveFileName(this, tr("Export video"), QString("run%1.mp4").arg(shown_run_),
                                                   tr("Videos (*.mp4 *.avi)"));
    if (!p.isEmpty()) exportVideo(p);
  });
  file->addSeparator();
  add(file, tr("&Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q), [this] { close(); });

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* u = undo_.createUndoAction(this, tr("&Undo"));
  u->setShortcut(QKeySequence::Undo);
  QAction* r = undo_.createRedoAction(this, tr("&Redo"));
  r->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
  edit->addAction(u);
  edit->addAction(r);
  teach_actions_ << u << r;

  QMenu* teach = menuBar()->addMenu(tr("&Teach"));
  QToolBar* tb = addToolBar(tr("Teaching"));
  tb->setObjectName("TeachingToolbar");
  course_ = new QComboBox(this);
  course_->addItem(tr("left turn (region)"), "left");
  course_->addItem(tr("straight (region)"), "straight");
  course_->addItem(tr("right turn (region)"), "right");
  course_->addItem(tr("full track (scaffolded, phase 2)"), "full");
  tb->addWidget(new QLabel(tr(" Course: "), this));
  tb->addWidget(course_);
  QAction* demo = add(teach, tr("&Demonstrate"), QKeySequence(Qt::CTRL | Qt::Key_D), [this] { startDemo(); });
  QAction* prac = add(teach, tr("&Practice run"), QKeySequence(Qt::CTRL | Qt::Key_P), [this] { practice(); });
  tb->addAction(demo);
  tb->addAction(prac);
  teach_actions_ << demo << prac;
  play_action_ = add(teach, tr("Play / &pause"), QKeySequence(Qt::Key_K), [this] {
    if (play_timer_->isActive()) play_timer_->stop();
    else {
      if (cursor_ >= timeline_->maximum()) cursor_ = 0;
      play_timer_->start();
    }
  });
  tb->addAction(play_action_);
  rate_ = new QComboBox(this);
  for (const char* s : {"0.25x", "0.5x", "1x", "2x", "4x"}) rate_->addItem(s);
  rate_->setCurrentIndex(2);
  tb->addWidget(rate_);
  colouring_ = new QComboBox(this);
  colouring_->addItem(tr("colour: data support"));
  colouring_->addItem(tr("colour: selected policy"));
  tb->addWidget(colouring_);
  connect(colouring_, &QComboBox::currentIndexChanged, this, [this] { updatePath(); });
  add(teach, tr("Toggle &colouring"), QKeySequence(Qt::CTRL | Qt::Key_L),
      [this] { colouring_->setCurrentIndex(1 - colouring_->currentIndex()); });
  add(teach, tr("&Fit view"), QKeySequence(Qt::Key_F), [this] { view_->fitView(); });
  support_action_ = add(teach, tr("Support &map"), QKeySequence(Qt::CTRL | Qt::Key_M), [this] {
    // Switched on: at the current speed, i.e. the shown run's commanded speed at the playback step.
    const core::RunRecord* r = t_->session().findRun(shown_run_);
    if (support_action_->isChecked() && r && r->full_trace && cursor_ >= 0 && cursor_ < static_cast<int>(r->trace.size())) {
      const QSignalBlocker b(support_speed_);
      support_speed_->setValue(std::clamp(r->trace[static_cast<std::size_t>(cursor_)].a[0], 0.1, 3.0));
    }
    updateSupportMap();
  });
  support_action_->setCheckable(true);
  support_action_->setToolTip(tr("Colour the centreline by the scaffolded policy's data support at the given speed"));
  tb->addAction(support_action_);
  support_speed_ = new QDoubleSpinBox(this);
  support_speed_->setRange(0.1, 3.0);
  support_speed_->setSingleStep(0.1);
  support_speed_->setValue(1.0);
  support_speed_->setSuffix(tr(" m/s"));
  tb->addWidget(support_speed_);
  connect(support_speed_, &QDoubleSpinBox::valueChanged, this, [this] { updateSupportMap(); });
  counter_ = new QLabel(this);
  tb->addWidget(counter_);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  add(help, tr("&Keyboard shortcuts"), QKeySequence(Qt::Key_F1), [this] { showShortcuts(); });
}

void MainWindow::buildDocks() {
  // Feedback palette.
  auto* pal = new QWidget(this);
  auto* pl = new QVBoxLayout(pal);
  selection_label_ = new QLabel(tr("No segment selected: drag along the path."), pal);
  selection_label_->setWordWrap(true);
  op_ = new QComboBox(pal);
  op_->addItem(tr("Credit (add as executed)"), -1);
  for (const auto& o : core::operatorTable()) op_->addItem(QString("%1  %2").arg(o.id).arg(QString::fromStdString(o.name)), o.id);
  param_ = new QComboBox(pal);
  preview_label_ = new QLabel(pal);
  preview_label_->setWordWrap(true);
  apply_ = new QPushButton(tr("Apply feedback (Return)"), pal);
  apply_->setShortcut(QKeySequence(Qt::Key_Return));
  pl->addWidget(selection_label_);
  pl->addWidget(op_);
  pl->addWidget(param_);
  pl->addWidget(preview_label_);
  pl->addWidget(apply_);
  pl->addStretch();
  connect(op_, &QComboBox::currentIndexChanged, this, [this] {
    param_->clear();
    const int op = op_->currentData().toInt();
    if (op >= 0)
      for (const auto& p : core::operatorTable()[static_cast<std::size_t>(op)].params) param_->addItem(QString::fromStdString(p));
    param_->setEnabled(op >= 0);
    updatePreview();
  });
  connect(param_, &QComboBox::currentIndexChanged, this, [this] { updatePreview(); });
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (sel_first_ < 0) return statusBar()->showMessage(tr("Select a segment of the path first."), 4000);
    applyFeedback(paletteItem());
  });
  auto* d1 = new QDockWidget(tr("Feedback"), this);
  d1->setObjectName("FeedbackDock");
  d1->setWidget(pal);
  addDockWidget(Qt::RightDockWidgetArea, d1);

  // Playback.
  auto* pb = new QWidget(this);
  auto* bl = new QVBoxLayout(pb);
  timeline_ = new QSlider(Qt::Horizontal, pb);
  plot_ = new SpeedPlot(pb);
  legend_ = new QLabel(pb);
  bl->addWidget(timeline_);
  bl->addWidget(plot_);
  bl->addWidget(legend_);
  connect(timeline_, &QSlider::valueChanged, this, [this](int v) {
    cursor_ = v;
    plot_->setCursor(v);
    updatePath();
    if (camera_dock_->isVisible()) camera_->setStep(v);
  });
  auto* d2 = new QDockWidget(tr("Playback"), this);
  d2->setObjectName("PlaybackDock");
  d2->setWidget(pb);
  addDockWidget(Qt::BottomDockWidgetArea, d2);

  // Datasets.
  auto* dw = new QWidget(this);
  auto* dl = new QVBoxLayout(dw);
  datasets_ = new QTableWidget(dw);
  datasets_->setColumnCount(7);
  datasets_->setHorizontalHeaderLabels({tr("dataset"), tr("points"), tr("demo"), tr("credit"), tr("operators"), tr("τ(1)"), tr("τ(5)")});
  datasets_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  datasets_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  datasets_->setSelectionBehavior(QAbstractItemView::SelectRows);
  auto* exp = new QPushButton(tr("Export selected dataset as CSV..."), dw);
  dl->addWidget(datasets_);
  dl->addWidget(exp);
  connect(exp, &QPushButton::clicked, this, [this] {
    const int row = datasets_->currentRow();
    if (row < 0) return;
    const QString p = QFileDialog::getSaveFileName(this, tr("Export dataset"), QString::fromStdString(t_->learner().dataset(row).name) + ".csv");
    if (p.isEmpty()) return;
    try {
      core::writeFileAtomic(p.toStdString(), core::datasetToCsv(t_->learner().dataset(row)));
      statusBar()->showMessage(tr("Exported %1").arg(p), 4000);
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("Export"), QString::fromStdString(e.what()));
    }
  });
  auto* d3 = new QDockWidget(tr("Datasets"), this);
  d3->setObjectName("DatasetsDock");
  d3->setWidget(dw);
  addDockWidget(Qt::RightDockWidgetArea, d3);

  // Run history.
  auto* hw = new QWidget(this);
  auto* hl = new QVBoxLayout(hw);
  history_ = new QListWidget(hw);
  auto* del = new QPushButton(tr("Delete selected demonstration"), hw);
  hl->addWidget(history_);
  hl->addWidget(del);
  connect(history_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row < 0) return;
    const int id = history_->item(row)->data(Qt::UserRole).toInt();
    showRun(t_->session().findRun(id));
  });
  connect(del, &QPushButton::clicked, this, [this] {
    const int row = history_->currentRow();
    if (row < 0 || busy_) return;
    const int id = history_->item(row)->data(Qt::UserRole).toInt();
    core::RunRecord* r = t_->session().findRun(id);
    if (!r || r->kind != "demo") return statusBar()->showMessage(tr("Select a demonstration in the history."), 4000);
    const Snapshot before = t_->snapshot();
    std::size_t n = 0;
    for (int j = 0; j < t_->learner().datasetCount(); ++j) n += t_->learner().removeDemo(j, id);
    auto& h = t_->session().history;
    std::erase_if(h, [id](const core::RunRecord& x) { return x.id == id; });
    runInBackground(tr("Re-deriving policies"), before, [this] { t_->rederiveAll(); },
                    [this, before, n, id] {
                      pushSnapshot(tr("Delete demonstration #%1").arg(id), before);
                      statusBar()->showMessage(tr("Deleted demonstration #%1 (%2 points)").arg(id).arg(n), 5000);
                    });
  });
  auto* d4 = new QDockWidget(tr("Run history"), this);
  d4->setObjectName("HistoryDock");
  d4->setWidget(hw);
  addDockWidget(Qt::LeftDockWidgetArea, d4);
  op_->setCurrentIndex(8);  // 7 Adjust turn: a common first choice

  // Analysis: evaluate, learning curve and selection are tabs beside playback at the bottom,
  // so the world view keeps most of the window; the camera panel is a tab beside the datasets.
  // Each in a scroll area, so that a small dock scrolls instead of squeezing the world view.
  auto dockFor = [this](QWidget* w, const QString& title, const QString& name) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    auto* sc = new QScrollArea(d);
    sc->setWidgetResizable(true);
    sc->setFrameShape(QFrame::NoFrame);
    sc->setWidget(w);
    d->setWidget(sc);
    return d;
  };
  eval_ = new EvaluateView(this);
  curve_ = new LearningCurveView(this);
  selview_ = new SelectionView(this);
  camera_ = new CameraPanel(this);
  eval_dock_ = dockFor(eval_, tr("Evaluate"), "EvaluateDock");
  curve_dock_ = dockFor(curve_, tr("Learning curve"), "LearningCurveDock");
  sel_dock_ = dockFor(selview_, tr("Selection"), "SelectionDock");
  camera_dock_ = dockFor(camera_, tr("Camera"), "CameraDock");
  addDockWidget(Qt::BottomDockWidgetArea, eval_dock_);
  tabifyDockWidget(d2, eval_dock_);
  tabifyDockWidget(d2, curve_dock_);
  tabifyDockWidget(d2, sel_dock_);
  d2->raise();
  addDockWidget(Qt::RightDockWidgetArea, camera_dock_);
  tabifyDockWidget(d3, camera_dock_);
  camera_dock_->raise();
  connect(camera_dock_, &QDockWidget::visibilityChanged, this, [this](bool on) {
    if (on) camera_->setStep(cursor_);
  });
  QMenu* views = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : findChildren<QDockWidget*>()) views->addAction(d->toggleViewAction());
}

QDockWidget* MainWindow::dock(const QString& v) const {
  if (v == "evaluate") return eval_dock_;
  if (v == "learning") return curve_dock_;
  if (v == "selection") return sel_dock_;
  if (v == "camera") return camera_dock_;
  return nullptr;
}

bool MainWindow::showRunId(int id, int step) {
  const core::RunRecord* r = t_->session().findRun(id);
  if (!r) return false;
  cursor_ = step;
  showRun(r);
  return true;
}

void MainWindow::setSupportMap(bool on, double speed) {
  support_speed_->setValue(speed);
  support_action_->setChecked(on);
  updateSupportMap();
}

void MainWindow::updateSupportMap() {
  Scene& sc = view_->scene();
  sc.support_map.clear();
  if (support_action_->isChecked() && !busy_) {
    sim::SupportMapConfig cfg;
    cfg.speed = support_speed_->value();
    const int levels = static_cast<int>(t_->session().config.support.kappas.size());
    const auto m = sim::supportMap(t_->track(), t_->camera(), t_->learner(), sim::courseFor(t_->track(), ""), cfg);
    int weak = 0;
    for (const auto& x : m) {
      sc.support_map.push_back({static_cast<float>(x.pose.x), static_cast<float>(x.pose.y), static_cast<float>(x.pose.theta),
                                supportColour(x.support_level, levels)});
      weak += x.support_level >= levels;
    }
    statusBar()->showMessage(m.empty() ? tr("Support map: no data yet.")
                                       : tr("Support map at %1 m/s: %2% of the centreline beyond τ(κ=%3) (red).")
                                             .arg(cfg.speed, 0, 'f', 1)
                                             .arg(100.0 * weak / static_cast<double>(m.size()), 0, 'f', 0)
                                             .arg(t_->session().config.support.kappas.back()),
                             6000);
  }
  view_->redraw();
}

bool MainWindow::exportVideo(const QString& path) {
  const core::RunRecord* r = t_->session().findRun(shown_run_);
  if (!r) return false;
  // The export runs on a worker thread with its own OSMesa context, on copies of what it draws.
  auto session = std::make_shared<core::Session>();
  session->primitives = t_->session().primitives;
  session->config = t_->session().config;
  auto run = std::make_shared<core::RunRecord>(*r);
  auto track = std::make_shared<sim::Track>(t_->track());
  auto done = std::make_shared<std::atomic<int>>(0);
  auto stop = std::make_shared<std::atomic<bool>>(false);
  QProgressDialog dlg(tr("Writing %1...").arg(QFileInfo(path).fileName()), tr("Cancel"), 0, static_cast<int>(run->trace.size()), this);
  dlg.setWindowModality(Qt::WindowModal);
  dlg.setMinimumDuration(300);
  ui::VideoOptions opt;
  opt.by_selection = colouring_->currentIndex() == 1;
  opt.progress = [done, stop](int k, int) {
    *done = k;
    return !stop->load();
  };
  auto error = std::make_shared<QString>();
  QFutureWatcher<void> w;
  QEventLoop loop;
  connect(&w, &QFutureWatcher<void>::finished, &loop, &QEventLoop::quit);
  QTimer poll;
  connect(&poll, &QTimer::timeout, this, [&] {
    dlg.setValue(done->load());
    if (dlg.wasCanceled()) *stop = true;
  });
  poll.start(100);
  w.setFuture(QtConcurrent::run([=] {
    try {
      writeRunVideo(path.toStdString(), *session, *track, *run, opt);
    } catch (const std::exception& e) {
      *error = QString::fromStdString(e.what());
    }
  }));
  loop.exec();
  poll.stop();
  dlg.reset();
  if (!error->isEmpty()) {
    if (!stop->load()) QMessageBox::warning(this, tr("Export video"), *error);
    statusBar()->showMessage(stop->load() ? tr("Video export cancelled.") : tr("Video export failed."), 5000);
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1 (%2 frames at 30 fps)").arg(path).arg(run->trace.size()), 5000);
  return true;
}

void MainWindow::setTeaching(std::unique_ptr<Teaching> t, const QString& path) {
  play_timer_->stop();
  teleop_timer_->stop();
  t_ = std::move(t);
  path_ = path;
  undo_.clear();
  view_->setTrack(&t_->track());
  eval_->setTeaching(t_.get());
  view_->scene().path.clear();
  view_->scene().robot.reset();
  shown_run_ = -1;
  sel_first_ = sel_last_ = -1;
  if (!path.isEmpty()) addRecent(path);
  refreshAll();
  if (const core::RunRecord* r = t_->currentRun()) showRun(r);
  updateTitle();
}

bool MainWindow::openSession(const QString& p) {
  try {
    setTeaching(Teaching::fromSession(p.toStdString()), p);
    statusBar()->showMessage(tr("Opened %1").arg(p), 4000);
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot open session"), QString::fromStdString(e.what()) + tr("\n\nThe current session is kept."));
    return false;
  }
}

bool MainWindow::saveSessionTo(const QString& p) {
  try {
    core::storeLearner(t_->learner(), t_->session());
    core::saveSession(p.toStdString(), t_->session());
    path_ = p;
    undo_.setClean();
    addRecent(p);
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
  if (b == QMessageBox::Save) {
    if (path_.isEmpty()) {
      const QString p = QFileDialog::getSaveFileName(this, tr("Save session"), "session.json");
      return !p.isEmpty() && saveSessionTo(p);
    }
    return saveSessionTo(path_);
  }
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (busy_) waitIdle();
  if (!confirmDiscard()) return e->ignore();
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState(kLayoutVersion));
  QFile::remove(recoveryPath());
  e->accept();
}

void MainWindow::autosave() {
  if (undo_.isClean() || busy_) return;
  try {
    core::Session s = t_->session();
    core::storeLearner(t_->learner(), s);
    core::saveSession(recoveryPath().toStdString(), s);
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 5000);
  }
}

void MainWindow::addRecent(const QString& p) {
  QSettings s;
  QStringList r = s.value("recent").toStringList();
  r.removeAll(QFileInfo(p).absoluteFilePath());
  r.prepend(QFileInfo(p).absoluteFilePath());
  while (r.size() > 8) r.removeLast();
  s.setValue("recent", r);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  for (const QString& p : QSettings().value("recent").toStringList())
    connect(recent_menu_->addAction(p), &QAction::triggered, this, [this, p] {
      if (confirmDiscard()) openSession(p);
    });
}

std::string MainWindow::courseName() const { return course_->currentData().toString().toStdString(); }

void MainWindow::runInBackground(const QString& what, const Snapshot& before, std::function<void()> work,
                                 std::function<void()> done) {
  busy_ = true;
  for (QAction* a : teach_actions_) a->setEnabled(false);
  apply_->setEnabled(false);
  progress_->show();
  cancel_button_->show();
  statusBar()->showMessage(what + "...");
  // Cancel abandons the step: the state before it comes back (its bandwidths need no re-tuning).
  cancel_ = false;
  cancelled_ = false;
  t_->learner().setCancelFlag(&cancel_);
  on_done_ = [this, before, done = std::move(done)] {
    t_->learner().setCancelFlag(nullptr);
    if (!cancelled_) return done();
    t_->restore(before);
    t_->rederiveAll();
    refreshAll();
    statusBar()->showMessage(tr("Cancelled: the session is as it was before."), 5000);
  };
  watcher_.setFuture(QtConcurrent::run([this, work = std::move(work)] {
    try {
      work();
    } catch (const core::Cancelled&) {
      cancelled_ = true;
    }
  }));
}

void MainWindow::pushSnapshot(const QString& text, const Snapshot& before) {
  undo_.push(new SnapshotCommand(this, text, before, t_->snapshot()));
}

// ---- teaching -------------------------------------------------------------------------

void MainWindow::startDemo() {
  if (busy_ || t_->demo()) return;
  play_timer_->stop();
  t_->beginDemo(courseName(), next_seed_++ * 7919 + static_cast<std::uint64_t>(t_->session().next_id));
  view_->scene().path.clear();
  view_->scene().highlight_region = courseName() == "full" ? "" : courseName();
  view_->setSelection(-1, -1);
  view_->setFocus();
  teleop_timer_->start();
  statusBar()->showMessage(tr("Demonstrating: arrow keys change target speeds, Space stops, Esc ends."));
}

void MainWindow::teleopKey(int key) {
  if (!t_->demo()) return;
  switch (key) {
    case Qt::Key_Up: t_->teleop().press(sim::Key::Up); break;
    case Qt::Key_Down: t_->teleop().press(sim::Key::Down); break;
    case Qt::Key_Left: t_->teleop().press(sim::Key::Left); break;
    case Qt::Key_Right: t_->teleop().press(sim::Key::Right); break;
    case Qt::Key_Space: t_->teleop().press(sim::Key::Space); break;
    case Qt::Key_Escape: t_->demo()->abort(); break;
  }
}

void MainWindow::teleopTick() {
  sim::Episode* e = t_->demo();
  if (!e) return teleop_timer_->stop();
  sim::Decision d;
  d.a = t_->teleop().target();
  e->step(d);
  const auto& trace = e->trace();
  if (!trace.empty()) {
    const auto& s = trace.back();
    view_->scene().path.push_back({static_cast<float>(s.x), static_cast<float>(s.y), static_cast<float>(s.theta), {0.3f, 0.3f, 0.35f, 1}});
  }
  view_->scene().robot = e->pose();
  hud_->setText(tr("target v %1 m/s   ω %2 rad/s   t %3 s")
                    .arg(t_->teleop().target()[0], 0, 'f', 2)
                    .arg(t_->teleop().target()[1], 0, 'f', 2)
                    .arg(e->time(), 0, 'f', 1));
  view_->redraw();
  if (e->done()) finishDemo();
}

void MainWindow::finishDemo() {
  teleop_timer_->stop();
  sim::Episode* e = t_->demo();
  const QString outcome = QString::fromStdString(core::outcomeName(e->outcome()));
  const auto b = QMessageBox::question(this, tr("Demonstration ended"),
                                       tr("The demonstration ended (%1, %2 steps). Keep it in the dataset?").arg(outcome).arg(e->trace().size()),
                                       QMessageBox::Yes | QMessageBox::No);
  if (b != QMessageBox::Yes) {
    t_->discardDemo();
    statusBar()->showMessage(tr("Demonstration discarded."), 4000);
    return;
  }
  const Snapshot before = t_->snapshot();
  auto added = std::make_shared<std::size_t>(0);
  runInBackground(tr("Adding the demonstration and re-deriving"), before, [this, added] { *added = t_->keepDemo(); },
                  [this, before, added] {
                    pushSnapshot(tr("Demonstration"), before);
                    statusBar()->showMessage(tr("Kept the demonstration: %1 points.").arg(*added), 5000);
                  });
}

void MainWindow::practice() {
  if (busy_ || t_->demo()) return;
  const Snapshot before = t_->snapshot();
  try {
    t_->practice(courseName(), next_seed_++ * 104729 + static_cast<std::uint64_t>(t_->session().next_id));
  } catch (const std::exception& e) {
    QMessageBox::information(this, tr("Practice run"), QString::fromStdString(e.what()));
    return;
  }
  pushSnapshot(tr("Practice run"), before);
  const core::RunRecord& r = t_->session().history.back();
  showRun(&r);
  cursor_ = 0;
  timeline_->setValue(0);
  play_timer_->start();
  statusBar()->showMessage(tr("Practice run #%1: %2, %3% of the course at %4 m/s. Select a segment to give feedback.")
                               .arg(r.id)
                               .arg(QString::fromStdString(core::outcomeName(r.outcome)))
                               .arg(r.completion, 0, 'f', 1)
                               .arg(r.speed_mean, 0, 'f', 2));
}

core::FeedbackItem MainWindow::paletteItem() const {
  core::FeedbackItem it;
  it.first = sel_first_, it.last = sel_last_;
  const int op = op_->currentData().toInt();
  it.credit = op < 0;
  it.op = op, it.param = op < 0 ? -1 : param_->currentIndex();
  return it;
}

void MainWindow::applyFeedback(const core::FeedbackItem& item) {
  if (busy_) return;
  core::RunRecord* r = t_->currentRun();
  if (!r || r->id != shown_run_) {
    statusBar()->showMessage(tr("Feedback goes on the latest practice run: select it in the history."), 5000);
    return;
  }
  const Snapshot before = t_->snapshot();
  core::RouteCounts added;
  try {
    added = t_->applyFeedback(item);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Feedback"), QString::fromStdString(e.what()));
    return;
  }
  std::vector<bool> touched(added.size());
  QStringList parts;
  for (std::size_t j = 0; j < added.size(); ++j) {
    touched[j] = added[j] > 0;
    if (added[j]) parts << QString("%1 → %2").arg(added[j]).arg(QString::fromStdString(t_->learner().dataset(static_cast<int>(j)).name));
  }
  const QString what = item.credit ? tr("Credit") : tr("Operator %1 %2").arg(item.op).arg(param_->currentText());
  runInBackground(tr("Re-deriving policies"), before, [this, touched] { t_->rederive(touched); },
                  [this, before, what, parts] {
                    pushSnapshot(what, before);
                    statusBar()->showMessage(tr("%1 applied: %2").arg(what, parts.join(", ")), 6000);
                  });
}

// ---- display --------------------------------------------------------------------------

void MainWindow::refreshAll() {
  refreshDatasets();
  refreshHistory();
  int practice = 0;
  for (const auto& r : t_->session().history) practice += r.kind == "practice";
  counter_->setText(tr("  phase %1 · %2 practice runs  ").arg(t_->session().phase).arg(practice));
  curve_->setHistory(t_->session().history);
  if (support_action_->isChecked()) updateSupportMap();
  if (const core::RunRecord* r = t_->session().findRun(shown_run_)) showRun(r);
  else view_->redraw();
}

void MainWindow::refreshDatasets() {
  const core::Learner& l = t_->learner();
  datasets_->setRowCount(l.datasetCount());
  for (int j = 0; j < l.datasetCount(); ++j) {
    const auto b = core::breakdown(l.dataset(j));
    std::size_t ops = 0;
    for (auto n : b.op) ops += n;
    const auto& sup = l.support(j);
    const QStringList cells = {QString::fromStdString(l.dataset(j).name), QString::number(l.dataset(j).size()),
                               QString::number(b.demo), QString::number(b.credit), QString::number(ops),
                               QString::number(sup.threshold(sup.kappas.front()), 'g', 3),
                               QString::number(sup.threshold(sup.strong_kappa), 'g', 3)};
    for (int c = 0; c < cells.size(); ++c) datasets_->setItem(j, c, new QTableWidgetItem(cells[c]));
    QStringList tip;
    for (int k = 0; k < 9; ++k)
      if (b.op[static_cast<std::size_t>(k)]) tip << tr("operator %1: %2").arg(k).arg(b.op[static_cast<std::size_t>(k)]);
    datasets_->item(j, 4)->setToolTip(tip.join("\n"));
  }
}

void MainWindow::refreshHistory() {
  const QSignalBlocker block(history_);
  history_->clear();
  for (const auto& r : t_->session().history) {
    const QString text = QString("#%1 %2 %3: %4, %5% %6 m/s%7")
                             .arg(r.id)
                             .arg(QString::fromStdString(r.kind))
                             .arg(QString::fromStdString(r.region.empty() ? "full track" : r.region))
                             .arg(QString::fromStdString(core::outcomeName(r.outcome)))
                             .arg(r.completion, 0, 'f', 0)
                             .arg(r.speed_mean, 0, 'f', 2)
                             .arg(r.feedback.empty() ? QString() : tr(" · %1 feedback").arg(r.feedback.size()));
    auto* item = new QListWidgetItem(text, history_);
    item->setData(Qt::UserRole, r.id);
    if (r.id == shown_run_) history_->setCurrentItem(item);
  }
}

void MainWindow::showRun(const core::RunRecord* r) {
  if (!r) return;
  shown_run_ = r->id;
  {
    const QSignalBlocker block(history_);
    for (int i = 0; i < history_->count(); ++i)
      if (history_->item(i)->data(Qt::UserRole).toInt() == r->id) history_->setCurrentRow(i);
  }
  std::vector<double> v, w;
  for (const auto& s : r->trace) v.push_back(s.a[0]), w.push_back(s.a[1]);
  plot_->setSeries(v, w);
  {
    const QSignalBlocker b(timeline_);
    timeline_->setRange(0, std::max<int>(0, static_cast<int>(r->trace.size()) - 1));
    if (cursor_ < 0 || cursor_ > timeline_->maximum()) cursor_ = timeline_->maximum();
    timeline_->setValue(cursor_);
  }
  view_->scene().highlight_region = r->region;
  selview_->setRun(&t_->track(), r, t_->learner().primitives());
  camera_->setRun(&t_->track(), &t_->camera(), r);
  if (camera_dock_->isVisible()) camera_->setStep(cursor_);
  if (sel_last_ >= static_cast<int>(r->trace.size())) sel_first_ = sel_last_ = -1;
  updatePath();
  updatePreview();
}

void MainWindow::updatePath() {
  const core::RunRecord* r = t_->session().findRun(shown_run_);
  Scene& sc = view_->scene();
  sc.path.clear();
  if (!r) return view_->redraw();
  const bool by_sel = colouring_->currentIndex() == 1;
  const int n_levels = static_cast<int>(t_->session().config.support.kappas.size());
  const int shown = cursor_ < 0 ? static_cast<int>(r->trace.size()) : std::min<int>(cursor_ + 1, static_cast<int>(r->trace.size()));
  setRunPath(sc, *r, by_sel, t_->learner().primitiveCount(), n_levels, shown - 1);
  sc.sel_first = sel_first_, sc.sel_last = std::min(sel_last_, shown - 1);
  legend_->setText(by_sel ? tr("Path colour = selected policy: dark = primitive (blue left, green straight, orange right), light = its feedback policy.")
                          : tr("Path colour = data support: green within τ(κ=1), yellow within τ(3), orange within τ(5), red weak (beyond τ(5))."));
  view_->redraw();
}

void MainWindow::updatePreview() {
  const core::RunRecord* r = t_->session().findRun(shown_run_);
  view_->scene().ghost.clear();
  if (!r || sel_first_ < 0 || sel_last_ >= static_cast<int>(r->trace.size())) {
    selection_label_->setText(tr("No segment selected: drag along the path, click a step, shift-click to extend, double-click a colour stretch."));
    preview_label_->clear();
    plot_->setPreview(-1, {}, {});
    return view_->redraw();
  }
  QStringList policies;
  for (int i = sel_first_; i <= sel_last_; ++i) {
    const int j = r->trace[static_cast<std::size_t>(i)].selected;
    const QString name = j < 0 ? tr("teleoperation") : QString::fromStdString(t_->learner().dataset(j).name);
    if (!policies.contains(name)) policies << name;
  }
  selection_label_->setText(tr("Steps %1–%2 (%3 steps, t = %4–%5 s), predicted by: %6")
                                .arg(sel_first_)
                                .arg(sel_last_)
                                .arg(sel_last_ - sel_first_ + 1)
                                .arg(r->trace[static_cast<std::size_t>(sel_first_)].t, 0, 'f', 2)
                                .arg(r->trace[static_cast<std::size_t>(sel_last_)].t, 0, 'f', 2)
                                .arg(policies.join(", ")));
  if (!r->full_trace) {
    preview_label_->setText(tr("This older run keeps only its path: feedback needs a recent run."));
    return;
  }
  const core::FeedbackItem it = paletteItem();
  std::vector<double> v, w;
  const auto& cfg = t_->session().config;
  // Ghost: the corrected actions driven noise-free from the segment's first pose (Eq. 3).
  const auto& s0 = r->trace[static_cast<std::size_t>(sel_first_)];
  double x = s0.x, y = s0.y, th = s0.theta, ev = 0, cv = 0, ew = 0, cw = 0;
  const double dt = 1.0 / 30;
  view_->scene().ghost.push_back({x, y});
  for (int i = sel_first_; i <= sel_last_; ++i) {
    const core::Act a = r->trace[static_cast<std::size_t>(i)].a;
    const double prog = sel_last_ > sel_first_ ? static_cast<double>(i - sel_first_) / (sel_last_ - sel_first_) : 1.0;
    const core::Act c = it.credit ? a : core::applyOperator(it.op, it.param, a, prog, cfg.operators, cfg.limits);
    v.push_back(c[0]), w.push_back(c[1]);
    ev += a[0], ew += a[1], cv += c[0], cw += c[1];
    x += c[0] * std::cos(th) * dt, y += c[0] * std::sin(th) * dt, th += c[1] * dt;
    view_->scene().ghost.push_back({x, y});
  }
  const double n = sel_last_ - sel_first_ + 1;
  preview_label_->setText(tr("Executed mean v %1 m/s, ω %2 rad/s\nCorrected mean v %3 m/s, ω %4 rad/s\n(blue line on the track: the path the corrected actions would drive)")
                              .arg(ev / n, 0, 'f', 2).arg(ew / n, 0, 'f', 2).arg(cv / n, 0, 'f', 2).arg(cw / n, 0, 'f', 2));
  plot_->setPreview(sel_first_, v, w);
  view_->redraw();
}

void MainWindow::playTick() {
  static const double rates[] = {0.25, 0.5, 1, 2, 4};
  play_acc_ += rates[rate_->currentIndex()];
  const int adv = static_cast<int>(play_acc_);
  play_acc_ -= adv;
  const int next = std::min(timeline_->maximum(), cursor_ + adv);
  timeline_->setValue(next);
  if (next >= timeline_->maximum()) play_timer_->stop();
}

void MainWindow::showShortcuts() {
  QMessageBox::information(this, tr("Keyboard shortcuts"),
                           tr("<table>"
                              "<tr><td>Ctrl+N / Ctrl+O</td><td>new / open session</td></tr>"
                              "<tr><td>Ctrl+S / Ctrl+Shift+S</td><td>save / save as</td></tr>"
                              "<tr><td>Ctrl+Q</td><td>quit</td></tr>"
                              "<tr><td>Ctrl+Z / Ctrl+Shift+Z</td><td>undo / redo (demonstrations, feedback, practice runs)</td></tr>"
                              "<tr><td>Ctrl+D</td><td>demonstrate on the chosen course</td></tr>"
                              "<tr><td>Arrow Up / Down</td><td>target speed ±0.1 m/s (while demonstrating)</td></tr>"
                              "<tr><td>Arrow Left / Right</td><td>target turn rate ±0.25 rad/s</td></tr>"
                              "<tr><td>Space</td><td>stop (targets to zero)</td></tr>"
                              "<tr><td>Esc</td><td>end the demonstration</td></tr>"
                              "<tr><td>Ctrl+P</td><td>practice run of the course's policy</td></tr>"
                              "<tr><td>K</td><td>play / pause the run</td></tr>"
                              "<tr><td>Ctrl+L</td><td>colour the path by support / by selected policy</td></tr>"
                              "<tr><td>Return</td><td>apply the chosen feedback to the selected segment</td></tr>"
                              "<tr><td>F</td><td>fit the track in the view</td></tr>"
                              "<tr><td>Mouse</td><td>left drag on the path: select; click / shift-click / double-click: step / extend / colour stretch; right drag: pan; wheel: zoom</td></tr>"
                              "<tr><td>F1</td><td>this list</td></tr></table>"));
}

}  // namespace scaffold::ui
