// Workstation tests on a real X display (ctest runs them under xvfb-run): practice runs,
// feedback with routing, exact undo/redo, sessions, and a screenshot of the window.
#include <QApplication>
#include <QAction>
#include <QComboBox>
#include <QMessageBox>
#include <QTimer>
#include <QDir>
#include <QStandardPaths>
#include <QTest>
#include <filesystem>
#include <fstream>

#include "core/session.h"
#include "sim/demonstrator.h"
#include "sim/evaluation.h"
#include "sim/support_map.h"
#include "ui/background_task.h"
#include "ui/camera_panel.h"
#include "ui/evaluate_view.h"
#include "ui/feedback_dock.h"
#include "ui/learning_curve_view.h"
#include "ui/main_window.h"
#include "ui/selection_view.h"
#include "ui/shortcuts.h"
#include "ui/world_view.h"
#include <opencv2/videoio.hpp>

using namespace scaffold;

namespace {
std::string trackPath() { return std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json"; }

// A teaching state with two scripted demonstrations of each primitive.
std::unique_ptr<sim::Teaching> taught() {
  auto t = sim::Teaching::onTrack(trackPath());
  for (const std::string r : {"left", "straight", "right"})
    for (int k = 0; k < 2; ++k) {
      const core::CourseId c = core::CourseId::region(r);
      sim::Demonstrator d(t->arena().track(), t->arena().course(c), static_cast<std::uint64_t>(k));
      t->demonstrate(c, 100 + static_cast<std::uint64_t>(k), d);
    }
  t->update();
  return t;
}

core::RunRecord latestPractice(ui::MainWindow& w) { return *w.teaching().history().latestPractice(); }
}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QFile::remove(ui::MainWindow::recoveryPath());
  }

  void startsShowsTrackAndQuits() {
    ui::MainWindow w(sim::Teaching::onTrack(trackPath()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.worldView()->scene().track != nullptr);
    QCOMPARE(w.teaching().learner().datasetCount(), 6);
    QVERIFY(w.windowTitle().startsWith("Scaffold"));
    // File > Quit (Ctrl+Q) closes a clean session without asking.
    QAction* quit = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_Q)) quit = a;
    QVERIFY(quit);
    QCOMPARE(quit->text(), QString("&Quit"));
    quit->trigger();
    QVERIFY(!w.isVisible());
  }

  void backgroundTaskReportsHowTheJobEnded() {
    ui::BackgroundTask task;
    using R = ui::BackgroundTask::Result;
    R result = R::Failed;
    QString error = "unset";
    const auto finish = [&](R r, const QString& e) { result = r, error = e; };
    // Done, with its progress counted.
    QVERIFY(task.start([](const ui::BackgroundTask::Control& c) { *c.done = 7; }, finish));
    task.wait();
    QVERIFY(result == R::Done);
    QVERIFY(error.isEmpty());
    QCOMPARE(task.done(), 7);
    QVERIFY(!task.running());
    // Cancelled: a job polling the flag (as core::TaskControl does) stops; one job at a time.
    QVERIFY(task.start([](const ui::BackgroundTask::Control& c) {
      while (true) c.task().check();
    }, finish));
    QVERIFY(task.running());
    QVERIFY(!task.start([](const ui::BackgroundTask::Control&) {}, finish));
    task.cancel();
    task.wait();
    QVERIFY(result == R::Cancelled);
    // Failed: the exception's message.
    QVERIFY(task.start([](const ui::BackgroundTask::Control&) { throw std::runtime_error("disk full"); }, finish));
    task.wait();
    QVERIFY(result == R::Failed);
    QCOMPARE(error, QString("disk full"));
  }

  void oneShortcutTableMakesTheActionsAndTheList() {
    ui::MainWindow w(sim::Teaching::onTrack(trackPath()), {});
    const QString list = ui::shortcutListHtml();
    int keyed = 0;
    for (QAction* a : w.findChildren<QAction*>()) {
      if (a->shortcut().isEmpty()) continue;
      ++keyed;
      const QString key = a->shortcut().toString(QKeySequence::NativeText);
      QVERIFY2(list.contains(key.toHtmlEscaped()), qPrintable(key + " (" + a->text() + ") is not in the F1 list"));
    }
    QVERIFY(keyed >= 15);
    for (const auto& s : ui::shortcutTable())
      if (s.command && s.menu) QCOMPARE(w.action(*s.command)->shortcut(), s.key);
    for (const char* k : {"Ctrl+M", "Ctrl+E", "Ctrl+D", "Return", "Esc"}) QVERIFY2(list.contains(k), k);
  }

  void operatorsArePickedByIdAndName() {
    ui::MainWindow w(sim::Teaching::onTrack(trackPath()), {});
    auto* palette = w.findChild<ui::FeedbackDock*>();
    QVERIFY(palette);
    QCOMPARE(palette->operatorId(), 7);  // adjust turn: the first choice offered
    QVERIFY(palette->setOperator(8, "tighten"));
    QVERIFY(palette->item(3, 9) == (core::FeedbackItem{3, 9, false, 8, core::parameterIndex(8, "tighten")}));
    QVERIFY(palette->setOperator(-1));
    QVERIFY(palette->item(0, 1).credit);
    QVERIFY(!palette->setOperator(9));
    QVERIFY(!palette->setOperator(3, "sideways"));
    QCOMPARE(ui::FeedbackDock::describe({0, 1, false, 7, 1}), QString("Operator 7 tighten"));
  }

  void feedbackIsRoutedAndUndoRestoresExactly() {
    ui::MainWindow w(taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const std::vector<core::Dataset> before = [&] {
      std::vector<core::Dataset> v;
      for (int j = 0; j < 6; ++j) v.push_back(w.teaching().learner().dataset(j));
      return v;
    }();
    const core::Obs probe = core::Obs::Constant(0.3);
    const core::Act predicted = w.teaching().learner().predict(0, probe).a;
    // Practice the left primitive, then correct the first 20 steps with "tighten".
    w.setCourse(core::CourseId::region("left"));
    w.practice();
    const core::RunRecord* run = w.teaching().history().latestPractice();
    QVERIFY(run);
    QCOMPARE(run->policy, std::string("left"));
    core::FeedbackItem item{0, 19, false, 7, 1};
    w.applyFeedback(item);
    w.waitIdle();
    QTRY_VERIFY(!w.busy());
    QCOMPARE(w.teaching().learner().dataset(0).size(), before[0].size() + 20);
    QCOMPARE(w.teaching().learner().dataset(0).points.back().origin.op, 7);
    QVERIFY(w.isWindowModified());
    // Undo twice (feedback, practice run): datasets and predictions as before.
    w.undoStack().undo();
    w.undoStack().undo();
    for (int j = 0; j < 6; ++j) QVERIFY(w.teaching().learner().dataset(j) == before[static_cast<std::size_t>(j)]);
    QVERIFY(w.teaching().learner().predict(0, probe).a == predicted);
    w.undoStack().redo();
    w.undoStack().redo();
    QCOMPARE(w.teaching().learner().dataset(0).size(), before[0].size() + 20);
    // Save, and a bad file keeps the current session.
    const QString path = QDir::temp().filePath("scaffold_ui_test_session.json");
    QVERIFY(w.saveSessionTo(path));
    QVERIFY(!w.isWindowModified());
    const core::Session saved = core::loadSession(path.toStdString());
    QCOMPARE(saved.datasets[0].size(), before[0].size() + 20);
    {
      std::ofstream(QDir::temp().filePath("scaffold_ui_bad.json").toStdString()) << "{\"format\": 1}";
    }
    QTimer::singleShot(300, [] {
      for (QWidget* top : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(top)) box->accept();
    });
    QVERIFY(!w.openSession(QDir::temp().filePath("scaffold_ui_bad.json")));
    QCOMPARE(w.teaching().learner().dataset(0).size(), before[0].size() + 20);
    // Screenshot for the user guide / for a person to look at.
    w.setCourse(core::CourseId::full());
    w.practice();
    QTRY_VERIFY(!w.busy());
    w.resize(1400, 900);
    QTest::qWait(2500);  // playback
    const QString shot = QString::fromStdString(std::string(SCAFFOLD_BINARY_DIR) + "/workstation.png");
    QVERIFY(w.grab().save(shot));
  }

  void analysisViews() {
    ui::MainWindow w(taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setCourse(core::CourseId::region("left"));
    w.practice();
    const core::RunRecord run = latestPractice(w);
    const sim::Track& track = w.teaching().arena().track();
    // Evaluate: the table row is the summary of the same executions run directly.
    ui::EvaluateView* ev = w.evaluateView();
    QVERIFY(ev->targets()[0].policy == core::PolicyId::dataset(0));
    QVERIFY(ev->start(0, 3, 5));
    ev->waitIdle();
    QTRY_VERIFY(!ev->running());
    QCOMPARE(ev->rows().size(), std::size_t{1});
    const sim::Summary direct =
        sim::summarize(sim::evaluatePolicy(track, w.teaching().learner(), core::PolicyId::dataset(0), sim::courseFor(track, core::CourseId::region("left")), 3, 5, 1));
    QCOMPARE(ev->rows()[0].summary.completion_mean, direct.completion_mean);
    QCOMPARE(ev->rows()[0].summary.speed_mean, direct.speed_mean);
    QCOMPARE(ev->rows()[0].summary.runs, 3);
    // Cancel: no row is added.
    QVERIFY(ev->start(3, 400, 1));
    ev->cancel();
    ev->waitIdle();
    QTRY_VERIFY(!ev->running());
    QCOMPARE(ev->rows().size(), std::size_t{1});
    // Another track file: the scaffolded policy evaluated on it; a bad file is refused.
    const int other = ev->addTrackTarget(QString::fromStdString(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/tight.json"));
    QVERIFY(other >= 0);
    QCOMPARE(ev->addTrackTarget(QDir::temp().filePath("scaffold_no_such_track.json")), -1);
    QVERIFY(ev->start(other, 2, 3));
    ev->waitIdle();
    QTRY_VERIFY(!ev->running());
    QCOMPARE(ev->rows().size(), std::size_t{2});
    const sim::Track tight = sim::Track::load(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/tight.json");
    const sim::Summary on_tight =
        sim::summarize(sim::evaluatePolicy(tight, w.teaching().learner(), core::PolicyId::scaffold(), sim::courseFor(tight, core::CourseId::full()), 2, 3, 1));
    QCOMPARE(ev->rows()[1].summary.completion_mean, on_tight.completion_mean);
    // Learning curve: one point per practice run.
    QCOMPARE(w.learningCurveView()->pointCount(), 1);
    // Selection view: the counts per dataset are those of the trace.
    int left = 0;
    for (const auto& s : run.trace) left += s.selected == 0;
    QCOMPARE(w.selectionView()->count(0), left);
    // Camera panel: the replayed frame at step 30 gives the recorded observation exactly.
    QVERIFY(w.showRunId(run.id, 30));
    w.cameraPanel()->setStep(30);
    QVERIFY(w.cameraPanel()->shownObservation().has_value());
    QVERIFY(*w.cameraPanel()->shownObservation() == run.trace[30].z);
    // Support map: the scaffolded policy's support along the centreline, drawn in the view.
    w.setSupportMap(true, 1.0);
    const auto m = sim::supportMap(track, w.teaching().arena().camera(), w.teaching().learner(), sim::courseFor(track, core::CourseId::full()), {});
    QVERIFY(!m.empty());
    QCOMPARE(w.worldView()->scene().support_map.size(), m.size());
    w.setSupportMap(false, 1.0);
    QVERIFY(w.worldView()->scene().support_map.empty());
    // Video export from the window (OSMesa on a worker thread beside the window's GL).
    const QString video = QDir::temp().filePath("scaffold_ui_test_run.avi");
    QFile::remove(video);
    QVERIFY(w.exportVideo(video));
    cv::VideoCapture cap(video.toStdString());
    QVERIFY(cap.isOpened());
    QCOMPARE(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT)), static_cast<int>(run.trace.size()));
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
