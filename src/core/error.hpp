// Errors with context: what went wrong, where, and what to do about it.
#pragma once

#include <cstdio>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace undex {

/// A problem in a case file or a --set override: names the source, line, key and reason.
class CaseError : public std::runtime_error {
 public:
  CaseError(std::string source, int line, std::string key, std::string reason,
            std::string suggestion = {})
      : std::runtime_error(format(source, line, key, reason, suggestion)),
        source_(std::move(source)),
        line_(line),
        key_(std::move(key)),
        reason_(std::move(reason)) {}

  const std::string& source() const { return source_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string format(const std::string& source, int line, const std::string& key,
                            const std::string& reason, const std::string& suggestion) {
    return fmt::format("{}{}: {}{}{}", source, line > 0 ? fmt::format(":{}", line) : std::string(),
                       key.empty() ? std::string() : fmt::format("key '{}': ", key), reason,
                       suggestion.empty() ? std::string() : fmt::format(" ({})", suggestion));
  }

  std::string source_;
  int line_;
  std::string key_;
  std::string reason_;
};

/// A run that went unstable (NaN, negative density, collapsing time step).
/// `stateTime` is the time the bad state is at (a drift ahead of the run's clock), NaN
/// when it is the run's own time.
class InstabilityError : public std::runtime_error {
 public:
  explicit InstabilityError(const std::string& what, double stateTime = std::numeric_limits<double>::quiet_NaN())
      : std::runtime_error(what), stateTime_(stateTime) {}
  double stateTime() const { return stateTime_; }

 private:
  double stateTime_;
};

/// A checkpoint that cannot be written or used: names the file and the reason.
class CheckpointError : public std::runtime_error {
 public:
  CheckpointError(const std::string& file, const std::string& reason)
      : std::runtime_error(fmt::format("checkpoint {}: {}", file, reason)) {}
};

/// An output directory a run may not write into: names the directory, what it holds and
/// the way out.
class OutputDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Memory ran out after a run had begun to write its outputs: where it stood, and the
/// std::bad_alloc's own text. Built and reported without allocating: no std::string.
class RunOutOfMemory : public std::bad_alloc {
 public:
  RunOutOfMemory(double time, long step, const char* cause) noexcept : time_(time), step_(step) {
    std::snprintf(cause_, sizeof cause_, "%s", cause);
  }
  const char* what() const noexcept override { return "out of memory while running"; }
  double time() const noexcept { return time_; }  ///< the time the run had reached [s]
  long step() const noexcept { return step_; }    ///< the steps it had taken
  const char* cause() const noexcept { return cause_; }

 private:
  double time_;
  long step_;
  char cause_[96];
};

}  // namespace undex
