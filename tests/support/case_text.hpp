// Helpers for tests that read case files from text: edit a fixture, find a line, catch the error.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/case.hpp"

namespace undex::testing {

/// `text` with the first `from` replaced by `to` (a test failure if `from` is absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "fixture does not contain: " << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

/// The 1-based line of the first `needle` at or after `from`.
inline int lineAt(const std::string& text, const std::string& needle, std::size_t from = 0) {
  const auto pos = text.find(needle, from);
  EXPECT_NE(pos, std::string::npos) << "text does not contain: " << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

/// The CaseError that reading `text` as the file `source` throws (a test failure if none).
inline CaseError caseErrorOf(const std::string& text, const std::string& source,
                             const std::vector<std::string>& overrides = {}) {
  try {
    readCaseText(text, source, overrides);
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a CaseError";
  return CaseError("", -1, "", "");
}

}  // namespace undex::testing
