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
#include "ui/main_window.h"
#include "ui/world_view.h"

using namespace scaffold;

namespace {
std::string trackPath() { return std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json"; }

// A teaching state with two scripted demonstrations of each primitive.
std::unique_ptr<ui::Teaching> taught() {
  auto t = ui::Teaching::fromTrack(trackPath());
  for (const std::string r : {"left", "straight", "right"})
    for (int k = 0; k < 2; ++k) {
      t->beginDemo(r, 100 + static_cast<std::uint64_t>(k));
      sim::Demonstrator d(t->track(), t->course(r), static_cast<std::uint64_t>(k));
      d.begin();
      sim::Episode* e = t->demo();
      while (!e->done()) e->step(d.decide(e->observation(), e->stepIndex(), e->pose()));
      t->keepDemo();
    }
  return t;
}
}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QFile::remove(ui::MainWindow::recoveryPath());
  }

  void startsShowsTrackAndQuits() {
    ui::MainWindow w(ui::Teaching::fromTrack(trackPath()), {});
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
    QComboBox* course = w.findChild<QComboBox*>();
    QVERIFY(course);
    course->setCurrentIndex(0);
    w.practice();
    const core::RunRecord* run = w.teaching().currentRun();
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
    course->setCurrentIndex(3);
    w.practice();
    QTRY_VERIFY(!w.busy());
    w.resize(1400, 900);
    QTest::qWait(2500);  // playback
    const QString shot = QString::fromStdString(std::string(SCAFFOLD_BINARY_DIR) + "/workstation.png");
    QVERIFY(w.grab().save(shot));
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
