// The status line: a message wider than the bar is drawn cut with "…" and shown whole as the
// bar's tooltip; the message itself stays whole; a message that fits is drawn as it is.
#include "ui/status_line.h"

#include <QHelpEvent>
#include <QLabel>
#include <QToolTip>

#include "ui/main_window.h"
#include "ui/recent_files.h"
#include "ui_test.h"

using namespace scaffold;

namespace {
const QString kLong =
    "Phase 2 from now on: feedback on full-track runs is routed to each primitive or its feedback dataset. Practice "
    "run #29 left the track (36% of the course at 0.93 m/s). Select a segment to give feedback, ask for suggestions "
    "(Ctrl+T) or replay it (K).";
}

class StatusLineTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  void aLongMessageIsCutWithAnEllipsisAndShownWholeAsTheTooltip() {
    ui::StatusLine bar;
    auto* permanent = new QLabel("busy", &bar);
    bar.addPermanentWidget(permanent);
    bar.resize(500, 24);
    bar.show();
    QVERIFY(QTest::qWaitForWindowExposed(&bar));
    bar.showMessage(kLong);
    QCOMPARE(bar.currentMessage(), kLong);
    const QString shown = bar.shownText();
    QVERIFY2(shown.endsWith(QChar(0x2026)) && shown.size() < kLong.size(), qPrintable(shown));
    QVERIFY(kLong.startsWith(shown.chopped(1)));
    QVERIFY(bar.fontMetrics().horizontalAdvance(shown) <= bar.messageRect().width());
    QVERIFY(bar.messageRect().right() < permanent->x());  // the busy sign is not drawn over
    QHelpEvent help(QEvent::ToolTip, QPoint(20, 10), bar.mapToGlobal(QPoint(20, 10)));
    QApplication::sendEvent(&bar, &help);
    QTRY_COMPARE(QToolTip::text(), kLong);
    QToolTip::hideText();
    // Wide enough: drawn whole.
    bar.resize(1590, 24);
    QTRY_COMPARE(bar.width(), 1590);
    QCOMPARE(bar.shownText(), kLong);
    bar.showMessage("Saved s.json");
    bar.resize(500, 24);
    QCOMPARE(bar.shownText(), QString("Saved s.json"));
  }

  // The window's bar is one: at 900 px a practice run's words end in "…", never mid-word.
  void theWindowUsesIt() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    w.resize(900, 600);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* bar = qobject_cast<ui::StatusLine*>(w.statusBar());
    QVERIFY(bar);
    bar->showMessage(kLong);
    QVERIFY2(bar->shownText().endsWith(QChar(0x2026)), qPrintable(bar->shownText()));
    QVERIFY(bar->fontMetrics().horizontalAdvance(bar->shownText()) <= bar->messageRect().width());
  }
};

static uitest::Register<StatusLineTest> registered_status_line("status_line");
#include "status_line_test.moc"
