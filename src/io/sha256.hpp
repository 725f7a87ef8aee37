// SHA-256 (FIPS 180-4), by OpenSSL's EVP interface: the digests of the checkpoints' data.
#pragma once

#include <cstddef>
#include <span>
#include <string>

struct evp_md_ctx_st;  // OpenSSL's EVP_MD_CTX

namespace undex {

/// A running SHA-256 of the bytes given to update(); hex() ends it.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(std::span<const std::byte> bytes);
  /// The digest as 64 lowercase hexadecimal digits; the object takes no more bytes after.
  std::string hex();

 private:
  evp_md_ctx_st* ctx_;
};

/// The SHA-256 of `bytes`, as 64 lowercase hexadecimal digits.
std::string sha256Hex(std::span<const std::byte> bytes);

}  // namespace undex
