// The words the window shows for codes: outcomes, step counts, courses, operators.
#include "ui/wording.h"

#include "ui_test.h"

using namespace scaffold;

class WordingTest : public QObject {
  Q_OBJECT
 private slots:
  void outcomesInHumanWords() {
    QCOMPARE(ui::outcomeText(core::Outcome::Success), QString("reached the finish"));
    QCOMPARE(ui::outcomeText(core::Outcome::OffTrack), QString("left the track"));
    QCOMPARE(ui::outcomeText(core::Outcome::Stopped), QString("stopped"));
    QCOMPARE(ui::outcomeText(core::Outcome::Timeout), QString("ran out of time"));
    QCOMPARE(ui::outcomeText(core::Outcome::Aborted), QString("ended by you"));
    for (auto o : {core::Outcome::Success, core::Outcome::OffTrack, core::Outcome::Stopped, core::Outcome::Timeout, core::Outcome::Aborted})
      QVERIFY(!ui::outcomeText(o).contains('_'));
  }

  void countsAndCourses() {
    QCOMPARE(ui::stepsText(1), QString("1 step"));
    QCOMPARE(ui::stepsText(0), QString("0 steps"));
    QCOMPARE(ui::stepsText(31), QString("31 steps"));
    QCOMPARE(ui::pointsText(1), QString("1 point"));
    QCOMPARE(ui::pointsText(0), QString("0 points"));
    QCOMPARE(ui::pointsText(178), QString("178 points"));
    QCOMPARE(ui::takeoversText(1), QString("1 take-over"));
    QCOMPARE(ui::takeoversText(2), QString("2 take-overs"));
    QCOMPARE(ui::courseText(core::CourseId::full()), QString("full track"));
    QCOMPARE(ui::courseText(core::CourseId::region("left")), QString("left turn region"));
    QCOMPARE(ui::courseText(core::CourseId::region("bend")), QString("bend region"));
  }

  // The window says "left feedback"; the learner's "left.feedback" is a name for files.
  void datasetsInTheWindowsWords() {
    const core::Learner l({"left", "straight", "right"}, {});
    QCOMPARE(ui::datasetText(l, 0), QString("left"));
    QCOMPARE(ui::datasetText(l, 2), QString("right"));
    QCOMPARE(ui::datasetText(l, 3), QString("left feedback"));
    QCOMPARE(ui::datasetText(l, 5), QString("right feedback"));
    QCOMPARE(QString::fromStdString(l.dataset(3).name), QString("left.feedback"));
  }

  // Numbers stay with their word and units whole where a label wraps ("+0.1 m/" and "s" had
  // been broken over two lines in the demonstration bar).
  // The full track's question names the empty primitives as a sentence does: "straight, right
  // has no demonstrations" was read aloud by a newcomer as a broken sentence.
  void emptyPrimitivesInASentence() {
    const QString one = ui::emptyPrimitivesText({"right"});
    QVERIFY2(one.contains("step. The right primitive has no demonstrations yet, so it can never be chosen"), qPrintable(one));
    QVERIFY(one.contains("Demonstrate it on its region first"));
    const QString two = ui::emptyPrimitivesText({"straight", "right"});
    QVERIFY2(two.contains("The straight and right primitives have no demonstrations yet, so they can never be chosen"),
             qPrintable(two));
    QVERIFY(two.contains("Demonstrate them on their regions first"));
    QVERIFY(ui::emptyPrimitivesText({"a", "b", "c"}).contains("The a, b and c primitives have"));
  }

  void numbersAndUnitsWrapWhole() {
    const QString nb(QChar(0x00A0)), wj(QChar(0x2060));
    QCOMPARE(ui::wrapsWhole("each press +0.1 m/s, ω 0.00 rad/s · 2 feedback items"),
             "each press +0.1" + nb + "m/" + wj + "s, ω" + nb + "0.00" + nb + "rad/" + wj + "s · 2" + nb + "feedback items");
    QCOMPARE(ui::wrapsWhole("no units here"), QString("no units here"));
    // A one-letter name keeps its value: "· t 2.1 s", "v -0.5 m/s"; a word before a number does not.
    QCOMPARE(ui::wrapsWhole("rad/s · t 2.1 s"), "rad/" + wj + "s · t" + nb + "2.1" + nb + "s");
    QCOMPARE(ui::wrapsWhole("at v -0.5 m/s"), "at v" + nb + "-0.5" + nb + "m/" + wj + "s");
    // ω is a one-letter name too (the demonstration bar had put "ω" at a line's end and
    // "−0.25" at the next one's start), with the minus sign fixedText writes.
    QCOMPARE(ui::wrapsWhole("target ω \u22120.25 rad/s"), "target ω" + nb + "\u22120.25" + nb + "rad/" + wj + "s");
    QCOMPARE(ui::wrapsWhole("take-over 2"), QString("take-over 2"));
    // A key stays with what it does.
    QCOMPARE(ui::wrapsWhole("Space pauses, Esc ends, T hands back, ←/→ turn"),
             "Space" + nb + "pauses, Esc" + nb + "ends, T" + nb + "hands back, ←/→" + nb + "turn");
    QCOMPARE(ui::wrapsWhole("Tea at Esc"), QString("Tea at Esc"));
  }

  void anItemInPlainWords() {
    core::FeedbackItem ccw;
    ccw.credit = false, ccw.op = 0, ccw.param = core::parameterIndex(0, "ccw");
    QCOMPARE(ui::itemPurpose(ccw), QString("turn more to the left, counter-clockwise"));
    core::FeedbackItem credit;
    credit.credit = true;
    QVERIFY(ui::itemPurpose(credit).isEmpty());
  }

  void numbersThatShowAsZeroHaveNoSign() {
    QCOMPARE(ui::fixedText(-0.001, 2), QString("0.00"));
    QCOMPARE(ui::fixedText(-0.0, 2), QString("0.00"));
    QCOMPARE(ui::fixedText(-0.006, 2), QString("\u22120.01"));  // the minus sign, as the operators' effects
    QCOMPARE(ui::fixedText(1.234, 2), QString("1.23"));
    QCOMPARE(ui::fixedText(-10.0, 1), QString("\u221210.0"));
  }

  // Every operator: the paper's name, and what each parameter does to v and ω with the amounts.
  void operatorsWithPaperNamesAndEffects() {
    const core::OperatorAmounts a;
    QCOMPARE(ui::operatorName(7), QString("Adjust turn, fractional"));
    QCOMPARE(ui::parameterText(7, core::parameterIndex(7, "tighten"), a),
             QString("tighten: ω × 1.25, v × 0.75 — a tighter turn, and slower"));
    QCOMPARE(ui::parameterText(0, core::parameterIndex(0, "cw"), a),
             QString("cw: ω \u22120.25 rad/s — turn more to the right, clockwise"));
    for (const auto& o : core::operatorTable()) {
      const QString tip = ui::operatorToolTip(o.id, a);
      QVERIFY(tip.contains(QString::fromStdString(o.name)));
      QVERIFY2(tip.contains("(rot) = rotational speed ω, (tr) = translational speed v"), qPrintable(tip));
      for (int p = 0; p < static_cast<int>(o.params.size()); ++p) {
        QVERIFY(tip.contains(ui::parameterText(o.id, p, a)));
        QVERIFY2(!ui::parameterText(o.id, p, a).endsWith("— "), qPrintable(ui::parameterText(o.id, p, a)));  // a plain word for each
      }
    }
    QCOMPARE(ui::itemText({3, 9, true, -1, -1}), QString("Credit"));
    QCOMPARE(ui::itemText({3, 9, false, 7, 1}), QString("7 Adjust turn, fractional: tighten"));
  }
};

static uitest::Register<WordingTest> registered_wording("wording");
#include "wording_test.moc"
