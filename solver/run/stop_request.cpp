#include "run/stop_request.hpp"

#include <signal.h>

#include <csignal>
#include <initializer_list>

namespace sedsph {

namespace {

volatile std::sig_atomic_t requested = 0;

void onStopSignal(int signal) {
  if (requested != 0) {  // the second: what the signal does by default (async-signal-safe calls only)
    ::signal(signal, SIG_DFL);
    ::raise(signal);
    return;
  }
  requested = signal;
}

}  // namespace

void catchStopSignals() {
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (sigaction(s, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;  // a frame being written goes on writing
    sigaction(s, &action, nullptr);
  }
}

int stopSignal() { return requested; }

const char* stopSignalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

}  // namespace sedsph
