// Termination signals reach the event loop: raised in this process, the watch says which, and
// the process goes on (the default action would have ended it).
#include "ui/signal_watch.h"

#include <QSignalSpy>
#include <csignal>
#include <stdexcept>

#include "ui_test.h"

class SignalWatchTest : public QObject {
  Q_OBJECT
 private slots:
  // From the default actions, whatever this process was started with (a script's background
  // job starts with SIGINT ignored, which the watch leaves ignored: gui_main_test checks that).
  void init() {
    for (const int s : {SIGTERM, SIGHUP, SIGINT}) std::signal(s, SIG_DFL);
  }

  void eachSignalArrivesInTheEventLoopOnce() {
    scaffold::ui::SignalWatch watch;
    QSignalSpy spy(&watch, &scaffold::ui::SignalWatch::received);
    for (const int s : {SIGTERM, SIGHUP, SIGINT}) {
      QVERIFY(std::raise(s) == 0);
      QTRY_COMPARE(spy.count(), 1);
      QCOMPARE(spy.takeFirst().at(0).toInt(), s);
    }
    QTest::qWait(50);
    QCOMPARE(spy.count(), 0);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, scaffold::ui::SignalWatch second);
  }

  void signalsHaveTheirNames() {
    QCOMPARE(scaffold::ui::SignalWatch::name(SIGTERM), "SIGTERM");
    QCOMPARE(scaffold::ui::SignalWatch::name(SIGHUP), "SIGHUP");
    QCOMPARE(scaffold::ui::SignalWatch::name(SIGINT), "SIGINT");
    QCOMPARE(scaffold::ui::SignalWatch::name(SIGUSR1), "signal");
  }

  // Gone, it leaves the signals ignored (a second SIGTERM while the workstation tore down had
  // killed it, with the wrong exit status and its lock files left), and a later watch can be made.
  void aWatchCanBeMadeAgainAfterTheLastWent() {
    { scaffold::ui::SignalWatch first; }
    QVERIFY(std::raise(SIGTERM) == 0);  // ignored: this process goes on
    scaffold::ui::SignalWatch again;
    QSignalSpy spy(&again, &scaffold::ui::SignalWatch::received);
    QVERIFY(std::raise(SIGTERM) == 0);
    QTRY_COMPARE(spy.count(), 1);
  }
};

static uitest::Register<SignalWatchTest> registered_signal_watch("signal_watch");
#include "signal_watch_test.moc"
