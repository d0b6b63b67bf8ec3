// The save question: a name typed without an extension gets the filter's, so that File > Open
// (which lists *.json) shows the saved session; a name with one keeps it.
#include "ui/save_dialog.h"

#include <QDir>
#include <QFileDialog>
#include <QLineEdit>
#include <QTemporaryDir>

#include "ui_test.h"

namespace {
// Types `name` into the next save dialog and accepts it.
void typeAndAccept(const QString& name) {
  uitest::answerDialog([name](QWidget* w) {
    auto* d = qobject_cast<QFileDialog*>(w);
    if (!d) return false;
    auto* edit = d->findChild<QLineEdit*>("fileNameEdit");
    if (!edit) return false;
    edit->setText(name);
    QMetaObject::invokeMethod(d, "accept", Qt::QueuedConnection);  // a protected slot: as Save does
    return true;
  });
}
}  // namespace

class SaveDialogTest : public QObject {
  Q_OBJECT
 private slots:
  void aNameWithoutAnExtensionGetsTheFilters() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    typeAndAccept("mysession");
    const QString got = scaffold::ui::askSaveFileName(nullptr, "Save session as", dir.path(), "Sessions (*.json)", "json");
    QCOMPARE(got, QDir(dir.path()).filePath("mysession.json"));
    typeAndAccept("run3.avi");
    QCOMPARE(scaffold::ui::askSaveFileName(nullptr, "Export video", dir.path(), "Videos (*.mp4 *.avi)", "mp4"),
             QDir(dir.path()).filePath("run3.avi"));
  }
};

static uitest::Register<SaveDialogTest> registered_save_dialog("save_dialog");
#include "save_dialog_test.moc"
