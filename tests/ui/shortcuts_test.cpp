// One shortcut table makes the menu actions and the F1 list; the menus show every key of an
// action; redo answers Ctrl+Y as well.
#include "ui/shortcuts.h"

#include <QAction>
#include <QUndoCommand>

#include "ui/teleop_loop.h"

#include "ui_test.h"

using namespace scaffold;

class ShortcutsTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  void oneTableMakesTheActionsAndTheList() {
    ui::MainWindow w(sim::Teaching::onTrack(uitest::trackPath()), {});
    const QString list = ui::shortcutListHtml();
    int keyed = 0;
    for (QAction* a : w.findChildren<QAction*>())
      for (const QKeySequence& k : a->shortcuts()) {
        ++keyed;
        const QString key = k.toString(QKeySequence::NativeText);
        QVERIFY2(list.contains(key.toHtmlEscaped()), qPrintable(key + " (" + a->text() + ") is not in the F1 list"));
      }
    QVERIFY(keyed >= 18);
    for (const auto& s : ui::shortcutTable())
      if (s.command && s.menu) QCOMPARE(w.action(*s.command)->shortcuts(), s.keys);
    for (const char* k : {"Ctrl+M", "Ctrl+E", "Ctrl+D", "Ctrl+T", "Ctrl+Y", "Ctrl+Shift+Z", "Return", "Esc", "Space", "Ctrl+L"})
      QVERIFY2(list.contains(k), k);
    // The take-over key of a live practice run is listed with what it does.
    QVERIFY(list.contains("<td>T</td>"));
    QVERIFY(list.contains("take over the live practice run"));
  }

  // A menu shows one key column per entry: every key F1 lists for the entry is in it, Redo's
  // Ctrl+Y too, also after the undo stack has renamed Redo for the step it would redo.
  void theMenusShowEveryKey() {
    ui::MainWindow w(sim::Teaching::onTrack(uitest::trackPath()), {});
    // What QMenu draws in the key column: the text after a tab, or else the first shortcut.
    const auto column = [](const QAction* a) {
      return a->text().contains('\t') ? a->text().section('\t', 1) : a->shortcut().toString(QKeySequence::NativeText);
    };
    const auto check = [&] {
      for (const auto& s : ui::shortcutTable()) {
        if (!s.command || !s.menu) continue;
        const QAction* a = w.action(*s.command);
        QVERIFY(!a->text().section('\t', 0, 0).isEmpty());
        for (const QKeySequence& k : s.keys) {
          const QString key = k.toString(QKeySequence::NativeText);
          QVERIFY2(column(a).split(", ").contains(key), qPrintable(a->text() + " does not show " + key));
        }
      }
    };
    check();
    struct Step : QUndoCommand {
      Step() : QUndoCommand("a step") {}
      void undo() override {}
      void redo() override {}
    };
    w.undoStack().push(new Step);
    w.undoStack().undo();
    QVERIFY(w.action(ui::Command::Redo)->text().contains("a step"));
    check();
    QCOMPARE(w.action(ui::Command::Redo)->text().count('\t'), 1);
  }

  // No key sequence belongs to two actions (Qt would then fire neither).
  void noKeyIsShared() {
    ui::MainWindow w(sim::Teaching::onTrack(uitest::trackPath()), {});
    std::map<QString, QString> owner;
    for (QAction* a : w.findChildren<QAction*>())
      for (const QKeySequence& k : a->shortcuts()) {
        const QString key = k.toString(QKeySequence::PortableText);
        QVERIFY2(!owner.count(key), qPrintable(key + ": " + owner[key] + " and " + a->text()));
        owner[key] = a->text();
      }
    QCOMPARE(w.action(ui::Command::PractiseLive)->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_L));
  }

  // Half-speed driving is a checkable Teach entry, kept across windows and starts, and the
  // loop follows it; so is Follow robot.
  void halfSpeedAndFollowingAreKept() {
    {
      ui::MainWindow w(sim::Teaching::onTrack(uitest::trackPath()), {});
      QAction* half = w.action(ui::Command::HalfSpeed);
      QVERIFY(half->isCheckable() && !half->isChecked());
      QVERIFY(!w.teleop()->halfSpeed());
      half->setChecked(true);
      QVERIFY(w.teleop()->halfSpeed());
    }
    ui::MainWindow again(sim::Teaching::onTrack(uitest::trackPath()), {});
    QVERIFY(again.action(ui::Command::HalfSpeed)->isChecked());
    QVERIFY(again.teleop()->halfSpeed());
    again.action(ui::Command::HalfSpeed)->setChecked(false);
    QVERIFY(!again.teleop()->halfSpeed());
    // Following the robot is kept the same way (on at the first start).
    QVERIFY(again.action(ui::Command::FollowRobot)->isChecked());
    again.action(ui::Command::FollowRobot)->trigger();
    ui::MainWindow third(sim::Teaching::onTrack(uitest::trackPath()), {});
    QVERIFY(!third.action(ui::Command::FollowRobot)->isChecked());
  }

  void ctrlYRedoes() {
    ui::MainWindow w(sim::Teaching::onTrack(uitest::trackPath()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    int undone = 0;
    struct Count : QUndoCommand {
      int* n;
      explicit Count(int* c) : QUndoCommand("count"), n(c) {}
      void undo() override { ++*n; }
      void redo() override { --*n; }
    };
    w.undoStack().push(new Count(&undone));  // redo() on push: -1
    w.undoStack().undo();
    QCOMPARE(undone, 0);
    QTest::keyClick(w.windowHandle(), Qt::Key_Y, Qt::ControlModifier);
    QTest::qWait(50);
    QCOMPARE(undone, -1);
    QCOMPARE(w.undoStack().index(), 1);
  }
};

static uitest::Register<ShortcutsTest> registered_shortcuts("shortcuts");
#include "shortcuts_test.moc"
