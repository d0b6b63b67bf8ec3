#include "ui/drive_keys.h"

#include <QApplication>
#include <QDockWidget>
#include <QKeyEvent>
#include <QMainWindow>

namespace scaffold::ui {

DriveKeys::DriveKeys(QMainWindow* window, QWidget* view, std::function<bool()> driving)
    : QObject(window), window_(window), view_(view), driving_(std::move(driving)) {
  qApp->installEventFilter(this);
}

bool DriveKeys::isDrivingKey(int k) {
  switch (k) {
    case Qt::Key_Up:
    case Qt::Key_Down:
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Space:
    case Qt::Key_Escape:
    case Qt::Key_T:
      return true;
    default:
      return false;
  }
}

// The main window itself, or one of its docks floated as a window of its own; not a dialog
// or a popup (a menu, a combo box's list), which the window may own too.
bool DriveKeys::inWindow(const QWidget* w) const {
  const QWidget* top = w->window();
  if (top == window_) return true;
  const auto* dock = qobject_cast<const QDockWidget*>(top);
  return dock && dock->parentWidget() == window_;
}

bool DriveKeys::eventFilter(QObject* watched, QEvent* e) {
  if (e->type() != QEvent::KeyPress || !watched->isWidgetType()) return false;
  auto* w = static_cast<QWidget*>(watched);
  if (w == view_ || view_->isAncestorOf(w) || !inWindow(w)) return false;
  const auto* k = static_cast<QKeyEvent*>(e);
  const Qt::KeyboardModifiers mods = k->modifiers() & ~Qt::KeypadModifier;
  if (!isDrivingKey(k->key()) || mods != Qt::NoModifier || !driving_()) return false;
  view_->setFocus(Qt::OtherFocusReason);
  QKeyEvent copy(k->type(), k->key(), k->modifiers(), k->text(), k->isAutoRepeat(), k->count());
  QCoreApplication::sendEvent(view_, &copy);
  return true;
}

}  // namespace scaffold::ui
