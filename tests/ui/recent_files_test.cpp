// The recovery file of each running window: its own slot, held by a lock; a slot whose process
// is gone is free again.
#include "ui/recent_files.h"

#include <QFile>
#include <QDateTime>
#include <QSysInfo>
#include <QLockFile>
#include <QProcess>
#include <QTemporaryDir>

#include "ui_test.h"

using namespace scaffold;

class RecentFilesTest : public QObject {
  Q_OBJECT
 private slots:
  void eachWindowHasItsOwnRecoveryFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    std::unique_ptr<QLockFile> first, second;
    // The first window takes recovery.json; a second one, while the first runs, the next slot.
    QCOMPARE(ui::RecentFiles::claimRecoverySlot(dir.path(), first), dir.filePath("recovery.json"));
    QVERIFY(first && first->isLocked());
    QCOMPARE(ui::RecentFiles::claimRecoverySlot(dir.path(), second), dir.filePath("recovery-1.json"));
    // The first one closed: its slot is free for the next window.
    first.reset();
    std::unique_ptr<QLockFile> third;
    QCOMPARE(ui::RecentFiles::claimRecoverySlot(dir.path(), third), dir.filePath("recovery.json"));
  }

  // A window that crashed leaves its lock file behind; the process named in it is gone, so the
  // slot is free, and its recovery file is what the next start offers. However old a running
  // window's lock is, it is not taken.
  void aCrashedWindowsSlotIsFreeAgain() {
    QTemporaryDir dir;
    QProcess ended;  // a process that has ended: its pid names nobody now
    ended.start("sh", {"-c", "echo $$"});
    QVERIFY(ended.waitForFinished(5000));
    const QByteArray pid = ended.readAllStandardOutput().trimmed();
    QVERIFY(!pid.isEmpty());
    QFile lock(dir.filePath("recovery.json.lock"));
    QVERIFY(lock.open(QIODevice::WriteOnly));
    lock.write(pid + "\nscaffold\n" + QSysInfo::machineHostName().toUtf8() + "\n");
    lock.close();
    std::unique_ptr<QLockFile> held;
    QCOMPARE(ui::RecentFiles::claimRecoverySlot(dir.path(), held), dir.filePath("recovery.json"));
    QFile mine(dir.filePath("recovery.json.lock"));
    QVERIFY(mine.open(QIODevice::ReadWrite));
    QVERIFY(mine.setFileTime(QDateTime::currentDateTime().addSecs(-3600), QFileDevice::FileModificationTime));
    mine.close();
    std::unique_ptr<QLockFile> other;
    QCOMPARE(ui::RecentFiles::claimRecoverySlot(dir.path(), other), dir.filePath("recovery-1.json"));
  }
};

static uitest::Register<RecentFilesTest> registered_recent_files("recent_files");
#include "recent_files_test.moc"
