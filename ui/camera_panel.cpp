#include "ui/camera_panel.h"

#include <QLabel>
#include <QPainter>
#include <QVBoxLayout>

namespace scaffold::ui {

// The camera image scaled to the panel's width, keeping its aspect; or a message.
class CameraPanel::Image : public QWidget {
 public:
  explicit Image(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 180);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  }
  void setImage(QImage img) { img_ = std::move(img), text_.clear(), update(); }
  void setText(const QString& t) { img_ = {}, text_ = t, update(); }
  void clear() { setText({}); }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override { return w * 3 / 8; }  // the camera's 320 x 120
  QSize sizeHint() const override { return {640, 240}; }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    if (img_.isNull()) return void(p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, text_));
    const QSize s = img_.size().scaled(size(), Qt::KeepAspectRatio);
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(QRect(QPoint((width() - s.width()) / 2, 0), s), img_);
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
  auto* l = new QVBoxLayout(this);
  l->addWidget(image_);
  l->addWidget(values_);
  l->addStretch();
  setRun(nullptr, nullptr, nullptr);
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
  replay_->seek(k);
  const sim::Episode& e = replay_->episode();
  const sim::EdgeFit& fit = e.features().lastFit();
  const cv::Mat img = sim::annotatedCameraImage(*camera_, e.frame(), fit, track_->width(), 2);
  image_->setImage(QImage(img.data, img.cols, img.rows, static_cast<int>(img.step), QImage::Format_BGR888).copy());
  const core::Obs& z = e.observation();
  shown_ = z;
  values_->setText(tr("<b>step %1</b> (t = %2 s) &nbsp; border pixels %3, fit on %4 points%5<br>"
                      "<table><tr><td>v</td><td>%6 m/s</td><td>&nbsp;&nbsp;a</td><td>%8 1/m²</td><td>&nbsp;&nbsp;c</td><td>%10</td></tr>"
                      "<tr><td>ω</td><td>%7 rad/s</td><td>&nbsp;&nbsp;b</td><td>%9 1/m</td><td>&nbsp;&nbsp;d</td><td>%11 m</td></tr></table>"
                      "<small>right edge y = a x³ + b x² + c x + d in the robot frame (x forward, y left); "
                      "cyan: fitted right edge, magenta: left edge at + track width</small>")
                       .arg(k)
                       .arg(e.time(), 0, 'f', 2)
                       .arg(e.frame().pixels.size())
                       .arg(fit.points)
                       .arg(fit.held ? tr(" (too few: previous fit held)") : QString())
                       .arg(z[0], 0, 'f', 3)
                       .arg(z[1], 0, 'f', 3)
                       .arg(z[2], 0, 'g', 4)
                       .arg(z[3], 0, 'g', 4)
                       .arg(z[4], 0, 'g', 4)
                       .arg(z[5], 0, 'g', 4));
}

}  // namespace scaffold::ui
