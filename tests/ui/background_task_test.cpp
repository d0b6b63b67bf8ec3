// The background task: how a job ended (done with its progress, cancelled, failed with its
// message), one job at a time, and waiting for it with other events left queued.
#include "ui/background_task.h"

#include <QThread>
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
  // Waiting processes no event: a click queued behind the job would act in the middle of what
  // waits (ending the window for a signal, a save). It acts once the event loop runs again,
  // and the watcher's late signal does not finish the job a second time.
  void waitingLeavesQueuedEventsQueued() {
    ui::BackgroundTask task;
    int finishes = 0;
    QVERIFY(task.start([](const ui::BackgroundTask::Control&) { QThread::msleep(200); },
                       [&](ui::BackgroundTask::Result, const QString&) { ++finishes; }));
    bool clicked = false;
    QMetaObject::invokeMethod(&task, [&] { clicked = true; }, Qt::QueuedConnection);
    task.wait();
    QCOMPARE(finishes, 1);
    QVERIFY(!task.running());
    QVERIFY(!clicked);
    QTRY_VERIFY(clicked);
    QCoreApplication::processEvents();
    QCOMPARE(finishes, 1);
  }
};

static uitest::Register<BackgroundTaskTest> registered_background_task("background_task");
#include "background_task_test.moc"
