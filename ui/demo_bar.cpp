#include "ui/demo_bar.h"

#include <QAction>
#include <QBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <algorithm>

#include "ui/wording.h"

namespace scaffold::ui {

namespace {
// "&Keep demonstration" with another noun for its last word ("&Keep run"); no noun: as it is.
QString withNoun(const QString& text, const QString& noun) {
  return noun.isEmpty() || !text.contains(' ') ? text : text.left(text.lastIndexOf(' ') + 1) + noun;
}

// "Keep demonstration (Ctrl+K)".
QString buttonText(const QAction* a) {
  return QString("%1 (%2)").arg(QString(a->text()).remove('&'), a->shortcut().toString(QKeySequence::NativeText));
}

QPushButton* button(QAction* a, QWidget* parent) {
  auto* b = new QPushButton(buttonText(a), parent);
  b->setFocusPolicy(Qt::NoFocus);  // Space or Return must not press it
  QObject::connect(b, &QPushButton::clicked, a, &QAction::trigger);
  return b;
}
}  // namespace

DemoBar::DemoBar(QAction* keep, QAction* discard, QWidget* parent)
    : QFrame(parent), keep_action_(keep), discard_action_(discard), keep_text_(keep->text()), discard_text_(discard->text()) {
  setObjectName("DemoBar");
  setFrameShape(QFrame::StyledPanel);
  setAutoFillBackground(true);
  QPalette p = palette();
  p.setColor(QPalette::Window, QColor(255, 247, 214));  // a pale yellow, apart from the docks
  setPalette(p);
  setFocusPolicy(Qt::NoFocus);
  layout_ = new QBoxLayout(QBoxLayout::LeftToRight, this);
  layout_->setContentsMargins(8, 4, 8, 4);
  text_ = new QLabel(this);
  text_->setWordWrap(true);
  text_->setTextFormat(Qt::PlainText);
  keep_ = button(keep, this);
  discard_ = button(discard, this);
  buttons_ = new QBoxLayout(QBoxLayout::LeftToRight);
  buttons_->addStretch();
  buttons_->addWidget(keep_);
  buttons_->addWidget(discard_);
  layout_->addWidget(text_, 1);
  layout_->addLayout(buttons_);
  hide();
}

// Beside the text when there is room for both (the text keeps at least 60 % of the width),
// under it when not: a narrow bar would wrap the text into a tall column over the view. Under
// it, side by side while they fit, else one above the other.
void DemoBar::resizeEvent(QResizeEvent* e) {
  QFrame::resizeEvent(e);
  const int buttons = keep_->sizeHint().width() + discard_->sizeHint().width() + 24;
  const auto dir = buttons < width() * 4 / 10 ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom;
  if (layout_->direction() != dir) layout_->setDirection(dir);
  const auto row = buttons <= width() ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom;
  if (buttons_->direction() != row) buttons_->setDirection(row);
}

// No wider than its widest button needs: the bar's buttons side by side must not widen the
// world view's column, which would squeeze the side docks (and Qt does not give that room
// back to them when the bar goes).
QSize DemoBar::minimumSizeHint() const {
  const QSize laid = QFrame::minimumSizeHint();
  if (keep_->isHidden()) return laid;
  const QMargins m = layout_->contentsMargins();
  const int widest = std::max({text_->minimumSizeHint().width(), keep_->minimumSizeHint().width(),
                               discard_->minimumSizeHint().width()});
  return {std::min(laid.width(), widest + m.left() + m.right()), laid.height()};
}

void DemoBar::showDriving(const QString& t) {
  text_->setText(wrapsWhole(t));
  keep_->hide();
  discard_->hide();
  show();
}

void DemoBar::showEnded(const QString& t, const QString& noun) {
  text_->setText(wrapsWhole(t));
  // The menu's entries say the same as the buttons ("Keep run" for a live practice run).
  keep_action_->setText(withNoun(keep_text_, noun));
  discard_action_->setText(withNoun(discard_text_, noun));
  keep_->setText(buttonText(keep_action_));
  discard_->setText(buttonText(discard_action_));
  keep_->show();
  discard_->show();
  show();
}

void DemoBar::dismiss() {
  keep_action_->setText(keep_text_);
  discard_action_->setText(discard_text_);
  hide();
}

bool DemoBar::askingToKeep() const { return isVisible() && keep_->isVisible(); }

QString DemoBar::text() const {
  // As written, without the no-break space and word joiner that keep numbers and units whole.
  return QString(text_->text()).replace(QChar(0x00A0), ' ').remove(QChar(0x2060));
}

}  // namespace scaffold::ui
