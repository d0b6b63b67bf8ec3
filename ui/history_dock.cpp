#include "ui/history_dock.h"

#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace scaffold::ui {

HistoryDock::HistoryDock(QWidget* parent) : QDockWidget(tr("Run history"), parent) {
  setObjectName("HistoryDock");
  auto* w = new QWidget(this);
  auto* l = new QVBoxLayout(w);
  list_ = new QListWidget(w);
  auto* del = new QPushButton(tr("Delete selected demonstration"), w);
  l->addWidget(list_);
  l->addWidget(del);
  setWidget(w);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0) emit runChosen(currentId());
  });
  connect(del, &QPushButton::clicked, this, [this] {
    if (currentId() >= 0) emit deleteRequested(currentId());
  });
}

void HistoryDock::refresh(const core::History& h, int shown_id) {
  const QSignalBlocker block(list_);
  list_->clear();
  for (const auto& r : h.runs) {
    const QString text = QString("#%1 %2 %3: %4, %5% %6 m/s%7")
                             .arg(r.id)
                             .arg(QString::fromStdString(core::runKindName(r.kind)))
                             .arg(r.course.isFull() ? tr("full track") : QString::fromStdString(r.course.region()))
                             .arg(QString::fromStdString(core::outcomeName(r.outcome)))
                             .arg(r.completion, 0, 'f', 0)
                             .arg(r.speed_mean, 0, 'f', 2)
                             .arg(r.feedback.empty() ? QString() : tr(" · %1 feedback").arg(r.feedback.size()));
    auto* item = new QListWidgetItem(text, list_);
    item->setData(Qt::UserRole, r.id);
    if (r.id == shown_id) list_->setCurrentItem(item);
  }
}

void HistoryDock::select(int id) {
  const QSignalBlocker block(list_);
  for (int i = 0; i < list_->count(); ++i)
    if (list_->item(i)->data(Qt::UserRole).toInt() == id) list_->setCurrentRow(i);
}

int HistoryDock::currentId() const {
  const QListWidgetItem* it = list_->currentItem();
  return it ? it->data(Qt::UserRole).toInt() : -1;
}

}  // namespace scaffold::ui
