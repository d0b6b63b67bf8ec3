#include "app/plots.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/atomic_file.h"

namespace scaffold::app {

namespace {
const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kWhite(255, 255, 255);
const std::vector<cv::Scalar> kPalette = {cv::Scalar(60, 90, 170), cv::Scalar(80, 160, 60), cv::Scalar(200, 120, 40),
                                          cv::Scalar(60, 60, 200), cv::Scalar(150, 80, 150), cv::Scalar(40, 170, 200)};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

void text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.5, cv::Scalar c = kInk, bool centre = false) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  if (centre) p.x -= sz.width / 2;
  cv::putText(img, s, p, kFont, scale, c, 1, cv::LINE_AA);
}

double niceMax(double v) {
  if (!(v > 0)) return 1;
  const double e = std::pow(10, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * e >= v) return m * e;
  return 10 * e;
}

struct Frame {
  cv::Rect plot;
  double ymax;
};

Frame axes(cv::Mat& img, const std::string& title, const std::string& ylabel, double ymax) {
  const cv::Rect plot(80, 50, img.cols - 110, img.rows - 130);
  text(img, title, {img.cols / 2, 30}, 0.65, kInk, true);
  for (int i = 0; i <= 5; ++i) {
    const int y = plot.y + plot.height - plot.height * i / 5;
    cv::line(img, {plot.x, y}, {plot.x + plot.width, y}, kGrid, 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, ymax >= 10 ? "%.0f" : "%.1f", ymax * i / 5);
    text(img, buf, {plot.x - 45, y + 5}, 0.45);
  }
  cv::line(img, {plot.x, plot.y}, {plot.x, plot.y + plot.height}, kInk, 1);
  cv::line(img, {plot.x, plot.y + plot.height}, {plot.x + plot.width, plot.y + plot.height}, kInk, 1);
  // Vertical y label, drawn rotated.
  cv::Mat lab(24, 300, CV_8UC3, kWhite);
  text(lab, ylabel, {150, 17}, 0.5, kInk, true);
  cv::rotate(lab, lab, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int y0 = std::max(0, plot.y + plot.height / 2 - 150);
  lab.copyTo(img(cv::Rect(5, y0, lab.cols, std::min(lab.rows, img.rows - y0))));
  return {plot, ymax};
}
}  // namespace

cv::Mat drawBarChart(const BarChart& c, int width, int height) {
  cv::Mat img(height, width, CV_8UC3, kWhite);
  double vmax = c.ymax;
  if (vmax <= 0) {
    for (std::size_t s = 0; s < c.value.size(); ++s)
      for (std::size_t g = 0; g < c.value[s].size(); ++g)
        if (std::isfinite(c.value[s][g])) vmax = std::max(vmax, c.value[s][g] + (c.error.empty() ? 0 : c.error[s][g]));
    vmax = niceMax(vmax * 1.05);
  }
  const Frame f = axes(img, c.title, c.ylabel, vmax);
  const int ng = static_cast<int>(c.groups.size()), ns = static_cast<int>(c.series.size());
  const double gw = static_cast<double>(f.plot.width) / std::max(1, ng);
  const double bw = gw * 0.8 / std::max(1, ns);
  auto ypix = [&](double v) { return f.plot.y + f.plot.height - static_cast<int>(std::lround(f.plot.height * std::clamp(v / vmax, 0.0, 1.0))); };
  for (int g = 0; g < ng; ++g) {
    const double gx = f.plot.x + gw * g + gw * 0.1;
    text(img, c.groups[static_cast<std::size_t>(g)], {static_cast<int>(f.plot.x + gw * (g + 0.5)), f.plot.y + f.plot.height + 22}, 0.5, kInk, true);
    for (int s = 0; s < ns; ++s) {
      const double v = c.value[static_cast<std::size_t>(s)][static_cast<std::size_t>(g)];
      if (!std::isfinite(v)) continue;
      const int x0 = static_cast<int>(gx + bw * s), x1 = static_cast<int>(gx + bw * (s + 1)) - 3;
      cv::rectangle(img, {x0, ypix(v)}, {x1, f.plot.y + f.plot.height}, kPalette[static_cast<std::size_t>(s) % kPalette.size()], cv::FILLED);
      if (!c.error.empty()) {
        const double e = c.error[static_cast<std::size_t>(s)][static_cast<std::size_t>(g)];
        const int xm = (x0 + x1) / 2;
        cv::line(img, {xm, ypix(v - e)}, {xm, ypix(v + e)}, kInk, 1, cv::LINE_AA);
        cv::line(img, {xm - 5, ypix(v + e)}, {xm + 5, ypix(v + e)}, kInk, 1);
        cv::line(img, {xm - 5, ypix(v - e)}, {xm + 5, ypix(v - e)}, kInk, 1);
      }
    }
  }
  // Legend.
  int lx = f.plot.x + 10;
  for (int s = 0; s < ns; ++s) {
    const int ly = height - 30;
    cv::rectangle(img, {lx, ly - 12}, {lx + 14, ly + 2}, kPalette[static_cast<std::size_t>(s) % kPalette.size()], cv::FILLED);
    text(img, c.series[static_cast<std::size_t>(s)], {lx + 20, ly}, 0.5);
    int base = 0;
    lx += 40 + cv::getTextSize(c.series[static_cast<std::size_t>(s)], kFont, 0.5, 1, &base).width;
  }
  return img;
}

cv::Mat drawLineChart(const LineChart& c, int width, int height) {
  cv::Mat img(height, width, CV_8UC3, kWhite);
  const Frame f = axes(img, c.title, c.ylabel, c.ymax);
  const double xmax = c.x.empty() ? 1 : std::max(1.0, c.x.back());
  auto px = [&](double x, double y) {
    return cv::Point(f.plot.x + static_cast<int>(std::lround(f.plot.width * x / xmax)),
                     f.plot.y + f.plot.height - static_cast<int>(std::lround(f.plot.height * std::clamp(y / c.ymax, 0.0, 1.0))));
  };
  for (int i = 0; i <= 4; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", xmax * i / 4);
    text(img, buf, {f.plot.x + f.plot.width * i / 4, f.plot.y + f.plot.height + 20}, 0.45, kInk, true);
  }
  text(img, c.xlabel, {f.plot.x + f.plot.width / 2, height - 30}, 0.5, kInk, true);
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    if (i > 0) cv::line(img, px(c.x[i - 1], c.y[i - 1]), px(c.x[i], c.y[i]), kPalette[1], 2, cv::LINE_AA);
    if (i < c.err.size()) cv::line(img, px(c.x[i], c.y[i] - c.err[i]), px(c.x[i], c.y[i] + c.err[i]), kInk, 1, cv::LINE_AA);
    cv::circle(img, px(c.x[i], c.y[i]), 4, kPalette[1], cv::FILLED, cv::LINE_AA);
  }
  return img;
}

cv::Mat drawStripChart(const StripChart& c, int width, int height) {
  cv::Mat img(height, width, CV_8UC3, kWhite);
  const Frame f = axes(img, c.title, c.ylabel, c.ymax);
  const int ng = static_cast<int>(c.groups.size());
  const double gw = static_cast<double>(f.plot.width) / std::max(1, ng);
  auto ypix = [&](double v) { return f.plot.y + f.plot.height - static_cast<int>(std::lround(f.plot.height * std::clamp(v / c.ymax, 0.0, 1.0))); };
  for (int g = 0; g < ng; ++g) {
    const int xm = static_cast<int>(f.plot.x + gw * (g + 0.5));
    // Group names alternate between two rows so that long names do not overlap.
    text(img, c.groups[static_cast<std::size_t>(g)], {xm, f.plot.y + f.plot.height + 20 + 18 * (g % 2)}, 0.42, kInk, true);
    const auto& v = c.values[static_cast<std::size_t>(g)];
    if (v.empty()) continue;
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size() / 2;
    const double med = sorted.size() % 2 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
    cv::line(img, {xm - static_cast<int>(gw * 0.3), ypix(med)}, {xm + static_cast<int>(gw * 0.3), ypix(med)}, kInk, 2);
    // Dots spread sideways by their index, so that equal values stay visible.
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double off = v.size() > 1 ? (static_cast<double>(i) / static_cast<double>(v.size() - 1) - 0.5) * gw * 0.5 : 0.0;
      cv::circle(img, {xm + static_cast<int>(off), ypix(v[i])}, 4, kPalette[static_cast<std::size_t>(g) % kPalette.size()],
                 cv::FILLED, cv::LINE_AA);
    }
  }
  return img;
}

cv::Mat drawSelectionPanel(const sim::Track& t, const std::vector<core::TraceStep>& run, int primitive, int n,
                           const std::string& title, int size) {
  cv::Mat img(size, size, CV_8UC3, kWhite);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto* b : {&t.leftBorder(), &t.rightBorder()})
    for (const auto& p : *b) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const double margin = 24, scale = (size - 2 * margin) / std::max(x1 - x0, y1 - y0);
  auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(margin + (x - x0) * scale), static_cast<int>(size - margin - (y - y0) * scale));
  };
  for (const auto* b : {&t.leftBorder(), &t.rightBorder()}) {
    std::vector<cv::Point> pts;
    for (const auto& p : *b) pts.push_back(px(p.x, p.y));
    cv::polylines(img, pts, false, cv::Scalar(120, 120, 120), 1, cv::LINE_AA);
  }
  const auto st = t.lineAt(t.startS()), fi = t.lineAt(t.finishS());
  cv::line(img, px(st.first.x, st.first.y), px(st.second.x, st.second.y), cv::Scalar(0, 170, 0), 2);
  cv::line(img, px(fi.first.x, fi.first.y), px(fi.second.x, fi.second.y), cv::Scalar(200, 0, 200), 2);
  std::vector<cv::Point> path;
  for (const auto& s : run) path.push_back(px(s.x, s.y));
  if (path.size() > 1) cv::polylines(img, path, false, cv::Scalar(220, 200, 0), 1, cv::LINE_AA);
  for (std::size_t i = 0; i < run.size(); i += 3) {
    if (run[i].selected == primitive) cv::circle(img, path[i], 3, cv::Scalar(200, 60, 0), 1, cv::LINE_AA);
    else if (run[i].selected == primitive + n) cv::circle(img, path[i], 3, cv::Scalar(0, 0, 220), 1, cv::LINE_AA);
  }
  text(img, title, {size / 2, 16}, 0.45, kInk, true);
  return img;
}

void writePng(const std::string& path, const cv::Mat& img) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error(path + ": PNG encoding failed");
  core::writeFileAtomic(path, std::string(buf.begin(), buf.end()));
}

}  // namespace scaffold::app
