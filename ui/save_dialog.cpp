#include "ui/save_dialog.h"

#include <QFileDialog>

namespace scaffold::ui {

QString askSaveFileName(QWidget* parent, const QString& title, const QString& start, const QString& filter,
                        const QString& suffix) {
  QFileDialog dialog(parent, title, start, filter);
  dialog.setObjectName("SaveDialog");
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setFileMode(QFileDialog::AnyFile);
  dialog.setDefaultSuffix(suffix);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  return dialog.selectedFiles().first();
}

}  // namespace scaffold::ui
