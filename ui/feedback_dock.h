// The feedback palette: the selected segment (its steps, times and the policies that drove
// it), the correction — credit or an advice-operator with its parameter, each with its paper
// name and what it does to v and ω — the preview of the correction, and the buttons that act
// on the segment (Apply; a row with room for more). Below, the scripted teacher's second
// opinion: its suggested items for the latest practice run, each with its reason, to load
// into the palette (then apply, edit or ignore). The palette starts with no correction chosen.
#pragma once
#include <QDockWidget>
#include <optional>
#include <string>
#include <vector>

#include "core/history.h"
#include "core/operators.h"
#include "sim/teaching.h"

class QAbstractButton;
class QComboBox;
class QFormLayout;
class QHBoxLayout;
class QLabel;
class QListWidget;
class QPushButton;

namespace scaffold::ui {

class FeedbackDock : public QDockWidget {
  Q_OBJECT
 public:
  static constexpr int kNoChoice = -2;  // operatorId() before a choice; -1 is credit
  // A parameter's plain words in the parameter list ("faster"), shown after its name when open.
  static constexpr int kPurposeRole = Qt::UserRole + 1;
  // `suggest`: the action that asks the teacher (its button is in the dock).
  FeedbackDock(QAction* suggest, QWidget* parent = nullptr);
  // The session's operator amounts: the tooltips and the effect line say them.
  void setAmounts(const core::OperatorAmounts& amounts);
  // Chooses credit (-1), an operator by id (with a parameter by name; empty: none yet, the
  // person chooses it) or no choice (kNoChoice); false for an unknown id or name.
  bool setOperator(int op, const std::string& param = {});
  // Off while a demonstration or live run is driven: the palette is for practice runs, and a
  // correction chosen then would wait for the next segment.
  void setPaletteEnabled(bool on);
  int operatorId() const;
  // The chosen correction on steps first..last; none before a choice is made (an operator's
  // parameter included).
  std::optional<core::FeedbackItem> item(int first, int last) const;
  // Apply's state, and the line under it saying what Return does or why it does nothing.
  void setApply(bool enabled, const QString& hint);
  bool applyEnabled() const;
  QString applyHint() const;
  // Buttons acting on the selected segment go in the row beside Apply.
  void addSegmentAction(QAbstractButton* b);

  // What the palette shows: no selection (with a hint), or a segment with its preview
  // (nullptr: no correction chosen yet, or a run that keeps only its path).
  void showNoSelection(const QString& hint);
  void showSegment(const core::RunRecord& run, int first, int last, const sim::CorrectionPreview* preview,
                   const std::vector<QString>& names);
  QString segmentText() const;

  struct SuggestionRow {
    core::FeedbackItem item;
    QString reason;
    bool applied = false;
    QString overlap;  // the feedback already given on steps it shares ("" for none)
  };
  // The teacher's suggestions (none: `status` says why), or nothing (hidden). Above them, the
  // teacher's `warning` about feedback given before, with a button (`take_back`: its text)
  // that asks for it to be taken back (takeBackRequested); none when empty.
  void showSuggestions(const std::vector<SuggestionRow>& rows, const QString& status, const QString& warning = {},
                       const QString& take_back = {});
  QString warningText() const;  // empty when no warning is shown
  void clearSuggestions();
  QString suggestionStatus() const;  // the line that says why no suggestions are listed
  // The suggestion loaded into the palette is marked in the list (-1: none); unmarked when
  // the person selects a segment of their own.
  void markSuggestion(int index);
  int markedSuggestion() const;
  // Scrolls a short dock so that the correction, its parameter and Apply are in sight.
  void showPalette();
  int suggestionCount() const;

 signals:
  void applyRequested();
  void choiceChanged();  // operator or parameter: the preview needs redoing
  void suggestionChosen(int index);
  void takeBackRequested();

 protected:
  void resizeEvent(QResizeEvent* e) override;
  // Return in an open operator or parameter list picks the entry; it does not also apply.
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  QFormLayout* form_ = nullptr;
  bool picked_by_key_ = false;  // Return just picked an entry of an open list
  void operatorChanged();
  void fitSuggestionList();
  static QString noSelectionText();
  int fitted_width_ = -1;  // the list's viewport width the rows were fitted at
  void scrollTo(QWidget* w, int margin = 4);  // a short dock scrolls so that w shows (margin: px below it)
  void updateEffect();
  core::OperatorAmounts amounts_;
  bool palette_on_ = true;
  QLabel *selection_ = nullptr, *effect_ = nullptr, *preview_ = nullptr, *apply_hint_ = nullptr;
  QLabel *suggest_status_ = nullptr, *suggest_hint_ = nullptr, *warning_ = nullptr;
  QPushButton* take_back_ = nullptr;
  QComboBox *op_ = nullptr, *param_ = nullptr;
  QPushButton* apply_ = nullptr;
  QHBoxLayout* segment_actions_ = nullptr;
  QListWidget* suggestions_ = nullptr;
};

}  // namespace scaffold::ui
