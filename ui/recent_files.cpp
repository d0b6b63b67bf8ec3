#include "ui/recent_files.h"

#include <QDir>
#include <QFileInfo>
#include <QLockFile>
#include <QMenu>
#include <QSettings>
#include <QStandardPaths>
#include <filesystem>
#include <system_error>

#include "sim/resources.h"

namespace scaffold::ui {

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) { rebuild(); }

QString RecentFiles::claimRecoverySlot(const QString& dir, std::unique_ptr<QLockFile>& held) {
  QDir().mkpath(dir);
  for (int n = 0; n < 16; ++n) {
    const QString file = dir + (n == 0 ? QString("/recovery.json") : QString("/recovery-%1.json").arg(n));
    auto lock = std::make_unique<QLockFile>(file + ".lock");
    lock->setStaleLockTime(0);  // a lock is stale only when its process is gone, however old
    if (lock->tryLock(0)) {
      held = std::move(lock);
      return file;
    }
  }
  held.reset();  // sixteen windows open: the last slot, unlocked
  return dir + "/recovery-15.json";
}

QString RecentFiles::recoveryPath() {
  static std::unique_ptr<QLockFile> held;
  static QString path;
  // Claimed again if the folder changed (the tests' QStandardPaths test mode).
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  if (path.isEmpty() || QFileInfo(path).absolutePath() != QDir(dir).absolutePath()) path = claimRecoverySlot(dir, held);
  return path;
}

QString RecentFiles::examplePath() {
  return QString::fromStdString(sim::findResource("resources/sessions/example.json"));
}

bool RecentFiles::isExample(const QString& path) {
  if (path.isEmpty()) return false;
  const QString file = QFileInfo(path).canonicalFilePath();
  if (file.isEmpty()) return false;
  // Where the build (and an installed tree) keeps it, even when this binary runs from
  // elsewhere and examplePath() finds no example: a copied binary had saved over it.
  if (file.endsWith("/resources/sessions/example.json")) return true;
  const QString example = QFileInfo(examplePath()).canonicalFilePath();
  if (example.isEmpty()) return false;
  // The same file by another name: a hard link.
  std::error_code ec;
  return file == example || std::filesystem::equivalent(file.toStdString(), example.toStdString(), ec);
}

void RecentFiles::add(const QString& p) {
  QSettings s;
  QStringList r = s.value("recent").toStringList();
  r.removeAll(QFileInfo(p).absoluteFilePath());
  r.prepend(QFileInfo(p).absoluteFilePath());
  while (r.size() > 8) r.removeLast();
  s.setValue("recent", r);
  rebuild();
}

void RecentFiles::rebuild() {
  menu_->clear();
  for (const QString& p : QSettings().value("recent").toStringList())
    connect(menu_->addAction(p), &QAction::triggered, this, [this, p] { emit openRequested(p); });
}

}  // namespace scaffold::ui
