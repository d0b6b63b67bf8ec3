#include "ui/feedback_dock.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QAbstractItemView>
#include <QFormLayout>
#include <QKeyEvent>
#include <QFrame>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollArea>
#include <QStyledItemDelegate>
#include <QTimer>
#include <QVBoxLayout>

#include "ui/shortcuts.h"
#include "ui/wording.h"

namespace scaffold::ui {

namespace {
QLabel* wrapped(QWidget* parent) {
  auto* l = new QLabel(parent);
  l->setWordWrap(true);
  l->setTextFormat(Qt::PlainText);
  l->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
  return l;
}
QString keyOf(Command c) { return shortcutOf(c).keys.value(0).toString(QKeySequence::NativeText); }

// The segment's line: at any width at least as tall as the no-selection text there, so that
// selecting a segment (a shorter text) does not move everything under it up, away from the
// pointer, and back down when the selection is cleared. A hidden label with that text measures it.
class SegmentLabel : public QLabel {
 public:
  SegmentLabel(const QString& idle, QWidget* parent) : QLabel(parent), idle_(idle) {
    for (QLabel* l : {static_cast<QLabel*>(this), &idle_}) {
      l->setWordWrap(true);
      l->setTextFormat(Qt::PlainText);
      l->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    }
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
  }
  int heightForWidth(int w) const override { return std::max(QLabel::heightForWidth(w), idle_.heightForWidth(w)); }
  QSize minimumSizeHint() const override {
    const QSize s = QLabel::minimumSizeHint();
    return {s.width(), std::max(s.height(), heightForWidth(width()))};
  }

 private:
  QLabel idle_;
};

// The parameter list's rows: the name and, after a dash, what it asks (kPurposeRole).
class PurposeDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;

 protected:
  void initStyleOption(QStyleOptionViewItem* o, const QModelIndex& i) const override {
    QStyledItemDelegate::initStyleOption(o, i);
    const QString purpose = i.data(FeedbackDock::kPurposeRole).toString();
    if (!purpose.isEmpty()) o->text += " — " + purpose;
  }
};

// The scrolled content: at least as tall as its layout at the width it has, not at its
// minimum width. A resizable QScrollArea takes the larger of the two, and the wrapped texts'
// height at the minimum width (about 220 px) had made the content 80 px taller than it is at
// the dock's width: a dock that fitted scrolled, with blank space under the suggestions.
class FittedContent : public QWidget {
 public:
  using QWidget::QWidget;
  QSize minimumSizeHint() const override {
    QSize s = QWidget::minimumSizeHint();
    if (layout() && layout()->hasHeightForWidth() && width() >= s.width()) s.setHeight(layout()->totalHeightForWidth(width()));
    return s;
  }

 protected:
  void resizeEvent(QResizeEvent* e) override {
    QWidget::resizeEvent(e);
    if (e->size().width() != e->oldSize().width()) updateGeometry();
  }
};
}  // namespace

FeedbackDock::FeedbackDock(QAction* suggest, QWidget* parent) : QDockWidget(tr("Feedback"), parent) {
  setObjectName("FeedbackDock");
  auto* w = new FittedContent(this);
  auto* l = new QVBoxLayout(w);
  // Tight spacing: the dock is to show a selection, its preview and the suggestions at once.
  l->setContentsMargins(8, 4, 8, 4);
  l->setSpacing(4);
  selection_ = new SegmentLabel(noSelectionText(), w);
  selection_->setObjectName("SegmentText");
  op_ = new QComboBox(w);
  op_->setObjectName("OperatorBox");
  // Shrinks with the dock (the popup shows the whole names).
  op_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  op_->setMinimumContentsLength(12);
  param_ = new QComboBox(w);
  param_->setObjectName("ParameterBox");
  param_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  op_->view()->installEventFilter(this);  // Return in an open list: eventFilter
  param_->view()->installEventFilter(this);
  op_->view()->setItemDelegate(new PurposeDelegate(op_->view()));
  param_->view()->setItemDelegate(new PurposeDelegate(param_->view()));
  param_->setMinimumContentsLength(8);
  auto* form = new QFormLayout;
  form_ = form;
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // labels go above their fields when narrow: resizeEvent
  form->addRow(tr("Correction:"), op_);
  form->addRow(tr("Parameter:"), param_);
  effect_ = wrapped(w);
  effect_->setObjectName("EffectText");
  preview_ = wrapped(w);
  preview_->setObjectName("PreviewText");
  const Shortcut& apply = shortcutOf(Command::ApplyFeedback);
  apply_ = new QPushButton(tr("%1 (%2)").arg(tr(apply.text), keyOf(Command::ApplyFeedback)), w);
  apply_->setObjectName("ApplyButton");
  apply_->setShortcut(apply.keys.value(0));
  segment_actions_ = new QHBoxLayout;
  segment_actions_->addWidget(apply_);
  segment_actions_->addStretch();
  apply_hint_ = wrapped(w);
  apply_hint_->setObjectName("ApplyHint");
  auto* line = new QFrame(w);
  line->setFrameShape(QFrame::HLine);
  auto* ask = new QPushButton(tr("Suggest feedback (%1)").arg(keyOf(Command::SuggestFeedback)), w);
  ask->setObjectName("SuggestButton");
  ask->setToolTip(tr("The scripted teacher's second opinion on the latest practice run: what it would correct, and why"));
  connect(ask, &QPushButton::clicked, suggest, &QAction::trigger);
  connect(suggest, &QAction::enabledChanged, ask, &QPushButton::setEnabled);  // greyed while a demonstration is on
  auto* ask_row = new QHBoxLayout;
  ask_row->addWidget(ask);
  ask_row->addStretch();
  warning_ = wrapped(w);
  warning_->setObjectName("TakeBackWarning");
  take_back_ = new QPushButton(w);
  take_back_->setObjectName("TakeBackButton");
  take_back_->setToolTip(
      tr("Removes that run's feedback points from the data and re-derives the policies (Undo puts them back)"));
  connect(take_back_, &QPushButton::clicked, this, &FeedbackDock::takeBackRequested);
  auto* take_back_row = new QHBoxLayout;
  take_back_row->addWidget(take_back_);
  take_back_row->addStretch();
  warning_->hide();
  take_back_->hide();
  suggest_status_ = wrapped(w);
  suggestions_ = new QListWidget(w);
  suggestions_->setObjectName("SuggestionList");
  suggestions_->setWordWrap(true);
  suggestions_->setTextElideMode(Qt::ElideNone);
  suggestions_->setSpacing(3);
  suggestions_->setAlternatingRowColors(true);
  suggestions_->viewport()->installEventFilter(this);  // rows fitted again when it resizes
  suggest_hint_ = wrapped(w);
  suggest_hint_->setText(tr("Click one to load it above."));
  suggestions_->setToolTip(tr("Click a suggestion to load its segment and correction into the palette above; look at "
                              "the preview, then Apply, change it, or ignore it."));
  // Apply right under the choice it applies, the explanation of its effect and the preview's
  // numbers after: in a short dock (a 900x600 window) Apply was below the fold once a
  // correction was chosen and its text had grown.
  // Suggest feedback first: in a short dock (a 900x600 window) it was below the fold at the
  // first start, where a newcomer looks for what to do with the run shown.
  l->addLayout(ask_row);
  l->addWidget(selection_);
  l->addLayout(form);
  l->addLayout(segment_actions_);
  l->addWidget(apply_hint_);
  l->addWidget(effect_);
  l->addWidget(preview_);
  l->addWidget(line);
  l->addWidget(warning_);
  l->addLayout(take_back_row);
  l->addWidget(suggest_status_);
  l->addWidget(suggestions_);
  l->addWidget(suggest_hint_);
  l->addStretch(1);
  // A short dock scrolls instead of clipping the text.
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setWidget(w);
  setWidget(scroll);
  connect(op_, &QComboBox::currentIndexChanged, this, &FeedbackDock::operatorChanged);
  connect(param_, &QComboBox::currentIndexChanged, this, [this] {
    updateEffect();
    emit choiceChanged();
  });
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (!picked_by_key_) emit applyRequested();
  });
  connect(suggestions_, &QListWidget::itemClicked, this, [this](QListWidgetItem* it) { emit suggestionChosen(suggestions_->row(it)); });
  connect(suggestions_, &QListWidget::itemActivated, this, [this](QListWidgetItem* it) { emit suggestionChosen(suggestions_->row(it)); });
  setAmounts({});
  setApply(false, {});
  showNoSelection({});
  clearSuggestions();
}

void FeedbackDock::setAmounts(const core::OperatorAmounts& a) {
  amounts_ = a;
  const int keep = operatorId();
  const int keep_param = param_->currentIndex();  // -1: none
  QSignalBlocker b(op_);
  op_->clear();
  op_->addItem(tr("— choose —"), kNoChoice);
  op_->addItem(tr("Credit: add the steps as driven"), -1);
  op_->setItemData(1, tr("Positive credit: the segment's observations and actions are added unchanged"), Qt::ToolTipRole);
  for (const auto& o : core::operatorTable()) {
    op_->addItem(QString("%1  %2").arg(o.id).arg(operatorName(o.id)), o.id);
    op_->setItemData(op_->count() - 1, operatorToolTip(o.id, amounts_), Qt::ToolTipRole);
    // The open list says what each offers ("7  adjust turn, fractional — a wider or a tighter
    // turn"): the paper's names alone had a newcomer reading every tooltip.
    op_->setItemData(op_->count() - 1, operatorPurpose(o.id), kPurposeRole);
  }
  op_->setCurrentIndex(std::max(0, op_->findData(keep)));
  // The open list shows whole names even when the box itself is narrower.
  op_->view()->setMinimumWidth(op_->view()->sizeHintForColumn(0) + 24);
  b.unblock();
  operatorChanged();  // the parameters and their tooltips again
  if (keep_param >= 0 && keep_param < param_->count()) param_->setCurrentIndex(keep_param);
}

void FeedbackDock::operatorChanged() {
  const QSignalBlocker b(param_);
  param_->clear();
  const int op = operatorId();
  if (op >= 0) {
    const auto& params = core::operatorTable()[static_cast<std::size_t>(op)].params;
    // The open list says what each asks in plain words ("inc — faster"): "dec / inc" alone
    // had sent a newcomer to the tooltips to find "faster". The box keeps the paper's name.
    // No parameter until one is chosen: a first one filled in (with Apply enabled) let a
    // reflex Return apply "loosen" to a person who had only picked the operator.
    param_->addItem(tr("— choose —"), kNoChoice);
    for (int k = 0; k < static_cast<int>(params.size()); ++k) {
      param_->addItem(QString::fromStdString(params[static_cast<std::size_t>(k)]), k);
      param_->setItemData(k + 1, parameterText(op, k, amounts_), Qt::ToolTipRole);
      param_->setItemData(k + 1, itemPurpose(core::FeedbackItem{0, 0, false, op, k}), kPurposeRole);
    }
    param_->view()->setMinimumWidth(param_->view()->sizeHintForColumn(0) + 24);
  }
  param_->setEnabled(palette_on_ && op >= 0);
  updateEffect();
  emit choiceChanged();
}

void FeedbackDock::setPaletteEnabled(bool on) {
  palette_on_ = on;
  op_->setEnabled(on);
  param_->setEnabled(on && operatorId() >= 0);
  updateEffect();
}

bool FeedbackDock::setOperator(int op, const std::string& param) {
  const int row = op_->findData(op);
  if (row < 0) return false;
  int p = kNoChoice;
  if (!param.empty()) {
    p = op >= 0 ? core::parameterIndex(op, param) : -1;
    if (p < 0) return false;
  }
  op_->setCurrentIndex(row);
  if (op >= 0) param_->setCurrentIndex(param_->findData(p));
  return true;
}

bool FeedbackDock::eventFilter(QObject* watched, QEvent* e) {
  if (e->type() == QEvent::ShortcutOverride && (watched == op_->view() || watched == param_->view())) {
    const int key = static_cast<QKeyEvent*>(e)->key();
    if (key == Qt::Key_Return || key == Qt::Key_Enter) {
      // The list picks the entry and closes (its own handling); the same key press must not
      // also reach the Apply shortcut once the list is gone.
      picked_by_key_ = true;
      QTimer::singleShot(200, this, [this] { picked_by_key_ = false; });
    }
  }
  // The list narrowed or widened (the dock's scroll bar came or went): its rows wrap anew.
  if (e->type() == QEvent::Resize && watched == suggestions_->viewport() && suggestions_->count() > 0 &&
      suggestions_->viewport()->width() != fitted_width_)
    QTimer::singleShot(0, this, [this] { fitSuggestionList(); });
  return QDockWidget::eventFilter(watched, e);
}

int FeedbackDock::operatorId() const { return op_->currentIndex() < 0 ? kNoChoice : op_->currentData().toInt(); }

std::optional<core::FeedbackItem> FeedbackDock::item(int first, int last) const {
  const int op = operatorId();
  if (op == kNoChoice) return std::nullopt;
  if (op < 0) return core::FeedbackItem{first, last, true, -1, -1};
  const int param = param_->currentIndex() < 0 ? kNoChoice : param_->currentData().toInt();
  if (param == kNoChoice) return std::nullopt;
  return core::FeedbackItem{first, last, false, op, param};
}

void FeedbackDock::updateEffect() {
  const int op = operatorId();
  // While the palette is off (a demonstration or a live run is driven) the dock says why in its
  // first line; an invitation to choose a correction under it had contradicted that.
  if (!palette_on_) return effect_->clear();
  // What the choice is, not "choose" again: the line under Apply already asks for one.
  if (op == kNoChoice)
    return effect_->setText(tr("Credit says the segment was driven well; an advice-operator changes its actions (hover an "
                               "entry for what it does)."));
  if (op < 0) return effect_->setText(tr("Credit: the segment's steps are added to the data as they were driven."));
  const int param = param_->currentIndex() < 0 ? kNoChoice : param_->currentData().toInt();
  if (param == kNoChoice) return effect_->setText(tr("%1: %2. Choose a parameter.").arg(operatorName(op), operatorPurpose(op)));
  effect_->setText(parameterText(op, param, amounts_));
}

void FeedbackDock::setApply(bool enabled, const QString& hint) {
  const bool became = enabled && !apply_->isEnabled();
  apply_->setEnabled(enabled);
  if (became) {
    // A short dock scrolled elsewhere (to the suggestions, or to the effect's text) brings Apply
    // into view the moment it can be pressed, once the layout has placed the new texts. Not
    // while the person works in the dock (the focus is on its Correction or Parameter list):
    // moving the lists from under the pointer makes the next click land elsewhere, and Return
    // applies without Apply in view (the hint under it says so).
    QTimer::singleShot(0, this, [this] {
      const QWidget* f = QApplication::focusWidget();
      if (f == op_ || f == param_) return;
      scrollTo(apply_);
    });
  }
  apply_hint_->setText(hint);
  apply_hint_->setVisible(!hint.isEmpty());
}

bool FeedbackDock::applyEnabled() const { return apply_->isEnabled(); }

QString FeedbackDock::applyHint() const { return apply_hint_->text(); }

void FeedbackDock::addSegmentAction(QAbstractButton* b) { segment_actions_->insertWidget(segment_actions_->count() - 1, b); }

QString FeedbackDock::noSelectionText() {
  return tr("No segment selected: drag along the path, click a step, shift-click to extend, double-click a colour "
            "stretch.");
}

void FeedbackDock::showNoSelection(const QString& hint) {
  selection_->setText(hint.isEmpty() ? noSelectionText() : hint);
  preview_->clear();
  preview_->hide();
}

QString FeedbackDock::segmentText() const { return selection_->text(); }

void FeedbackDock::showSegment(const core::RunRecord& r, int first, int last, const sim::CorrectionPreview* p,
                               const std::vector<QString>& names) {
  QStringList policies;
  for (const QString& n : names) policies << n;
  const double t0 = r.trace[static_cast<std::size_t>(first)].t, t1 = r.trace[static_cast<std::size_t>(last)].t;
  selection_->setText(first == last  // one step: "Step 323 (t = 10.77 s)", not "Steps 323–323 (1 step, ...)"
                          ? tr("Step %1 (t = %2 s), predicted by: %3").arg(first).arg(t0, 0, 'f', 2).arg(policies.join(", "))
                          : tr("Steps %1–%2 (%3, t = %4–%5 s), predicted by: %6")
                                .arg(first)
                                .arg(last)
                                .arg(stepsText(last - first + 1))
                                .arg(t0, 0, 'f', 2)
                                .arg(t1, 0, 'f', 2)
                                .arg(policies.join(", ")));
  preview_->show();
  if (!r.full_trace) return preview_->setText(tr("This older run keeps only its path: feedback needs a recent run."));
  // No correction chosen yet: the line under Apply already says to choose one.
  if (!p) return preview_->clear(), preview_->hide();
  // Credit changes no action: only what was driven is shown.
  if (operatorId() == -1)
    return preview_->setText(tr("Executed mean v %1 m/s, ω %2 rad/s (credit adds these as driven)")
                                 .arg(fixedText(p->executed_mean[0], 2))
                                 .arg(fixedText(p->executed_mean[1], 2)));
  preview_->setText(tr("Executed mean v %1 m/s, ω %2 rad/s\nCorrected mean v %3 m/s, ω %4 rad/s\n(cyan line: where the "
                       "corrected actions drive)")
                        .arg(fixedText(p->executed_mean[0], 2))
                        .arg(fixedText(p->executed_mean[1], 2))
                        .arg(fixedText(p->corrected_mean[0], 2))
                        .arg(fixedText(p->corrected_mean[1], 2)));
}

QString FeedbackDock::suggestionStatus() const { return suggest_status_->isHidden() ? QString() : suggest_status_->text(); }

QString FeedbackDock::warningText() const { return warning_->isHidden() ? QString() : warning_->text(); }

void FeedbackDock::showSuggestions(const std::vector<SuggestionRow>& rows, const QString& status, const QString& warning,
                                   const QString& take_back) {
  suggestions_->clear();
  warning_->setText(warning);
  warning_->setVisible(!warning.isEmpty());
  take_back_->setText(take_back);
  take_back_->setVisible(!warning.isEmpty() && !take_back.isEmpty());
  for (const auto& r : rows) {
    QString reason = r.reason;
    if (!reason.isEmpty()) reason[0] = reason[0].toUpper();
    // What it asks in plain words ("A tighter turn, and slower") first, then the paper's
    // operator, by which the operator list names it.
    QString plain = itemPurpose(r.item);
    if (!plain.isEmpty()) plain[0] = plain[0].toUpper();
    // The step range is not broken at its dash (no-break space, word joiner).
    const QString text = QString("%1%2\n→ %3, steps\u00a0%4–\u2060%5")
                             .arg(r.applied ? tr("✓ applied: ") : QString(), reason,
                                  plain.isEmpty() ? itemText(r.item) : plain + " (" + itemText(r.item) + ")")
                             .arg(r.item.first)
                             .arg(r.item.last);
    auto* it = new QListWidgetItem(r.overlap.isEmpty() ? text : text + "\n" + r.overlap, suggestions_);
    if (!r.item.credit) it->setToolTip(itemText(r.item) + "\n" + parameterText(r.item.op, r.item.param, amounts_));
  }
  suggest_status_->setText(status);
  suggest_status_->setVisible(!status.isEmpty());
  suggestions_->setVisible(!rows.empty());
  suggest_hint_->setVisible(!rows.empty());
  // In a short dock, scroll down to them; to the warning and its button first, if any.
  QWidget* last = !warning.isEmpty() ? (take_back_->isHidden() ? static_cast<QWidget*>(warning_) : take_back_)
                  : rows.empty()     ? static_cast<QWidget*>(suggest_status_)
                                     : suggest_hint_;
  QTimer::singleShot(0, this, [this, last] {  // once the layout has placed them
    fitSuggestionList();
    scrollTo(last, 50);
  });
}

void FeedbackDock::showPalette() {
  // A short dock scrolled down to the suggestions: back up to the segment's line, the
  // correction and Apply (the last brought into view wins when not all fit).
  scrollTo(apply_);
  scrollTo(op_);
  scrollTo(selection_);
}

void FeedbackDock::scrollTo(QWidget* w, int margin) {
  if (auto* scroll = qobject_cast<QScrollArea*>(widget())) scroll->ensureWidgetVisible(w, 0, margin);
}

// As tall as its rows (up to 260 px), so the hint stays close under them; the rows wrap at
// the list's width, so this is measured once the list is shown and laid out.
void FeedbackDock::fitSuggestionList() {
  // Each row is given the height of its text wrapped at the row's width less the item's margins
  // (~8 px): the view's own measure wrapped at another width and then cut the last line.
  const QFontMetrics fm = suggestions_->fontMetrics();
  const int row_w = std::max(68, suggestions_->viewport()->width() - 2 * suggestions_->spacing());
  const int wrap = row_w - 8;
  int h = 2 * suggestions_->frameWidth();
  for (int i = 0; i < suggestions_->count(); ++i) {
    const int text_h = fm.boundingRect(QRect(0, 0, wrap, 10000), Qt::TextWordWrap, suggestions_->item(i)->text()).height() + 4;
    suggestions_->item(i)->setSizeHint(QSize(row_w, text_h));
    h += text_h + 2 * suggestions_->spacing();
  }
  fitted_width_ = suggestions_->viewport()->width();
  suggestions_->setFixedHeight(std::clamp(h, 60, 260));
}

void FeedbackDock::resizeEvent(QResizeEvent* e) {
  QDockWidget::resizeEvent(e);
  // In a narrow dock the operator names (up to about 40 characters) do not fit beside their
  // label: the labels then go above the fields, which take the dock's whole width.
  form_->setRowWrapPolicy(width() < 20 * fontMetrics().averageCharWidth() + 160 ? QFormLayout::WrapAllRows
                                                                               : QFormLayout::WrapLongRows);
  if (suggestions_->isVisible()) QTimer::singleShot(0, this, [this] { fitSuggestionList(); });
}

void FeedbackDock::clearSuggestions() {
  suggestions_->clear();
  suggestions_->hide();
  suggest_hint_->hide();
  suggest_status_->hide();
  warning_->hide();
  take_back_->hide();
}

int FeedbackDock::suggestionCount() const { return suggestions_->count(); }

void FeedbackDock::markSuggestion(int index) {
  if (index < 0 || index >= suggestions_->count()) {
    suggestions_->clearSelection();
    return suggestions_->setCurrentItem(nullptr);
  }
  suggestions_->setCurrentRow(index);
}

int FeedbackDock::markedSuggestion() const {
  const QList<QListWidgetItem*> marked = suggestions_->selectedItems();
  return marked.isEmpty() ? -1 : suggestions_->row(marked.front());
}

}  // namespace scaffold::ui
