#include "ui/playback_dock.h"

#include <QColor>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/scene_renderer.h"
#include "ui/speed_plot.h"

namespace scaffold::ui {

namespace {
struct Rate {
  const char* name;
  double steps_per_tick;  // recorded steps per 30 Hz tick
};
constexpr Rate kRates[] = {{"0.25x", 0.25}, {"0.5x", 0.5}, {"1x", 1}, {"2x", 2}, {"4x", 4}};
}  // namespace

PlaybackDock::PlaybackDock(QWidget* parent) : QDockWidget(tr("Playback"), parent) {
  setObjectName("PlaybackDock");
  auto* w = new QWidget(this);
  auto* l = new QVBoxLayout(w);
  auto* row = new QHBoxLayout;
  timeline_ = new QSlider(Qt::Horizontal, w);
  rate_ = new QComboBox(w);
  rate_->setObjectName("RateBox");
  for (const Rate& r : kRates) rate_->addItem(r.name, r.steps_per_tick);
  rate_->setCurrentIndex(rate_->findData(1.0));
  row->addWidget(timeline_, 1);
  row->addWidget(rate_);
  plot_ = new SpeedPlot(w);
  legend_ = new QLabel(w);
  legend_->setWordWrap(true);
  legend_->setTextFormat(Qt::RichText);
  legend_->setObjectName("PathLegend");
  l->addLayout(row);
  l->addWidget(plot_);
  l->addWidget(legend_);
  setWidget(w);
  timer_.setInterval(33);  // 30 Hz: real time at 1x
  connect(&timer_, &QTimer::timeout, this, &PlaybackDock::tick);
  connect(timeline_, &QSlider::valueChanged, this, [this](int v) {
    step_ = v;
    plot_->setCursor(v);
    emit stepChanged(v);
  });
  connect(plot_, &SpeedPlot::rangeSelected, this, &PlaybackDock::rangeSelected);
  setLegend(false);
}

void PlaybackDock::setRun(const core::RunRecord& r, std::optional<int> step) {
  if (step) step_ = *step;
  std::vector<double> v, w;
  // An older run keeps only its path: its speeds are not in the session (they read as zeros).
  if (r.full_trace)
    for (const auto& s : r.trace) v.push_back(s.a[0]), w.push_back(s.a[1]);
  plot_->setEmptyText(r.full_trace || r.trace.empty()
                          ? tr("no run shown")
                          : tr("run #%1 keeps only its path: its speeds are not in the session").arg(r.id));
  plot_->setSeries(v, w);
  const QSignalBlocker b(timeline_);
  timeline_->setRange(0, std::max<int>(0, static_cast<int>(r.trace.size()) - 1));
  if (step_ < 0 || step_ > timeline_->maximum()) step_ = timeline_->maximum();
  timeline_->setValue(step_);
  plot_->setCursor(step_);
}

void PlaybackDock::setStep(int k) {
  step_ = k < 0 ? timeline_->maximum() : std::min(k, timeline_->maximum());
  const QSignalBlocker b(timeline_);
  timeline_->setValue(step_);
  plot_->setCursor(step_);
}

int PlaybackDock::lastStep() const { return timeline_->maximum(); }

void PlaybackDock::setPlaying(bool on) {
  if (on == timer_.isActive()) return;
  if (on) timer_.start();
  else timer_.stop();
  emit playingChanged(on);
}

void PlaybackDock::togglePlay() {
  if (timer_.isActive()) return setPlaying(false);
  if (step_ >= timeline_->maximum()) timeline_->setValue(0);
  setPlaying(true);
}

void PlaybackDock::seek(int k) {
  setPlaying(false);
  timeline_->setValue(k < 0 ? timeline_->maximum() : k);  // emits stepChanged
}

void PlaybackDock::playFromStart() {
  timeline_->setValue(0);
  setPlaying(true);
}

void PlaybackDock::setLegend(bool by_selection) {
  // One line at 900 px: a second one had squeezed the dock's plot under its caption.
  const QString colours = by_selection ? tr("Path colour = policy: blue left, green straight, orange right (light: "
                                            "its feedback).")
                                       : tr("Path colour = data support: green within τ(κ=1), yellow τ(3), orange τ(5), "
                                            "red beyond (weak).");
  // The take-over swatch in the path's own colour (ui::takeoverColour), in both colourings;
  // the halo's as it shows over the view's background (composite, opaque).
  const Rgba c = takeoverColour();
  const Rgba h = composite(givenHalo(), viewBackground());
  legend_->setText(QString("%1 <span style=\"color:%2; font-weight:bold\">&#9679;</span> %3 "
                           "<span style=\"color:%4; font-weight:bold\">&#9644;</span> %5")
                       .arg(colours.toHtmlEscaped(), QColor::fromRgbF(c.r, c.g, c.b).name(),
                            tr("you drove (take-over).").toHtmlEscaped(), QColor::fromRgbF(h.r, h.g, h.b).name(),
                            tr("feedback given.").toHtmlEscaped()));
}

void PlaybackDock::tick() {
  carry_ += rate_->currentData().toDouble();
  const int adv = static_cast<int>(carry_);
  carry_ -= adv;
  const int next = std::min(timeline_->maximum(), step_ + adv);
  timeline_->setValue(next);
  if (next >= timeline_->maximum()) setPlaying(false);
}

}  // namespace scaffold::ui
