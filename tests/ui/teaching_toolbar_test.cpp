// The teaching toolbar's counter says the phase of the chosen course — what its next practice
// run and its feedback will be — with the practice runs on that course and in the session.
#include "ui/teaching_toolbar.h"

#include <QAbstractItemView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QStatusBar>

#include "ui/recent_files.h"
#include "ui/teaching_commands.h"
#include "ui/world_view.h"
#include "ui_test.h"

using namespace scaffold;

class TeachingToolbarTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  // The example has reached phase 2 (its last runs are on the full track); on a region the
  // counter still says phase 1, as the course box's tooltip does.
  void theCounterFollowsTheCourse() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const core::History& h = w.teaching().history();
    QCOMPARE(h.phase, 2);
    const auto practice = [&](const core::CourseId& c) {
      return std::count_if(h.runs.begin(), h.runs.end(), [&](const auto& r) { return r.kind == core::RunKind::Practice && r.course == c; });
    };
    const auto all = std::count_if(h.runs.begin(), h.runs.end(), [](const auto& r) { return r.kind == core::RunKind::Practice; });
    const QLabel* counter = w.toolbar()->findChild<QLabel*>("PhaseCounter");
    QVERIFY(counter);
    w.setCourse(core::CourseId::region("left"));
    const auto left = practice(core::CourseId::region("left"));
    QVERIFY(left > 0 && left < all);
    QCOMPARE(counter->text(), QString(" phase 1 · practice %1 here, %2 in all ").arg(left).arg(all));
    QVERIFY2(counter->toolTip().contains("left turn region"), qPrintable(counter->toolTip()));
    // The course entries are alike: none says a phase (the counter beside says the chosen one's;
    // only the full track's entry said it).
    const auto* box = w.toolbar()->findChild<QComboBox*>("CourseBox");
    QVERIFY(box);
    QStringList entries;
    for (int i = 0; i < box->count(); ++i) entries << box->itemText(i);
    QCOMPARE(entries, (QStringList{"left turn region", "straight region", "right turn region", "full track"}));
    w.setCourse(core::CourseId::full());
    QCOMPARE(counter->text(), QString(" phase 2 · practice %1 here, %2 in all ").arg(practice(core::CourseId::full())).arg(all));
    // A new practice run counts on its course at once.
    w.setCourse(core::CourseId::region("left"));
    w.practice();
    QCOMPARE(counter->text(), QString(" phase 1 · practice %1 here, %2 in all ").arg(left + 1).arg(all + 1));
  }

  // The course chosen is tinted on the track, from the start of a new session: where the next
  // demonstration or practice run goes (none was, until a run on it was shown).
  void theChosenCourseIsTintedOnTheTrack() {
    ui::MainWindow w(sim::Teaching::onTrack(uitest::trackPath()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCOMPARE(w.worldView()->scene().highlight_region, std::string("left"));
    w.setCourse(core::CourseId::region("right"));
    QCOMPARE(w.worldView()->scene().highlight_region, std::string("right"));
    w.setCourse(core::CourseId::full());
    QCOMPARE(w.worldView()->scene().highlight_region, std::string());
  }

  // The course list opens below the box whichever entry is chosen, so each entry is always in
  // the same place (the style's popup was laid over the box, the chosen entry under the pointer).
  void theCourseListOpensBelowTheBox() {
    ui::MainWindow w(sim::Teaching::onTrack(uitest::trackPath()), {});
    w.resize(900, 600);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* box = w.findChild<QComboBox*>("CourseBox");
    QVERIFY(box);
    std::vector<int> tops;
    for (int i : {0, 2, 3}) {
      box->setCurrentIndex(i);
      box->showPopup();
      QWidget* popup = box->view()->window();
      QTRY_VERIFY(popup->isVisible());
      const int bottom = box->mapToGlobal(QPoint(0, box->height())).y();
      QVERIFY2(popup->geometry().top() >= bottom - 1, qPrintable(QString("%1 < %2").arg(popup->geometry().top()).arg(bottom)));
      tops.push_back(box->view()->mapToGlobal(box->view()->visualRect(box->model()->index(1, 0)).topLeft()).y());
      box->hidePopup();
      QTRY_VERIFY(!popup->isVisible());
    }
    QCOMPARE(tops[0], tops[1]);
    QCOMPARE(tops[1], tops[2]);
  }

  // The course cannot change under a demonstration: the box is off until it is kept,
  // discarded or cancelled (it had kept the arrow keys, and said another course than the bar).
  void theCourseStaysWhileADemonstrationIsDriven() {
    ui::MainWindow w(uitest::taught(), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* box = w.findChild<QComboBox*>("CourseBox");
    QVERIFY(box && box->isEnabled());
    w.action(ui::Command::Demonstrate)->trigger();
    QTRY_VERIFY(w.commands()->demonstrating());
    QVERIFY(!box->isEnabled());
    uitest::key(w.worldView(), Qt::Key_Escape);  // before the first key: cancelled
    QTRY_VERIFY(!w.commands()->demonstrating());
    QVERIFY(box->isEnabled());
  }

  // The toolbars take one row when both fit, two when not, and this is judged again when the
  // counter grows: a wider count in a window that just held both one row used to push the
  // view toolbar's last tools behind a "»" button.
  void aWiderCounterTakesASecondRow() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* view = w.findChild<QToolBar*>("ViewToolbar");
    QVERIFY(view);
    // A window exactly as wide as both bars with the session's counts: one row.
    w.resize(w.toolbar()->sizeHint().width() + view->sizeHint().width() + 8, w.height());
    QTRY_VERIFY(!w.toolBarBreak(view));
    // The counts of a long session (counted as the window counts a history): a wider counter.
    const int before = w.toolbar()->sizeHint().width();
    core::History many;
    for (int i = 0; i < 12345; ++i) {
      core::RunRecord r;
      r.kind = core::RunKind::Practice;
      r.course = w.toolbar()->course();
      many.runs.push_back(r);
    }
    w.toolbar()->showCounts(many);
    QTRY_VERIFY(w.toolbar()->sizeHint().width() > before);
    QTRY_VERIFY(w.toolBarBreak(view));
    w.toolbar()->showCounts(w.teaching().history());
    QTRY_VERIFY(!w.toolBarBreak(view));
  }

  // A support-map speed typed and entered gives the keyboard back to the world view (left in
  // the box, Ctrl+Z and Ctrl+E went to its text); the status line gives the speed as the box does.
  void anEnteredSupportSpeedGivesTheKeysBack() {
    ui::MainWindow w(sim::Teaching::open(ui::RecentFiles::examplePath().toStdString()), {});
    uitest::activate(w);
    w.action(ui::Command::SupportMap)->setChecked(true);
    auto* box = w.findChild<QDoubleSpinBox*>("SupportSpeed");
    QVERIFY(box);
    box->setFocus();
    QTRY_VERIFY(box->hasFocus());
    box->selectAll();
    QTest::keyClicks(box, "0.63");
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(box->value(), 0.63);
    QTRY_VERIFY(w.worldView()->hasFocus());
    QTRY_VERIFY2(w.statusBar()->currentMessage().startsWith("Support map at 0.63 m/s"), qPrintable(w.statusBar()->currentMessage()));
    // The next window (the next start) keeps the speed chosen, as it keeps the other view
    // choices (it went back to 1.00 m/s).
    ui::MainWindow next(uitest::taught(), {});
    QCOMPARE(next.findChild<QDoubleSpinBox*>("SupportSpeed")->value(), 0.63);
  }
};

static uitest::Register<TeachingToolbarTest> registered_teaching_toolbar("teaching_toolbar");
#include "teaching_toolbar_test.moc"
