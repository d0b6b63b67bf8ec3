// What the window shows of the teaching: the run on display (its path in the world view,
// coloured by support or by the selected policy and grown to the playback step; its speeds;
// the selection and camera views), the segment the teacher selected with the preview of the
// chosen correction, the support map, and a live demonstration while it is driven. It holds
// which run is shown and which segment is selected; the widgets belong to the window.
#pragma once
#include <QObject>
#include <optional>

#include "sim/teaching.h"

class QDockWidget;

namespace scaffold::ui {

class CameraPanel;
class FeedbackDock;
class HistoryDock;
class PlaybackDock;
class SelectionView;
class WorldView;

class RunPresenter : public QObject {
  Q_OBJECT
 public:
  struct Widgets {
    WorldView* view;
    PlaybackDock* playback;
    FeedbackDock* feedback;
    HistoryDock* history;
    SelectionView* selection;
    CameraPanel* camera;
    QDockWidget* camera_dock;
  };
  RunPresenter(Widgets w, QObject* parent);

  // A new teaching to show (it must outlive the presenter or the next call): no run shown.
  void setTeaching(const sim::Teaching* t);
  const core::RunRecord* shownRun() const;
  // Shows run r at playback step `step` (negative: the last; by default where the playback is).
  void show(const core::RunRecord* r, std::optional<int> step = std::nullopt);
  // After the teaching changed: the shown run again (if it still exists), the support map.
  void refresh();
  void play();  // the shown run from its start
  void setColouring(bool by_selection);
  bool bySelection() const { return by_selection_; }
  // The feedback palette's item on the selected segment; none without a selection.
  std::optional<core::FeedbackItem> selectedItem() const;
  // The support map of the scaffolded policy at `speed` m/s (off: none); its summary is emitted.
  void setSupportMap(bool on, double speed);
  // A live demonstration on course c: the view cleared, then its path and robot after each step.
  void beginDemo(const core::CourseId& c);
  void demoStepped(const sim::Episode& e);

 signals:
  void message(const QString& text, int timeout_ms);

 private:
  void select(int first, int last);
  void updatePath();
  void updatePreview();
  void updateSupportMap();
  Widgets w_;
  const sim::Teaching* t_ = nullptr;
  int shown_ = -1;  // history id on display
  int first_ = -1, last_ = -1;
  bool by_selection_ = false, support_on_ = false;
  double support_speed_ = 1.0;
};

}  // namespace scaffold::ui
