// A line of progress on the terminal: step, simulated time, dt, % done, ETA.
#pragma once

#include <cstdio>
#include <string>

#include <fmt/format.h>

namespace undex {

/// On a terminal, one line rewritten in place; otherwise a plain line every `interval`
/// wall seconds (so logs of batch runs stay readable). Silent when quiet.
class Progress {
 public:
  Progress(bool quiet, bool terminal, double interval)
      : quiet_(quiet), terminal_(terminal), interval_(interval) {}

  void update(long step, double t, double dt, double fraction, double wallSeconds, std::size_t particles) {
    if (quiet_ || wallSeconds - lastPrint_ < (terminal_ ? 0.2 : interval_)) return;
    lastPrint_ = wallSeconds;
    const double eta = fraction > 1e-9 ? wallSeconds * (1.0 - fraction) / fraction : 0.0;
    const double rate = wallSeconds > 0 ? static_cast<double>(particles) * static_cast<double>(step) / wallSeconds : 0.0;
    const std::string line = fmt::format("step {:>7d}  t = {:.4e} s  dt = {:.3e} s  {:5.1f} %  ETA {:.0f} s  {:.2e} particle-steps/s",
                                         step, t, dt, 100.0 * fraction, eta, rate);
    if (terminal_) {
      std::fprintf(stderr, "\r%s   ", line.c_str());
      printedInPlace_ = true;
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
    std::fflush(stderr);
  }

  /// End the in-place line so that what follows starts on a fresh one.
  void finish() {
    if (printedInPlace_) std::fprintf(stderr, "\n");
    printedInPlace_ = false;
  }

 private:
  bool quiet_, terminal_;
  double interval_;
  double lastPrint_ = -1e30;
  bool printedInPlace_ = false;
};

}  // namespace undex
