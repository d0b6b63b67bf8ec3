// One shortcut table makes the menu actions and the F1 list; redo answers Ctrl+Y as well.
#include "ui/shortcuts.h"

#include <QAction>
#include <QUndoCommand>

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
