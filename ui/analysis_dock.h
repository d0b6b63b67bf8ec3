// A dock for one of the analysis views (Evaluate, learning curve, selection, camera): the
// view in a scroll area, so that a small dock scrolls instead of squeezing the world view.
#pragma once
#include <QDockWidget>

namespace scaffold::ui {

class AnalysisDock : public QDockWidget {
  Q_OBJECT
 public:
  AnalysisDock(QWidget* view, const QString& title, const QString& object_name, QWidget* parent);
};

}  // namespace scaffold::ui
