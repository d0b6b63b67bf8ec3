// The teleoperation loop of a demonstration: it waits for the first arrow key, one static
// step of the target per press, Space pauses at v = 0 without recording or counting toward
// the stopped rule, Esc ends it.
#include "ui/teleop_loop.h"

#include <QSignalSpy>

#include "sim/track.h"
#include "ui_test.h"

using namespace scaffold;
using State = ui::TeleopLoop::State;

namespace {
const sim::Arena& arena() {
  static const sim::Arena a(sim::Track::load(uitest::trackPath()));
  return a;
}
}  // namespace

class TeleopLoopTest : public QObject {
  Q_OBJECT
 private slots:
  void waitsForTheFirstArrowKey() {
    ui::TeleopLoop loop;
    loop.start(arena(), core::CourseId::region("straight"), 7);
    QVERIFY(loop.state() == State::Waiting);
    // Longer than the episode's start grace (2 s) plus its stop time (1 s): a demonstration
    // nobody has begun is not ended by the stopped rule, and nothing is recorded.
    QTest::qWait(3300);
    QVERIFY(loop.state() == State::Waiting);
    QVERIFY(loop.episode()->trace().empty());
    QVERIFY(!loop.episode()->done());
    QVERIFY(loop.key(Qt::Key_Up));
    QVERIFY(loop.state() == State::Driving);
    QTRY_VERIFY(loop.episode()->trace().size() >= 3);
  }

  void oneStaticStepPerPress() {
    ui::TeleopLoop loop;
    loop.start(arena(), core::CourseId::region("straight"), 7);
    for (int i = 0; i < 3; ++i) loop.key(Qt::Key_Up);
    loop.key(Qt::Key_Left);
    // Up: +0.1 m/s per press, Left: +0.25 rad/s per press (the paper's static steps).
    QCOMPARE(loop.teleop().target()[0], 0.1 * 3);
    QCOMPARE(loop.teleop().target()[1], 0.25);
    loop.key(Qt::Key_Down);
    QVERIFY(std::abs(loop.teleop().target()[0] - 0.2) < 1e-12);
    QVERIFY(!loop.key(Qt::Key_A));  // not a teleoperation key
  }

  void spacePausesWithoutRecordingOrStopping() {
    ui::TeleopLoop loop;
    QSignalSpy finished(&loop, &ui::TeleopLoop::finished);
    loop.start(arena(), core::CourseId::region("straight"), 7);
    for (int i = 0; i < 5; ++i) loop.key(Qt::Key_Up);
    QTRY_VERIFY(loop.episode()->trace().size() >= 10);
    loop.key(Qt::Key_Space);
    QTRY_VERIFY(loop.state() == State::Paused);
    // The stop the person asked for is one recorded step at v = 0; then nothing is stepped.
    const std::size_t n = loop.episode()->trace().size();
    QCOMPARE(loop.episode()->trace().back().a[0], 0.0);
    QCOMPARE(loop.teleop().target()[0], 0.0);
    QTest::qWait(1500);  // longer than the stopped rule's 1 s
    QCOMPARE(loop.episode()->trace().size(), n);
    QVERIFY(!loop.episode()->done());
    QCOMPARE(finished.count(), 0);
    // An arrow key drives on.
    loop.key(Qt::Key_Up);
    QVERIFY(loop.state() == State::Driving);
    QTRY_VERIFY(loop.episode()->trace().size() > n + 3);
    QCOMPARE(loop.episode()->trace().back().a[0], 0.1);
  }

  void escEndsIt() {
    ui::TeleopLoop loop;
    QSignalSpy finished(&loop, &ui::TeleopLoop::finished);
    loop.start(arena(), core::CourseId::region("straight"), 7);
    loop.key(Qt::Key_Up);
    QTRY_VERIFY(!loop.episode()->trace().empty());
    QVERIFY(loop.key(Qt::Key_Escape));
    QVERIFY(loop.state() == State::Ended);
    QCOMPARE(finished.count(), 1);
    QVERIFY(loop.episode()->outcome() == core::Outcome::Aborted);
    QVERIFY(!loop.key(Qt::Key_Up));  // an ended demonstration takes no more keys
    const std::size_t n = loop.episode()->trace().size();
    QTest::qWait(200);
    QCOMPARE(loop.episode()->trace().size(), n);
  }
};

static uitest::Register<TeleopLoopTest> reg("teleop_loop");
#include "teleop_loop_test.moc"
