// The teacher's suggestions in the Feedback dock: they are for the latest practice run only,
// and when that run failed where the feedback before it was given, earlier than the runs before
// had got, the teacher says to take that feedback back (sim::feedbackToTakeBack).
#include <QListWidget>
#include <QPushButton>
#include <QStatusBar>
#include <QUndoStack>

#include "sim/suggestions.h"
#include "sim/teaching.h"
#include "ui/feedback_dock.h"
#include "ui/run_presenter.h"
#include "ui/wording.h"
#include "ui_test.h"

using namespace scaffold;

namespace {
// The practice run `r` as another run: id `id`, cut after step `last` with `outcome`.
core::RunRecord copyOf(const core::RunRecord& r, int id, std::size_t last, core::Outcome outcome) {
  core::RunRecord c = r;
  c.id = id;
  c.trace.resize(std::min(last + 1, r.trace.size()));
  c.outcome = outcome;
  c.feedback.clear();
  return c;
}
}  // namespace

class RunPresenterSuggestionsTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { uitest::freshSettings(); }

  void suggestionsAreForTheLatestPracticeRun() {
    ui::MainWindow w(uitest::taught(), {});
    uitest::activate(w);
    w.practice();
    const int first = w.teaching().history().latestPractice()->id;
    w.practice();
    QVERIFY(w.showRunId(first));
    w.presenter()->suggest();
    QVERIFY(w.presenter()->suggestions().empty());
    QCOMPARE(w.feedbackDock()->suggestionCount(), 0);
    QVERIFY(!w.presenter()->useSuggestion(0));
  }

  // Five full-track runs that got as far as one real run, a sixth answered on a stretch a third
  // of the way, then a seventh that left the track in that stretch: Suggest feedback says to
  // take the sixth run's feedback back. A seventh that got as far as the others says nothing.
  void feedbackThatBrokeWhatWorkedIsNamed() {
    for (const bool broken : {true, false}) {
      auto t = uitest::taught();
      const core::RunRecord r = t->practise(core::CourseId::full(), 11);
      const std::size_t a = r.trace.size() / 3;
      QVERIFY(r.trace.back().progress - r.trace[a + 15].progress > 4);  // more than 5 % of the 64 m course
      sim::TeachingState s = t->state();
      s.history.runs.pop_back();
      int id = s.history.next_id;
      for (int i = 0; i < 6; ++i) s.history.runs.push_back(copyOf(r, id++, r.trace.size(), r.outcome));
      s.history.runs.back().feedback.push_back({{static_cast<int>(a), static_cast<int>(a) + 29, false, 0, 0}, {}, false, ""});
      s.history.runs.push_back(copyOf(r, id++, broken ? a + 15 : r.trace.size(), core::Outcome::OffTrack));
      s.history.next_id = id;
      t->restore(std::move(s));
      ui::MainWindow w(std::move(t), {});
      uitest::activate(w);
      QCOMPARE(w.presenter()->shownRun()->id, id - 1);
      w.presenter()->suggest();
      const QString warning = w.feedbackDock()->warningText();
      const QString named = QString("The feedback on run #%1 may have broken what worked").arg(id - 2);
      QVERIFY2(warning.contains(named) == broken, qPrintable(warning));
      if (!broken) continue;
      // Its button takes the feedback back, as one step Undo can take back too: Undo had been
      // the advice, and an opened session has nothing to undo.
      QVERIFY(!w.undoStack().canUndo());
      auto* button = w.feedbackDock()->findChild<QPushButton*>("TakeBackButton");
      QVERIFY(button && button->isVisible());
      QCOMPARE(button->text(), QString("Take back the feedback on #%1").arg(id - 2));
      button->click();
      w.waitIdle();
      QVERIFY(w.teaching().history().find(id - 2)->feedback.empty());
      QVERIFY(w.teaching().history().find(id - 1));  // the run that showed it stays
      QVERIFY2(w.statusBar()->currentMessage().startsWith(QString("Took back the feedback on run #%1").arg(id - 2)),
               qPrintable(w.statusBar()->currentMessage()));
      QCOMPARE(w.feedbackDock()->warningText(), QString());  // the suggestions made with it are gone
      w.presenter()->suggest();
      QCOMPARE(w.feedbackDock()->warningText(), QString());
      QVERIFY(w.undoStack().canUndo());
      w.undoStack().undo();
      QCOMPARE(w.teaching().history().find(id - 2)->feedback.size(), 1u);
    }
  }

  // A suggestion on steps that already have feedback the person gave says what they have; one
  // on other steps, and one applied as suggested (marked applied), say nothing of it.
  void aSuggestionOnAnsweredStepsSaysWhatTheyHave() {
    auto t = uitest::taught();
    t->practise(core::CourseId::full(), 11);
    sim::TeachingState s = t->state();
    core::RunRecord& run = s.history.runs.back();
    const sim::Teacher teacher(t->arena().track());
    // What the window suggests: the teacher's critique of the run as driven.
    const std::vector<sim::Suggestion> said = sim::suggestFeedback(teacher, t->arena().track(), t->view(run));
    QVERIFY(!said.empty());
    const core::FeedbackItem first = said.front().item;
    // Credit, or an advice-operator, on the first suggestion's first steps: not the suggestion.
    core::FeedbackItem given = first;
    given.last = std::min(first.last, first.first + 3);
    given.credit = !first.credit, given.op = first.credit ? 0 : -1, given.param = first.credit ? 0 : -1;
    run.feedback.push_back({given, {}, false, ""});
    t->restore(std::move(s));
    ui::MainWindow w(std::move(t), {});
    uitest::activate(w);
    w.presenter()->suggest();
    auto* list = w.feedbackDock()->findChild<QListWidget*>("SuggestionList");
    QVERIFY(list && list->count() == static_cast<int>(said.size()));
    const QString expected = QString("(steps\u00a0%1–\u2060%2 already have: %3)").arg(given.first).arg(given.last).arg(ui::itemText(given));
    QVERIFY2(list->item(0)->text().endsWith("\n" + expected), qPrintable(list->item(0)->text()));
    for (int i = 1; i < list->count(); ++i) {
      const core::FeedbackItem& o = said[static_cast<std::size_t>(i)].item;
      const bool shares = o.first <= given.last && given.first <= o.last;
      QCOMPARE(list->item(i)->text().contains("already have"), shares);
    }
  }
};

static uitest::Register<RunPresenterSuggestionsTest> registered_run_presenter_suggestions("run_presenter_suggestions");
#include "run_presenter_suggestions_test.moc"
