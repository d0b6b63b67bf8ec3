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
    for (const char* k : {"Ctrl+M", "Ctrl+E", "Ctrl+D", "Ctrl+T", "Ctrl+Y", "Ctrl+Shift+Z", "Return", "Esc", "Space"})
      QVERIFY2(list.contains(k), k);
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

static uitest::Register<ShortcutsTest> reg("shortcuts");
#include "shortcuts_test.moc"
