// The Evaluate tab: an evaluation of the scaffolded policy says when a primitive has no data
// (it can never be chosen, so the policy fails where that one is needed).
#include "ui/evaluate_view.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <sstream>

#include "sim/teaching.h"
#include "ui/main_window.h"
#include "ui/wording.h"
#include "ui_test.h"

using namespace scaffold;

class EvaluateViewTest : public QObject {
  Q_OBJECT
 private slots:
  void anEmptyPrimitiveIsSaidWithTheResult() {
    const auto t = uitest::taught({"left", "straight"});  // right: no demonstration
    ui::EvaluateView ev;
    ev.setTeaching(t.get());
    QSignalSpy said(&ev, &ui::EvaluateView::message);
    int scaffold = -1, left = -1;
    for (int i = 0; i < static_cast<int>(ev.targets().size()); ++i) {
      if (ev.targets()[i].policy.isScaffold() && ev.targets()[i].course.isFull() && ev.targets()[i].track_file.isEmpty()) scaffold = i;
      if (ev.targets()[i].policy == core::PolicyId::dataset(0)) left = i;
    }
    QVERIFY(scaffold >= 0 && left >= 0);
    QVERIFY(ev.start(scaffold, 2, 1));
    ev.waitIdle();
    QTRY_VERIFY(!ev.running());
    QTRY_VERIFY(!said.isEmpty() && said.last().at(0).toString().contains("executions done"));
    QVERIFY2(said.last().at(0).toString().endsWith(
                 " The right primitive has no data yet: the scaffolded policy could never choose it."),
             qPrintable(said.last().at(0).toString()));
    // The row says when in the teaching it was taken: after the latest run.
    QCOMPARE(QString::fromStdString(ev.rows().back().label), QString("scaffolded policy on the full track after run #%1 (N=2, seed 1)").arg(t->history().runs.back().id));
    // A primitive's own evaluation does not depend on the others: no such word.
    QVERIFY(ev.start(left, 2, 1));
    ev.waitIdle();
    QTRY_VERIFY(!ev.running());
    QTRY_VERIFY(said.last().at(0).toString().contains("executions done"));
    QVERIFY(!said.last().at(0).toString().contains("no data yet"));
  }

  // Save results writes the table as CSV for other tools, every figure to the last digit, atomically; a place
  // that is not a file is refused with the reason, and nothing is written.
  void theResultsAreSavedAsCsv() {
    const auto t = uitest::taught();
    ui::EvaluateView ev;
    ev.setTeaching(t.get());
    auto* save = ev.findChild<QPushButton*>("SaveEvaluations");
    QVERIFY(save && !save->isEnabled());  // nothing to save yet
    QVERIFY(ev.start(0, 3, 2));
    ev.waitIdle();
    QTRY_VERIFY(!ev.running() && ev.rows().size() == 1);
    QVERIFY(save->isEnabled());
    const std::string csv = ui::EvaluateView::resultsCsv(ev.rows());
    std::istringstream in(csv);
    std::string header, row, extra;
    std::getline(in, header);
    std::getline(in, row);
    QVERIFY(!std::getline(in, extra));
    QCOMPARE(QString::fromStdString(header),
             QString("label,runs,complete,completion_mean,completion_std,speed_mean,speed_mean_std,speed_max,"
                     "speed_max_std,rot_max,rot_max_std,efficiency_mean,efficiency_std"));
    const QString label = "\"" + QString::fromStdString(ev.rows()[0].label) + "\",";
    QVERIFY2(QString::fromStdString(row).startsWith(label), row.c_str());
    const QStringList f = QString::fromStdString(row).mid(label.size()).split(',');
    QCOMPARE(f.size(), 12);
    const sim::Summary& s = ev.rows()[0].summary;
    QCOMPARE(f[0].toInt(), 3);
    QCOMPARE(f[1].toInt(), s.complete);
    QCOMPARE(f[2].toDouble(), s.completion_mean);  // 17 digits: the same double
    QCOMPARE(f[5].toDouble(), s.speed_mean_std);
    QCOMPARE(f[10].isEmpty(), !s.efficiency_mean.has_value());
    const QString dir = QDir::temp().filePath(QString("scaffold_eval_csv_%1").arg(QCoreApplication::applicationPid()));
    QDir(dir).removeRecursively();
    QVERIFY(QDir().mkpath(dir + "/a_folder"));
    QVERIFY(ev.saveResults(dir + "/e.csv"));
    QFile file(dir + "/e.csv");
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.readAll().toStdString(), csv);
    QVERIFY(!ev.saveResults(dir + "/a_folder"));
    QVERIFY(QFileInfo(dir + "/a_folder").isDir());
    ev.clearResults();
    QVERIFY(!save->isEnabled());
    QDir(dir).removeRecursively();
  }

  // Clear asks first (the rows are saved with the session and clearing has no undo); a session
  // holding as many rows as it can keep takes no more, and says so.
  void clearAsksAndTheRowsAreBounded() {
    const auto t = uitest::taught();
    ui::EvaluateView ev;
    ev.setTeaching(t.get());
    core::EvaluationRecord e;
    e.label = "x", e.policy = "left", e.summary.runs = 1;
    t->addEvaluation(e);
    ev.setTeaching(t.get());
    QPushButton* clear = nullptr;
    for (auto* b : ev.findChildren<QPushButton*>())
      if (b->text() == "Clear") clear = b;
    QVERIFY(clear);
    for (const auto answer : {QMessageBox::No, QMessageBox::Yes}) {
      QString asked;
      uitest::answerDialog([&](QWidget* top) {
        auto* box = qobject_cast<QMessageBox*>(top);
        if (!box) return false;
        asked = box->text();
        box->button(answer)->click();
        return true;
      });
      clear->click();
      QVERIFY2(asked.startsWith("Clear all 1 evaluation results?"), qPrintable(asked));
      QCOMPARE(ev.rows().size(), answer == QMessageBox::No ? std::size_t{1} : std::size_t{0});
    }
    for (std::size_t i = 0; i < core::kMaxEvaluations; ++i) t->addEvaluation(e);
    QSignalSpy said(&ev, &ui::EvaluateView::message);
    QVERIFY(!ev.start(0, 2, 1));
    QVERIFY(said.last().at(0).toString().contains("as many as it can keep"));
    QCOMPARE(ev.rows().size(), core::kMaxEvaluations);
  }

  // Choosing a course in the teaching toolbar picks its policy in Evaluate (it stayed at the
  // scaffolded policy with the left turn region chosen).
  void theToolbarsCourseIsTheOneEvaluated() {
    ui::MainWindow w(uitest::taught(), {});
    auto* target = w.evaluateView()->findChild<QComboBox*>("EvaluateTarget");
    QVERIFY(target);
    // A new session starts on the first region: its primitive is the one evaluated.
    QCOMPARE(target->currentText(), QString("left primitive on its region"));
    w.setCourse(core::CourseId::region("right"));
    QCOMPARE(target->currentText(), QString("right primitive on its region"));
    w.setCourse(core::CourseId::full());
    QCOMPARE(target->currentText(), QString("scaffolded policy on the full track"));
  }

  void theNoteNamesEveryEmptyPrimitive() {
    QCOMPARE(ui::emptyPrimitivesNote({}), QString());
    QCOMPARE(ui::emptyPrimitivesNote({"left", "right"}),
             QString(" The left and right primitives have no data yet: the scaffolded policy could never choose them."));
    const auto t = uitest::taught({"straight"});
    QCOMPARE(ui::emptyPrimitives(t->learner()), (QStringList{"left", "right"}));
    // Selection chooses among the 2N datasets: a primitive whose feedback set has points (its
    // demonstrations deleted after feedback) can be chosen, so it is not named.
    core::Learner l = t->learner();
    core::Dataset fb = l.dataset(5);  // right.feedback
    fb.points.push_back({core::Obs::Zero(), core::Act(1, 0), {core::OriginKind::Operator, 7, 1, 1}});
    l.setDataset(5, fb);
    QCOMPARE(ui::emptyPrimitives(l), (QStringList{"left"}));
  }
};

static uitest::Register<EvaluateViewTest> registered_evaluate_view("evaluate_view");
#include "evaluate_view_test.moc"
