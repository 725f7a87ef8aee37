// Files written under a temporary name and renamed into place, so a killed run never
// leaves a half-written file behind.
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "io/fault_injection.hpp"

namespace undex {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target)
      : target_(std::move(target)), tmp_(target_.string() + ".tmp") {
    try {
      out_.open(tmp_, std::ios::out | std::ios::trunc | std::ios::binary);
    } catch (...) {  // the file is made before the stream's buffer, whose allocation can fail
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
      throw;
    }
    if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (!committed_) {
      out_.close();
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
    }
  }

  std::ofstream& stream() { return out_; }

  /// Flush, close and rename into place. A write that fails (a full disk) throws, naming
  /// the temporary file, which the destructor removes; the target is left as it was.
  void commit() {
    injectedWriteDelay(target_);
    if (injectedWriteFailure(target_)) {
      out_.close();
      throw std::runtime_error("error writing " + tmp_.string() + ": " + std::strerror(ENOSPC) +
                               " (injected by UNDEX_FAIL_WRITE)");
    }
    // The reason: the errno of the write that failed, before the close or in it.
    const int earlier = out_ ? 0 : errno;
    errno = 0;
    out_.close();
    const int reason = errno != 0 ? errno : earlier;
    if (!out_)
      throw std::runtime_error("error writing " + tmp_.string() +
                               (reason != 0 ? ": " + std::string(std::strerror(reason)) : std::string()));
    std::filesystem::rename(tmp_, target_);
    committed_ = true;
  }

 private:
  std::filesystem::path target_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace undex
