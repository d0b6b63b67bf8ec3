// The teleoperation loop of a demonstration: it waits for the first arrow key, one static
// step of the target per press, Space pauses where the robot is (targets kept) without
// recording or counting toward the stopped rule, Esc ends it. Live practice: the policy drives from the first tick, T
// takes over (arrow keys then steer from the robot's command), T hands back, Esc ends.
#include "ui/teleop_loop.h"

#include <QElapsedTimer>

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
// Two scripted demonstrations of each primitive, derived.
const sim::Teaching& teaching() {
  static const std::unique_ptr<sim::Teaching> t = uitest::taught();
  return *t;
}
const core::CourseId kStraight = core::CourseId::region("straight");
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

  void aHeldLoopTakesNoStepAndGoesOnWhenReleased() {
    ui::TeleopLoop loop;
    loop.start(arena(), kStraight, 7);
    loop.key(Qt::Key_Up);
    QTRY_VERIFY(loop.episode()->trace().size() >= 3);
    loop.hold(true);
    const std::size_t n = loop.episode()->trace().size();
    QTest::qWait(300);  // nine steps' time
    QCOMPARE(loop.episode()->trace().size(), n);
    QVERIFY(loop.state() == State::Driving);  // held, not paused: no key is needed to go on
    loop.hold(false);
    QTRY_VERIFY(loop.episode()->trace().size() >= n + 3);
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
    // The pause freezes the robot at once: no step at a zero target goes into the data, and the
    // targets stay as they were.
    QVERIFY(loop.state() == State::Paused);
    const std::size_t n = loop.episode()->trace().size();
    QVERIFY(std::abs(loop.episode()->trace().back().a[0] - 0.5) < 1e-12);
    QVERIFY(std::abs(loop.teleop().target()[0] - 0.5) < 1e-12);
    QTest::qWait(1500);  // longer than the stopped rule's 1 s
    QCOMPARE(loop.episode()->trace().size(), n);
    QVERIFY(!loop.episode()->done());
    QCOMPARE(finished.count(), 0);
    // Space again drives on at the same targets.
    loop.key(Qt::Key_Space);
    QVERIFY(loop.state() == State::Driving);
    QTRY_VERIFY(loop.episode()->trace().size() > n + 3);
    for (std::size_t i = n; i < loop.episode()->trace().size(); ++i)
      QVERIFY(std::abs(loop.episode()->trace()[i].a[0] - 0.5) < 1e-12);  // never a zero step
    // An arrow key while paused drives on and changes the target.
    loop.key(Qt::Key_Space);
    QVERIFY(loop.state() == State::Paused);
    loop.key(Qt::Key_Up);
    QVERIFY(loop.state() == State::Driving);
    QVERIFY(std::abs(loop.teleop().target()[0] - 0.6) < 1e-12);
  }

  // Half speed: a world step every 66 ms of the clock, each the same 1/30 s of the world.
  void halfSpeedStepsTheSameWorldLessOften() {
    ui::TeleopLoop loop;
    QVERIFY(!loop.halfSpeed());
    loop.setHalfSpeed(true);
    QVERIFY(loop.halfSpeed());
    loop.start(arena(), core::CourseId::region("straight"), 7);
    QElapsedTimer clock;
    loop.key(Qt::Key_Up);
    clock.start();
    QTest::qWait(660);
    const auto steps = static_cast<double>(loop.episode()->trace().size());
    const double ms = static_cast<double>(clock.elapsed());
    QVERIFY(steps >= 1);
    QVERIFY2(steps <= ms / 66 + 2, qPrintable(QString("%1 steps in %2 ms").arg(steps).arg(ms)));  // at most one per 66 ms
    QCOMPARE(loop.episode()->time(), steps / 30);  // the world's step is unchanged
    loop.setHalfSpeed(false);
    QVERIFY(!loop.halfSpeed());
  }

  void spaceBeforeTheFirstArrowKeyWaits() {
    ui::TeleopLoop loop;
    loop.start(arena(), core::CourseId::region("straight"), 7);
    QVERIFY(loop.key(Qt::Key_Space));
    QVERIFY(loop.state() == State::Waiting);  // not driving, not paused: ↑ starts it
    QTest::qWait(100);
    QVERIFY(loop.episode()->trace().empty());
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

  void livePracticeStepsThePolicy() {
    const sim::Teaching& t = teaching();
    const core::PolicyId p = t.policyFor(kStraight);
    ui::TeleopLoop loop;
    loop.startPractice(t.arena(), t.learner(), p, kStraight, 11);
    QVERIFY(loop.practising());
    QVERIFY(loop.state() == State::Driving);  // no first key to wait for: the policy drives
    QTRY_VERIFY(loop.episode()->trace().size() >= 12);
    for (const auto& s : loop.episode()->trace()) {
      QVERIFY(s.mode == core::ActionMode::Robot);
      QCOMPARE(s.selected, 1);  // the straight primitive's dataset
      const core::PolicyOutput o = t.learner().predict(p, s.z);
      QCOMPARE(s.a[0], o.a[0]);
      QCOMPARE(s.a[1], o.a[1]);
    }
  }

  void tTakesOverAndHandsBack() {
    const sim::Teaching& t = teaching();
    ui::TeleopLoop loop;
    QSignalSpy control(&loop, &ui::TeleopLoop::controlChanged);
    QSignalSpy ignored(&loop, &ui::TeleopLoop::keyIgnored);
    loop.startPractice(t.arena(), t.learner(), t.policyFor(kStraight), kStraight, 11);
    QTRY_VERIFY(loop.episode()->trace().size() >= 10);
    // An arrow key while the policy drives steers nothing.
    QVERIFY(loop.key(Qt::Key_Up));
    QCOMPARE(ignored.count(), 1);
    QVERIFY(!loop.livePractice()->personDriving());
    QVERIFY(loop.key(Qt::Key_T));
    QCOMPARE(control.count(), 1);
    QCOMPARE(control.at(0).at(0).toBool(), true);
    const std::size_t taken = loop.episode()->trace().size();
    const core::Act robot = loop.episode()->trace().back().a;
    QCOMPARE(loop.teleop().target(), robot);  // from the robot's command
    loop.key(Qt::Key_Up);
    loop.key(Qt::Key_Left);
    const core::Act driven(robot[0] + 0.1, robot[1] + 0.25);
    QTRY_VERIFY(loop.episode()->trace().size() >= taken + 8);
    QVERIFY(loop.key(Qt::Key_T));
    QCOMPARE(control.count(), 2);
    QCOMPARE(control.at(1).at(0).toBool(), false);
    const std::size_t back = loop.episode()->trace().size();
    QTRY_VERIFY(loop.episode()->trace().size() >= back + 6);
    const auto& trace = loop.episode()->trace();
    for (std::size_t i = 0; i < trace.size(); ++i) {
      const bool person = i >= taken && i < back;
      QVERIFY(trace[i].mode == (person ? core::ActionMode::Intervention : core::ActionMode::Robot));
      if (person) {
        QVERIFY(std::abs(trace[i].a[0] - driven[0]) < 1e-12);
        QVERIFY(std::abs(trace[i].a[1] - driven[1]) < 1e-12);
        QCOMPARE(trace[i].selected, -1);
      } else {
        QCOMPARE(trace[i].selected, 1);
      }
    }
    QCOMPARE(loop.livePractice()->takeovers(), 1);
    QCOMPARE(loop.livePractice()->interventionSteps(), static_cast<int>(back - taken));
    QVERIFY(!loop.episode()->done());
  }

  // Correcting keys: an arrow while the policy drives is a correction of the step shown 0.2 s
  // (6 steps) before, not ignored; once the person drives the arrows steer; a correction never
  // lands on a step the person drove (just handed back: the policy's first step after them).
  void correctingKeysSkipTheStepsThePersonDrove() {
    const sim::Teaching& t = teaching();
    ui::TeleopLoop loop;
    loop.setCoachKeys(true);
    QSignalSpy corrected(&loop, &ui::TeleopLoop::corrected);
    QSignalSpy ignored(&loop, &ui::TeleopLoop::keyIgnored);
    loop.startPractice(t.arena(), t.learner(), t.policyFor(kStraight), kStraight, 11);
    QTRY_VERIFY(loop.episode()->trace().size() >= 10);
    const int at = static_cast<int>(loop.episode()->trace().size()) - 1 - 6;
    QVERIFY(loop.key(Qt::Key_Left));
    QCOMPARE(corrected.count(), 1);
    QCOMPARE(corrected.at(0).at(0).toInt(), at);
    QCOMPARE(corrected.at(0).at(1).toInt(), int(Qt::Key_Left));
    QCOMPARE(ignored.count(), 0);
    QVERIFY(!loop.livePractice()->personDriving());
    QVERIFY(loop.key(Qt::Key_T));
    const std::size_t taken = loop.episode()->trace().size();
    QVERIFY(loop.key(Qt::Key_Up));  // steers
    QTRY_VERIFY(loop.episode()->trace().size() >= taken + 8);
    QCOMPARE(corrected.count(), 1);
    QVERIFY(loop.key(Qt::Key_T));
    const int back = static_cast<int>(loop.episode()->trace().size());
    QVERIFY(loop.key(Qt::Key_Right));  // the step shown is the person's: no correction
    QCOMPARE(corrected.count(), 1);
    QTRY_VERIFY(loop.episode()->trace().size() >= static_cast<std::size_t>(back) + 2);
    QVERIFY(static_cast<int>(loop.episode()->trace().size()) < back + 6);
    QVERIFY(loop.key(Qt::Key_Down));
    QCOMPARE(corrected.count(), 2);
    QCOMPARE(corrected.at(1).at(0).toInt(), back);
    QVERIFY(loop.episode()->trace()[static_cast<std::size_t>(back)].mode == core::ActionMode::Robot);
  }

  void escEndsALivePracticeRun() {
    const sim::Teaching& t = teaching();
    ui::TeleopLoop loop;
    QSignalSpy finished(&loop, &ui::TeleopLoop::finished);
    loop.startPractice(t.arena(), t.learner(), t.policyFor(kStraight), kStraight, 11);
    QTRY_VERIFY(loop.episode()->trace().size() >= 3);
    // Space pauses a live run too: nothing is stepped while it is held, T takes over in the
    // pause, an arrow key of the person's drives on, as does Space.
    QVERIFY(loop.key(Qt::Key_Space));
    QVERIFY(loop.state() == State::Paused);
    const std::size_t held = loop.episode()->trace().size();
    QTest::qWait(200);  // six steps at 30 Hz
    QCOMPARE(loop.episode()->trace().size(), held);
    QVERIFY(loop.key(Qt::Key_Right));  // the policy drives: ignored, still paused
    QVERIFY(loop.state() == State::Paused);
    QVERIFY(loop.key(Qt::Key_T));
    QVERIFY(loop.livePractice()->personDriving());
    QVERIFY(loop.state() == State::Paused);
    QVERIFY(loop.key(Qt::Key_Up));
    QVERIFY(loop.state() == State::Driving);
    QTRY_VERIFY(loop.episode()->trace().size() > held);
    QVERIFY(loop.key(Qt::Key_Space));
    QVERIFY(loop.state() == State::Paused);
    QVERIFY(loop.key(Qt::Key_Space));
    QVERIFY(loop.state() == State::Driving);
    QVERIFY(loop.key(Qt::Key_Escape));
    QCOMPARE(finished.count(), 1);
    QVERIFY(loop.state() == State::Ended);
    QVERIFY(loop.episode()->outcome() == core::Outcome::Aborted);
    const sim::EpisodeResult r = loop.take();
    QVERIFY(!r.trace.empty());
    QVERIFY(!loop.practising());  // idle again: the next start may be a demonstration
    QVERIFY(!loop.active());
  }
};

static uitest::Register<TeleopLoopTest> registered_teleop_loop("teleop_loop");
#include "teleop_loop_test.moc"
