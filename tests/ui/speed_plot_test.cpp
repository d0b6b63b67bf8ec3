// The playback's v/ω plot: each curve's scale beside the plot in the curve's colour (v on the
// left, ω on the right), so the two scales over one height cannot be confused.
#include "ui/speed_plot.h"

#include <cmath>

#include "core/history.h"
#include "ui/playback_dock.h"

#include <QImage>

#include "ui_test.h"

using namespace scaffold;

namespace {
// Pixels of about colour c (each channel within 60) in the columns [x0, x1) of the image.
int pixelsNear(const QImage& img, QColor c, int x0, int x1) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width(), x1); ++x) {
      const QColor p = img.pixelColor(x, y);
      n += std::abs(p.red() - c.red()) < 60 && std::abs(p.green() - c.green()) < 60 && std::abs(p.blue() - c.blue()) < 60;
    }
  return n;
}
}  // namespace

class SpeedPlotTest : public QObject {
  Q_OBJECT
 private slots:
  void eachScaleIsBesideThePlotInItsCurvesColour() {
    ui::SpeedPlot plot;
    plot.resize(480, 140);
    plot.setSeries(std::vector<double>(100, 1.0), std::vector<double>(100, 0.5));
    const QImage img = plot.grab().toImage();
    const QRectF r = plot.plotRect();
    const int left = static_cast<int>(r.left()), right = static_cast<int>(r.right()) + 1;
    QVERIFY(left >= ui::SpeedPlot::kMarginPx - 1 && right <= plot.width() - ui::SpeedPlot::kMarginPx + 1);
    // The margins hold only the labels: v's in blue on the left, ω's in orange on the right.
    QVERIFY(pixelsNear(img, ui::SpeedPlot::vColour(), 0, left - 1) > 20);
    QCOMPARE(pixelsNear(img, ui::SpeedPlot::omegaColour(), 0, left - 1), 0);
    QVERIFY(pixelsNear(img, ui::SpeedPlot::omegaColour(), right + 1, plot.width()) > 20);
    QCOMPARE(pixelsNear(img, ui::SpeedPlot::vColour(), right + 1, plot.width()), 0);
  }

  // A time grid: the curves fill the width whatever the run's length, so seconds are marked
  // (a newcomer could not tell when they had steered). Lines at least 50 px apart.
  void secondsAreMarkedAlongTheRun() {
    QCOMPARE(ui::SpeedPlot::timeTick(1.4, 400), 0.5);   // 0.5 s = 143 px
    QCOMPARE(ui::SpeedPlot::timeTick(9.6, 400), 2.0);   // 1 s would be 42 px
    QCOMPARE(ui::SpeedPlot::timeTick(30, 400), 5.0);    // 2 s would be 27 px
    QCOMPARE(ui::SpeedPlot::timeTick(300, 400), 60.0);  // 30 s would be 40 px
    ui::SpeedPlot plot;
    plot.resize(480, 140);
    plot.setSeries(std::vector<double>(301, 1.0), std::vector<double>(301, 0.5));  // 10 s at 30 Hz
    const QImage img = plot.grab().toImage();
    const QRectF r = plot.plotRect();
    QCOMPARE(ui::SpeedPlot::timeTick(10, r.width()), 2.0);
    const int y = static_cast<int>(r.bottom()) - 3;  // below both curves
    for (int k = 1; k <= 5; ++k) {
      const int x = static_cast<int>(std::lround(r.left() + r.width() * k / 5.0));
      bool line = false;
      for (int dx = -1; dx <= 1; ++dx) line = line || img.pixelColor(x + dx, y) == QColor(232, 232, 232);
      QVERIFY2(line, qPrintable(QString("no grid line at %1 s (x %2)").arg(2 * k).arg(x)));
    }
    QCOMPARE(img.pixelColor(static_cast<int>(r.left() + r.width() * 0.1), y), QColor(252, 252, 250));  // none at 1 s
    // 8.1 s (a line a second): the line at 8 s is 5 px from the plot's right edge, too close
    // for "8 s" to fit; its label is left out rather than drawn over the ω scale's "+1".
    plot.setSeries(std::vector<double>(244, 1.0), std::vector<double>(244, 0.5));
    QCOMPARE(ui::SpeedPlot::timeTick(243 / 30.0, r.width()), 1.0);
    const QImage short_run = plot.grab().toImage();
    int grey = 0;  // the labels' grey (150, 150, 150), antialiased, right of the plot's edge
    for (int px = static_cast<int>(r.right()) + 1; px < plot.width(); ++px)
      for (int py = 0; py < static_cast<int>(r.top()) + 14; ++py) {
        const QColor c = short_run.pixelColor(px, py);
        grey += std::abs(c.red() - c.green()) < 12 && std::abs(c.green() - c.blue()) < 12 && c.red() < 215;
      }
    QCOMPARE(grey, 0);
  }

  // The ω scale is the smallest of ±1, ±2, ±5 rad/s that holds the run and its preview, so a
  // 0.25 rad/s correction's dashed line stands apart from the run's.
  void theOmegaScaleFitsTheRun() {
    ui::SpeedPlot plot;
    QCOMPARE(plot.omegaScale(), 1.0);
    plot.setSeries(std::vector<double>(100, 1.0), std::vector<double>(100, -0.6));
    QCOMPARE(plot.omegaScale(), 1.0);
    plot.setPreview(10, std::vector<double>(20, 1.0), std::vector<double>(20, -1.5));
    QCOMPARE(plot.omegaScale(), 2.0);
    plot.setPreview(-1, {}, {});
    plot.setSeries(std::vector<double>(100, 1.0), std::vector<double>(100, 3.0));
    QCOMPARE(plot.omegaScale(), 5.0);
    plot.append(1.0, -7.0);  // beyond the robot's limit: clamped at the edge
    QCOMPARE(plot.omegaScale(), 5.0);
  }

  // The playback's plot of an older run that keeps only its path: no curves (its speeds are
  // not in the session; drawn, they read as zero), and a line that says why.
  void aPathOnlyRunHasNoCurvesAndSaysWhy() {
    ui::PlaybackDock dock;
    core::RunRecord r;
    r.id = 12;
    r.trace.resize(40);
    dock.setRun(r);
    QCOMPARE(dock.plot()->steps(), 40);
    QCOMPARE(dock.plot()->emptyText(), QString("no run shown"));
    r.full_trace = false;
    dock.setRun(r);
    QCOMPARE(dock.plot()->steps(), 0);
    QCOMPARE(dock.plot()->emptyText(), QString("run #12 keeps only its path: its speeds are not in the session"));
    QCOMPARE(dock.lastStep(), 39);  // the timeline still plays the path
  }

  // "dashed: corrected" only while a correction's preview is drawn: a demonstration as it is
  // driven has nothing corrected, and a newcomer looked for the dashed line.
  void theLegendNamesTheDashedLineOnlyWithAPreview() {
    ui::SpeedPlot plot;
    plot.setSeries({1.0, 1.1, 1.2}, {0.0, 0.1, 0.2});
    QCOMPARE(plot.legend(), QString("blue: v (m/s, left scale)   orange: ω (rad/s, right scale)"));
    plot.setPreview(1, {1.3, 1.4}, {0.2, 0.3});
    QVERIFY(plot.legend().endsWith("   dashed: corrected"));
    plot.setPreview(-1, {}, {});
    QVERIFY(!plot.legend().contains("dashed"));
  }
};

static uitest::Register<SpeedPlotTest> registered_speed_plot("speed_plot");
#include "speed_plot_test.moc"
