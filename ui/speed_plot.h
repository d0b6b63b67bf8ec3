// A small plot of commanded v (m/s) and omega (rad/s) over an execution, with the playback
// position, the selected segment, and the corrected actions of a feedback preview.
#pragma once
#include <QWidget>
#include <vector>

namespace scaffold::ui {

class SpeedPlot : public QWidget {
  Q_OBJECT
 public:
  explicit SpeedPlot(QWidget* parent = nullptr);
  void setSeries(std::vector<double> v, std::vector<double> w);
  // One more step at the end (a demonstration or live run as it is driven).
  void append(double v, double w);
  int steps() const { return static_cast<int>(v_.size()); }
  // What the plot says while it has no curves ("no run shown" unless set).
  void setEmptyText(const QString& text);
  QString emptyText() const { return empty_text_; }
  void setPreview(int first, std::vector<double> v, std::vector<double> w);
  void setCursor(int step);
  void setSelection(int first, int last);
  QSize sizeHint() const override { return {360, 140}; }
  // The plot's area (the scales' labels are in the margins beside it) and the curves' colours.
  QRectF plotRect() const;
  static QColor vColour();
  static QColor omegaColour();
  static constexpr int kMarginPx = 30;
  double omegaScale() const;  // rad/s at the plot's top (and, negative, its bottom)
  // s between the time grid's lines: 0.5, 1, 2, 5, 10, 20, 30 or 60, the smallest that puts
  // them at least 50 px apart when `seconds` fill `width_px`.
  static double timeTick(double seconds, double width_px);
  // The line under the plot: the curves' colours, and "dashed: corrected" while a feedback
  // preview is drawn (a demonstration has nothing corrected).
  QString legend() const;

 signals:
  // A drag along the plot (the timeline) selects the steps it covers.
  void rangeSelected(int first, int last);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;

 private:
  std::vector<double> v_, w_, pv_, pw_;
  int pfirst_ = -1, cursor_ = -1, sel0_ = -1, sel1_ = -1, anchor_ = -1;
  QString empty_text_;
  int stepAt(double x) const;
};

}  // namespace scaffold::ui
