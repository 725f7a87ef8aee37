// SIGINT and SIGTERM as a request to stop the run at the end of the current step.
#pragma once

#include <signal.h>  // sigaction (POSIX)

#include <csignal>

namespace undex {

/// While it lives, SIGINT and SIGTERM set a flag instead of ending the process; the run
/// loop polls it after each step, writes a checkpoint and stops. The handlers do nothing
/// else (a signal may arrive anywhere) and reset themselves on delivery, so a second
/// Ctrl-C ends the process at once, checkpoint or not. The previous handlers are put back
/// when the guard goes.
class InterruptGuard {
 public:
  InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  ~InterruptGuard();

  /// The signal received since the guard was made (SIGINT or SIGTERM), 0 if none.
  int received() const;

 private:
  struct sigaction previousInt_ {}, previousTerm_ {};
};

/// "SIGINT", "SIGTERM", else "a signal".
const char* signalName(int signal);

}  // namespace undex
