// Typed, checked reads of keys from a toml++ table, with errors that name the source,
// the line, the full dotted key and the reason (STYLE habit 8).
#pragma once

#include <toml++/toml.h>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace undex {

/// Edit distance between a and b (insertions, deletions, substitutions; ASCII case-folded).
std::size_t levenshtein(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is within a small edit distance
/// (≤ 2, or ≤ a third of the word's length), else nothing.
std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates);

/// "did you mean 'X'?" when a candidate is close, else "<listName>: a, b, c" (empty if
/// `listName` is empty or there are no candidates).
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates,
                       std::string_view listName = {});

/// `path` + "." + `key` (or just `key` at the root); keys that are not bare TOML keys are quoted.
std::string childPath(std::string_view path, std::string_view key);
/// `path` + "[index]".
std::string elementPath(std::string_view path, std::size_t index);

/// Human description of a node's type and (for scalars) value: "a string 'abc'", "an array".
std::string describeNode(const toml::node& node);

/// An allowed interval of a number: open or closed bounds on either side.
struct Range {
  std::optional<double> lo;
  std::optional<double> hi;
  bool loInclusive = true;
  bool hiInclusive = true;

  static Range any() { return {}; }
  static Range above(double lo) { return {lo, std::nullopt, false, true}; }   ///< (lo, ∞)
  static Range atLeast(double lo) { return {lo, std::nullopt, true, true}; }  ///< [lo, ∞)
  static Range between(double lo, bool loIncl, double hi, bool hiIncl) {
    return {lo, hi, loIncl, hiIncl};
  }
  bool contains(double v) const;
  /// "greater than 0", "at least 0", "in (0, 1]"; empty for any().
  std::string describe() const;
};

/// Formats a number the way it reads back: shortest round-trip form.
std::string formatNumber(double v);

/// Where the keys came from: the source name for messages, and which dotted paths a
/// --set override wrote (errors on those, or below them, are reported against "--set").
class ReadContext {
 public:
  explicit ReadContext(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  /// Records that `path` (e.g. "regions[0].density") was written by the override `text`.
  void markOverridden(std::string path, std::string text);
  /// The override that wrote `path` or one of its parents, if any.
  const std::string* overrideFor(std::string_view path) const;

  /// Throws CaseError for `key`; `line` is used unless an override wrote the key.
  [[noreturn]] void fail(int line, const std::string& key, const std::string& reason,
                         const std::string& hint = {}) const;

 private:
  struct Override {
    std::string path;
    std::string text;
  };
  std::string source_;
  std::vector<Override> overrides_;
};

/// Line where a node starts in its source, 0 if unknown (e.g. built in code).
int lineOf(const toml::node* node);

/// Reads keys from one table. Every getter checks the type (integers are accepted
/// where a number is expected) and, where given, the range; failures throw CaseError.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, const ReadContext& ctx)
      : table_(&table), path_(std::move(path)), ctx_(&ctx) {}

  const toml::table& table() const { return *table_; }
  const std::string& path() const { return path_; }
  const ReadContext& context() const { return *ctx_; }
  std::string keyPath(std::string_view key) const { return childPath(path_, key); }
  int line() const { return lineOf(table_); }

  /// Fails on the first key (in table order) not in `allowed`, suggesting the closest
  /// allowed key; `note` is appended to the reason (e.g. which axes the geometry has).
  void allowOnly(const std::vector<std::string>& allowed, std::string_view note = {}) const;

  bool has(std::string_view key) const { return table_->get(key) != nullptr; }
  const toml::node* find(std::string_view key) const { return table_->get(key); }

  double requireNumber(std::string_view key, const Range& range = Range::any()) const;
  double number(std::string_view key, double fallback, const Range& range = Range::any()) const;
  std::optional<double> optionalNumber(std::string_view key,
                                       const Range& range = Range::any()) const;
  long integer(std::string_view key, long fallback, const Range& range = Range::any()) const;
  bool boolean(std::string_view key, bool fallback) const;
  std::string requireString(std::string_view key) const;
  std::string string(std::string_view key, std::string fallback) const;
  /// A string that must be one of `choices` (suggesting the closest when not).
  std::string choice(std::string_view key, const std::vector<std::string>& choices,
                     std::optional<std::string> fallback = std::nullopt) const;

  /// An array of numbers; `count` > 0 requires that many (`countNote` explains why,
  /// e.g. "one per axis x, y").
  std::vector<double> requireNumbers(std::string_view key, std::size_t count = 0,
                                     std::string_view countNote = {}) const;
  std::vector<double> numbers(std::string_view key, std::vector<double> fallback,
                              std::size_t count = 0, std::string_view countNote = {}) const;

  TableReader requireTable(std::string_view key) const;
  std::optional<TableReader> optionalTable(std::string_view key) const;

  /// Throws for `key`: the key's line when present, else the line of this table.
  [[noreturn]] void fail(std::string_view key, const std::string& reason,
                         const std::string& hint = {}) const;
  /// Throws for element `index` of the array at `key`, at the element's line.
  [[noreturn]] void failElement(std::string_view key, std::size_t index,
                                const std::string& reason) const;

 private:
  double toNumber(std::string_view key, const toml::node& node, const Range& range) const;
  std::vector<double> toNumbers(std::string_view key, const toml::node& node, std::size_t count,
                                std::string_view countNote) const;
  [[noreturn]] void failMissing(std::string_view key, std::string_view what) const;

  const toml::table* table_;
  std::string path_;
  const ReadContext* ctx_;
};

}  // namespace undex
