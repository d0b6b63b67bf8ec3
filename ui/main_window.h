// The teaching workstation's main window: the F3MRP world view in the centre, docks for the
// feedback palette, playback, datasets and run history. Long work (re-deriving policies)
// runs on a worker thread; the window stays responsive.
#pragma once
#include <QFutureWatcher>
#include <QMainWindow>
#include <QUndoStack>
#include <atomic>
#include <memory>

#include "ui/teaching.h"

class QComboBox;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSlider;
class QTableWidget;
class QTimer;

namespace scaffold::ui {

class CameraPanel;
class EvaluateView;
class LearningCurveView;
class SelectionView;
class SpeedPlot;
class WorldView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow(std::unique_ptr<Teaching> t, const QString& session_path, QWidget* parent = nullptr);
  ~MainWindow() override;

  Teaching& teaching() { return *t_; }
  QUndoStack& undoStack() { return undo_; }
  WorldView* worldView() { return view_; }
  EvaluateView* evaluateView() { return eval_; }
  LearningCurveView* learningCurveView() { return curve_; }
  SelectionView* selectionView() { return selview_; }
  CameraPanel* cameraPanel() { return camera_; }
  // The dock holding a view ("evaluate", "learning", "selection", "camera"), or nullptr.
  QDockWidget* dock(const QString& view) const;
  // Shows history run `id` with the playback at step k (-1: the last step); false if no such run.
  bool showRunId(int id, int step = -1);
  // The support map of the scaffolded policy along the centreline at `speed` m/s.
  void setSupportMap(bool on, double speed);
  // Writes the shown run as a video (the File menu's action, without the dialogs).
  bool exportVideo(const QString& path);
  bool busy() const { return busy_; }
  static QString recoveryPath();

  // Teaching operations (also used by tests).
  void practice();
  void applyFeedback(const core::FeedbackItem& item);
  bool openSession(const QString& path);  // false: error shown, current session kept
  bool saveSessionTo(const QString& path);
  void waitIdle();                         // for tests: until the worker thread is done

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void buildActions();
  void buildDocks();
  void setTeaching(std::unique_ptr<Teaching> t, const QString& path);
  void refreshAll();
  void refreshDatasets();
  void refreshHistory();
  void showRun(const core::RunRecord* r);
  void updatePath();
  void updatePreview();
  void updateTitle();
  void updateSupportMap();
  bool confirmDiscard();
  // Runs work on the worker thread; Cancel restores `before` (the state before the step).
  void runInBackground(const QString& what, const Snapshot& before, std::function<void()> work, std::function<void()> done);
  void pushSnapshot(const QString& text, const Snapshot& before);
  void startDemo();
  void teleopTick();
  void teleopKey(int key);
  void finishDemo();
  void playTick();
  void autosave();
  void showShortcuts();
  void addRecent(const QString& path);
  void rebuildRecentMenu();
  std::string courseName() const;
  core::FeedbackItem paletteItem() const;

  std::unique_ptr<Teaching> t_;
  QString path_;
  QUndoStack undo_;
  WorldView* view_ = nullptr;
  SpeedPlot* plot_ = nullptr;
  EvaluateView* eval_ = nullptr;
  LearningCurveView* curve_ = nullptr;
  SelectionView* selview_ = nullptr;
  CameraPanel* camera_ = nullptr;
  QDockWidget *eval_dock_ = nullptr, *curve_dock_ = nullptr, *sel_dock_ = nullptr, *camera_dock_ = nullptr;
  QAction* support_action_ = nullptr;
  QDoubleSpinBox* support_speed_ = nullptr;
  QComboBox *course_ = nullptr, *op_ = nullptr, *param_ = nullptr, *rate_ = nullptr, *colouring_ = nullptr;
  QLabel *selection_label_ = nullptr, *preview_label_ = nullptr, *hud_ = nullptr, *counter_ = nullptr, *legend_ = nullptr;
  QPushButton* apply_ = nullptr;
  QSlider* timeline_ = nullptr;
  QTableWidget* datasets_ = nullptr;
  QListWidget* history_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTimer *teleop_timer_ = nullptr, *play_timer_ = nullptr, *autosave_timer_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QList<QAction*> teach_actions_;
  QAction* play_action_ = nullptr;
  int shown_run_ = -1;  // history id displayed
  int cursor_ = -1;
  double play_acc_ = 0;
  int sel_first_ = -1, sel_last_ = -1;
  bool busy_ = false;
  std::uint64_t next_seed_ = 1;
  QFutureWatcher<void> watcher_;
  std::atomic<bool> cancel_{false};
  bool cancelled_ = false;
  QPushButton* cancel_button_ = nullptr;
  std::function<void()> on_done_;
};

}  // namespace scaffold::ui
