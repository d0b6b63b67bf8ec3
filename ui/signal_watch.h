// Termination signals (SIGTERM, SIGHUP, SIGINT) as a Qt signal: a logout, a shutdown or a
// closed terminal ends the workstation through the event loop, so that it can keep its work
// first, instead of dying wherever it was.
#pragma once
#include <QObject>

class QSocketNotifier;

namespace scaffold::ui {

class SignalWatch : public QObject {
  Q_OBJECT
 public:
  // Installs the handlers (one watch per process; a second one throws std::logic_error).
  explicit SignalWatch(QObject* parent = nullptr);
  ~SignalWatch() override;  // the signals ignored: the process is ending
  // "SIGTERM" for SIGTERM, and so on; "signal" for another.
  static const char* name(int signo);

 signals:
  // In the event loop, after the handler: the signal's number.
  void received(int signo);

 private:
  QSocketNotifier* notifier_ = nullptr;
};

}  // namespace scaffold::ui
