// The demonstration bar: a readout while driving, Keep and Discard once it has ended; it
// never takes the keyboard, so no key meant for the demonstration can answer it.
#include "ui/demo_bar.h"

#include <QAction>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <algorithm>

#include "ui_test.h"

using namespace scaffold;

class DemoBarTest : public QObject {
  Q_OBJECT
 private slots:
  void drivingThenAskingToKeep() {
    QWidget top;
    QAction keep("&Keep demonstration", &top), discard("D&iscard demonstration", &top);
    keep.setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    ui::DemoBar bar(&keep, &discard, &top);
    top.show();
    QVERIFY(QTest::qWaitForWindowExposed(&top));
    QVERIFY(!bar.isVisible());
    bar.showDriving("Demonstrating");
    QVERIFY(bar.isVisible());
    QVERIFY(!bar.askingToKeep());
    bar.showEnded("Keep it?");
    QVERIFY(bar.askingToKeep());
    QCOMPARE(bar.text(), QString("Keep it?"));
    const auto buttons = bar.findChildren<QPushButton*>();
    QCOMPARE(buttons.size(), 2);
    for (QPushButton* b : buttons) QCOMPARE(b->focusPolicy(), Qt::NoFocus);
    QVERIFY(buttons[0]->text().contains("Keep demonstration (Ctrl+K)"));
    QSignalSpy kept(&keep, &QAction::triggered);
    QTest::mouseClick(buttons[0], Qt::LeftButton);
    QCOMPARE(kept.count(), 1);
    bar.dismiss();
    QVERIFY(!bar.isVisible());
  }

  // Wide, the buttons sit beside the text; narrow (the view of a 900x600 window, ~490 px),
  // under it, so that the text keeps the bar's width instead of a tall column.
  void theButtonsGoUnderTheTextWhenNarrow() {
    QWidget top;
    QAction keep("&Keep demonstration", &top), discard("D&iscard demonstration", &top);
    ui::DemoBar bar(&keep, &discard, &top);
    top.show();
    QVERIFY(QTest::qWaitForWindowExposed(&top));
    bar.showEnded("The demonstration ended by you after 331 steps (11.0 s, 38% of the course). Keep it in the data?");
    auto* text = bar.findChild<QLabel*>();
    auto* button = bar.findChildren<QPushButton*>().front();
    for (const int w : {1200, 490}) {
      bar.resize(w, bar.heightForWidth(w) > 0 ? bar.heightForWidth(w) : bar.sizeHint().height());
      QApplication::processEvents();
      if (w == 1200) QVERIFY(button->geometry().left() > text->geometry().right());
      else QVERIFY2(button->geometry().top() > text->geometry().bottom(), qPrintable(QString::number(text->width())));
      QVERIFY(text->width() > w / 2);
    }
  }

  // Asking to keep, the bar needs no more width than its widest button (or word): in a window
  // whose side docks were widened, the buttons side by side had widened the world view's
  // column and squeezed the docks, which Qt does not give the width back to afterwards.
  // Narrower than both buttons side by side, they stand one above the other, both whole.
  void itNeverNeedsBothButtonsWidth() {
    QWidget top;
    QAction keep("&Keep take-over", &top), discard("D&iscard take-over", &top);
    keep.setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
    discard.setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Backspace));
    ui::DemoBar bar(&keep, &discard, &top);
    top.show();
    QVERIFY(QTest::qWaitForWindowExposed(&top));
    bar.showEnded("The take-over at step 12 of run #7 ended by you after 14 steps (0.5 s, 36% of the stretch). Keep it?");
    const auto buttons = bar.findChildren<QPushButton*>();
    const int pair = buttons[0]->sizeHint().width() + buttons[1]->sizeHint().width();
    const int widest = std::max(buttons[0]->minimumSizeHint().width(), buttons[1]->minimumSizeHint().width());
    QVERIFY2(bar.minimumSizeHint().width() <= widest + 16,
             qPrintable(QString("%1 of %2").arg(bar.minimumSizeHint().width()).arg(widest)));
    const int w = widest + 40;
    QVERIFY(w < pair);
    bar.resize(w, bar.heightForWidth(w) > 0 ? bar.heightForWidth(w) : 200);
    QApplication::processEvents();
    const QRect keep_at = buttons[0]->geometry(), discard_at = buttons[1]->geometry();
    QVERIFY2(discard_at.top() > keep_at.bottom(), qPrintable(QString("%1 %2").arg(keep_at.bottom()).arg(discard_at.top())));
    for (QPushButton* b : buttons) {
      QVERIFY(bar.rect().contains(b->geometry()));
      QVERIFY(b->width() >= b->minimumSizeHint().width());
    }
    // Driving (no buttons), the readout's own width counts.
    bar.showDriving("Driving: v 0.30 m/s");
    QCOMPARE(bar.minimumSizeHint().width(), bar.QFrame::minimumSizeHint().width());
  }
};

static uitest::Register<DemoBarTest> registered_demo_bar("demo_bar");
#include "demo_bar_test.moc"
