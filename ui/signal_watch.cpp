#include "ui/signal_watch.h"

#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QSocketNotifier>
#include <cerrno>
#include <csignal>
#include <stdexcept>

namespace scaffold::ui {

namespace {
// The handler may call only async-signal-safe functions: it writes the signal's number to one
// end of a socket pair, and the notifier reads it from the other in the event loop.
int g_fds[2] = {-1, -1};
volatile std::sig_atomic_t g_write_fd = -1;  // what the handler reads: g_fds[0] while a watch lives
bool g_ignored_by_watch = false;  // a watch gone left the signals ignored, not the process's starter
constexpr int kSignals[] = {SIGTERM, SIGHUP, SIGINT};

void onSignal(int signo) {
  const int saved = errno;
  const unsigned char byte = static_cast<unsigned char>(signo);
  [[maybe_unused]] const ssize_t n = ::write(g_write_fd, &byte, 1);  // full: one is pending already
  errno = saved;
}
}  // namespace

SignalWatch::SignalWatch(QObject* parent) : QObject(parent) {
  if (g_fds[0] >= 0) throw std::logic_error("SignalWatch: one per process");
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0, g_fds) != 0)
    throw std::runtime_error("SignalWatch: socketpair failed");
  g_write_fd = g_fds[0];
  notifier_ = new QSocketNotifier(g_fds[1], QSocketNotifier::Read, this);
  connect(notifier_, &QSocketNotifier::activated, this, [this] {
    unsigned char byte = 0;
    while (::read(g_fds[1], &byte, 1) == 1) emit received(byte);
  });
  struct sigaction sa = {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  // A signal the process was started ignoring stays ignored: `nohup` ignores SIGHUP, a script's
  // background job SIGINT, and the workstation must survive them as before.
  for (const int s : kSignals) {
    struct sigaction old = {};
    if (!g_ignored_by_watch && ::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(s, &sa, nullptr);
  }
}

SignalWatch::~SignalWatch() {
  // Ignored from here on, not back to their default: the process is ending, and a second signal
  // in its last milliseconds had killed it where it was (the wrong exit status, stale locks).
  for (const int s : kSignals) std::signal(s, SIG_IGN);
  g_ignored_by_watch = true;
  g_write_fd = -1;  // a write to -1 fails harmlessly; a closed descriptor's number may be reused
  delete notifier_;
  ::close(g_fds[0]);
  ::close(g_fds[1]);
  g_fds[0] = g_fds[1] = -1;
}

const char* SignalWatch::name(int signo) {
  switch (signo) {
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    case SIGINT: return "SIGINT";
    default: return "signal";
  }
}

}  // namespace scaffold::ui
