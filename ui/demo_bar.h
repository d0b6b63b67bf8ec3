// A bar above the world view for a live demonstration: while driving, the keys and the
// commanded speeds; when it has ended, how it ended with Keep and Discard. It never covers
// the track and never takes the keyboard focus, so no key meant for the demonstration (the
// arrows, Space, Esc) can answer it: only a click or the menu's Keep / Discard shortcuts do.
#pragma once
#include <QFrame>

class QBoxLayout;
class QLabel;
class QPushButton;

namespace scaffold::ui {

class DemoBar : public QFrame {
  Q_OBJECT
 public:
  DemoBar(QAction* keep, QAction* discard, QWidget* parent);
  void showDriving(const QString& text);  // the live readout; no buttons
  // With Keep and Discard; `noun` names what they keep ("run": "Keep run (Ctrl+K)", in the menu
  // too), else the actions' own words ("Keep demonstration").
  void showEnded(const QString& text, const QString& noun = {});
  void dismiss();                         // hidden
  bool askingToKeep() const;
  QString text() const;  // as given (the label keeps numbers and units whole with joiners)
  QSize minimumSizeHint() const override;

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  QBoxLayout *layout_ = nullptr, *buttons_ = nullptr;
  QLabel* text_ = nullptr;
  QPushButton *keep_ = nullptr, *discard_ = nullptr;
  QAction *keep_action_ = nullptr, *discard_action_ = nullptr;
  QString keep_text_, discard_text_;  // the actions' own words ("&Keep demonstration")
};

}  // namespace scaffold::ui
