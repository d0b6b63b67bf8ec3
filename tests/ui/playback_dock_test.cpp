// The playback dock's path legend: one line at the width the dock has in a 900x600 window,
// in both colourings (a second line had squeezed the v/ω plot under its caption), and each
// mark the path can carry named in it.
#include "ui/playback_dock.h"

#include <QLabel>

#include "ui_test.h"

using namespace scaffold;

class PlaybackDockTest : public QObject {
  Q_OBJECT
 private slots:
  void theLegendIsOneLineAt900px() {
    ui::PlaybackDock dock;
    auto* legend = dock.findChild<QLabel*>("PathLegend");
    QVERIFY(legend);
    const int width = 900 - 2 * 9;  // the window's width less the dock's margins (about 9 px each side)
    const int line = legend->fontMetrics().lineSpacing();
    for (const bool by_selection : {false, true}) {
      dock.setLegend(by_selection);
      const QString text = legend->text();
      QVERIFY2(text.contains("you drove") && text.contains("feedback given"), qPrintable(text));
      const int h = legend->heightForWidth(width);
      QVERIFY2(h < 2 * line, qPrintable(QString("%1 px for %2 px lines: %3").arg(h).arg(line).arg(text)));
    }
  }
};

static uitest::Register<PlaybackDockTest> registered_playback_dock("playback_dock");
#include "playback_dock_test.moc"
