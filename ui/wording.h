// The words the workstation shows a person for the program's codes: outcomes, counts of
// steps, courses, and the advice-operators with their paper names (Table 1), what each
// parameter does to v and ω with the session's amounts, and in plain words.
#pragma once
#include <QString>
#include <QStringList>

#include "core/history.h"
#include "core/learner.h"
#include "core/operators.h"

namespace scaffold::ui {

QString outcomeText(core::Outcome o, bool stretch = false);  // "reached the finish" (a stretch: "reached the stretch's end"), "left the track", ...
// An error's words as a status-bar sentence: capital first letter, full stop.
QString sentenceText(const char* what);
QString stepsText(int n);              // "1 step", "31 steps"
QString pointsText(std::size_t n);     // "1 point", "31 points"
QString takeoversText(int n);          // "1 take-over", "2 take-overs"
QString correctionsText(int n);        // "1 correction", "2 corrections"
QString courseText(const core::CourseId& c);  // "left turn region", "full track"
// Dataset j of the learner as the window names it: "left" for a primitive, "left feedback"
// for its feedback set (the learner's own name, "left.feedback", stays in files and exports).
QString datasetText(const core::Learner& l, int j);
// The question before a full-track practice run while primitives (their window names, in
// order) have no data: one primitive in the singular, several in the plural ("straight and right").
QString emptyPrimitivesText(const QStringList& empty);
// The names of the primitives without data in their dataset or their feedback set ("right"),
// which the scaffolded policy can never select; and the phrase after an evaluation of it (""
// when none is empty).
QStringList emptyPrimitives(const core::Learner& l);
QString emptyPrimitivesNote(const QStringList& empty);
// Text as a label wraps it: a number stays with the word after it ("· 1" and "feedback item"
// were broken over two lines in a narrow dock), and a unit whole ("+0.1 m/" and "s"): no-break
// spaces after numbers, a one-letter name and a key name, a word joiner after a unit's slash
// (m/s, rad/s).
QString wrapsWhole(QString text);
// x with `decimals` digits after the point, a negative one with the minus sign U+2212
// ("−0.25"); a value that shows as zero has none ("0.00", not "−0.00", for -0.001).
QString fixedText(double x, int decimals);

// "Adjust turn, fractional" (the paper's name) and its key: "(rot)" rotational speed ω,
// "(tr)" translational speed v.
QString operatorName(int op);
// What the operator offers in plain words: "a wider or a tighter turn"; "" for an unknown one.
QString operatorPurpose(int op);
// "tighten: ω × 1.25, v × 0.75 — a tighter turn, and slower"
QString parameterText(int op, int param, const core::OperatorAmounts& amounts);
// The tooltip of an operator: its name, the key of (rot)/(tr), and every parameter's text.
QString operatorToolTip(int op, const core::OperatorAmounts& amounts);
// "Credit" or "7 Adjust turn, fractional: tighten"
QString itemText(const core::FeedbackItem& item);
// What the item asks of the robot in plain words: "a tighter turn, and slower"; credit: "".
QString itemPurpose(const core::FeedbackItem& item);

}  // namespace scaffold::ui
