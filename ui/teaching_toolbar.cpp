#include "ui/teaching_toolbar.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>

namespace scaffold::ui {

TeachingToolbar::TeachingToolbar(const QList<QAction*>& actions, QWidget* parent) : QToolBar(tr("Teaching"), parent) {
  setObjectName("TeachingToolbar");
  course_ = new QComboBox(this);
  course_->setObjectName("CourseBox");
  course_->setToolTip(tr("Where to demonstrate and practise: a primitive on its region (phase 1), or the full track "
                         "with the scaffolded policy (phase 2)"));
  // Data: the course's name as core::CourseId::parse reads it.
  course_->addItem(tr("left turn region"), "left");
  course_->addItem(tr("straight region"), "straight");
  course_->addItem(tr("right turn region"), "right");
  course_->addItem(tr("full track (phase 2)"), "full");
  addWidget(new QLabel(tr(" Course: "), this));
  addWidget(course_);
  addActions(actions);
  counter_ = new QLabel(this);
  counter_->setObjectName("PhaseCounter");
  addWidget(counter_);
  connect(course_, &QComboBox::currentIndexChanged, this, &TeachingToolbar::courseChanged);
}

core::CourseId TeachingToolbar::course() const { return core::CourseId::parse(course_->currentData().toString().toStdString()); }

void TeachingToolbar::setCourse(const core::CourseId& c) {
  course_->setCurrentIndex(course_->findData(QString::fromStdString(c.name())));
}

void TeachingToolbar::showCounts(int phase, int practice_runs) {
  counter_->setText(practice_runs == 1 ? tr(" phase %1 · 1 practice run ").arg(phase)
                                       : tr(" phase %1 · %2 practice runs ").arg(phase).arg(practice_runs));
}

ViewToolbar::ViewToolbar(QAction* follow, QAction* support, QWidget* parent) : QToolBar(tr("View"), parent) {
  setObjectName("ViewToolbar");
  colouring_ = new QComboBox(this);
  colouring_->setObjectName("ColouringBox");
  colouring_->addItem(tr("colour: data support"), false);
  colouring_->addItem(tr("colour: selected policy"), true);
  addWidget(colouring_);
  follow->setCheckable(true);
  follow->setChecked(true);
  addAction(follow);
  support->setCheckable(true);
  support->setToolTip(tr("Colour the centreline by the scaffolded policy's data support at the given speed"));
  addAction(support);
  support_speed_ = new QDoubleSpinBox(this);
  support_speed_->setObjectName("SupportSpeed");
  support_speed_->setRange(0.1, 3.0);
  support_speed_->setSingleStep(0.1);
  support_speed_->setValue(1.0);
  support_speed_->setSuffix(tr(" m/s"));
  addWidget(support_speed_);
  connect(colouring_, &QComboBox::currentIndexChanged, this, [this] { emit colouringChanged(colouring_->currentData().toBool()); });
  connect(support_speed_, &QDoubleSpinBox::valueChanged, this, &ViewToolbar::supportSpeedChanged);
}

void ViewToolbar::setColouring(bool by_selection) { colouring_->setCurrentIndex(colouring_->findData(by_selection)); }

double ViewToolbar::supportSpeed() const { return support_speed_->value(); }

void ViewToolbar::setSupportSpeed(double v) {
  const QSignalBlocker b(support_speed_);
  support_speed_->setValue(v);
}

}  // namespace scaffold::ui
