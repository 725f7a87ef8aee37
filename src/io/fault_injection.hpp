// The test hook that makes one file write fail, as a full disk would: UNDEX_FAIL_WRITE.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace undex {

/// Which write fails: the `count`-th file written whole (counted from 1), or with a `name`,
/// the `count`-th write of a file of that name ("checkpoint.h5", "0002.csv", "summary.json").
/// Parsed from UNDEX_FAIL_WRITE = "n" or "n:NAME"; unset or empty: none fails.
class WriteFaults {
 public:
  WriteFaults() = default;
  explicit WriteFaults(const char* spec) {
    if (spec == nullptr || *spec == '\0') return;
    const std::string s(spec);
    const std::size_t colon = s.find(':');
    const std::string number = s.substr(0, colon);
    const bool digits = !number.empty() && number.size() < 10 &&
                        number.find_first_not_of("0123456789") == std::string::npos;
    if (digits) count_ = std::stol(number);
    if (!digits || count_ < 1 || (colon != std::string::npos && colon + 1 == s.size()))
      throw std::invalid_argument("UNDEX_FAIL_WRITE=" + s + ": expected n or n:FILE_NAME, n >= 1 (the n-th file "
                                  "write fails, or the n-th write of a file of that name)");
    if (colon != std::string::npos) name_ = s.substr(colon + 1);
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

}  // namespace undex
