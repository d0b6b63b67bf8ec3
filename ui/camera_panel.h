// The camera panel: what the robot saw at the playback step — the robot's-eye
// image with the border pixels (white: left border, yellow: right), the fitted right-edge
// cubic (cyan) and the left edge it implies (magenta), and the 6 observation values. The
// frame is recovered by re-simulating the run (sim::RunReplay), so it is the exact frame of
// the execution, not a re-rendering with fresh noise.
#pragma once
#include <QWidget>
#include <memory>

#include "core/history.h"
#include "sim/replay.h"

class QBoxLayout;
class QLabel;

namespace scaffold::ui {

class CameraPanel : public QWidget {
  Q_OBJECT
 public:
  explicit CameraPanel(QWidget* parent = nullptr);
  ~CameraPanel() override;
  void setRun(const sim::Track* track, const sim::Camera* camera, const core::RunRecord* run);
  void setStep(int k);
  // The frame the robot sees now, in an episode being driven (a demonstration, a live run).
  void showLive(const sim::Track& track, const sim::Camera& camera, const sim::Episode& e);
  // The observation shown (for tests); empty before a frame is shown.
  std::optional<core::Obs> shownObservation() const { return shown_; }
  // Where the camera image is drawn in the panel (empty when none is shown).
  QRect imageRect() const;

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  class Image;
  void showFrame(const sim::CameraFrame& frame, const sim::EdgeFit& fit, const core::Obs& z, double time, int k);
  static constexpr int kValuesWidth = 400;  // px: the values' table and notes in a few lines
  Image* image_ = nullptr;
  QBoxLayout* layout_ = nullptr;
  QLabel* values_ = nullptr;
  const sim::Track* track_ = nullptr;
  const sim::Camera* camera_ = nullptr;
  core::RunRecord run_;
  std::unique_ptr<sim::RunReplay> replay_;
  std::optional<core::Obs> shown_;
};

}  // namespace scaffold::ui
