#include "ui/datasets_dock.h"

#include <QHeaderView>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "ui/save_dialog.h"
#include "ui/wording.h"

namespace scaffold::ui {

DatasetsDock::DatasetsDock(QWidget* parent) : QDockWidget(tr("Datasets"), parent) {
  setObjectName("DatasetsDock");
  auto* w = new QWidget(this);
  // The table beside its button, not above it: the dock is a short strip below the world view,
  // and the 2N rows need its height more than the table needs its width.
  auto* l = new QHBoxLayout(w);
  table_ = new QTableWidget(w);
  table_->setColumnCount(7);
  table_->setHorizontalHeaderLabels({tr("dataset"), tr("points"), tr("demo"), tr("credit"), tr("operators"), tr("τ(1)"), tr("τ(5)")});
  // What the numbers mean, on the headers: a newcomer could not read τ = 19 against 0.8.
  table_->horizontalHeaderItem(2)->setToolTip(
      tr("Points a person drove: demonstrations, take-overs (Take over here, T in live practice) and DAgger's labels; "
         "hover a cell for the split"));
  const QString tau =
      tr("The support threshold τ(κ): a step whose data is within τ(1) shows green, beyond τ(5) red (weakly "
         "supported). It is measured in the dataset's own kernel units, set by its tuned bandwidths, so it is not "
         "comparable between datasets: narrow kernels give a large τ.");
  table_->horizontalHeaderItem(5)->setToolTip(tau);
  table_->horizontalHeaderItem(6)->setToolTip(tau);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // Rows one line of text tall (Qt's default leaves about a third more), no row numbers (the
  // names say which dataset a row is), and the table as wide as its columns.
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->verticalHeader()->hide();
  table_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  table_->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Expanding);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  auto* exp = new QPushButton(tr("Export selected dataset as CSV..."), w);
  auto* side = new QVBoxLayout;
  side->addWidget(exp);
  side->addStretch(1);
  l->addWidget(table_);
  l->addLayout(side);
  l->addStretch(1);
  setWidget(w);
  connect(exp, &QPushButton::clicked, this, &DatasetsDock::exportSelected);
}

void DatasetsDock::refresh(const core::Learner& l) {
  learner_ = &l;
  table_->setRowCount(l.datasetCount());
  for (int j = 0; j < l.datasetCount(); ++j) {
    const auto b = core::breakdown(l.dataset(j));
    std::size_t ops = 0;
    for (auto n : b.op) ops += n;
    const auto& sup = l.support(j);
    // Points a teacher drove after taking over a practice run, and labels, count as demonstrated.
    const std::size_t taken = b.intervention + b.label;
    const QString demo = taken ? tr("%1 (+%2)").arg(b.demo).arg(taken) : QString::number(b.demo);
    const QStringList cells = {datasetText(l, j), QString::number(l.dataset(j).size()),
                               demo, QString::number(b.credit), QString::number(ops),
                               QString::number(sup.threshold(sup.kappas.front()), 'g', 3),
                               QString::number(sup.threshold(sup.strong_kappa), 'g', 3)};
    for (int c = 0; c < cells.size(); ++c) table_->setItem(j, c, new QTableWidgetItem(cells[c]));
    QStringList tip;
    for (std::size_t k = 0; k < b.op.size(); ++k)
      if (b.op[k]) tip << tr("operator %1: %2").arg(k).arg(b.op[k]);
    table_->item(j, 4)->setToolTip(tip.join("\n"));
    // A feedback set stays empty through phase 1, which a newcomer read as feedback lost.
    if (j >= l.primitiveCount())
      table_->item(j, 0)->setToolTip(
          tr("Feedback on a primitive's own region (phase 1) goes into the primitive's dataset, above. This set fills "
             "in phase 2: full-track feedback where the scaffolded policy's prediction was not strongly supported."));
    table_->item(j, 2)->setToolTip(tr("demonstrated: %1\ndriven after taking over a practice run: %2\nlabelled (DAgger): %3")
                                       .arg(b.demo)
                                       .arg(b.intervention)
                                       .arg(b.label));
  }
}

void DatasetsDock::exportSelected() {
  const int row = table_->currentRow();
  if (row < 0 || !learner_) return;
  const core::Dataset& d = learner_->dataset(row);
  const QString p = askSaveFileName(this, tr("Export dataset"), QString::fromStdString(d.name) + ".csv", tr("CSV (*.csv)"), "csv");
  if (p.isEmpty()) return;
  try {
    core::writeFileAtomic(p.toStdString(), core::datasetToCsv(d));
    emit message(tr("Exported %1").arg(p));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export"), QString::fromStdString(e.what()));
  }
}

}  // namespace scaffold::ui
