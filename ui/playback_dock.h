// Playback of the shown run: the timeline, the v/ω plot (with the selection and the preview
// of a correction), the legend of the path colours, and play / pause at a chosen rate.
#pragma once
#include <QDockWidget>
#include <QTimer>
#include <optional>

#include "core/history.h"

class QComboBox;
class QLabel;
class QSlider;

namespace scaffold::ui {

class SpeedPlot;

class PlaybackDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit PlaybackDock(QWidget* parent = nullptr);
  SpeedPlot* plot() { return plot_; }
  // Shows a run's speeds at playback step `step` (negative: the last), by default where the
  // playback was if the run has that step, else the last.
  void setRun(const core::RunRecord& r, std::optional<int> step = std::nullopt);
  int step() const { return step_; }
  void setStep(int k);  // -1: the last step
  int lastStep() const;
  void togglePlay();
  void playFromStart();
  void stop() { setPlaying(false); }
  // Stops and moves to step k (-1: the last) as the timeline would: the run's view follows.
  void seek(int k);
  bool playing() const { return timer_.isActive(); }
  void setLegend(bool by_selection);

 signals:
  void stepChanged(int step);
  void rangeSelected(int first, int last);  // a drag along the plot
  void playingChanged(bool playing);

 private:
  void tick();
  void setPlaying(bool on);
  QSlider* timeline_ = nullptr;
  SpeedPlot* plot_ = nullptr;
  QLabel* legend_ = nullptr;
  QComboBox* rate_ = nullptr;
  QTimer timer_;
  int step_ = -1;
  double carry_ = 0;  // fractional steps of the playback rate
};

}  // namespace scaffold::ui
