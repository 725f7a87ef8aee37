// SHA-256 (src/io/sha256.hpp) against the test vectors of FIPS 180-4 (NIST's examples),
// in one piece and fed in parts.
#include <gtest/gtest.h>

#include <span>
#include <string>

#include "io/sha256.hpp"

namespace undex {
namespace {

std::string digest(const std::string& text) { return sha256Hex(std::as_bytes(std::span(text))); }

TEST(Sha256, MatchesTheFipsTestVectors) {
  EXPECT_EQ(digest(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(digest("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(digest("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, FedInPartsGivesTheDigestOfTheWhole) {
  const std::string text(1000, 'a');
  Sha256 h;
  const auto bytes = std::as_bytes(std::span(text));
  h.update(bytes.first(1));
  h.update(bytes.subspan(1, 0));
  h.update(bytes.subspan(1, 600));
  h.update(bytes.subspan(601));
  EXPECT_EQ(h.hex(), digest(text));
  EXPECT_NE(digest(text), digest(text.substr(1)));
}

}  // namespace
}  // namespace undex
