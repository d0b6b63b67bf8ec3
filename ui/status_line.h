// The window's status bar: a message wider than the bar is drawn cut with "…" at its end, and
// its whole text is the bar's tooltip (QStatusBar clips it mid-word with no sign that more
// follows). currentMessage() stays the whole message.
#pragma once
#include <QStatusBar>

namespace scaffold::ui {

class StatusLine : public QStatusBar {
  Q_OBJECT
 public:
  explicit StatusLine(QWidget* parent = nullptr);
  // The text as drawn at the bar's present width.
  QString shownText() const;
  // Where the message is drawn: from the left edge to the first permanent widget shown.
  QRect messageRect() const;

 protected:
  void paintEvent(QPaintEvent* e) override;
  bool event(QEvent* e) override;
};

}  // namespace scaffold::ui
