// While the robot is driven by hand (a demonstration, a take-over, a live practice run), the
// driving keys (the arrows, Space, Esc, T, without modifiers) go to the world view from
// anywhere in the window: a click on the run history, a button or a list had taken the
// keyboard, and the arrows then moved that widget while the robot drove on in real time.
// The key also gives the world view the focus back. Dialogs and popups keep their keys.
#pragma once
#include <QObject>
#include <functional>

class QMainWindow;
class QWidget;

namespace scaffold::ui {

class DriveKeys : public QObject {
  Q_OBJECT
 public:
  // Filters the application's key presses for `window` while `driving()` holds.
  DriveKeys(QMainWindow* window, QWidget* view, std::function<bool()> driving);
  static bool isDrivingKey(int qt_key);

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  bool inWindow(const QWidget* w) const;
  QMainWindow* window_;
  QWidget* view_;
  std::function<bool()> driving_;
};

}  // namespace scaffold::ui
