#include "ui/history_dock.h"

#include <QKeyEvent>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QResizeEvent>
#include <QTimer>
#include <QVBoxLayout>

#include "sim/live_practice.h"
#include "ui/wording.h"

namespace scaffold::ui {

HistoryDock::HistoryDock(QWidget* parent) : QDockWidget(tr("Run history"), parent) {
  setObjectName("HistoryDock");
  auto* w = new QWidget(this);
  auto* l = new QVBoxLayout(w);
  list_ = new QListWidget(w);
  list_->setObjectName("HistoryList");
  list_->setWordWrap(true);  // a narrow dock wraps the lines instead of hiding their ends
  list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  list_->setMinimumWidth(120);
  del_ = new QPushButton(tr("Delete demonstration"), w);
  del_->setObjectName("DeleteDemo");
  del_->setToolTip(tr("Removes the chosen demonstration's points from every dataset (undoable)"));
  del_->setEnabled(false);
  l->addWidget(list_);
  l->addWidget(del_);
  setWidget(w);
  list_->viewport()->installEventFilter(this);
  list_->installEventFilter(this);  // its own Home and End (eventFilter)
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    updateDelete();
    if (row >= 0) emit runChosen(currentId());
  });
  connect(del_, &QPushButton::clicked, this, [this] {
    if (currentId() >= 0) emit deleteRequested(currentId());
  });
}


QString HistoryDock::describe(const core::RunRecord& r) {
  const bool demo = r.kind == core::RunKind::Demo;
  // A take-over of a stretch drove from that step to the stretch's end, not the course.
  const bool stretch = demo && r.stretch_run >= 0;
  const QString what = stretch ? tr("take-over of #%1 at step %2").arg(r.stretch_run).arg(r.stretch_step)
                       : demo  ? tr("demo")
                               : tr("practice");
  QString text = QString("#%1 %2 · %3: %4").arg(r.id).arg(what, courseText(r.course), outcomeText(r.outcome, stretch));
  if (r.outcome != core::Outcome::Success)
    text += stretch ? tr(" at %1% of the stretch").arg(r.completion, 0, 'f', 0) : tr(" at %1%").arg(r.completion, 0, 'f', 0);
  text += tr(" · %1 m/s").arg(r.speed_mean, 0, 'f', 2);
  // Practice runs a person took over (live practice): how often, and how long they drove.
  if (const sim::TakeoverCount n = sim::countTakeovers(r.trace); !demo && n.takeovers > 0)
    text += n.data == n.steps ? tr(" · %1, %2 driven").arg(takeoversText(n.takeovers), stepsText(n.steps))
                              : tr(" · %1, %2 driven (%3 as data: the others stood)")
                                    .arg(takeoversText(n.takeovers), stepsText(n.steps))
                                    .arg(n.data);
  if (!r.feedback.empty()) text += r.feedback.size() == 1 ? tr(" · 1 feedback item") : tr(" · %1 feedback items").arg(r.feedback.size());
  return text;
}

void HistoryDock::refresh(const core::History& h, int shown_id) {
  const QSignalBlocker block(list_);
  // After feedback or its undo the runs are the same: their lines are updated in place, so the
  // list stays where the person scrolled it (rebuilding it made the view jump).
  bool same = list_->count() == static_cast<int>(h.runs.size());
  for (int i = 0; same && i < list_->count(); ++i) same = list_->item(i)->data(Qt::UserRole).toInt() == h.runs[static_cast<std::size_t>(i)].id;
  if (same) {
    // The shown run's line grows by its feedback ("· 1 feedback item"); if it was in sight, it
    // stays whole in sight (its new last line had been left below the list's edge).
    QListWidgetItem* cur = list_->currentItem();
    const bool in_sight = cur && list_->viewport()->rect().intersects(list_->visualItemRect(cur));
    for (int i = 0; i < list_->count(); ++i) list_->item(i)->setText(wrapsWhole(describe(h.runs[static_cast<std::size_t>(i)])));
    if (currentId() != shown_id) select(shown_id);
    if (in_sight && list_->currentItem() == cur) showCurrentLater();
    return updateDelete();
  }
  list_->clear();
  for (const auto& r : h.runs) {
    auto* item = new QListWidgetItem(wrapsWhole(describe(r)), list_);
    item->setData(Qt::UserRole, r.id);
    item->setData(Qt::UserRole + 1, r.kind == core::RunKind::Demo);
    if (r.id == shown_id) list_->setCurrentItem(item);
  }
  updateDelete();
}

// A window made smaller keeps the shown run's line in sight if it was (the list had stayed
// scrolled to its top rows, the shown run below them); one scrolled away from it stays.
bool HistoryDock::eventFilter(QObject* o, QEvent* e) {
  // Home and End in the focused list go to its first and last run, as in any list, not to the
  // window's shortcuts (the playback's first and last step): a person pressing Home here saw the
  // shown run lose its path instead of the list going to its top.
  if (o == list_ && e->type() == QEvent::ShortcutOverride) {
    const auto* k = static_cast<QKeyEvent*>(e);
    if ((k->key() == Qt::Key_Home || k->key() == Qt::Key_End) && !(k->modifiers() & ~Qt::KeypadModifier)) {
      e->accept();
      return true;
    }
  }
  if (o == list_->viewport() && e->type() == QEvent::Resize && list_->currentItem()) {
    const QSize old = static_cast<QResizeEvent*>(e)->oldSize();
    if (old.isValid() && QRect(QPoint(0, 0), old).intersects(list_->visualItemRect(list_->currentItem())))
      showCurrentLater();
  }
  return QDockWidget::eventFilter(o, e);
}

void HistoryDock::showCurrentLater() {
  QTimer::singleShot(0, list_, [l = list_] {
    if (l->currentItem()) l->scrollToItem(l->currentItem(), QAbstractItemView::EnsureVisible);
  });
}

void HistoryDock::setDeleteAllowed(bool allowed) {
  delete_allowed_ = allowed;
  updateDelete();
}

void HistoryDock::select(int id) {
  const QSignalBlocker block(list_);
  for (int i = 0; i < list_->count(); ++i)
    if (list_->item(i)->data(Qt::UserRole).toInt() == id) list_->setCurrentRow(i);
  updateDelete();
}

void HistoryDock::updateDelete() {
  const QListWidgetItem* it = list_->currentItem();
  del_->setEnabled(delete_allowed_ && it && it->data(Qt::UserRole + 1).toBool());
}

int HistoryDock::currentId() const {
  const QListWidgetItem* it = list_->currentItem();
  return it ? it->data(Qt::UserRole).toInt() : -1;
}

}  // namespace scaffold::ui
