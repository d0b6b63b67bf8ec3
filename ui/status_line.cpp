#include "ui/status_line.h"

#include <QHelpEvent>
#include <QPainter>
#include <QSizeGrip>
#include <QStyleOption>
#include <QToolTip>

namespace scaffold::ui {

StatusLine::StatusLine(QWidget* parent) : QStatusBar(parent) {
  setObjectName("StatusLine");
  connect(this, &QStatusBar::messageChanged, this, [this] { update(); });
}

QRect StatusLine::messageRect() const {
  // The margins QStatusBar leaves: 6 px on the left, 12 px on the right or 4 px before the
  // first widget shown (the permanent ones: a message hides the others; a tooltip is a window).
  int right = width() - 12;
  for (const QWidget* w : findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
    if (w->isVisible() && !w->isWindow() && !qobject_cast<const QSizeGrip*>(w)) right = std::min(right, w->x() - 4);
  return {6, 0, std::max(0, right - 6), height()};
}

QString StatusLine::shownText() const {
  return fontMetrics().elidedText(currentMessage(), Qt::ElideRight, messageRect().width());
}

void StatusLine::paintEvent(QPaintEvent* e) {
  if (currentMessage().isEmpty()) return QStatusBar::paintEvent(e);
  QPainter p(this);
  QStyleOption opt;
  opt.initFrom(this);
  style()->drawPrimitive(QStyle::PE_PanelStatusBar, &opt, &p, this);
  p.setPen(palette().windowText().color());
  p.drawText(messageRect(), Qt::AlignLeading | Qt::AlignVCenter | Qt::TextSingleLine, shownText());
}

bool StatusLine::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(e);
    const QString m = currentMessage();
    if (!m.isEmpty() && shownText() != m && messageRect().contains(help->pos())) {
      QToolTip::showText(help->globalPos(), m, this, messageRect());
      return true;
    }
  }
  return QStatusBar::event(e);
}

}  // namespace scaffold::ui
