#include "ui/save_dialog.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

namespace scaffold::ui {

namespace {
constexpr const char* kFolderKey = "files/folder";

QString chosen(QFileDialog& dialog) {
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  const QString file = dialog.selectedFiles().first();
  QSettings().setValue(kFolderKey, QFileInfo(file).absolutePath());
  return file;
}
}  // namespace

QString lastFolder() {
  const QString folder = QSettings().value(kFolderKey).toString();
  return !folder.isEmpty() && QFileInfo(folder).isDir() ? folder : QString();
}

QString startFolder() {
  if (const QString last = lastFolder(); !last.isEmpty()) return last;
  const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  return !documents.isEmpty() && QFileInfo(documents).isDir() ? documents : QDir::homePath();
}

QString askSaveFileName(QWidget* parent, const QString& title, const QString& start, const QString& filter,
                        const QString& suffix) {
  const QString folder = startFolder();
  const bool bare = !start.contains('/');  // a name, or nothing
  QFileDialog dialog(parent, title, bare && !folder.isEmpty() ? QDir(folder).filePath(start) : start, filter);
  dialog.setObjectName("SaveDialog");
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setFileMode(QFileDialog::AnyFile);
  dialog.setDefaultSuffix(suffix);
  return chosen(dialog);
}

QString askOpenFileName(QWidget* parent, const QString& title, const QString& filter) {
  QFileDialog dialog(parent, title, startFolder(), filter);
  dialog.setObjectName("OpenDialog");
  dialog.setAcceptMode(QFileDialog::AcceptOpen);
  dialog.setFileMode(QFileDialog::ExistingFile);
  return chosen(dialog);
}

}  // namespace scaffold::ui
