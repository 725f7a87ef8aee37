#include "sim/interrupt.hpp"

namespace undex {

namespace {

// The one piece of global state: a signal handler can reach nothing else. Only the
// handler writes it (and the guard, before installing the handler).
volatile std::sig_atomic_t gReceived = 0;

void onSignal(int signal) { gReceived = signal; }

}  // namespace

InterruptGuard::InterruptGuard() {
  gReceived = 0;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, &previousInt_);
  sigaction(SIGTERM, &sa, &previousTerm_);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &previousInt_, nullptr);
  sigaction(SIGTERM, &previousTerm_, nullptr);
}

int InterruptGuard::received() const { return gReceived; }

const char* signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

}  // namespace undex
