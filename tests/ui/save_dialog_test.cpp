// The save question: a name typed without an extension gets the filter's, so that File > Open
// (which lists *.json) shows the saved session; a name with one keeps it.
#include "ui/save_dialog.h"

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QStandardPaths>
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
  void init() { uitest::freshSettings(); }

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

  // Before any file was chosen, a question starts in the Documents folder (or home), not in the
  // working directory (the source tree under `make run`).
  void theFirstQuestionStartsInDocuments() {
    QVERIFY(scaffold::ui::lastFolder().isEmpty());
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    const QString expected = QFileInfo(documents).isDir() ? documents : QDir::homePath();
    QCOMPARE(scaffold::ui::startFolder(), expected);
    QString started;
    uitest::answerDialog([&started](QWidget* w) {
      auto* d = qobject_cast<QFileDialog*>(w);
      if (!d) return false;
      started = d->directory().absolutePath();
      QMetaObject::invokeMethod(d, "reject", Qt::QueuedConnection);
      return true;
    });
    QCOMPARE(scaffold::ui::askSaveFileName(nullptr, "Save session as", "session.json", "Sessions (*.json)", "json"), QString());
    QCOMPARE(started, QDir(expected).absolutePath());
  }

  // The next question starts where the last one chose a file: a save of a bare name and an
  // open (they started in the working directory, which was the source tree under `make run`).
  void theNextQuestionStartsInTheLastFolder() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    typeAndAccept("first.json");
    QCOMPARE(scaffold::ui::askSaveFileName(nullptr, "Save session as", QDir(dir.path()).filePath("x.json"),
                                           "Sessions (*.json)", "json"),
             QDir(dir.path()).filePath("first.json"));
    QCOMPARE(scaffold::ui::lastFolder(), dir.path());
    QString started;
    const auto startsAt = [&started](const QString& name) {
      uitest::answerDialog([&started, name](QWidget* w) {
        auto* d = qobject_cast<QFileDialog*>(w);
        if (!d) return false;
        started = d->directory().absolutePath();
        if (auto* edit = d->findChild<QLineEdit*>("fileNameEdit")) edit->setText(name);
        QMetaObject::invokeMethod(d, "accept", Qt::QueuedConnection);
        return true;
      });
    };
    startsAt("left.csv");
    QCOMPARE(scaffold::ui::askSaveFileName(nullptr, "Export dataset", "left.csv", "CSV (*.csv)", "csv"),
             QDir(dir.path()).filePath("left.csv"));
    QCOMPARE(started, dir.path());
    QFile f(QDir(dir.path()).filePath("first.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.close();
    startsAt("first.json");
    QCOMPARE(scaffold::ui::askOpenFileName(nullptr, "Open session", "Sessions (*.json)"), QDir(dir.path()).filePath("first.json"));
    QCOMPARE(started, dir.path());
  }
};

static uitest::Register<SaveDialogTest> registered_save_dialog("save_dialog");
#include "save_dialog_test.moc"
