// The session files the window knows: the Open Recent menu (kept in QSettings), the
// recovery file that autosave writes and a clean exit removes, and the example session.
#pragma once
#include <QObject>
#include <QString>
#include <memory>

class QLockFile;
class QMenu;

namespace scaffold::ui {

class RecentFiles : public QObject {
  Q_OBJECT
 public:
  RecentFiles(QMenu* menu, QObject* parent);
  void add(const QString& path);  // first in the list, at most 8 kept
  // This process's recovery file. Each running window has its own (recovery.json, then
  // recovery-1.json, ...), held by a lock file beside it: a second window autosaved over the
  // first one's recovery file, and at its start offered that file as if a crash had left it.
  // A slot whose process is gone (a crash) is free again, its file then offered at the start.
  static QString recoveryPath();
  // The first slot in `dir` whose lock this process can take; `held` keeps the lock.
  static QString claimRecoverySlot(const QString& dir, std::unique_ptr<QLockFile>& held);
  // resources/sessions/example.json where sim/resources.h finds shipped files (the build makes
  // it in build/resources/sessions/); empty if there is none.
  static QString examplePath();
  // Whether `path` names the shipped example session: the file examplePath() finds (by any
  // name: symbolic or hard links), or any resources/sessions/example.json.
  static bool isExample(const QString& path);

 signals:
  void openRequested(const QString& path);

 private:
  void rebuild();
  QMenu* menu_;
};

}  // namespace scaffold::ui
