// The report's figures (app/figures.h) drawn with QtCharts in the workstation's look, and with
// QPainter for the maps of Fig. 3; each written as PNG and as SVG (QSvgGenerator) from the
// same drawing. Needs a QApplication (the offscreen platform does: no display).
#pragma once
#include <QByteArray>
#include <QChart>
#include <QSize>
#include <functional>
#include <string>

#include "app/figures.h"

class QGraphicsScene;
class QPainter;

namespace scaffold::ui {

// New charts (the caller owns them; a QGraphicsScene they are added to takes them over).
QChart* lineChart(const app::figures::LineChart& c, QSize size);
QChart* barChart(const app::figures::BarChart& c, QSize size);
QChart* stripChart(const app::figures::StripChart& c, QSize size);

// Adds chart to scene and lays it out over (0, 0, size): its plot area and mapToPosition are
// then those of the written figure.
void layOut(QGraphicsScene& scene, QChart* chart, QSize size);

QSize selectionSize(const app::figures::SelectionPanels& c, int panel_px);
void paintSelectionPanels(QPainter& p, const app::figures::SelectionPanels& c, int panel_px);

// One drawing as a PNG of size pixels (white behind) and as an SVG of the same view box.
struct Drawing {
  QByteArray png, svg;
};
Drawing draw(QSize size, const QString& title, const std::function<void(QPainter&)>& paint);
Drawing drawChart(QChart* chart, QSize size);  // takes the chart over
void writeDrawing(const Drawing& d, const std::string& stem);  // STEM.png, STEM.svg, atomically

// The writer the workstation's build installs. Figures asked for on another thread are drawn
// on the thread that made the writer (the QApplication's), while it runs serveUntil.
class ReportFigureWriter final : public app::figures::FigureWriter {
 public:
  void line(const app::figures::LineChart& c, const std::string& stem, app::figures::Size size) override;
  void bars(const app::figures::BarChart& c, const std::string& stem, app::figures::Size size) override;
  void strips(const app::figures::StripChart& c, const std::string& stem, app::figures::Size size) override;
  void selection(const app::figures::SelectionPanels& c, const std::string& stem, int panel_px) override;
  void serveUntil(const std::function<bool()>& done) override;
};

}  // namespace scaffold::ui
