#include "ui/wording.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QStringList>
#include <algorithm>
#include <iterator>
#include <map>
#include <utility>

namespace scaffold::ui {

namespace {
QString tr(const char* s) { return QCoreApplication::translate("Wording", s); }

// What each operator's parameter is for, in plain words; the amounts come from effectText.
QString purpose(int op, const std::string& param) {
  static const std::map<std::pair<int, std::string>, const char*> words = {
      {{0, "cw"}, "turn more to the right, clockwise"},
      {{0, "ccw"}, "turn more to the left, counter-clockwise"},
      {{1, "dec"}, "slower"},
      {{1, "inc"}, "faster"},
      {{2, "dec"}, "turn less"},
      {{2, "inc"}, "turn more"},
      {{2, "zero"}, "do not turn"},
      {{3, "dec"}, "slower"},
      {{3, "inc"}, "faster"},
      {{3, "zero"}, "stop"},
      {{4, "dec"}, "turn less and less along the segment"},
      {{4, "inc"}, "turn more and more along the segment"},
      {{5, "dec"}, "slow down along the segment"},
      {{5, "inc"}, "speed up along the segment"},
      {{6, "dec"}, "slower on the same curve"},
      {{6, "inc"}, "faster on the same curve"},
      {{7, "loosen"}, "a wider turn, and faster"},
      {{7, "tighten"}, "a tighter turn, and slower"},
      {{8, "loosen"}, "widen the turn along the segment, speeding up"},
      {{8, "tighten"}, "tighten the turn along the segment, slowing down"},
  };
  const auto it = words.find({op, param});
  return it == words.end() ? QString() : tr(it->second);
}

// "left", "left and right", "left, straight and right".
QString namesText(const QStringList& names) {
  return names.size() <= 1 ? names.value(0) : names.mid(0, names.size() - 1).join(", ") + tr(" and ") + names.back();
}

// What each operator offers, its parameters' purposes in short, in the parameters' order.
const char* operatorWords(int op) {
  static const char* const words[] = {
      "steer right or left",
      "slower or faster",
      "turn less or more, or not at all",
      "slower or faster, or stop",
      "turn less or more, growing along the segment",
      "slow down or speed up along the segment",
      "slower or faster on the same curve",
      "a wider or a tighter turn",
      "widen or tighten the turn along the segment",
  };
  return op >= 0 && op < static_cast<int>(std::size(words)) ? words[op] : "";
}
}  // namespace

QString outcomeText(core::Outcome o, bool stretch) {
  switch (o) {
    case core::Outcome::Success: return stretch ? tr("reached the stretch's end") : tr("reached the finish");
    case core::Outcome::OffTrack: return tr("left the track");
    case core::Outcome::Stopped: return tr("stopped");
    case core::Outcome::Timeout: return tr("ran out of time");
    case core::Outcome::Aborted: return tr("ended by you");
  }
  return {};
}

QString sentenceText(const char* what) {
  QString t = QString::fromUtf8(what).trimmed();
  if (!t.isEmpty()) t[0] = t[0].toUpper();
  if (!t.isEmpty() && !t.endsWith('.')) t += '.';
  return t;
}

QString stepsText(int n) { return n == 1 ? tr("1 step") : tr("%1 steps").arg(n); }

QString pointsText(std::size_t n) { return n == 1 ? tr("1 point") : tr("%1 points").arg(n); }

QString fixedText(double x, int decimals) {
  QString t = QString::number(x, 'f', decimals);
  const bool zero = std::none_of(t.begin(), t.end(), [](QChar c) { return c >= '1' && c <= '9'; });
  if (zero && t.startsWith('-')) t.remove(0, 1);
  // The minus sign, as the operators' effects write theirs ("ω −0.25 rad/s"), not a hyphen.
  if (t.startsWith('-')) t[0] = QChar(0x2212);
  return t;
}

QString takeoversText(int n) { return n == 1 ? tr("1 take-over") : tr("%1 take-overs").arg(n); }
QString correctionsText(int n) { return n == 1 ? tr("1 correction") : tr("%1 corrections").arg(n); }

QString courseText(const core::CourseId& c) {
  if (c.isFull()) return tr("full track");
  const std::string& r = c.region();
  if (r == "left") return tr("left turn region");
  if (r == "right") return tr("right turn region");
  if (r == "straight") return tr("straight region");
  return tr("%1 region").arg(QString::fromStdString(r));
}

QString wrapsWhole(QString text) {
  static const QRegularExpression number_space("(\\d) ");
  text.replace(number_space, QString("\\1") + QChar(0x00A0));
  // A one-letter name with its value: "t 2.1 s" ("· t" had ended a line, "2.1 s" begun the next).
  static const QRegularExpression letter_number("(^|[\\s(·])(\\w) (?=[-+\u2212]?\\d)",
                                                QRegularExpression::UseUnicodePropertiesOption);  // ω is a letter too
  text.replace(letter_number, QString("\\1\\2") + QChar(0x00A0));
  // A key with the word it does: "Esc ends", "T hands back", "←/→ turn" ("Esc" had ended a line).
  static const QRegularExpression key_word("(^|[\\s(,])(Esc|Space|T|↑/↓|←/→|↑|↓|←|→) (?=\\w)");
  text.replace(key_word, QString("\\1\\2") + QChar(0x00A0));
  static const QRegularExpression unit_slash("(m|rad)/s");
  return text.replace(unit_slash, QString("\\1/") + QChar(0x2060) + "s");
}

QString emptyPrimitivesText(const QStringList& empty) {
  const QString names = namesText(empty);
  const QString missing =
      empty.size() == 1
          ? tr("The %1 primitive has no demonstrations yet, so it can never be chosen, and the run will likely fail "
               "where it is needed.\n\nDemonstrate it on its region first (pick the region as the course, then "
               "Demonstrate), or practise anyway?").arg(names)
          : tr("The %1 primitives have no demonstrations yet, so they can never be chosen, and the run will likely "
               "fail where they are needed.\n\nDemonstrate them on their regions first (pick a region as the course, "
               "then Demonstrate), or practise anyway?").arg(names);
  return tr("The full track is driven by the scaffolded policy, which chooses among the primitives at every step. ") +
         missing;
}

QStringList emptyPrimitives(const core::Learner& l) {
  QStringList empty;
  for (int j = 0; j < l.primitiveCount(); ++j)
    if (!l.selectable(j)) empty << QString::fromStdString(l.dataset(j).name);
  return empty;
}

QString emptyPrimitivesNote(const QStringList& empty) {
  if (empty.isEmpty()) return {};
  const QString names = namesText(empty);
  return empty.size() == 1 ? tr(" The %1 primitive has no data yet: the scaffolded policy could never choose it.").arg(names)
                           : tr(" The %1 primitives have no data yet: the scaffolded policy could never choose them.").arg(names);
}

QString datasetText(const core::Learner& l, int j) {
  const int n = l.primitiveCount();  // datasets 0..n-1 the primitives, n..2n-1 their feedback sets
  if (j < n) return QString::fromStdString(l.dataset(j).name);
  return tr("%1 feedback").arg(QString::fromStdString(l.dataset(j - n).name));
}

QString operatorName(int op) { return QString::fromStdString(core::operatorTable().at(static_cast<std::size_t>(op)).name); }

QString operatorPurpose(int op) { return tr(operatorWords(op)); }

QString parameterText(int op, int param, const core::OperatorAmounts& amounts) {
  const std::string& name = core::operatorTable().at(static_cast<std::size_t>(op)).params.at(static_cast<std::size_t>(param));
  return QString("%1: %2 — %3")
      .arg(QString::fromStdString(name), QString::fromStdString(core::effectText(op, param, amounts)), purpose(op, name));
}

QString operatorToolTip(int op, const core::OperatorAmounts& amounts) {
  const auto& info = core::operatorTable().at(static_cast<std::size_t>(op));
  QStringList lines{QString("%1  %2").arg(op).arg(operatorName(op))};
  for (int p = 0; p < static_cast<int>(info.params.size()); ++p) lines << "  " + parameterText(op, p, amounts);
  lines << tr("(rot) = rotational speed ω, (tr) = translational speed v; applied to every step of the segment, "
              "within the robot's limits.");
  return lines.join("\n");
}

QString itemText(const core::FeedbackItem& it) {
  if (it.credit) return tr("Credit");
  const auto& params = core::operatorTable().at(static_cast<std::size_t>(it.op)).params;
  return QString("%1 %2: %3").arg(it.op).arg(operatorName(it.op), QString::fromStdString(params.at(static_cast<std::size_t>(it.param))));
}

QString itemPurpose(const core::FeedbackItem& it) {
  if (it.credit) return {};
  const auto& params = core::operatorTable().at(static_cast<std::size_t>(it.op)).params;
  return purpose(it.op, params.at(static_cast<std::size_t>(it.param)));
}

}  // namespace scaffold::ui
