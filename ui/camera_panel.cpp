#include "ui/camera_panel.h"

#include <QBoxLayout>
#include <algorithm>
#include <QLabel>
#include <QPainter>
#include <QResizeEvent>

#include "sim/world.h"

namespace scaffold::ui {

// The camera image as large as fits in the widget, keeping its aspect (320 x 120); or a message.
// It takes the room it is given in both directions, so a wide, low dock shows the whole image
// (ground and borders included) instead of a wide top part of it.
class CameraPanel::Image : public QWidget {
 public:
  explicit Image(QWidget* parent) : QWidget(parent) {
    setMinimumSize(kMinWidth, kMinWidth * 3 / 8);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  }
  static constexpr int kMinWidth = 240;
  void setImage(QImage img) { img_ = std::move(img), text_.clear(), update(); }
  void setText(const QString& t) { img_ = {}, text_ = t, update(); }
  void clear() { setText({}); }
  // Small: the scroll area sizes the panel by its hints (heightForWidth), and the image is
  // to take the height the dock has, not to ask for more.
  QSize sizeHint() const override { return {320, 120}; }
  // Where the image is drawn (empty without one).
  QRect imageRect() const {
    if (img_.isNull()) return {};
    const QSize s = img_.size().scaled(size(), Qt::KeepAspectRatio);
    return {QPoint((width() - s.width()) / 2, (height() - s.height()) / 2), s};
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    if (img_.isNull()) return void(p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, text_));
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(imageRect(), img_);
  }

 private:
  QImage img_;
  QString text_;
};

CameraPanel::CameraPanel(QWidget* parent) : QWidget(parent) {
  image_ = new Image(this);
  values_ = new QLabel(this);
  values_->setTextFormat(Qt::RichText);
  values_->setWordWrap(true);
  values_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  layout_ = new QBoxLayout(QBoxLayout::TopToBottom, this);
  layout_->addWidget(image_, 1);
  layout_->addWidget(values_);
  setRun(nullptr, nullptr, nullptr);
}

QRect CameraPanel::imageRect() const {
  const QRect r = image_->imageRect();
  return r.isNull() ? r : r.translated(image_->pos());
}

void CameraPanel::resizeEvent(QResizeEvent* e) {
  // Wide and low (the bottom dock area): the values beside the image, which then gets the
  // full height; narrow (a side dock or floating): below it.
  // Beside it when the image then still gets (nearly) the panel's full height: 320 x 120 at a
  // height h needs 2.67 h of width.
  const bool wide = e->size().width() - kValuesWidth >= 2 * e->size().height();
  layout_->setDirection(wide ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
  if (wide) values_->setFixedWidth(kValuesWidth);
  else values_->setMinimumWidth(0), values_->setMaximumWidth(QWIDGETSIZE_MAX);
  QWidget::resizeEvent(e);
}

CameraPanel::~CameraPanel() = default;

void CameraPanel::setRun(const sim::Track* track, const sim::Camera* camera, const core::RunRecord* run) {
  // The same run again (a refresh): keep the replay where it is.
  if (run && replay_ && track == track_ && camera == camera_ && run->id == run_.id && run->seed == run_.seed &&
      run->trace.size() == run_.trace.size())
    return;
  track_ = track, camera_ = camera;
  replay_.reset();
  shown_.reset();
  image_->clear();
  if (!run || !track || !camera) {
    image_->setText(tr("No run selected."));
    values_->clear();
    return;
  }
  run_ = *run;  // own a copy: the history may change while the panel shows it
  try {
    replay_ = std::make_unique<sim::RunReplay>(*track_, *camera_, run_);
  } catch (const std::exception& e) {
    image_->setText(QString::fromStdString(e.what()));
    values_->clear();
  }
}

void CameraPanel::setStep(int k) {
  if (!replay_ || k < 0 || k >= replay_->steps()) return;
  const sim::ReplayStep& st = replay_->seek(k);
  showFrame(st.frame, st.fit, st.z, st.time, k);
}

void CameraPanel::showLive(const sim::Track& track, const sim::Camera& camera, const sim::Episode& e) {
  // A demonstration or live run in progress: its own frame, not a replay of a recorded run.
  replay_.reset();
  track_ = &track, camera_ = &camera;
  showFrame(e.frame(), e.features().lastFit(), e.observation(), e.time(), std::max(0, static_cast<int>(e.trace().size()) - 1));
}

void CameraPanel::showFrame(const sim::CameraFrame& frame, const sim::EdgeFit& fit, const core::Obs& z, double time,
                            int k) {
  const cv::Mat img = sim::annotatedCameraImage(*camera_, frame, fit, track_->width(), 2);
  image_->setImage(QImage(img.data, img.cols, img.rows, static_cast<int>(img.step), QImage::Format_BGR888).copy());
  shown_ = z;
  values_->setText(tr("<b>step %1</b> (t = %2 s) &nbsp; border pixels %3, fit on %4 points%5<br>"
                      "<table><tr><td>v</td><td>%6 m/s</td><td>&nbsp;&nbsp;a</td><td>%8 1/m²</td><td>&nbsp;&nbsp;c</td><td>%10</td></tr>"
                      "<tr><td>ω</td><td>%7 rad/s</td><td>&nbsp;&nbsp;b</td><td>%9 1/m</td><td>&nbsp;&nbsp;d</td><td>%11 m</td></tr></table>"
                      "<small>v, ω: the measured velocity, with the actuation noise (sd %12 m/s, %13 rad/s: a "
                      "robot creeping forward can read below 0); "
                      "right edge y = a x³ + b x² + c x + d in the robot frame (x forward, y left); "
                      "cyan: fitted right edge, magenta: left edge at + track width</small>")
                       .arg(k)
                       .arg(time, 0, 'f', 2)
                       .arg(frame.pixels.size())
                       .arg(fit.points)
                       .arg(fit.held ? tr(" (too few: previous fit held)") : QString())
                       .arg(z[0], 0, 'f', 3)
                       .arg(z[1], 0, 'f', 3)
                       .arg(z[2], 0, 'g', 4)
                       .arg(z[3], 0, 'g', 4)
                       .arg(z[4], 0, 'g', 4)
                       .arg(z[5], 0, 'g', 4)
                       .arg(sim::WorldConfig{}.noise_v_sd)
                       .arg(sim::WorldConfig{}.noise_omega_sd));
}

}  // namespace scaffold::ui
