// The run history: every demonstration and practice run in order with its outcome and
// feedback; choosing one shows it, and a demonstration can be deleted.
#pragma once
#include <QDockWidget>

#include "core/history.h"

class QListWidget;
class QPushButton;

namespace scaffold::ui {

class HistoryDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit HistoryDock(QWidget* parent = nullptr);
  void refresh(const core::History& h, int shown_id);
  void select(int id);  // without emitting runChosen
  // While a demonstration is driven or waits, or the learner is busy, nothing can be deleted:
  // the button is disabled rather than enabled to say "finish first".
  void setDeleteAllowed(bool allowed);
  // "#12 practice · full track: left the track at 66% · 1.20 m/s · 2 feedback items"
  static QString describe(const core::RunRecord& r);

 signals:
  void runChosen(int id);
  void deleteRequested(int id);

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  int currentId() const;  // -1: none
  void updateDelete();     // only a demonstration can be deleted
  void showCurrentLater();  // the chosen run's line in sight, once the lines are laid out
  bool delete_allowed_ = true;
  QListWidget* list_ = nullptr;
  QPushButton* del_ = nullptr;
};

}  // namespace scaffold::ui
