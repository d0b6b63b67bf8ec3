// Help > User guide: docs/user-guide.md shown in the window (Markdown, with its screenshots),
// so a newcomer has it beside the robot without a browser. Links to the other documents open
// in the same view; web links in the system's browser.
#pragma once
#include <QDialog>

class QTextBrowser;

namespace scaffold::ui {

class UserGuide : public QDialog {
  Q_OBJECT
 public:
  explicit UserGuide(QWidget* parent);
  // The guide's file (found beside the binary or in the source tree), empty if it is nowhere.
  static QString path();
  QTextBrowser* browser() const { return text_; }

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  // The screenshots (1600 px wide) at most as wide as the view: no sideways scrolling.
  void fitImages();
  QTextBrowser* text_ = nullptr;
};

}  // namespace scaffold::ui
