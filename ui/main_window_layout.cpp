// The main window's layout as its size changes: the toolbars' rows and the docks' shares.
#include <QDockWidget>
#include <QResizeEvent>
#include <QTimer>
#include <QToolBar>
#include <algorithm>

#include "ui/datasets_dock.h"
#include "ui/feedback_dock.h"
#include "ui/history_dock.h"
#include "ui/main_window.h"
#include "ui/playback_dock.h"
#include "ui/teaching_toolbar.h"

namespace scaffold::ui {

void MainWindow::resizeEvent(QResizeEvent* e) {  // and when the counter's width changes (updateToolbarRows)
  QMainWindow::resizeEvent(e);
  updateToolbarRows();
  const QSize was = e->oldSize(), now = e->size();
  if (!was.isValid() || was.isEmpty()) return;
  // Qt gives a change of the window's size to the world view alone. Growing, a side dock
  // narrower than the first start would make it at this width gets that width back (a Feedback
  // dock left 60 px wide cuts off its buttons). Shrinking, the docks shrink in proportion, no
  // smaller than the first start would make them: after 1280 x 800, a window made 900 x 600
  // had kept docks that left the world view 325 px wide, the track 8 px across.
  QTimer::singleShot(0, this, [this, was, now] {
    QList<QDockWidget*> docks;
    QList<int> widths;
    for (QDockWidget* d : {static_cast<QDockWidget*>(feedback_), static_cast<QDockWidget*>(history_)}) {
      if (!d->isVisible() || d->isFloating()) continue;
      const int first = sideDockWidth(d), w = d->width();
      if (now.width() > was.width() && w < first) docks.push_back(d), widths.push_back(first);
      else if (now.width() < was.width() && w > first)
        docks.push_back(d), widths.push_back(std::max(first, w * now.width() / was.width()));
    }
    if (!docks.isEmpty()) resizeDocks(docks, widths, Qt::Horizontal);
    if (now.height() == was.height()) return;
    // The bottom docks share one place (tabs): the one shown sets its height, by the same rule
    // (growing, Qt gives the request only part of the room: 222 of 248 px at 1280 x 800).
    for (QDockWidget* d : {static_cast<QDockWidget*>(playback_), eval_dock_, curve_dock_, sel_dock_,
                           static_cast<QDockWidget*>(datasets_), camera_dock_}) {
      if (!d || !d->isVisible() || d->isFloating() || dockWidgetArea(d) != Qt::BottomDockWidgetArea ||
          d->visibleRegion().isEmpty())
        continue;
      const int first = bottomDockHeight(), h = d->height();
      if (now.height() > was.height() && h < first) resizeDocks({d}, {first}, Qt::Vertical);
      else if (now.height() < was.height() && h > first)
        resizeDocks({d}, {std::max(first, h * now.height() / was.height())}, Qt::Vertical);
      break;
    }
  });
}

int MainWindow::sideDockWidth(const QDockWidget* d) const {
  return d == feedback_ ? std::clamp(width() * 27 / 100, 240, 380) : std::clamp(width() * 17 / 100, 150, 260);
}

int MainWindow::bottomDockHeight() const { return std::clamp(height() * 31 / 100, 150, 260); }

// One row of toolbars when both fit in the window's width, two when not (nothing hidden
// behind an extension button).
void MainWindow::updateToolbarRows() {
  if (!toolbar_ || !view_bar_) return;
  const bool fits = toolbar_->sizeHint().width() + view_bar_->sizeHint().width() + 8 <= width();
  const bool split = toolBarBreak(view_bar_);
  if (fits && split) removeToolBarBreak(view_bar_);
  if (!fits && !split) insertToolBarBreak(view_bar_);
}

}  // namespace scaffold::ui
