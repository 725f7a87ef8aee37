// The test hooks of the files written whole: UNDEX_FAIL_WRITE makes one write fail, as a
// full disk would; UNDEX_SLOW_WRITE holds writes open, so that a test can kill the process
// in the middle of one.
#pragma once

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <utility>

namespace undex {

/// "n" or "n:NAME", n >= 1, the value of a hook's variable: n, and NAME ("" without one).
/// Throws std::invalid_argument naming `variable` and saying what `n` means.
inline std::pair<long, std::string> countAndName(const char* variable, const std::string& spec, const char* meaning) {
  const std::size_t colon = spec.find(':');
  const std::string number = spec.substr(0, colon);
  const bool digits = !number.empty() && number.size() < 10 && number.find_first_not_of("0123456789") == std::string::npos;
  const long n = digits ? std::stol(number) : 0;
  if (n < 1 || (colon != std::string::npos && colon + 1 == spec.size()))
    throw std::invalid_argument(std::string(variable) + "=" + spec + ": expected n or n:FILE_NAME, n >= 1 (" + meaning +
                                ")");
  return {n, colon == std::string::npos ? std::string() : spec.substr(colon + 1)};
}

/// Which write fails: the `count`-th file written whole (counted from 1), or with a `name`,
/// the `count`-th write of a file of that name ("checkpoint.h5", "0002.csv", "summary.json").
/// Parsed from UNDEX_FAIL_WRITE = "n" or "n:NAME"; unset or empty: none fails.
class WriteFaults {
 public:
  WriteFaults() = default;
  explicit WriteFaults(const char* spec) {
    if (spec == nullptr || *spec == '\0') return;
    std::tie(count_, name_) = countAndName("UNDEX_FAIL_WRITE", spec,
                                           "the n-th file write fails, or the n-th write of a file of that name");
  }

  /// Counts a write of `target` and says whether it is the one to fail.
  bool failsNow(const std::filesystem::path& target) {
    if (count_ == 0 || (!name_.empty() && target.filename() != name_)) return false;
    return ++seen_ == count_;
  }

 private:
  long count_ = 0;  // 0: none fails
  std::string name_;
  long seen_ = 0;
};

/// How long each write of a file waits before it is closed and renamed, its temporary file
/// (`NAME.tmp`) on disk: `n` milliseconds, for every file written whole or, with a `name`,
/// for the files of that name. Parsed from UNDEX_SLOW_WRITE = "n" or "n:NAME"; unset or
/// empty: none waits. It opens a window wide enough for a test to kill the process in
/// the middle of a write (tests/sim/test_kill_anywhere.cpp); it changes no byte written.
class WriteDelays {
 public:
  WriteDelays() = default;
  explicit WriteDelays(const char* spec) {
    if (spec == nullptr || *spec == '\0') return;
    std::tie(milliseconds_, name_) =
        countAndName("UNDEX_SLOW_WRITE", spec, "each write waits n ms before it is renamed into place");
  }

  /// The wait before the write of `target` is finished.
  std::chrono::milliseconds delayOf(const std::filesystem::path& target) const {
    if (milliseconds_ == 0 || (!name_.empty() && target.filename() != name_)) return std::chrono::milliseconds(0);
    return std::chrono::milliseconds(milliseconds_);
  }

 private:
  long milliseconds_ = 0;
  std::string name_;
};

/// Whether the write of `target` that AtomicFile::commit is about to finish must fail.
/// The one place the hook lives; every file written whole (snapshots, index.csv, .pvd,
/// envelope.csv, gauge_summary.csv, case.toml, summary.json, checkpoint.h5) goes through it.
///
/// Global state, the one the hook needs: the count of writes so far in this process. The
/// files are written by independent writers that share no object, so the count cannot
/// live in one of them; a parameter threaded through every writer for a test hook would
/// cost more than this. UNDEX_FAIL_WRITE is read once, at the first write. Not thread-safe:
/// files are written from the run's main thread only.
inline bool injectedWriteFailure(const std::filesystem::path& target) {
  static WriteFaults faults(std::getenv("UNDEX_FAIL_WRITE"));
  return faults.failsNow(target);
}

/// Waits as UNDEX_SLOW_WRITE asks before the write of `target` is finished (AtomicFile::commit),
/// with its bytes in `target`.tmp. Read once, at the first write, like UNDEX_FAIL_WRITE;
/// constant afterwards, so no state changes.
inline void injectedWriteDelay(const std::filesystem::path& target) {
  static const WriteDelays delays(std::getenv("UNDEX_SLOW_WRITE"));
  if (const auto wait = delays.delayOf(target); wait.count() > 0) std::this_thread::sleep_for(wait);
}

}  // namespace undex
