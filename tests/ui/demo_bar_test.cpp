// The demonstration bar: a readout while driving, Keep and Discard once it has ended; it
// never takes the keyboard, so no key meant for the demonstration can answer it.
#include "ui/demo_bar.h"

#include <QAction>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>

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
};

static uitest::Register<DemoBarTest> registered_demo_bar("demo_bar");
#include "demo_bar_test.moc"
