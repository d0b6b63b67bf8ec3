// The feedback palette: the selected segment (its steps, times and the policies that drove
// it), credit or an advice-operator with its parameter, the preview of the correction, and
// Apply. Operators are chosen by id and parameters by name (core::operatorTable()).
#pragma once
#include <QDockWidget>
#include <string>
#include <vector>

#include "core/history.h"
#include "sim/teaching.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace scaffold::ui {

class FeedbackDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit FeedbackDock(QWidget* parent = nullptr);
  // The chosen operator (-1: credit) and parameter; false for an unknown id or name.
  bool setOperator(int op, const std::string& param = {});
  int operatorId() const;
  core::FeedbackItem item(int first, int last) const;  // with the chosen credit or operator
  static QString describe(const core::FeedbackItem& item);  // "Credit", "Operator 7 tighten"
  void setApplyEnabled(bool on);
  // What the palette shows: no selection, a selection on a run that keeps only its path,
  // or a selection with its preview. `names`: the policy names of preview.policies.
  void showNoSelection();
  void showSegment(const core::RunRecord& run, int first, int last, const sim::CorrectionPreview* preview,
                   const std::vector<QString>& names);

 signals:
  void applyRequested();
  void choiceChanged();  // operator or parameter: the preview needs redoing

 private:
  QLabel *selection_ = nullptr, *preview_ = nullptr;
  QComboBox *op_ = nullptr, *param_ = nullptr;
  QPushButton* apply_ = nullptr;
};

}  // namespace scaffold::ui
