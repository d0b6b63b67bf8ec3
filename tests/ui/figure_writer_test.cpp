// The figure writer's PNG and SVG: sizes, not blank, well-formed XML, the tick labels chosen
// by hand, and the data drawn where the chart maps them; drawing asked for from other threads.
#include "ui/figure_writer.h"

#include <gtest/gtest.h>

#include <QGraphicsScene>
#include <QImage>
#include <QLineSeries>
#include <QScatterSeries>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/atomic_file.h"
#include "tests/svg_reader.h"
#include "tests/test_files.h"
#include "ui/scene_renderer.h"

namespace fs = std::filesystem;
namespace fig = scaffold::app::figures;
using scaffold::ui::ReportFigureWriter;

namespace {

fs::path dir() {
  static const fs::path d = testfiles::freshDir("scaffold_figure_test");
  return d;
}
using testfiles::slurp;
// Share of pixels that are not white, and whether any is within 12 of colour c per channel.
double inked(const QImage& img) {
  long n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) n += img.pixel(x, y) != qRgb(255, 255, 255);
  return static_cast<double>(n) / (img.width() * img.height());
}
bool hasColour(const QImage& img, QColor c) {
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      if (std::abs(qRed(p) - c.red()) < 12 && std::abs(qGreen(p) - c.green()) < 12 && std::abs(qBlue(p) - c.blue()) < 12)
        return true;
    }
  return false;
}
const QColor kFirst(0x20, 0x9f, 0xdf), kSecond(0x99, 0xca, 0x53);
const QSize kSize(900, 520);

fig::LineChart learningCurve() {
  fig::LineChart c;
  c.title = "Fig. 6: a learning curve";
  c.x.title = "practice runs";
  c.y.title = "completion (%)";
  c.y.percent = true;
  c.series.push_back({"", {0, 5, 10, 15, 22}, {20, 50, 35, 90, 80}, {5, 10, 10, 5, 8}});
  return c;
}

svgtest::Svg svgOf(const fs::path& stem) { return svgtest::readSvg(slurp(stem.string() + ".svg")); }

}  // namespace

TEST(FigureWriter, LineChartPngHasItsSizeAndInk) {
  ReportFigureWriter w;
  const fs::path stem = dir() / "line";
  w.line(learningCurve(), stem.string(), {900, 520});
  QImage img;
  ASSERT_TRUE(img.load(QString::fromStdString(stem.string() + ".png")));
  EXPECT_EQ(img.size(), kSize);
  const double ink = inked(img);
  EXPECT_GT(ink, 0.02);  // axes, grid, labels, the line
  EXPECT_LT(ink, 0.5);   // and mostly white background
  EXPECT_TRUE(hasColour(img, kFirst));
  // Deterministic: the same figure again gives the same bytes.
  w.line(learningCurve(), (dir() / "line_again").string(), {900, 520});
  EXPECT_EQ(slurp(stem.string() + ".png"), slurp((dir() / "line_again.png").string()));
  EXPECT_EQ(slurp(stem.string() + ".svg"), slurp((dir() / "line_again.svg").string()));
}

TEST(FigureWriter, LineChartSvgHasRoundTicksAndTheData) {
  ReportFigureWriter w;
  const fs::path stem = dir() / "line_svg";
  const fig::LineChart c = learningCurve();
  w.line(c, stem.string(), {900, 520});
  const svgtest::Svg svg = svgOf(stem);
  ASSERT_EQ(svg.error, "");
  EXPECT_EQ(svg.root, "svg");
  EXPECT_EQ(svg.images, 0);  // vectors, not an embedded raster
  // x: 0..22 -> ticks 0, 5, ..., 25 (chart_axis_test.cpp); y: percent, 0, 20, ..., 100.
  for (const char* t : {"0", "5", "10", "15", "20", "25", "40", "60", "80", "100"}) EXPECT_TRUE(svg.hasText(t)) << t;
  for (const char* t : {"6", "11", "16", "22", "30", "120"}) EXPECT_FALSE(svg.hasText(t)) << t;
  for (const char* t : {"Fig. 6: a learning curve", "practice runs", "completion (%)"}) EXPECT_TRUE(svg.hasText(t)) << t;

  // Where the chart maps the data, laid out as the writer lays it out.
  QGraphicsScene scene;
  QChart* ch = scaffold::ui::lineChart(c, kSize);
  scaffold::ui::layOut(scene, ch, kSize);
  QAbstractSeries* line = ch->series().front();
  const auto at = [&](double x, double y) { return ch->mapToPosition(QPointF(x, y), line); };
  const auto& s = c.series[0];
  for (std::size_t i = 0; i + 1 < s.x.size(); ++i)
    EXPECT_TRUE(svg.hasEdge(at(s.x[i], s.y[i]), at(s.x[i + 1], s.y[i + 1]))) << "no line from point " << i;
  // Each error bar: a vertical edge y - err .. y + err at the point.
  for (std::size_t i = 0; i < s.x.size(); ++i)
    EXPECT_TRUE(svg.hasEdge(at(s.x[i], s.y[i] - s.err[i]), at(s.x[i], s.y[i] + s.err[i]))) << "no error bar at point " << i;
  // A point drawn elsewhere is not found: the check can fail.
  EXPECT_FALSE(svg.hasEdge(at(s.x[0], s.y[0] + 1), at(s.x[1], s.y[1])));
}

TEST(FigureWriter, GroupedBarsWithErrorBarsAtTheirCentres) {
  fig::BarChart c;
  c.title = "Fig. 5: speeds";
  c.x_title = "region";
  c.y.title = "speed (m/s)";
  c.groups = {"left", "straight", "right"};
  c.sets = {{"Baseline", {1.0, 0.6, 0.6}, {0.1, 0.05, 0.05}}, {"Feedback", {2.2, 3.3, 1.9}, {0.1, 0.2, 0.1}}};
  ReportFigureWriter w;
  const fs::path stem = dir() / "bars";
  w.bars(c, stem.string(), {900, 520});
  QImage img;
  ASSERT_TRUE(img.load(QString::fromStdString(stem.string() + ".png")));
  EXPECT_EQ(img.size(), kSize);
  EXPECT_TRUE(hasColour(img, kFirst) && hasColour(img, kSecond));
  const svgtest::Svg svg = svgOf(stem);
  ASSERT_EQ(svg.error, "");
  // Largest value with its error 3.5 m/s: 0.7 -> step 1, axis 0..4.
  for (const char* t : {"0", "1", "2", "3", "4", "left", "straight", "right", "Baseline", "Feedback", "region"})
    EXPECT_TRUE(svg.hasText(t)) << t;
  EXPECT_FALSE(svg.hasText("5"));
  EXPECT_FALSE(svg.hasText("3.5"));

  QGraphicsScene scene;
  QChart* ch = scaffold::ui::barChart(c, kSize);
  scaffold::ui::layOut(scene, ch, kSize);
  QAbstractSeries* any = ch->series().back();  // an error bar's series: same axes
  // Each set's bars: a filled shape of its colour whose top is at the value; its error bar
  // rises from the bar's horizontal centre.
  for (std::size_t k = 0; k < c.sets.size(); ++k) {
    const std::string colour = (k == 0 ? kFirst : kSecond).name().toStdString();
    std::vector<std::pair<double, double>> bars;  // (centre x, top y)
    for (const auto& sh : svg.shapes) {
      if (sh.fill != colour || sh.points.size() < 4) continue;
      double x0 = 1e9, x1 = -1e9, top = 1e9;
      for (const auto& p : sh.points) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), top = std::min(top, p.y);
      if (x1 - x0 > 20) bars.emplace_back((x0 + x1) / 2, top);  // not a legend marker
    }
    ASSERT_EQ(bars.size(), 3u) << colour;
    std::sort(bars.begin(), bars.end());
    for (std::size_t g = 0; g < 3; ++g) {
      const double v = c.sets[k].value[g], e = c.sets[k].err[g];
      EXPECT_NEAR(bars[g].second, ch->mapToPosition(QPointF(0, v), any).y(), 0.6) << k << " " << g;
      const double lo = ch->mapToPosition(QPointF(0, v - e), any).y(), hi = ch->mapToPosition(QPointF(0, v + e), any).y();
      EXPECT_TRUE(svg.hasEdge(QPointF(bars[g].first, lo), QPointF(bars[g].first, hi), 0.6))
          << "error bar of set " << k << " group " << g << " not at its bar's centre";
    }
  }
}

TEST(FigureWriter, StripChartDotsAndMedians) {
  fig::StripChart c;
  c.title = "Completion per seed";
  c.y.title = "completion (%)";
  c.y.percent = true;
  c.groups = {{"SF_F", {70, 80, 95, 100}}, {"SD_F", {10, 20, 30}}};
  ReportFigureWriter w;
  const fs::path stem = dir() / "strip";
  w.strips(c, stem.string(), {1100, 560});
  QImage img;
  ASSERT_TRUE(img.load(QString::fromStdString(stem.string() + ".png")));
  EXPECT_EQ(img.size(), QSize(1100, 560));
  EXPECT_GT(inked(img), 0.02);
  const svgtest::Svg svg = svgOf(stem);
  ASSERT_EQ(svg.error, "");
  for (const char* t : {"SF_F", "SD_F", "0", "20", "100", "Completion per seed"}) EXPECT_TRUE(svg.hasText(t)) << t;
  QGraphicsScene scene;
  QChart* ch = scaffold::ui::stripChart(c, QSize(1100, 560));
  scaffold::ui::layOut(scene, ch, QSize(1100, 560));
  QAbstractSeries* any = ch->series().front();
  // Medians 87.5 (of 70, 80, 95, 100) and 20: a horizontal bar across each group's centre.
  for (const auto& [g, med] : {std::pair<double, double>{0, 87.5}, {1, 20}}) {
    EXPECT_TRUE(svg.hasEdge(ch->mapToPosition(QPointF(g - 0.35, med), any), ch->mapToPosition(QPointF(g + 0.35, med), any), 0.1))
        << "median of group " << g;
  }
  // One dot per value: group 0's four in the first colour, group 1's three in the second.
  int first = 0, second = 0;
  for (const auto& sh : svg.shapes) {
    first += sh.element == "circle" && sh.fill == kFirst.name().toStdString();
    second += sh.element == "circle" && sh.fill == kSecond.name().toStdString();
  }
  EXPECT_EQ(first, 4);
  EXPECT_EQ(second, 3);
}

// The i-th dot of every column is the i-th value (the same seed in a sweep): a value that is not
// finite leaves its place empty instead of moving the dots after it.
TEST(FigureWriter, StripChartDotsKeepTheirPlaceAcrossAMissingValue) {
  fig::StripChart c;
  c.title = "t";
  c.y.title = "y";
  c.groups = {{"A", {10, std::nan(""), 30}}, {"B", {10, 20, 30}}};
  QGraphicsScene scene;
  QChart* ch = scaffold::ui::stripChart(c, QSize(600, 400));
  scaffold::ui::layOut(scene, ch, QSize(600, 400));
  std::vector<QList<QPointF>> dots;
  for (QAbstractSeries* s : ch->series())
    if (auto* sc = qobject_cast<QScatterSeries*>(s)) dots.push_back(sc->points());
  ASSERT_EQ(dots.size(), 2u);
  ASSERT_EQ(dots[0].size(), 2u);
  // Group 0: the first and the third place (-0.25 and +0.25 about its centre), as in group 1.
  EXPECT_DOUBLE_EQ(dots[0][0].x(), -0.25);
  EXPECT_DOUBLE_EQ(dots[0][1].x(), 0.25);
  EXPECT_DOUBLE_EQ(dots[0][1].y(), 30);
  EXPECT_DOUBLE_EQ(dots[1][2].x(), 1.25);
}

TEST(FigureWriter, SelectionPanelsAreVectorMapsWithCounts) {
  const auto track = scaffold::sim::Track::load(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json");
  fig::SelectionPanels p;
  p.title = "Fig. 3: selection";
  p.track = &track;
  std::vector<scaffold::core::TraceStep> run;
  // 10 steps of dataset 0 (left), 5 of its feedback dataset 3, 20 of dataset 1, along the centreline.
  for (int i = 0; i < 35; ++i) {
    scaffold::core::TraceStep s;
    const auto pose = track.poseAt(track.startS() + 0.5 * i);
    s.x = pose.x, s.y = pose.y;
    s.selected = i < 10 ? 0 : i < 15 ? 3 : 1;
    run.push_back(s);
  }
  p.runs = {run};
  p.run_names = {"A"};
  p.primitives = {"left", "straight", "right"};
  ReportFigureWriter w;
  const fs::path stem = dir() / "selection";
  w.selection(p, stem.string(), 200);
  QImage img;
  ASSERT_TRUE(img.load(QString::fromStdString(stem.string() + ".png")));
  EXPECT_EQ(img.size(), QSize(600, 46 + 200));
  const svgtest::Svg svg = svgOf(stem);
  ASSERT_EQ(svg.error, "");
  EXPECT_EQ(svg.images, 0);
  for (const char* t : {"A: left (10 steps; feedback 5)", "A: straight (20 steps; feedback 0)", "A: right (0 steps; feedback 0)"})
    EXPECT_TRUE(svg.hasText(t)) << t;
  // Dataset 0's piece of the path: its 10 steps and the first step after, in its colour.
  const auto c0 = scaffold::ui::selectionColour(0, 3);
  const std::string colour = QColor::fromRgbF(c0.r, c0.g, c0.b).name().toStdString();
  int pieces = 0;
  for (const auto& sh : svg.shapes) pieces += sh.stroke == colour && sh.points.size() == 11;
  EXPECT_EQ(pieces, 1);
}

TEST(FigureWriter, DrawsOnItsThreadWhatOthersAskFor) {
  ReportFigureWriter w;
  std::atomic<bool> done{false};
  std::exception_ptr bad;
  std::thread t([&] {
    w.line(learningCurve(), (dir() / "from_thread").string(), {640, 400});
    try {
      w.line(learningCurve(), (dir() / "no_such_folder" / "x").string(), {640, 400});
    } catch (...) {
      bad = std::current_exception();
    }
    done = true;
  });
  w.serveUntil([&] { return done.load(); });
  t.join();
  QImage img;
  ASSERT_TRUE(img.load(QString::fromStdString((dir() / "from_thread.png").string())));
  EXPECT_EQ(img.size(), QSize(640, 400));
  EXPECT_EQ(svgOf(dir() / "from_thread").error, "");
  // The failed save reached the thread that asked, as the WriteError it is.
  ASSERT_TRUE(bad);
  EXPECT_THROW(std::rethrow_exception(bad), scaffold::core::WriteError);
}
