#include "ui/feedback_dock.h"

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "core/operators.h"
#include "ui/shortcuts.h"

namespace scaffold::ui {

FeedbackDock::FeedbackDock(QWidget* parent) : QDockWidget(tr("Feedback"), parent) {
  setObjectName("FeedbackDock");
  auto* w = new QWidget(this);
  auto* l = new QVBoxLayout(w);
  selection_ = new QLabel(w);
  selection_->setWordWrap(true);
  op_ = new QComboBox(w);
  op_->setObjectName("OperatorBox");
  op_->addItem(tr("Credit (add as executed)"), -1);
  for (const auto& o : core::operatorTable()) op_->addItem(QString("%1  %2").arg(o.id).arg(QString::fromStdString(o.name)), o.id);
  param_ = new QComboBox(w);
  param_->setObjectName("ParameterBox");
  preview_ = new QLabel(w);
  preview_->setWordWrap(true);
  const Shortcut& apply = shortcutOf(Command::ApplyFeedback);
  apply_ = new QPushButton(tr("%1 (%2)").arg(tr(apply.text), apply.key.toString(QKeySequence::NativeText)), w);
  apply_->setShortcut(apply.key);
  for (QWidget* x : std::initializer_list<QWidget*>{selection_, op_, param_, preview_, apply_}) l->addWidget(x);
  l->addStretch();
  setWidget(w);
  connect(op_, &QComboBox::currentIndexChanged, this, [this] {
    param_->clear();
    const int op = operatorId();
    if (op >= 0)
      for (std::size_t k = 0; k < core::operatorTable()[static_cast<std::size_t>(op)].params.size(); ++k)
        param_->addItem(QString::fromStdString(core::operatorTable()[static_cast<std::size_t>(op)].params[k]), static_cast<int>(k));
    param_->setEnabled(op >= 0);
    emit choiceChanged();
  });
  connect(param_, &QComboBox::currentIndexChanged, this, [this] { emit choiceChanged(); });
  connect(apply_, &QPushButton::clicked, this, [this] { emit applyRequested(); });
  setOperator(7);  // adjust turn: a common first choice
  showNoSelection();
}

bool FeedbackDock::setOperator(int op, const std::string& param) {
  const int row = op_->findData(op);
  if (row < 0) return false;
  op_->setCurrentIndex(row);
  if (param.empty()) return true;
  const int p = op >= 0 ? core::parameterIndex(op, param) : -1;
  if (p < 0) return false;
  param_->setCurrentIndex(param_->findData(p));
  return true;
}

int FeedbackDock::operatorId() const { return op_->currentData().toInt(); }

core::FeedbackItem FeedbackDock::item(int first, int last) const {
  const int op = operatorId();
  if (op < 0) return {first, last, true, -1, -1};
  return {first, last, false, op, param_->currentData().toInt()};
}

QString FeedbackDock::describe(const core::FeedbackItem& it) {
  if (it.credit) return tr("Credit");
  const auto& params = core::operatorTable().at(static_cast<std::size_t>(it.op)).params;
  return tr("Operator %1 %2").arg(it.op).arg(QString::fromStdString(params.at(static_cast<std::size_t>(it.param))));
}

void FeedbackDock::setApplyEnabled(bool on) { apply_->setEnabled(on); }

void FeedbackDock::showNoSelection() {
  selection_->setText(tr("No segment selected: drag along the path, click a step, shift-click to extend, double-click a colour stretch."));
  preview_->clear();
}

void FeedbackDock::showSegment(const core::RunRecord& r, int first, int last, const sim::CorrectionPreview* p,
                               const std::vector<QString>& names) {
  QStringList policies;
  for (const QString& n : names) policies << n;
  selection_->setText(tr("Steps %1–%2 (%3 steps, t = %4–%5 s), predicted by: %6")
                          .arg(first)
                          .arg(last)
                          .arg(last - first + 1)
                          .arg(r.trace[static_cast<std::size_t>(first)].t, 0, 'f', 2)
                          .arg(r.trace[static_cast<std::size_t>(last)].t, 0, 'f', 2)
                          .arg(policies.join(", ")));
  if (!p) {
    preview_->setText(tr("This older run keeps only its path: feedback needs a recent run."));
    return;
  }
  preview_->setText(tr("Executed mean v %1 m/s, ω %2 rad/s\nCorrected mean v %3 m/s, ω %4 rad/s\n(blue line on the track: "
                       "the path the corrected actions would drive)")
                        .arg(p->executed_mean[0], 0, 'f', 2)
                        .arg(p->executed_mean[1], 0, 'f', 2)
                        .arg(p->corrected_mean[0], 0, 'f', 2)
                        .arg(p->corrected_mean[1], 0, 'f', 2));
}

}  // namespace scaffold::ui
