// The datasets: for each of the 2N datasets its size, the origins of its points (demo,
// credit, each operator) and its data-support thresholds; a dataset can be exported as CSV.
#pragma once
#include <QDockWidget>

#include "core/learner.h"

class QTableWidget;

namespace scaffold::ui {

class DatasetsDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit DatasetsDock(QWidget* parent = nullptr);
  // Shows the learner's datasets; the learner must outlive the dock or the next refresh.
  void refresh(const core::Learner& l);

 signals:
  void message(const QString& text);

 private:
  void exportSelected();
  QTableWidget* table_ = nullptr;
  const core::Learner* learner_ = nullptr;
};

}  // namespace scaffold::ui
