// The background task: how a job ended (done with its progress, cancelled, failed with its
// message), one job at a time.
#include "ui/background_task.h"

#include <stdexcept>

#include "ui_test.h"

using namespace scaffold;

class BackgroundTaskTest : public QObject {
  Q_OBJECT
 private slots:
  void reportsHowTheJobEnded() {
    ui::BackgroundTask task;
    using R = ui::BackgroundTask::Result;
    R result = R::Failed;
    QString error = "unset";
    const auto finish = [&](R r, const QString& e) { result = r, error = e; };
    // Done, with its progress counted.
    QVERIFY(task.start([](const ui::BackgroundTask::Control& c) { *c.done = 7; }, finish));
    task.wait();
    QVERIFY(result == R::Done);
    QVERIFY(error.isEmpty());
    QCOMPARE(task.done(), 7);
    QVERIFY(!task.running());
    // Cancelled: a job polling the flag (as core::TaskControl does) stops; one job at a time.
    QVERIFY(task.start([](const ui::BackgroundTask::Control& c) {
      while (true) c.task().check();
    }, finish));
    QVERIFY(task.running());
    QVERIFY(!task.start([](const ui::BackgroundTask::Control&) {}, finish));
    task.cancel();
    task.wait();
    QVERIFY(result == R::Cancelled);
    // Failed: the exception's message.
    QVERIFY(task.start([](const ui::BackgroundTask::Control&) { throw std::runtime_error("disk full"); }, finish));
    task.wait();
    QVERIFY(result == R::Failed);
    QCOMPARE(error, QString("disk full"));
  }
};

static uitest::Register<BackgroundTaskTest> registered_background_task("background_task");
#include "background_task_test.moc"
