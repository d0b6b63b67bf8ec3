// The driving keys while the robot is driven by hand go to the world view from anywhere in
// the window; otherwise each widget keeps its own keys.
#include "ui/drive_keys.h"

#include <QComboBox>
#include <QListWidget>
#include <QPushButton>
#include <QStatusBar>

#include "ui/run_presenter.h"
#include "ui/teaching_commands.h"
#include "ui/teleop_loop.h"
#include "ui/world_view.h"
#include "ui_test.h"

using namespace scaffold;

class DriveKeysTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  // A demonstration waits for its first key; the person has clicked the run history. Up
  // starts the demonstration (the robot's target speed 0.1 m/s) and does not move the history's
  // row; the world view has the keyboard again, so Esc ends the demonstration.
  void theArrowsDriveWhereverTheFocusIs() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::activate(w);
    QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
    auto* list = w.findChild<QListWidget*>("HistoryList");
    QVERIFY(list && list->count() >= 2);
    // Not driving: the list keeps its arrows.
    list->setFocus();
    list->setCurrentRow(0);
    QTest::keyClick(list, Qt::Key_Down);
    QCOMPARE(list->currentRow(), 1);
    w.action(ui::Command::Demonstrate)->trigger();
    QVERIFY(w.commands()->demonstrating());
    // The playback's keys are the shown run's: not while driving (K played the run shown before).
    for (ui::Command c : {ui::Command::PlayPause, ui::Command::PlaybackStart, ui::Command::PlaybackEnd})
      QVERIFY(!w.action(c)->isEnabled());
    // Nor is the palette, which is for practice runs.
    auto* correction = w.findChild<QComboBox*>("OperatorBox");
    QVERIFY(correction && !correction->isEnabled());
    list->setFocus();
    QTRY_VERIFY(list->hasFocus());
    const int row = list->currentRow();
    QTest::keyClick(list, Qt::Key_Up);
    QCOMPARE(list->currentRow(), row);
    QVERIFY(w.worldView()->hasFocus());
    QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= 3);
    QCOMPARE(w.teleop()->teleop().target()[0], 0.1);
    // Space on a button does not press it: it pauses the robot. (Suggest feedback is greyed
    // while driving: that it takes no Space is the other half of the point.)
    QVERIFY(!w.findChild<QPushButton*>("SuggestButton")->isEnabled());
    QPushButton* suggest = nullptr;  // another button that takes the focus (the Evaluate tab's Clear)
    for (auto* b : w.findChildren<QPushButton*>())
      if (b->isVisible() && b->isEnabled() && b->focusPolicy() != Qt::NoFocus) suggest = b;
    QVERIFY(suggest);
    suggest->setFocus();
    QTRY_VERIFY(suggest->hasFocus());
    QTest::keyClick(suggest, Qt::Key_Space);
    QTRY_VERIFY(w.teleop()->state() == ui::TeleopLoop::State::Paused);  // after one step at the zero target
    // With a modifier the key is not the robot's: Ctrl+Down is the list's.
    list->setFocus();
    QTest::keyClick(list, Qt::Key_Down, Qt::ControlModifier);
    QVERIFY(list->hasFocus());
    QTest::keyClick(list, Qt::Key_Escape);
    QTRY_VERIFY(w.commands()->demoPending());
    w.action(ui::Command::DiscardDemo)->trigger();
    QVERIFY(correction->isEnabled());
  }

  // While a demonstration is driven, a click on another run in the history shows nothing else
  // (the playback is the demonstration's): the list goes back, and the status bar says why.
  void theHistoryWaitsWhileDriving() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::activate(w);
    QVERIFY(uitest::practiseOn(w, core::CourseId::region("straight")));
    const int shown = w.presenter()->lastShown();
    auto* list = w.findChild<QListWidget*>("HistoryList");
    w.action(ui::Command::Demonstrate)->trigger();
    uitest::key(w.worldView(), Qt::Key_Up);
    QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= 3);
    // A person's click on the first run, as the X server delivers it to the list.
    list->scrollToItem(list->item(0));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0)).center());
    QTRY_COMPARE(list->currentItem()->data(Qt::UserRole).toInt(), shown);
    QTest::qWait(50);
    QCOMPARE(list->currentItem()->data(Qt::UserRole).toInt(), shown);
    QCOMPARE(list->selectedItems().size(), 1);
    QCOMPARE(list->selectedItems().front()->data(Qt::UserRole).toInt(), shown);
    QCOMPARE(w.presenter()->lastShown(), shown);
    QCOMPARE(w.statusBar()->currentMessage(), w.commands()->finishFirst());
    QVERIFY(w.commands()->demonstrating());
    // Delete says the same, and deletes nothing.
    const std::size_t runs = w.teaching().history().runs.size();
    w.statusBar()->clearMessage();
    w.commands()->deleteDemonstration(w.teaching().history().runs.front().id);
    QCOMPARE(w.teaching().history().runs.size(), runs);
    QCOMPARE(w.statusBar()->currentMessage(), w.commands()->finishFirst());
  }

  void theDrivingKeys() {
    for (int k : {Qt::Key_Up, Qt::Key_Down, Qt::Key_Left, Qt::Key_Right, Qt::Key_Space, Qt::Key_Escape, Qt::Key_T})
      QVERIFY(ui::DriveKeys::isDrivingKey(k));
    for (int k : {Qt::Key_Return, Qt::Key_Tab, Qt::Key_A, Qt::Key_Home, Qt::Key_Delete}) QVERIFY(!ui::DriveKeys::isDrivingKey(k));
  }
};

static uitest::Register<DriveKeysTest> registered_drive_keys("drive_keys");
#include "drive_keys_test.moc"
