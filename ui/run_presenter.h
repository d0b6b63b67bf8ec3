// What the window shows of the teaching: the run on display (its path in the world view,
// coloured by support or by the selected policy and grown to the playback step; its speeds;
// the selection and camera views), the segment the teacher selected with the preview of the
// chosen correction, whether Apply may act on it, the scripted teacher's suggestions for it,
// the support map, and a live demonstration while it is driven. It holds which run is shown
// and which segment is selected; the widgets belong to the window. A selection belongs to
// one run: showing another run, another session or a demonstration clears it.
#pragma once
#include <QObject>
#include <optional>

#include "sim/suggestions.h"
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
  // The id of the run on display, or during a demonstration of the one shown before it
  // began (-1: none): what undoing the step about to be taken should show again.
  int lastShown() const { return demo_ ? before_demo_ : shown_; }
  // Shows run r at playback step `step` (negative: the last); by default another run from its
  // last step (the whole path), the shown run where the playback is.
  void show(const core::RunRecord* r, std::optional<int> step = std::nullopt);
  // After the teaching changed: the shown run again (if it still exists), the support map.
  void refresh();
  void play();  // the shown run from its start
  void setColouring(bool by_selection);
  bool bySelection() const { return by_selection_; }
  // Selects steps first..last of the shown run (as a drag would).
  void select(int first, int last);
  // The segment let go of (Esc in the world view, a press off the path); the suggestions stay.
  void deselect();
  std::pair<int, int> selection() const { return {first_, last_}; }
  // The palette's item on the selected segment if Apply may act on it now: a selection on the
  // latest practice run, a chosen correction not yet given on that segment, the window idle.
  // Otherwise none, and `why` says what is missing.
  std::optional<core::FeedbackItem> applicableItem(QString* why = nullptr) const;
  void setBusy(bool busy);
  // The scripted teacher's critique of the shown run, listed in the palette; choosing one
  // loads its segment and correction (useSuggestion). `asked`: the person asked for it (Suggest
  // feedback), not listed again by the window; said with suggestionsShown.
  void suggest(bool asked = false) {
    makeSuggestions();
    emit suggestionsShown(asked);
  }
  const std::vector<sim::Suggestion>& suggestions() const { return suggestions_; }
  bool useSuggestion(int index);
  int loadedSuggestion() const { return loaded_; }    // its index in suggestions(); -1: none
  int takeBackRun() const { return take_back_run_; }  // whose feedback the teacher would take back; -1: none
  // Whether `item` is the suggestion last loaded, unchanged (its segment and correction).
  bool isLoadedSuggestion(const core::FeedbackItem& item) const {
    return loaded_ >= 0 && loaded_ < static_cast<int>(suggestions_.size()) &&
           suggestions_[static_cast<std::size_t>(loaded_)].item == item;
  }
  // The support map of the scaffolded policy at `speed` m/s (off: none); its summary is emitted.
  void setSupportMap(bool on, double speed);
  // A live demonstration on course c: the shown run and its selection cleared, the view
  // following the robot; its path and robot after each step; when it has ended the whole path;
  // afterwards the kept demonstration, or (discarded) the run shown before. A live practice
  // run (`live`) is shown the same way, its path coloured as a practice run's as it grows
  // (take-over steps marked); afterwards the recorded run.
  void beginDemo(const core::CourseId& c, bool live = false);
  void demoStepped(const sim::Episode& e);
  void demoEnded();
  void endDemo(const core::RunRecord* kept);
  void clearSuggestions();  // the listed suggestions and the teacher's warning, gone
  // While a demonstration or live run is driven or waits for Keep or Discard: what the person
  // must do before anything else (empty otherwise). The window's one wording of it.
  QString waitText() const;

 signals:
  void message(const QString& text, int timeout_ms);
  void selectionChanged();  // a segment was selected or the selection cleared
  void selectionLetGo();    // the person let go of the segment (Esc, a press off the path)
  void suggestionsShown(bool asked);  // suggest() listed the suggestions, or why there are none
  void takeBackRequested(int run);  // the person asked to take back the feedback on `run`

 private:
  void clearSelection();
  void makeSuggestions();
  void updatePath();
  void setBand();
  void updatePreview();
  void updateApply();
  void updateSuggestions();
  void updateSupportMap();
  Widgets w_;
  const sim::Teaching* t_ = nullptr;
  int shown_ = -1;       // history id on display
  int before_demo_ = -1;  // shown before the demonstration began
  int first_ = -1, last_ = -1;
  bool by_selection_ = false, support_on_ = false, busy_ = false, demo_ = false, live_ = false;
  bool ended_ = false;  // the demonstration or live run has ended and waits for Keep or Discard
  double support_speed_ = 1.0;
  std::vector<sim::Suggestion> suggestions_;
  int suggestions_run_ = -1;  // the run they are for
  int take_back_run_ = -1;    // the run whose feedback the teacher would take back (-1: none)
  int loaded_ = -1;           // the suggestion last loaded into the palette (-1: none)
};

}  // namespace scaffold::ui
