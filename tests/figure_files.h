// Checks of figure files as the reproduction and the sweep write them: the PNG's size and
// that it is not blank (OpenCV), the SVG well formed with its tick labels (svg_reader.h).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/svg_reader.h"
#include "tests/test_files.h"

namespace figtest {

using testfiles::slurp;

// STEM.png is width x height, at least 1 % of it not white; returns STEM.svg read back.
inline svgtest::Svg checkFigure(const std::filesystem::path& stem, int width, int height) {
  const std::string png = stem.string() + ".png", svg = stem.string() + ".svg";
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  EXPECT_FALSE(img.empty()) << png;
  if (!img.empty()) {
    EXPECT_EQ(img.cols, width) << png;
    if (height > 0) {
      EXPECT_EQ(img.rows, height) << png;
    }
    cv::Mat white;
    cv::inRange(img, cv::Scalar(255, 255, 255), cv::Scalar(255, 255, 255), white);
    const double inked = 1.0 - static_cast<double>(cv::countNonZero(white)) / (img.rows * img.cols);
    EXPECT_GT(inked, 0.01) << png << " is blank";
  }
  const svgtest::Svg s = svgtest::readSvg(slurp(svg));
  EXPECT_EQ(s.error, "") << svg;
  EXPECT_EQ(s.root, "svg") << svg;
  EXPECT_EQ(s.images, 0) << svg << " embeds a raster";
  return s;
}

// The numeric labels of an axis, ascending. The horizontal axis's: the most numeric texts on
// one baseline in the bottom fifth of a width x height figure. The vertical axis's: the numeric
// texts in its left eighth that are not on that baseline (the horizontal axis's 0 is there too).
inline std::vector<double> axisLabels(const svgtest::Svg& s, bool horizontal, int width, int height) {
  std::map<long, std::vector<double>> bottom;  // by baseline
  std::vector<std::pair<long, double>> left;
  for (const auto& t : s.texts) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(t.text, &used);
    } catch (...) {
      continue;
    }
    if (used != t.text.size()) continue;
    if (t.at.y > 0.8 * height) bottom[std::lround(t.at.y)].push_back(v);
    if (t.at.x < 0.125 * width) left.emplace_back(std::lround(t.at.y), v);
  }
  long base = -1;
  std::size_t most = 2;  // an axis has at least 3 labels
  for (const auto& [y, v] : bottom)
    if (v.size() > most) most = v.size(), base = y;
  std::vector<double> out;
  if (horizontal && base >= 0) out = bottom[base];
  if (!horizontal)
    for (const auto& [y, v] : left)
      if (y != base) out.push_back(v);
  std::sort(out.begin(), out.end());
  return out;
}

// Labels 0, step, 2 step, ... with step 1, 2 or 5 times a power of ten; the top covers `reach`
// and is less than a step beyond it.
inline void expectRoundTicks(const std::vector<double>& labels, double reach, const std::string& what) {
  ASSERT_GE(labels.size(), 3u) << what;
  EXPECT_EQ(labels.front(), 0) << what;
  const double step = labels[1] - labels[0];
  const double p = std::pow(10.0, std::floor(std::log10(step) + 1e-9)), m = step / p;
  EXPECT_TRUE(std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 5) < 1e-6) << what << ": step " << step;
  for (std::size_t i = 1; i < labels.size(); ++i) EXPECT_NEAR(labels[i] - labels[i - 1], step, 1e-6 * step) << what;
  EXPECT_GE(labels.back(), reach - 1e-9) << what;
  EXPECT_LT(labels.back() - step, reach) << what;
}

}  // namespace figtest
