// Figures for the reproduction report, drawn with OpenCV (no display needed).
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/trace.h"
#include "sim/track.h"

namespace scaffold::app {

struct BarChart {
  std::string title, ylabel;
  std::vector<std::string> groups;        // x categories
  std::vector<std::string> series;        // bars per group (legend)
  std::vector<std::vector<double>> value; // [series][group]; NaN: no bar
  std::vector<std::vector<double>> error; // same shape, 1 std
  double ymax = 0;                        // 0: from the data
};
cv::Mat drawBarChart(const BarChart& c, int width = 900, int height = 520);

struct LineChart {
  std::string title, xlabel, ylabel;
  std::vector<double> x, y, err;
  double ymax = 100;
};
cv::Mat drawLineChart(const LineChart& c, int width = 900, int height = 520);

// Values of several groups, one dot per value (e.g. per seed), with the group's median as a bar.
struct StripChart {
  std::string title, ylabel;
  std::vector<std::string> groups;
  std::vector<std::vector<double>> values;  // [group]
  double ymax = 100;
};
cv::Mat drawStripChart(const StripChart& c, int width = 1100, int height = 520);

// One panel of Fig. 3: the track, the path (cyan), steps where dataset `primitive` was
// selected (blue) and where its feedback dataset `primitive + n` was (red).
cv::Mat drawSelectionPanel(const sim::Track& t, const std::vector<core::TraceStep>& run, int primitive, int n,
                           const std::string& title, int size = 360);

void writePng(const std::string& path, const cv::Mat& img);

}  // namespace scaffold::app
