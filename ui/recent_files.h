// The session files the window knows: the Open Recent menu (kept in QSettings), the
// recovery file that autosave writes and a clean exit removes, and the example session.
#pragma once
#include <QObject>
#include <QString>

class QMenu;

namespace scaffold::ui {

class RecentFiles : public QObject {
  Q_OBJECT
 public:
  RecentFiles(QMenu* menu, QObject* parent);
  void add(const QString& path);  // first in the list, at most 8 kept
  static QString recoveryPath();
  // resources/sessions/example.json where sim/resources.h finds shipped files (the build makes
  // it in build/resources/sessions/); empty if there is none.
  static QString examplePath();

 signals:
  void openRequested(const QString& path);

 private:
  void rebuild();
  QMenu* menu_;
};

}  // namespace scaffold::ui
