// The main window's session files (ui/main_window_files.cpp): opening another session, the
// example (as a copy, or taught in the window when no file has it), File > New from any
// folder, and the keyboard coming back to the window after a dialog.
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "core/session.h"
#include "ui/camera_panel.h"
#include "ui/evaluate_view.h"
#include "ui/history_dock.h"
#include "ui/playback_dock.h"
#include "ui/teaching_commands.h"
#include "ui/teleop_loop.h"
#include "ui/world_view.h"
#include "ui/recent_files.h"
#include "ui/run_presenter.h"
#include "ui/selection_view.h"
#include "ui_test.h"

using namespace scaffold;
using uitest::taught;
using uitest::trackPath;

namespace {
// Closes the window and answers the question it asks with Cancel; returns the question's text.
QString questionOnClose(ui::MainWindow& w) {
  QString asked;
  uitest::answerDialog([&asked](QWidget* top) {
    auto* box = qobject_cast<QMessageBox*>(top);
    if (!box) return false;
    asked = box->text();
    box->button(QMessageBox::Cancel)->click();
    return true;
  });
  w.close();
  return asked;
}
}  // namespace

class MainWindowFilesTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  // Another session: its own latest run from its start to its end, no rows of the previous
  // session's evaluations, the course it was taught on.
  void openingASessionStartsAfresh() {
    ui::MainWindow w(taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    QVERIFY(w.evaluateView()->start(0, 2, 1));
    w.evaluateView()->waitIdle();
    QTRY_COMPARE(w.evaluateView()->rows().size(), std::size_t{1});
    QVERIFY(w.showRunId(w.teaching().history().latestPractice()->id, 5));
    auto other = taught();
    other->practise(core::CourseId::region("right"), 77);
    const QString path = QDir::temp().filePath("scaffold_ui_other.json");
    core::saveSession(path.toStdString(), other->image());
    QVERIFY(w.openSession(path));
    const core::RunRecord* shown = w.presenter()->shownRun();
    QVERIFY(shown);
    QCOMPARE(shown->course, core::CourseId::region("right"));
    auto* playback = w.findChild<ui::PlaybackDock*>();
    QCOMPARE(playback->step(), static_cast<int>(shown->trace.size()) - 1);
    QCOMPARE(w.evaluateView()->rows().size(), std::size_t{0});
    QCOMPARE(w.findChild<QComboBox*>("CourseBox")->currentData().toString(), QString("right"));
  }

  // The message naming the run shown on opening goes when another run is chosen in the history.
  void choosingAnotherRunClearsTheOpeningMessage() {
    ui::MainWindow w(sim::Teaching::onTrack(trackPath()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto t = taught();
    t->practise(core::CourseId::region("straight"), 5);
    const QString path = QDir::temp().filePath("scaffold_ui_status.json");
    core::saveSession(path.toStdString(), t->image());
    QVERIFY(w.openSession(path));
    const int latest = w.teaching().history().latestPractice()->id;
    QVERIFY2(w.statusBar()->currentMessage().contains(QString("Practice run #%1 is shown").arg(latest)),
             qPrintable(w.statusBar()->currentMessage()));
    auto* history = w.findChild<ui::HistoryDock*>();
    emit history->runChosen(latest);  // the same run: the message still holds
    QVERIFY(!w.statusBar()->currentMessage().isEmpty());
    const int other = w.teaching().history().runs.front().id;
    QVERIFY(other != latest);
    emit history->runChosen(other);
    QCOMPARE(w.presenter()->shownRun()->id, other);
    QCOMPARE(w.statusBar()->currentMessage(), QString());
  }

  // Quitting with a demonstration not in the session says what would be lost by quitting and
  // how to keep it, while it is driven and once it has ended; Cancel keeps the window.
  void quittingWithAnUnkeptDemonstrationSaysHowToKeepIt() {
    ui::MainWindow w(taught(), {});
    uitest::activate(w);
    w.setCourse(core::CourseId::region("straight"));
    w.action(ui::Command::Demonstrate)->trigger();
    QVERIFY(w.commands()->demonstrating());
    QString asked = questionOnClose(w);
    QVERIFY2(asked.contains("The demonstration is still being driven: if you quit now, it is lost."), qPrintable(asked));
    QVERIFY2(asked.contains("choose Cancel, end it (Esc), then Keep (Ctrl+K)"), qPrintable(asked));
    QVERIFY(w.isVisible());
    // Any other command is refused with what to do first: end it, then keep or discard it.
    QCOMPARE(w.commands()->finishFirst(), QString("Finish the demonstration first (Esc ends it)."));
    for (int i = 0; i < 3; ++i) uitest::key(w.worldView(), Qt::Key_Up);
    QTRY_VERIFY(w.teleop()->episode() && w.teleop()->episode()->trace().size() >= 10);
    uitest::key(w.worldView(), Qt::Key_Escape);
    QTRY_VERIFY(w.commands()->demoPending());
    asked = questionOnClose(w);
    QVERIFY2(asked.contains("The demonstration has ended but has not been kept: if you quit now, it is lost."),
             qPrintable(asked));
    QVERIFY2(asked.contains("choose Cancel, then Keep (Ctrl+K)"), qPrintable(asked));
    QCOMPARE(w.commands()->finishFirst(), QString("Keep or discard the demonstration first."));
    QVERIFY(w.isVisible());
    QVERIFY(w.commands()->demoPending());  // still there to keep
  }

  // A session recovered after a crash is unsaved work until saved: "*" and "recovered" in the
  // title, Quit asks (and Cancel keeps the window and the recovery file), saving clears both.
  void aRecoveredSessionIsUnsavedWork() {
    ui::MainWindow w(taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QString rec = ui::MainWindow::recoveryPath();
    QDir().mkpath(QFileInfo(rec).path());
    core::saveSession(rec.toStdString(), w.teaching().image());
    w.markRecovered();
    QVERIFY(w.isWindowModified());
    QVERIFY2(w.windowTitle().contains("recovered session"), qPrintable(w.windowTitle()));
    QVERIFY2(w.statusBar()->currentMessage().contains("not saved yet"), qPrintable(w.statusBar()->currentMessage()));
    const QString asked = questionOnClose(w);
    QVERIFY2(asked.contains("unsaved changes"), qPrintable(asked));
    QVERIFY(w.isVisible());
    QVERIFY(QFile::exists(rec));
    const QString path = QDir::temp().filePath("scaffold_ui_recovered.json");
    QVERIFY(w.saveSessionTo(path));
    QVERIFY(!w.isWindowModified());
    QVERIFY(!QFile::exists(rec));
    QVERIFY(w.windowTitle().contains("scaffold_ui_recovered.json"));
    QVERIFY(!w.windowTitle().contains("(recovered)"));
    // Recovered work of a saved file keeps the file's name (Save goes back to it), said as
    // recovered: a newcomer's Ctrl+S after a crash had asked for a new name and left the file
    // behind.
    ui::MainWindow w2(taught(), path);
    w2.markRecovered();
    QVERIFY2(w2.windowTitle().contains("scaffold_ui_recovered.json (recovered)"), qPrintable(w2.windowTitle()));
    QVERIFY(w2.isWindowModified());
    w2.action(ui::Command::Save)->trigger();  // to the file, no question asked
    QVERIFY(!w2.isWindowModified());
    QVERIFY(!w2.windowTitle().contains("(recovered)"));
    QFile::remove(path);
  }

  // The recovery file holds the window's unsaved work and nothing else: undone back to what
  // was saved, it goes; another session opened (the old one discarded), it goes. A newcomer
  // who discarded a session and then crashed was offered the discarded one back.
  void theRecoveryFileIsOnlyTheUnsavedWorkOfTheSessionOpen() {
    ui::MainWindow w(taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QString rec = ui::MainWindow::recoveryPath();
    QFile::remove(rec);
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    QTRY_VERIFY(!w.busy());
    w.autosave();
    QVERIFY(QFile::exists(rec));
    QCOMPARE(core::loadSession(rec.toStdString()).history, w.teaching().history().runs);
    w.undoStack().undo();  // back to the session as it came
    QVERIFY(!w.isWindowModified());
    w.autosave();
    QVERIFY(!QFile::exists(rec));
    w.undoStack().redo();
    w.autosave();
    QVERIFY(QFile::exists(rec));
    auto other = taught();
    const QString path = QDir::temp().filePath(QString("scaffold_ui_rec_other_%1.json").arg(::getpid()));
    core::saveSession(path.toStdString(), other->image());
    QVERIFY(w.openSession(path));  // the practised session is discarded
    QVERIFY(!QFile::exists(rec));
    // A recovery file this window did not write (one it could not read at its start, or one a
    // person declined) is not its to remove.
    core::saveSession(rec.toStdString(), other->image());
    w.autosave();
    QVERIFY(QFile::exists(rec));
    QVERIFY(w.openSession(path));
    QVERIFY(QFile::exists(rec));
    QFile::remove(rec);
    QFile::remove(path);
  }

  // Ended from outside (SIGTERM, a logout), the window asks nothing: its unsaved work is in the
  // recovery file at once, which the next start offers back; with none, no recovery file.
  void endedFromOutsideTheUnsavedWorkIsKeptForRecovery() {
    const QString rec = ui::MainWindow::recoveryPath();
    QFile::remove(rec);
    ui::MainWindow clean(taught(), {});
    clean.endFromOutside("SIGTERM");
    QVERIFY(!QFile::exists(rec));
    ui::MainWindow w(taught(), "relative.json");  // as `scaffold relative.json` names it
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    QTRY_VERIFY(!w.busy());
    w.endFromOutside("SIGTERM");
    QVERIFY(QFile::exists(rec));
    QCOMPARE(core::loadSession(rec.toStdString()).history, w.teaching().history().runs);
    // Whose work it is, absolute: the next start may be in another folder, where the name
    // alone had named (and Save overwritten) another file.
    const QString key = ui::MainWindow::recoverySettingsKey(rec);
    QCOMPARE(QSettings().value(key + "/path").toString(), QDir::current().absoluteFilePath("relative.json"));
    QCOMPARE(QSettings().value(key + "/ended").toString(), QString("SIGTERM"));
    QFile::remove(rec);
    // Closed by the person (Discard), a signal before the process ends keeps nothing: the
    // discarded work had come back as recovered.
    ui::MainWindow gone(taught(), {});
    gone.setCourse(core::CourseId::region("straight"));
    gone.practice();
    QTRY_VERIFY(!gone.busy());
    uitest::answerDialog([](QWidget* d) {
      auto* box = qobject_cast<QMessageBox*>(d);
      return box && (box->button(QMessageBox::Discard)->click(), true);
    });
    gone.close();
    QVERIFY(gone.closedByPerson());
    gone.endFromOutside("SIGTERM");
    QVERIFY(!gone.endedFromOutside());
    QVERIFY(!QFile::exists(rec));
  }

  // Ended from outside while the quit question is up: the question's end (no button) decides
  // nothing. It had been taken for Save, which wrote over the session's file.
  void endedWhileAskedNothingIsSaved() {
    const QString path = QDir::temp().filePath(QString("scaffold_ui_asked_%1.json").arg(::getpid()));
    core::saveSession(path.toStdString(), taught()->image());
    const auto bytes = [&path] {
      QFile f(path);
      return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    const QByteArray before = bytes();
    ui::MainWindow w(sim::Teaching::open(path.toStdString()), path);
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    QTRY_VERIFY(!w.busy());
    uitest::answerDialog([&w](QWidget* d) {
      auto* box = qobject_cast<QMessageBox*>(d);
      if (!box) return false;
      w.endFromOutside("SIGTERM");
      box->done(QMessageBox::NoButton);  // as the event loop's end leaves it
      return true;
    });
    w.close();
    QVERIFY(w.endedFromOutside());
    QCOMPARE(bytes(), before);
    QVERIFY(QFile::exists(ui::MainWindow::recoveryPath()));  // the work is there instead
    QFile::remove(ui::MainWindow::recoveryPath());
    QFile::remove(path);
  }

  // Evaluations are saved with the session: one taken is unsaved work (the title's "*", Quit
  // asks), undoing teaching leaves it, and the saved session reopens with the same rows. A
  // result that arrives after another session was opened is not that session's.
  void evaluationsAreKeptWithTheSession() {
    ui::MainWindow w(taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setCourse(core::CourseId::region("straight"));
    w.practice();
    QTRY_VERIFY(!w.busy());
    QVERIFY(w.undoStack().canUndo());
    // A run made in the window carries when it was recorded (UTC), for studies of teaching.
    QCOMPARE(core::utcTimeProblem(w.teaching().history().runs.back().recorded_at), std::string());
    const QString path = QDir::temp().filePath(QString("scaffold_ui_evals_%1.json").arg(::getpid()));
    QVERIFY(w.saveSessionTo(path));
    QVERIFY(!w.isWindowModified());
    QVERIFY(w.evaluateView()->start(0, 2, 1));
    w.evaluateView()->waitIdle();
    QTRY_COMPARE(w.evaluateView()->rows().size(), std::size_t{1});
    QVERIFY(w.isWindowModified());
    const QString asked = questionOnClose(w);
    QVERIFY2(asked.contains("unsaved changes"), qPrintable(asked));
    w.undoStack().undo();  // the practice run goes; the measurement stays
    QCOMPARE(w.evaluateView()->rows().size(), std::size_t{1});
    w.undoStack().redo();
    const core::EvaluationRecord taken = w.evaluateView()->rows()[0];
    QCOMPARE(taken.policy, std::string("left"));
    QCOMPARE(taken.after_run, w.teaching().history().runs.back().id);
    QVERIFY(w.saveSessionTo(path));
    QVERIFY(!w.isWindowModified());
    QCOMPARE(core::loadSession(path.toStdString()).evaluations, w.teaching().evaluations());
    QVERIFY(w.openSession(path));
    QCOMPARE(w.evaluateView()->rows().size(), std::size_t{1});
    QVERIFY(w.evaluateView()->rows()[0] == taken);
    QVERIFY(!w.isWindowModified());
    w.evaluateView()->clearResults();
    QVERIFY(w.isWindowModified());  // clearing them is a change to save, too
    QVERIFY(w.saveSessionTo(path));
    QVERIFY(core::loadSession(path.toStdString()).evaluations.empty());
    // Another session opened while an evaluation runs: the result is dropped, with a word.
    QSignalSpy said(w.evaluateView(), &ui::EvaluateView::message);
    QVERIFY(w.evaluateView()->start(0, 20, 1));
    QVERIFY(w.openSession(path));
    w.evaluateView()->waitIdle();
    QTRY_VERIFY(!w.evaluateView()->running());
    QTRY_VERIFY(!said.isEmpty() && said.last().at(0).toString().contains("the session it measured was closed"));
    QCOMPARE(w.evaluateView()->rows().size(), std::size_t{0});
    QVERIFY(!w.isWindowModified());
    QFile::remove(path);
  }

  // File > Open example: a taught session as an untitled copy; saving asks for a new name,
  // and the saved session reopens as it was.
  void theExampleOpensAsACopy() {
    QVERIFY2(!ui::RecentFiles::examplePath().isEmpty(), "resources/sessions/example.json is missing: make example");
    ui::MainWindow w(sim::Teaching::onTrack(trackPath()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.action(ui::Command::OpenExample)->isEnabled());
    w.action(ui::Command::OpenExample)->trigger();
    const core::History& h = w.teaching().history();
    QVERIFY(std::count_if(h.runs.begin(), h.runs.end(), [](auto& r) { return r.kind == core::RunKind::Demo; }) >= 3);
    QVERIFY(std::any_of(h.runs.begin(), h.runs.end(), [](auto& r) { return !r.feedback.empty(); }));
    QVERIFY(h.latestPractice() && h.latestPractice()->feedback.empty());  // the newcomer's to correct
    QVERIFY2(w.windowTitle().contains("example (a copy)"), qPrintable(w.windowTitle()));
    QCOMPARE(w.presenter()->shownRun(), h.latestPractice());
    const QString path = QDir::temp().filePath("scaffold_ui_example_copy.json");
    QVERIFY(w.saveSessionTo(path));
    QVERIFY(w.windowTitle().contains("scaffold_ui_example_copy.json"));
    const auto runs = h.runs.size();
    QVERIFY(w.openSession(path));
    QCOMPARE(w.teaching().history().runs.size(), runs);
  }

  // The example file opened by name (the command line, Open, a recent file) is a copy too:
  // Save asks for a name, and the example's bytes stay as they were.
  void theExampleOpenedByNameIsACopy() {
    const QString example = ui::RecentFiles::examplePath();
    QVERIFY(!example.isEmpty());
    QFile f(example);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    f.close();
    ui::MainWindow w(sim::Teaching::open(example.toStdString()), example);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.windowTitle().contains("example (a copy)"), qPrintable(w.windowTitle()));
    QVERIFY(w.openSession(example, false));
    QVERIFY2(w.windowTitle().contains("example (a copy)"), qPrintable(w.windowTitle()));
    w.applyFeedback({10, 40, false, 1, 1});
    QTRY_VERIFY(w.isWindowModified());
    QTimer::singleShot(0, [] {  // Save asks where: the question is cancelled
      if (auto* d = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) d->reject();
    });
    w.action(ui::Command::Save)->trigger();
    QVERIFY(w.isWindowModified());  // not saved
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), bytes);
    f.close();
    QVERIFY(ui::RecentFiles::isExample(QDir(QFileInfo(example).absolutePath()).filePath("./example.json")));
    QVERIFY(!ui::RecentFiles::isExample(QString::fromStdString(trackPath())) && !ui::RecentFiles::isExample(QString()));
    // A copy of the build tree's resources elsewhere (a binary run from another folder finds
    // no example of its own) is the example too; a session of that name elsewhere is not.
    QTemporaryDir other;
    QVERIFY(QDir(other.path()).mkpath("resources/sessions") && QDir(other.path()).mkpath("mine"));
    QVERIFY(QFile::copy(example, other.filePath("resources/sessions/example.json")));
    QVERIFY(QFile::copy(example, other.filePath("mine/example.json")));
    QVERIFY(ui::RecentFiles::isExample(other.filePath("resources/sessions/example.json")));
    QVERIFY(!ui::RecentFiles::isExample(other.filePath("mine/example.json")));
    // A hard link to it is the example by another name.
    const QString hard = QDir(QFileInfo(example).absolutePath()).filePath("hard-link-test.json");
    QFile::remove(hard);
    QCOMPARE(::link(QFile::encodeName(example).constData(), QFile::encodeName(hard).constData()), 0);
    const bool linked = ui::RecentFiles::isExample(hard);
    QFile::remove(hard);
    QVERIFY(linked);
    // Nor is it written when Save As is given its name: the window says so, and keeps the session.
    QString warned;
    uitest::answerDialog([&warned](QWidget* top) {
      auto* box = qobject_cast<QMessageBox*>(top);
      if (!box) return false;
      warned = box->text();
      box->accept();
      return true;
    });
    QVERIFY(!w.saveSessionTo(example));
    QVERIFY2(warned.contains("is the example session Scaffold ships"), qPrintable(warned));
    QVERIFY(w.isWindowModified());
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), bytes);
    f.close();
  }

  // With no example file beside the binary (a copy of it run from elsewhere), Open example
  // still opens it: the same session, taught in the window by the same teacher and seed.
  void theExampleIsMadeWhenNoFileHasIt() {
    ui::MainWindow w(sim::Teaching::onTrack(trackPath()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.action(ui::Command::OpenExample)->isEnabled());
    QVERIFY(w.openExample(QString()));
    const core::Session made = w.teaching().image();
    const core::Session built = core::loadSession(ui::RecentFiles::examplePath().toStdString());
    QCOMPARE(made.history.size(), built.history.size());
    QCOMPARE(w.teaching().learner().totalPoints(), core::learnerOf(built).totalPoints());
    QCOMPARE(QString::fromStdString(core::sessionToText(made)), QString::fromStdString(core::sessionToText(built)));
    QVERIFY2(w.windowTitle().contains("example (a copy)"), qPrintable(w.windowTitle()));
  }

  // File > New from a folder other than the repository's: the new session is on the track of
  // the one before (the example names its track by a relative file name), with no file to
  // open and so nothing to fail.
  void newStartsOnTheSameTrackFromAnyFolder() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // The analysis views show the example's run; after New they show none.
    w.dock("camera")->raise();
    QVERIFY(w.showRunId(w.teaching().history().latestPractice()->id, 20));
    QTRY_VERIFY(w.cameraPanel()->shownObservation().has_value());
    const auto stepsSelected = [&w] {
      int n = 0;
      for (int j = 0; j < w.teaching().learner().datasetCount(); ++j) n += w.selectionView()->count(j);
      return n;
    };
    QVERIFY(stepsSelected() > 0);
    const nlohmann::json track = w.teaching().arena().track().json();
    const QString before = QDir::currentPath();
    QVERIFY(QDir::setCurrent(QDir::tempPath()));
    // A warning, if one comes up, is read and closed (the watcher ends with the test).
    QString warned;
    QTimer watch;
    connect(&watch, &QTimer::timeout, [&] {
      for (QWidget* top : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(top); box && box->isVisible()) warned = box->text(), box->close();
    });
    watch.start(100);
    w.action(ui::Command::New)->trigger();
    QDir::setCurrent(before);
    QVERIFY2(warned.isEmpty(), qPrintable(warned));
    QCOMPARE(w.teaching().history().runs.size(), std::size_t{0});  // the undo stack was clean: no question
    QVERIFY(w.teaching().arena().track().json() == track);
    QCOMPARE(stepsSelected(), 0);
    QVERIFY(!w.cameraPanel()->shownObservation().has_value());
    // With no run at all, exporting a video says how to make one.
    w.action(ui::Command::ExportVideo)->trigger();
    QVERIFY2(w.statusBar()->currentMessage().startsWith("No run to export yet: demonstrate (Ctrl+D)"),
             qPrintable(w.statusBar()->currentMessage()));
  }

  // With no window manager to give it back (as here, under Xvfb), the keyboard focus went
  // nowhere when a modal dialog closed, so the next keys (arrows, Ctrl+P) did nothing. The
  // window takes it back when a dialog stops blocking it.
  // An untitled session is offered the same file name by Save and by Save As (Save As had
  // offered none).
  void saveAndSaveAsOfferTheSameNameToANewSession() {
    ui::MainWindow w(sim::Teaching::onTrack(trackPath()), {});
    for (const ui::Command c : {ui::Command::Save, ui::Command::SaveAs}) {
      QString offered = "(no question)";
      uitest::answerDialog([&offered](QWidget* d) {
        auto* f = qobject_cast<QFileDialog*>(d);
        if (!f) return false;
        if (auto* edit = f->findChild<QLineEdit*>("fileNameEdit")) offered = edit->text();
        QMetaObject::invokeMethod(f, "reject", Qt::QueuedConnection);
        return true;
      });
      w.action(c)->trigger();
      QCOMPARE(offered, QString("session.json"));
    }
  }

  void theWindowHasTheKeysAgainAfterADialog() {
    ui::MainWindow w(sim::Teaching::onTrack(trackPath()), {});
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QTimer::singleShot(300, [] {
      if (QWidget* m = QApplication::activeModalWidget()) m->close();
    });
    QMessageBox::information(&w, "A dialog", "Closed by the test.");
    QTRY_VERIFY(QApplication::activeWindow() == &w);
    QTRY_VERIFY(w.isActiveWindow());
  }
};

static uitest::Register<MainWindowFilesTest> registered_main_window_files("main_window_files");
#include "main_window_files_test.moc"
