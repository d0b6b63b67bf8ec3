#include "ui/teaching_toolbar.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSettings>

#include "ui/wording.h"

namespace scaffold::ui {

TeachingToolbar::TeachingToolbar(const QList<QAction*>& actions, QWidget* parent) : QToolBar(tr("Teaching"), parent) {
  setObjectName("TeachingToolbar");
  course_ = new QComboBox(this);
  course_->setObjectName("CourseBox");
  course_->setToolTip(tr("Where to demonstrate and practise: a primitive on its region (phase 1), or the full track "
                         "with the scaffolded policy (phase 2)"));
  // Data: the course's name as core::CourseId::parse reads it.
  // The phase is the counter's, right beside (in the entries too, the box was wide enough to
  // push the view toolbar to a second row at 1280 px).
  for (const char* name : {"left", "straight", "right", "full"})
    course_->addItem(courseText(core::CourseId::parse(name)), QString(name));
  // The list opens below the box, its entries always in the same places; the style's popup
  // over the box, with the current entry under the pointer, put them elsewhere each time, and
  // a newcomer picked "full track" for "right turn region".
  course_->setStyleSheet("QComboBox { combobox-popup: 0; }");
  addWidget(new QLabel(tr(" Course: "), this));
  addWidget(course_);
  addActions(actions);
  counter_ = new QLabel(this);
  counter_->setObjectName("PhaseCounter");
  addWidget(counter_);
  connect(course_, &QComboBox::currentIndexChanged, this, [this] {
    updateCounter();
    emit courseChanged();
  });
  connect(course_, &QComboBox::activated, this, &TeachingToolbar::coursePicked);
  updateCounter();
}

void TeachingToolbar::setCourseEnabled(bool on) { course_->setEnabled(on); }

core::CourseId TeachingToolbar::course() const { return core::CourseId::parse(course_->currentData().toString().toStdString()); }

void TeachingToolbar::setCourse(const core::CourseId& c) {
  course_->setCurrentIndex(course_->findData(QString::fromStdString(c.name())));
}

void TeachingToolbar::showCounts(const core::History& h) {
  practice_.clear();
  practice_all_ = 0;
  for (const core::RunRecord& r : h.runs)
    if (r.kind == core::RunKind::Practice) ++practice_[r.course], ++practice_all_;
  updateCounter();
}

QString TeachingToolbar::counterText() const { return counter_->text(); }

void TeachingToolbar::updateCounter() {
  // The course's phase rather than the session's: the session reaches phase 2 with its first
  // full-track run and stays there, while a run on a region is still a phase-1 run, its
  // feedback going to that primitive alone.
  const core::CourseId c = course();
  const int phase = c.isFull() ? 2 : 1;
  const auto it = practice_.find(c);
  const int here = it == practice_.end() ? 0 : it->second;
  // "practice": demonstrations are not counted (a newcomer read "0 runs" beside a listed demo).
  counter_->setText(tr(" phase %1 · practice %2 here, %3 in all ").arg(phase).arg(here).arg(practice_all_));
  emit counterChanged();
  counter_->setToolTip(tr("Phase %1: %2. Practice runs on the %3: %4; in the session: %5.")
                           .arg(phase)
                           .arg(c.isFull() ? tr("the full track with the scaffolded policy, its feedback routed to each "
                                                "primitive or its feedback dataset")
                                           : tr("a primitive practised on its region, its feedback going to that primitive"))
                           .arg(courseText(c))
                           .arg(here)
                           .arg(practice_all_));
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
  // The speed a person chose stays for the next start, as the view's other choices do.
  support_speed_->setValue(QSettings().value("view/support_speed", 1.0).toDouble());
  support_speed_->setSuffix(tr(" m/s"));
  addWidget(support_speed_);
  connect(colouring_, &QComboBox::currentIndexChanged, this, [this] { emit colouringChanged(colouring_->currentData().toBool()); });
  connect(support_speed_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    QSettings().setValue("view/support_speed", v);
    emit supportSpeedChanged(v);
  });
}

void ViewToolbar::setColouring(bool by_selection) { colouring_->setCurrentIndex(colouring_->findData(by_selection)); }

double ViewToolbar::supportSpeed() const { return support_speed_->value(); }

void ViewToolbar::setSupportSpeed(double v) {
  const QSignalBlocker b(support_speed_);
  support_speed_->setValue(v);
}

}  // namespace scaffold::ui
