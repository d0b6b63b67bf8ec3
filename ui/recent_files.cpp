#include "ui/recent_files.h"

#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QStandardPaths>

#include "sim/resources.h"

namespace scaffold::ui {

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) { rebuild(); }

QString RecentFiles::recoveryPath() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return dir + "/recovery.json";
}

QString RecentFiles::examplePath() {
  return QString::fromStdString(sim::findResource("resources/sessions/example.json"));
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
