// The session files the window remembers: the Open Recent menu (kept in QSettings) and the
// recovery file that autosave writes and a clean exit removes.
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

 signals:
  void openRequested(const QString& path);

 private:
  void rebuild();
  QMenu* menu_;
};

}  // namespace scaffold::ui
