// The selection view (paper Fig. 3): for one run, a panel per primitive showing where the
// scaffolded policy selected that primitive (dark) or its feedback policy (light) along the
// driven path; the rest of the path in grey.
#pragma once
#include <QWidget>
#include <vector>

#include "core/history.h"
#include "sim/track.h"

namespace scaffold::ui {

class SelectionView : public QWidget {
  Q_OBJECT
 public:
  explicit SelectionView(QWidget* parent = nullptr);
  void setRun(const sim::Track* track, const core::RunRecord* run, std::vector<std::string> primitives);
  // Steps of the run at which dataset j was selected (j < N primitive, j + N its feedback).
  int count(int dataset) const;
  // Primitive j's panel title: two lines, short enough for a third of the view's minimum width.
  QString title(int j) const;
  // The line under the panels: what dark and light mean, or, for a run no policy drove (a
  // demonstration), that nothing was selected.
  QString legend() const;
  QSize sizeHint() const override { return {900, 320}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  const sim::Track* track_ = nullptr;
  std::vector<core::TraceStep> trace_;
  std::vector<std::string> primitives_;
  int run_id_ = -1;
};

}  // namespace scaffold::ui
