// The workstation's teaching commands: demonstrate (and keep or discard what was driven),
// practise (in one go, or live with take-overs), apply feedback, delete a demonstration. Each does its quick part with
// sim::Teaching on the GUI thread; re-deriving the stale policies runs on the background
// task, so the window stays responsive. A completed step goes onto the undo stack with the
// states before and after it (derived policies included: undo and redo re-derive nothing); a
// cancelled or failed step brings the state before it back.
#pragma once
#include <QObject>
#include <QUndoStack>
#include <functional>
#include <set>

#include "sim/teaching.h"
#include "core/study_log.h"

class QWidget;

namespace scaffold::ui {

class BackgroundTask;
class DemoBar;
class RunPresenter;
class TeachingToolbar;
class TeleopLoop;

class TeachingCommands : public QObject {
  Q_OBJECT
 public:
  struct Parts {
    QWidget* window;  // parent of the dialogs
    QUndoStack* undo;
    BackgroundTask* task;
    RunPresenter* shown;
    TeleopLoop* teleop;
    TeachingToolbar* toolbar;  // the chosen course
    DemoBar* demo_bar;         // the live readout and Keep / Discard
  };
  TeachingCommands(Parts p, QObject* parent);
  void setTeaching(sim::Teaching* t);
  bool busy() const;
  // A demonstration or a live practice run is being driven, or one has ended and waits for
  // Keep or Discard.
  bool demonstrating() const;
  bool practisingLive() const;  // a live practice run is being driven
  QString finishFirst() const;   // what to do before another step, while demonstrating()
  bool demoPending() const { return pending_; }
  QString demoName() const;  // "demonstration", or "take-over at step N of run #M"

  void demonstrate();  // starts teleoperation on the chosen course (it waits for the first arrow key)
  // Starts teleoperation of steps first..last of `run` from where the robot was at `first`.
  void demonstrateFrom(const core::RunRecord& run, int first, int last);
  void keepDemo();     // the ended demonstration goes into the datasets
  void discardDemo();
  // A practice run of the chosen course's policy. On the full track with some primitives
  // still empty it asks first (the scaffolded policy cannot choose them).
  void practice();
  // A live practice run of the chosen course's policy (asking first as practice() does): the
  // policy drives in real time, T takes over and hands back. When it ends it is recorded, its
  // take-over steps added as data (an undoable step, re-derived on the background task), and
  // shown as the latest practice run; a run with steps the person drove first waits for Keep
  // or Discard (keepDemo, discardDemo), as a demonstration does.
  void practiseLive();
  // On the latest practice run, which must be shown; `suggested`: the teacher's suggestion,
  // applied as suggested (recorded with the item).
  void applyFeedback(const core::FeedbackItem& item, bool suggested = false);
  void deleteDemonstration(int id);
  // Takes back the feedback on practice run `run` (Teaching::takeBackFeedback), one undoable
  // step with the re-derivation.
  void takeBackFeedback(int run);
  void refreshBar() { demoProgress(); }  // the driving bar's text again (a setting changed)
  // Correcting keys (Teach > Correct with arrow keys) on or off, said in the status bar.
  void setCoachKeys(bool on);
  // Where the commands note what the person did, for a study log (empty: nowhere).
  void setNote(core::StudyNote n) { note_ = std::move(n); }

 signals:
  void message(const QString& text, int timeout_ms);
  void restored();  // a step was abandoned: the state before it is back
  void demoChanged();  // started, ended, kept or discarded

 private:
  // One undoable step that removes points (`remove` returns how many; its
  // std::invalid_argument is answered with `refused`), then re-derives; `said`: the message.
  void removePoints(const std::function<std::size_t()>& remove, const QString& refused, const QString& step,
                    bool keep_shown, const std::function<QString(std::size_t)>& said);
  void demoProgress();
  void finishDemo();
  void finishLive();
  void recordLive();   // the ended live run recorded, the steps the person drove as data
  void discardLive();  // neither
  void liveProgress();
  QString whereText(const core::RouteCounts& added) const;  // "added to the left dataset", ": 57 to straight, 4 to left"
  QString halfSpeedText() const;  // " · half speed" while the loop runs at half speed, else ""
  QString exitSideText() const;  // " on its left" / " on its right" after an exit, else ""
  QString borderText() const;     // " · ⚠ near the left edge" while the driven robot is close to a border
  void controlChanged(bool person);
  void corrected(int step, int qt_key);  // a correcting key (COACH) in a live practice run
  void correctionRefused();              // ... one with no policy step to correct
  // On the full track with some primitives empty: asks whether to practise anyway, unless the
  // person said not to ask again about those primitives in this session.
  bool confirmCourse(const core::CourseId& c);
  // A take-over discarded or cancelled: its run's segment selected again (and its suggestions
  // listed, if they were); false if that run is not the one shown.
  bool backToStretch();
  // Pushes the step; undo shows run `shown_before` again, redo run `shown_after` (ids, -1: none).
  void done(const QString& text, sim::TeachingState before, int shown_before, int shown_after);
  // The step's policies are re-derived on the background task; message() when done.
  void rederive(const QString& text, sim::TeachingState before, int shown_before, int shown_after,
                std::function<QString()> message);
  void note(const std::string& event, const core::StudyLog::Fields& fields = core::StudyLog::Fields::object()) const {
    if (note_) note_(event, fields);
  }
  Parts p_;
  core::StudyNote note_;
  sim::Teaching* t_ = nullptr;
  bool pending_ = false;
  // Empty primitives the person chose to practise without, "don't ask again" ticked: not asked
  // about again in this session while they stay empty.
  std::set<int> unasked_;
  QString take_over_;  // for a stretch: where the hands take over (the bar says it); else empty
  sim::Stretch stretch_;  // the stretch being demonstrated (run -1: a whole course)
  bool had_suggestions_ = false;  // the stretch's run had its suggestions listed when taken over
  // The live practice run's correcting keys (COACH), given as one-step feedback when it is recorded.
  std::vector<core::FeedbackItem> corrections_;
};

}  // namespace scaffold::ui
