// The Datasets tab: one row per dataset with its size, and at the default layout of a
// 1280x800 screen every row in sight with no scrolling.
#include "ui/datasets_dock.h"

#include <QDockWidget>
#include <QHeaderView>
#include <QScrollBar>
#include <QTableWidget>

#include "ui/main_window.h"
#include "ui/wording.h"
#include "ui_test.h"

using namespace scaffold;

class DatasetsDockTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  void everyDatasetIsInSightAt1280x800() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::showAt(w, 1280, 800);
    auto* dock = w.findChild<ui::DatasetsDock*>();
    QVERIFY(dock);
    dock->raise();
    QTest::qWait(50);
    QApplication::processEvents();
    auto* table = dock->findChild<QTableWidget*>();
    const core::Learner& l = w.teaching().learner();
    QCOMPARE(table->rowCount(), l.datasetCount());
    QCOMPARE(l.datasetCount(), 6);
    for (int j = 0; j < l.datasetCount(); ++j) {
      QCOMPARE(table->item(j, 0)->text(), ui::datasetText(l, j));  // "left feedback" for left.feedback
      QCOMPARE(table->item(j, 1)->text(), QString::number(l.dataset(j).size()));
    }
    // The last row lies whole inside the viewport, and nothing scrolls either way.
    const QRect last = table->visualItemRect(table->item(l.datasetCount() - 1, 0));
    QVERIFY2(last.bottom() < table->viewport()->height(),
             qPrintable(QString("last row ends at %1, viewport %2 px tall").arg(last.bottom()).arg(table->viewport()->height())));
    QVERIFY(!table->verticalScrollBar()->isVisible());
    QVERIFY(!table->horizontalScrollBar()->isVisible());
    // Rows are one line of text tall, not Qt's default.
    QVERIFY(last.height() <= table->fontMetrics().height() + 8);
    // The headers say what their numbers mean: τ is in each dataset's own units.
    for (int c : {5, 6}) QVERIFY(table->horizontalHeaderItem(c)->toolTip().contains("not comparable between datasets"));
    QVERIFY(table->horizontalHeaderItem(2)->toolTip().contains("take-overs"));
    // A feedback set says why it is empty in phase 1 (feedback there goes to the primitive's).
    for (int j = 0; j < l.datasetCount(); ++j)
      QCOMPARE(table->item(j, 0)->toolTip().contains("phase 1) goes into the primitive's dataset"), j >= l.primitiveCount());
  }
};

static uitest::Register<DatasetsDockTest> registered_datasets_dock("datasets_dock");
#include "datasets_dock_test.moc"
