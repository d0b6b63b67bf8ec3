// The teaching toolbar's counter says the phase of the chosen course — what its next practice
// run and its feedback will be — with the practice runs on that course and in the session.
#include "ui/teaching_toolbar.h"

#include <QLabel>

#include "ui/recent_files.h"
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
    QCOMPARE(counter->text(), QString(" phase 1 · %1 practice runs here (%2 in all) ").arg(left).arg(all));
    QVERIFY2(counter->toolTip().contains("left turn region"), qPrintable(counter->toolTip()));
    w.setCourse(core::CourseId::full());
    QCOMPARE(counter->text(), QString(" phase 2 · %1 practice runs here (%2 in all) ").arg(practice(core::CourseId::full())).arg(all));
    // A new practice run counts on its course at once.
    w.setCourse(core::CourseId::region("left"));
    w.practice();
    QCOMPARE(counter->text(), QString(" phase 1 · %1 practice runs here (%2 in all) ").arg(left + 1).arg(all + 1));
  }
};

static uitest::Register<TeachingToolbarTest> registered_teaching_toolbar("teaching_toolbar");
#include "teaching_toolbar_test.moc"
