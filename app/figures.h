// The report's figures as data, and who draws them. app/ says what each figure shows; the
// build with the workstation installs a FigureWriter (ui/report_figures.h: QtCharts on Qt's
// offscreen platform) that writes STEM.png and STEM.svg. A build without the UI installs
// none: the report is written without figures and says so (kNotDrawn). docs/figures.md.
#pragma once
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/trace.h"
#include "sim/track.h"

namespace scaffold::app::figures {

// A value axis. It starts at `min`; its top is `max`, or when that is NaN the data's largest
// value (with error bars) rounded up to a tick. Ticks fall at round values (ui/chart_axis.h).
struct Axis {
  std::string title;
  double min = 0;
  double max = NAN;
  bool percent = false;  // 0..100 %, ticks every 20 (max is ignored)
};

// One line of a line chart: points (x[i], y[i]) joined in order, each with a dot; with
// err, a vertical bar y[i] ± err[i] at each point. An empty name keeps it out of the legend.
struct Series {
  std::string name;
  std::vector<double> x, y, err;
};

struct LineChart {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
};

// Bars per group, one bar per set side by side (the legend names the sets). value[g] is the
// set's bar in group g (NaN: none); err[g] its error bar ± (empty: no error bars).
struct BarSet {
  std::string name;
  std::vector<double> value, err;
};

struct BarChart {
  std::string title;
  std::string x_title;  // under the group names ("": none)
  Axis y;
  std::vector<std::string> groups;
  std::vector<BarSet> sets;
};

// One dot per value in each group (e.g. one per seed) and the group's median as a bar.
struct Strip {
  std::string name;
  std::vector<double> values;
};

struct StripChart {
  std::string title;
  Axis y;
  std::vector<Strip> groups;
};

// A grid of maps of the track: one row per run, one column per primitive dataset j. Each panel
// draws the run's path, with the steps where dataset j predicted the action in j's colour and
// those of its feedback dataset j + primitives.size() in the lighter one (the workstation's
// selection view's colours).
struct SelectionPanels {
  std::string title;
  const sim::Track* track = nullptr;
  std::vector<std::vector<core::TraceStep>> runs;
  std::vector<std::string> run_names;   // one per run ("A", "B", ...)
  std::vector<std::string> primitives;  // column titles
};

struct Size {
  int width = 900, height = 520;  // pixels of the PNG, and the SVG's view box
};

class FigureWriter {
 public:
  virtual ~FigureWriter() = default;
  // Each writes STEM.png and STEM.svg (the same drawing, as vectors), each atomically, and
  // throws core::WriteError when one cannot be written. Callable from any thread: the
  // drawing itself happens on the thread that runs serveUntil (or the writer's own).
  virtual void line(const LineChart& c, const std::string& stem, Size size) = 0;
  virtual void bars(const BarChart& c, const std::string& stem, Size size) = 0;
  virtual void strips(const StripChart& c, const std::string& stem, Size size) = 0;
  // Panels of panel_px x panel_px under a title line.
  virtual void selection(const SelectionPanels& c, const std::string& stem, int panel_px) = 0;
  // Draws what other threads ask for until done() is true. Called on the writer's thread.
  virtual void serveUntil(const std::function<bool()>& done) = 0;
};

// The writer figures go to; nullptr (the default) when this build draws none. The entry
// point installs it before any command runs and keeps it for the process's life.
void setWriter(FigureWriter* w);
FigureWriter* writer();

// What a report says in place of its figures in a build without the UI.
extern const char* const kNotDrawn;

// Runs work() on `threads` threads at once and returns when every one has returned; the
// calling thread meanwhile draws the figures the others write (a writer draws on its own
// thread only). The first exception thrown by a work() is rethrown.
void runConcurrently(int threads, const std::function<void()>& work);

}  // namespace scaffold::app::figures
