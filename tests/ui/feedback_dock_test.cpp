// The feedback palette: a neutral start, operators picked by id and name, every operator with
// its paper name and a tooltip of its effect with the session's amounts, the segment's words,
// Apply's hint, and the row beside Apply for more segment buttons.
#include "ui/feedback_dock.h"

#include <QAbstractItemView>
#include <QTest>
#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>

#include "ui/wording.h"
#include "ui_test.h"

using namespace scaffold;

namespace {
QString toolTipOf(QComboBox* box, int data) { return box->itemData(box->findData(data), Qt::ToolTipRole).toString(); }
}  // namespace

class FeedbackDockTest : public QObject {
  Q_OBJECT
 private slots:
  // In the dock of a 900x600 window (about 245 x 265 px), Suggest feedback is in sight at the
  // first start, unscrolled: it was below the fold, under the palette's guiding texts.
  void suggestFeedbackIsInSightInAShortDock() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    dock.showNoSelection({});
    dock.resize(245, 265);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QApplication::processEvents();
    auto* scroll = dock.findChild<QScrollArea*>();
    auto* ask = dock.findChild<QPushButton*>("SuggestButton");
    QVERIFY(scroll && ask);
    QCOMPARE(scroll->verticalScrollBar()->value(), 0);
    const QRect at(ask->mapTo(scroll->viewport(), QPoint(0, 0)), ask->size());
    QVERIFY2(scroll->viewport()->rect().contains(at),
             qPrintable(QString("button at %1..%2 of %3").arg(at.top()).arg(at.bottom()).arg(scroll->viewport()->height())));
  }

  void startsWithNoCorrectionChosen() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    QCOMPARE(dock.operatorId(), ui::FeedbackDock::kNoChoice);
    QVERIFY(!dock.item(3, 9).has_value());
    QVERIFY(!dock.applyEnabled());
    QVERIFY(dock.findChild<QComboBox*>("OperatorBox")->currentText().contains("choose"));
    // The invitation to choose is there only while a correction can be chosen (not while a
    // demonstration is driven, when the dock's first line says the palette is for practice runs).
    auto* effect = dock.findChild<QLabel*>("EffectText");
    QVERIFY(effect->text().startsWith("Credit says the segment was driven well"));
    dock.setPaletteEnabled(false);
    QCOMPARE(effect->text(), QString());
    dock.setPaletteEnabled(true);
    QVERIFY(effect->text().startsWith("Credit says the segment was driven well"));
  }

  void operatorsArePickedByIdAndName() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    QVERIFY(dock.setOperator(8, "tighten"));
    QVERIFY(*dock.item(3, 9) == (core::FeedbackItem{3, 9, false, 8, core::parameterIndex(8, "tighten")}));
    // An operator without a parameter is no correction yet: none is filled in for the person.
    QVERIFY(dock.setOperator(3));
    QVERIFY(!dock.item(0, 1).has_value());
    auto* params = dock.findChild<QComboBox*>("ParameterBox");
    QCOMPARE(params->currentText(), QString("— choose —"));
    QCOMPARE(dock.findChild<QLabel*>("EffectText")->text(),
             QString("Modify speed, fractional (tr): slower or faster, or stop. Choose a parameter."));
    params->setCurrentIndex(params->findData(1));
    QVERIFY(*dock.item(0, 1) == (core::FeedbackItem{0, 1, false, 3, 1}));
    QVERIFY(dock.findChild<QLabel*>("EffectText")->text().startsWith("inc: "));
    QVERIFY(dock.setOperator(-1));
    QVERIFY(dock.item(0, 1)->credit);
    QVERIFY(!dock.setOperator(9));
    QVERIFY(!dock.setOperator(3, "sideways"));
    QVERIFY(dock.item(0, 1)->credit);  // a refused choice changes nothing
    QVERIFY(dock.setOperator(ui::FeedbackDock::kNoChoice));
    QVERIFY(!dock.item(0, 1).has_value());
  }

  void everyOperatorSaysWhatItDoes() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    auto* ops = dock.findChild<QComboBox*>("OperatorBox");
    auto* params = dock.findChild<QComboBox*>("ParameterBox");
    for (const auto& o : core::operatorTable()) {
      const int row = ops->findData(o.id);
      QVERIFY(row >= 0);
      QVERIFY(ops->itemText(row).contains(QString::fromStdString(o.name)));  // the paper's name
      QCOMPARE(toolTipOf(ops, o.id), ui::operatorToolTip(o.id, {}));
      QVERIFY(!ops->itemData(row, ui::FeedbackDock::kPurposeRole).toString().isEmpty());  // plain words
    }
    // The open list of corrections says what each offers, the box keeps the paper's name.
    QCOMPARE(ops->itemData(ops->findData(7), ui::FeedbackDock::kPurposeRole).toString(), QString("a wider or a tighter turn"));
    QCOMPARE(ops->itemData(ops->findData(0), ui::FeedbackDock::kPurposeRole).toString(), QString("steer right or left"));
    QCOMPARE(ui::operatorPurpose(9), QString());
    QVERIFY(toolTipOf(ops, 7).contains("tighten: ω × 1.25, v × 0.75 — a tighter turn, and slower"));
    QVERIFY(dock.setOperator(7, "tighten"));
    // The open list says what each parameter asks, in plain words; the box keeps the name.
    QCOMPARE(params->currentText(), QString("tighten"));
    QCOMPARE(params->itemData(params->currentIndex(), ui::FeedbackDock::kPurposeRole).toString(), QString("a tighter turn, and slower"));
    QVERIFY(dock.setOperator(3, "inc"));
    QCOMPARE(params->itemData(params->currentIndex(), ui::FeedbackDock::kPurposeRole).toString(), QString("faster"));
    QVERIFY(dock.setOperator(7, "tighten"));
    QCOMPARE(dock.findChild<QLabel*>("EffectText")->text(), QString("tighten: ω × 1.25, v × 0.75 — a tighter turn, and slower"));
    QCOMPARE(params->itemData(params->findData(core::parameterIndex(7, "loosen")), Qt::ToolTipRole).toString(),
             QString("loosen: ω × 0.75, v × 1.25 — a wider turn, and faster"));
    // A session with other amounts: the texts follow, the choice stays.
    core::OperatorAmounts big;
    big.fraction = 0.5;
    dock.setAmounts(big);
    QCOMPARE(dock.operatorId(), 7);
    QCOMPARE(dock.findChild<QLabel*>("EffectText")->text(), QString("tighten: ω × 1.5, v × 0.5 — a tighter turn, and slower"));
    QVERIFY(toolTipOf(ops, 7).contains("ω × 1.5, v × 0.5"));
  }

  void theSegmentInWords() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    core::RunRecord r;
    r.trace.resize(10);
    for (int i = 0; i < 10; ++i) r.trace[static_cast<std::size_t>(i)].t = i / 30.0;
    dock.showSegment(r, 4, 4, nullptr, {"left"});
    QCOMPARE(dock.segmentText(), QString("Step 4 (t = 0.13 s), predicted by: left"));  // not "Steps 4–4 (1 step, ..."
    dock.showSegment(r, 2, 4, nullptr, {"left", "left.feedback"});
    QVERIFY(dock.segmentText().contains("(3 steps,"));
    QVERIFY(dock.segmentText().endsWith("predicted by: left, left.feedback"));
    // The preview: executed against corrected means; credit corrects nothing, so only the first.
    r.full_trace = true;
    sim::CorrectionPreview p;
    p.executed_mean << 1.0, 0.5;
    p.corrected_mean << 0.75, 0.6;
    auto* preview = dock.findChild<QLabel*>("PreviewText");
    QVERIFY(preview);
    QVERIFY(dock.setOperator(7, "tighten"));
    dock.showSegment(r, 2, 4, &p, {"left"});
    QVERIFY2(preview->text().contains("Corrected mean v 0.75 m/s, ω 0.60 rad/s"), qPrintable(preview->text()));
    QVERIFY(dock.setOperator(-1));
    dock.showSegment(r, 2, 4, &p, {"left"});
    QCOMPARE(preview->text(), QString("Executed mean v 1.00 m/s, ω 0.50 rad/s (credit adds these as driven)"));
    dock.setApply(false, "Select a segment of the path first (drag along it).");
    QCOMPARE(dock.applyHint(), QString("Select a segment of the path first (drag along it)."));
  }

  // Buttons that act on the selected segment sit in Apply's row, after it.
  void roomBesideApply() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    auto* more = new QPushButton("Demonstrate from here");
    dock.addSegmentAction(more);
    dock.resize(420, 700);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    auto* apply = dock.findChild<QPushButton*>("ApplyButton");
    QCOMPARE(more->parentWidget(), apply->parentWidget());
    QCOMPARE(more->geometry().center().y(), apply->geometry().center().y());
    QVERIFY(more->geometry().left() > apply->geometry().right());
  }

  // In a dock too short for its contents, scrolled away, Apply comes into view when it can be
  // pressed.
  void applyScrollsIntoViewWhenItBecomesAvailable() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    dock.resize(300, 110);  // Apply, under the segment's line and the two lists, out of sight
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    auto* scroll = qobject_cast<QScrollArea*>(dock.widget());
    QVERIFY(scroll);
    QTRY_VERIFY(scroll->verticalScrollBar()->maximum() > 0);
    auto* apply = dock.findChild<QPushButton*>("ApplyButton");
    auto shown = [&] {
      const QRect r(apply->mapTo(scroll->viewport(), QPoint(0, 0)), apply->size());
      return scroll->viewport()->rect().contains(r);
    };
    scroll->verticalScrollBar()->setValue(0);
    QTRY_VERIFY(!shown());
    QVERIFY(dock.setOperator(3, "inc"));
    dock.setApply(true, "Return applies it to steps 1–9.");
    QTRY_VERIFY(shown());
    // Already available: a later hint does not move the view.
    scroll->verticalScrollBar()->setValue(0);
    dock.setApply(true, "Return applies it to steps 1–8.");
    QTest::qWait(50);
    QCOMPARE(scroll->verticalScrollBar()->value(), 0);
  }

  // In a dock of about the size it has in a 900x600 window, Apply is in sight with a segment
  // selected and a correction chosen, its preview shown, without scrolling; it comes right
  // under the choice, before the texts that grow with it (the effect, the preview's numbers),
  // where a short dock squeezed it out of sight or clipped it.
  void applyIsInSightInA900x600Window() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    dock.resize(225, 265);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    core::RunRecord r;
    r.full_trace = true;
    r.trace.resize(200);
    for (int i = 0; i < 200; ++i) r.trace[static_cast<std::size_t>(i)].t = i / 30.0;
    sim::CorrectionPreview p;
    p.executed_mean << 1.0, 0.5;
    p.corrected_mean << 0.75, 0.6;
    QVERIFY(dock.setOperator(7, "tighten"));
    dock.showSegment(r, 43, 191, &p, {"right", "right.feedback", "straight", "left"});
    dock.setApply(true, "Return applies it to steps 43–191.");
    auto* scroll = qobject_cast<QScrollArea*>(dock.widget());
    scroll->verticalScrollBar()->setValue(0);
    QTest::qWait(50);
    auto* apply = dock.findChild<QPushButton*>("ApplyButton");
    const QRect at(apply->mapTo(scroll->viewport(), QPoint(0, 0)), apply->size());
    const auto* preview = dock.findChild<QLabel*>("PreviewText");
    QVERIFY(preview && preview->isVisible());
    QVERIFY(apply->mapTo(scroll->widget(), QPoint(0, apply->height())).y() <= preview->mapTo(scroll->widget(), QPoint(0, 0)).y());
    QVERIFY2(scroll->viewport()->rect().contains(at), qPrintable(QString("Apply at y %1-%2 of %3").arg(at.top()).arg(at.bottom()).arg(scroll->viewport()->height())));
  }

  // The person choosing in the Correction list: the dock does not scroll from under the
  // pointer when Apply becomes available (Return applies; the hint says so).
  void theDockDoesNotMoveUnderAPersonChoosingACorrection() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    dock.resize(300, 160);
    dock.show();
    dock.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&dock));
    auto* scroll = qobject_cast<QScrollArea*>(dock.widget());
    QTRY_VERIFY(scroll->verticalScrollBar()->maximum() > 0);
    auto* op = dock.findChild<QComboBox*>("OperatorBox");
    op->setFocus();
    QTRY_VERIFY(op->hasFocus());
    scroll->verticalScrollBar()->setValue(0);
    QVERIFY(dock.setOperator(3, "inc"));
    dock.setApply(true, "Return applies it to steps 1–9.");
    QTest::qWait(50);
    QCOMPARE(scroll->verticalScrollBar()->value(), 0);
  }

  // Selecting a segment (a shorter text than "No segment selected: ...") leaves the palette and
  // the suggestions where they were, at any width: they no longer jumped up under the pointer.
  void selectingASegmentMovesNothingBelowIt() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    core::RunRecord r;
    r.trace.resize(600);
    for (int i = 0; i < 600; ++i) r.trace[static_cast<std::size_t>(i)].t = i / 30.0;
    auto* button = dock.findChild<QPushButton*>("SuggestButton");
    for (int width : {340, 300, 260}) {
      dock.resize(width, 500);
      dock.showNoSelection({});
      QTest::qWait(50);
      const int y = button->mapTo(&dock, QPoint(0, 0)).y();
      dock.showSegment(r, 331, 581, nullptr, {"left", "straight"});
      QTest::qWait(50);
      QCOMPARE(button->mapTo(&dock, QPoint(0, 0)).y(), y);
    }
  }

  // At any width of a short dock each suggestion's row is as tall as its text wrapped at the
  // width the row draws it: the view's own measure wrapped at the viewport's width and then drew
  // in a row narrower by its margins, so at some widths the last line was cut with "…".
  void everySuggestionShowsItsWholeText() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    dock.resize(300, 260);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    std::vector<ui::FeedbackDock::SuggestionRow> rows;
    rows.push_back({core::FeedbackItem{716, 746, false, 7, 0}, "left the track on the outside of a right turn", false, {}});
    rows.push_back({core::FeedbackItem{510, 539, false, 7, 0},
                    "came close to the outside border of a left turn (the robot's edge 0.11 m from it)", false, {}});
    dock.showSuggestions(rows, "Suggestions for run #28, most important first:");
    auto* list = dock.findChild<QListWidget*>("SuggestionList");
    QTRY_VERIFY(list->isVisible());
    const QFontMetrics fm = list->fontMetrics();
    for (int width = 300; width >= 200; width -= 4) {
      dock.resize(width, 260);
      QTest::qWait(30);
      for (int i = 0; i < list->count(); ++i) {
        const QRect r = list->visualItemRect(list->item(i));
        // The delegate draws the text inside the row less its margins (3-4 px a side).
        const int need = fm.boundingRect(QRect(0, 0, r.width() - 8, 10000), Qt::TextWordWrap, list->item(i)->text()).height();
        QVERIFY2(r.height() >= need,
                 qPrintable(QString("dock %1 px wide, row %2: %3 px for %4 px of text").arg(width).arg(i).arg(r.height()).arg(need)));
      }
    }
  }

  // A suggestion says what it asks in plain words first; the paper's operator, by which the
  // operator list names it, follows in brackets ("7 Adjust turn, …" first had read as jargon
  // to a newcomer). Its tooltip names the operator and the amounts.
  void aSuggestionSaysWhatItAsksFirst() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    std::vector<ui::FeedbackDock::SuggestionRow> rows;
    rows.push_back({core::FeedbackItem{716, 746, false, 7, 1}, "left the track on the outside of a right turn", false, {}});
    rows.push_back({core::FeedbackItem{200, 229, true, -1, -1}, "drove well on thin data", true, {}});
    dock.showSuggestions(rows, "Suggestions for run #28, most important first:");
    auto* list = dock.findChild<QListWidget*>("SuggestionList");
    QCOMPARE(list->count(), 2);
    QCOMPARE(list->item(0)->text(), QString("Left the track on the outside of a right turn\n→ A tighter turn, and slower "
                                            "(7 Adjust turn, fractional: tighten), steps\u00a0716–\u2060746"));
    QCOMPARE(list->item(1)->text(), QString("✓ applied: Drove well on thin data\n→ Credit, steps\u00a0200–\u2060229"));
    QVERIFY2(list->item(0)->toolTip().startsWith("7 Adjust turn, fractional: tighten\ntighten: "),
             qPrintable(list->item(0)->toolTip()));
    QVERIFY(list->item(1)->toolTip().isEmpty());
  }

  // Return in the open operator list picks the entry and closes the list; only the next
  // Return applies.
  void returnInTheOpenListPicksWithoutApplying() {
    QAction suggest("Suggest", nullptr);
    ui::FeedbackDock dock(&suggest);
    dock.show();
    dock.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&dock));
    dock.setApply(true, {});
    int applied = 0;
    QObject::connect(&dock, &ui::FeedbackDock::applyRequested, [&] { ++applied; });
    auto* ops = dock.findChild<QComboBox*>("OperatorBox");
    ops->showPopup();
    QTRY_VERIFY(ops->view()->isVisible());
    ops->view()->setCurrentIndex(ops->model()->index(ops->findData(3), 0));
    QTest::keyClick(ops->view(), Qt::Key_Return);
    QTRY_VERIFY(!ops->view()->isVisible());
    QCOMPARE(dock.operatorId(), 3);
    QTest::qWait(50);
    QCOMPARE(applied, 0);
    QTest::qWait(300);
    QVERIFY(QTest::qWaitForWindowActive(&dock));
    QTest::keyClick(dock.windowHandle(), Qt::Key_Return);
    QTRY_COMPARE(applied, 1);
  }
};

static uitest::Register<FeedbackDockTest> registered_feedback_dock("feedback_dock");
#include "feedback_dock_test.moc"
