// The workstation: `scaffold` with no subcommand, or with a session file.
#include <QApplication>
#include <QFileInfo>
#include <QMessageBox>
#include <iostream>

#include "app/cli_common.h"
#include "ui/main_window.h"

namespace scaffold::app {

int runWorkstation(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("scaffold");
  QApplication::setOrganizationName("Scaffold");
  QString session;
  if (argc >= 2) session = QString::fromLocal8Bit(argv[1]);
  std::unique_ptr<ui::Teaching> t;
  QString path;
  try {
    if (!session.isEmpty()) {
      t = ui::Teaching::fromSession(session.toStdString());
      path = session;
    } else {
      t = ui::Teaching::fromTrack(defaultTrackPath());
    }
  } catch (const std::exception& e) {
    std::cerr << "scaffold: " << e.what() << "\n";
    return kExitBadInput;
  }
  // A recovery file left by a crash: offer it.
  const QString rec = ui::MainWindow::recoveryPath();
  if (QFileInfo::exists(rec) &&
      QMessageBox::question(nullptr, "Scaffold", "Scaffold did not close cleanly last time. Recover the unsaved session?") ==
          QMessageBox::Yes) {
    try {
      t = ui::Teaching::fromSession(rec.toStdString());
      path.clear();
    } catch (const std::exception& e) {
      QMessageBox::warning(nullptr, "Scaffold", QString("The recovery file cannot be read: %1").arg(e.what()));
    }
  }
  ui::MainWindow w(std::move(t), path);
  w.show();
  return app.exec();
}

}  // namespace scaffold::app
