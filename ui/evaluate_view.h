// The Evaluate view: N executions of a policy — a primitive on its region, the
// scaffolded policy on the full track, or on another track file — on worker threads with a
// cancelable progress bar; a table of the paper's metrics per evaluation, and bar charts of
// completion and speeds across the evaluations (like the paper's Figs. 4, 5, 7 and 8).
// Evaluations run on a copy of the learner, so teaching can go on meanwhile. The table's rows
// are the teaching's evaluations (sim::Teaching::evaluations), saved with the session.
#pragma once
#include <QWidget>
#include <memory>
#include <vector>

#include "sim/evaluation.h"
#include "sim/teaching.h"

class QChartView;
class QComboBox;
class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace scaffold::ui {

class BackgroundTask;

class EvaluateView : public QWidget {
  Q_OBJECT
 public:
  explicit EvaluateView(QWidget* parent = nullptr);
  ~EvaluateView() override;
  // Refreshes the policy list and shows t's evaluations; a result that arrives for the
  // teaching before is dropped.
  void setTeaching(sim::Teaching* t);
  // Picks the policy the teaching toolbar's course is taught with: the region's primitive, or
  // the scaffolded policy for the full track (a person who chose a course evaluates it).
  void chooseCourse(const core::CourseId& c);
  // While the window re-derives the learner no evaluation starts (it would copy a learner
  // that is being changed).
  void setLearnerBusy(bool busy) { learner_busy_ = busy; }

  struct Target {
    QString label;
    core::PolicyId policy;
    core::CourseId course;
    QString track_file;  // non-empty: evaluate on this track instead of the session's
  };
  const std::vector<Target>& targets() const { return targets_; }
  // Adds "scaffolded policy on TRACK" (false, with the loader's message shown, if it cannot
  // be read); returns its index in targets(), or -1.
  int addTrackTarget(const QString& track_file);
  // Starts `runs` executions of targets()[i] (seeded by `seed`); false if one is running or
  // the target cannot be evaluated (the message is shown).
  bool start(int target, int runs, std::uint64_t seed);
  bool running() const;
  void cancel();
  void waitIdle();

  using Row = core::EvaluationRecord;
  const std::vector<Row>& rows() const;
  void clearResults();
  // The results as CSV for other tools, one row per table row (resultsCsv: every figure the
  // table shows, with 17 significant digits). saveResults writes it atomically; false (the
  // reason said) if it could not.
  static std::string resultsCsv(const std::vector<Row>& rows);
  bool saveResults(const QString& path);

 signals:
  // The row it will add (its summary still empty) and its executions.
  void evaluationStarted(const core::EvaluationRecord& row, int runs);
  void evaluationFinished(bool added);  // done (with a row added to this session's), cancelled or failed
  // A row was added or the rows cleared: the session has changed.
  void resultsChanged();
  // What the view is doing or what came of it (for the window's status bar).
  void message(const QString& text);

 private:
  void resizeEvent(QResizeEvent* e) override;
  void chooseTrackTarget();
  void fitCharts();
  void refreshResults();
  sim::Teaching* t_ = nullptr;
  int generation_ = 0;  // counts setTeaching: a result is kept only by the teaching it measured
  bool learner_busy_ = false;
  std::vector<Target> targets_;
  QComboBox* target_ = nullptr;
  QSpinBox *runs_ = nullptr, *seed_ = nullptr;
  QPushButton *run_ = nullptr, *stop_ = nullptr, *save_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QString status_;  // the last message
  static constexpr int kNameColumnPx = 120;
  void say(const QString& text);
  QTableWidget* table_ = nullptr;
  QChartView *completion_ = nullptr, *speed_ = nullptr;
  QHBoxLayout* results_ = nullptr;
  BackgroundTask* task_ = nullptr;
};

}  // namespace scaffold::ui
