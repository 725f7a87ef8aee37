#include "io/toml_table_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace undex {

namespace {

char foldCase(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool isBareKey(std::string_view key) {
  if (key.empty()) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

std::string quoted(std::string_view key) {
  std::string s = "\"";
  for (char c : key) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

std::string joinQuoted(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& item : items) {
    if (!s.empty()) s += ", ";
    s += item;
  }
  return s;
}

}  // namespace

std::size_t levenshtein(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t cost = foldCase(a[i - 1]) == foldCase(b[j - 1]) ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::optional<std::string> best;
  std::size_t bestDistance = limit + 1;
  for (const auto& candidate : candidates) {
    const std::size_t d = levenshtein(word, candidate);
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  return best;
}

std::string suggestion(std::string_view word, const std::vector<std::string>& candidates,
                       std::string_view listName) {
  if (auto match = closestMatch(word, candidates)) return "did you mean '" + *match + "'?";
  if (listName.empty() || candidates.empty()) return {};
  return std::string(listName) + ": " + joinQuoted(candidates);
}

std::string childPath(std::string_view path, std::string_view key) {
  std::string k = isBareKey(key) ? std::string(key) : quoted(key);
  if (path.empty()) return k;
  return std::string(path) + "." + k;
}

std::string elementPath(std::string_view path, std::size_t index) {
  return std::string(path) + "[" + std::to_string(index) + "]";
}

std::string formatNumber(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

std::string describeNode(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string: {
      std::string s = *node.value<std::string>();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "a string '" + s + "'";
    }
    case toml::node_type::integer:
      return fmt::format("an integer {}", *node.value<int64_t>());
    case toml::node_type::floating_point:
      return "a floating-point number " + formatNumber(*node.value<double>());
    case toml::node_type::boolean:
      return *node.value<bool>() ? "a boolean true" : "a boolean false";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

bool Range::contains(double v) const {
  if (lo && (loInclusive ? v < *lo : v <= *lo)) return false;
  if (hi && (hiInclusive ? v > *hi : v >= *hi)) return false;
  return true;
}

std::string Range::describe() const {
  if (lo && hi) {
    return fmt::format("in {}{}, {}{}", loInclusive ? '[' : '(', formatNumber(*lo),
                       formatNumber(*hi), hiInclusive ? ']' : ')');
  }
  if (lo) return (loInclusive ? "at least " : "greater than ") + formatNumber(*lo);
  if (hi) return (hiInclusive ? "at most " : "less than ") + formatNumber(*hi);
  return {};
}

void ReadContext::markOverridden(std::string path, std::string text) {
  overrides_.push_back({std::move(path), std::move(text)});
}

const std::string* ReadContext::overrideFor(std::string_view path) const {
  // The latest override wins, as it does when they are applied.
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    const std::string& p = it->path;
    if (path.size() < p.size() || path.substr(0, p.size()) != p) continue;
    if (path.size() == p.size() || path[p.size()] == '.' || path[p.size()] == '[') {
      return &it->text;
    }
  }
  return nullptr;
}

void ReadContext::fail(int line, const std::string& key, const std::string& reason,
                       const std::string& hint) const {
  if (const std::string* text = overrideFor(key)) {
    throw CaseError("--set", 0, key, reason + " (from --set " + *text + ")", hint);
  }
  throw CaseError(source_, line, key, reason, hint);
}

int lineOf(const toml::node* node) {
  return node ? static_cast<int>(node->source().begin.line) : 0;
}

void TableReader::allowOnly(const std::vector<std::string>& allowed, std::string_view note) const {
  // toml++ keeps keys sorted; report the unknown key that comes first in the file.
  const toml::key* first = nullptr;
  int firstLine = 0;
  for (const auto& [k, v] : *table_) {
    if (std::find(allowed.begin(), allowed.end(), k.str()) != allowed.end()) continue;
    if (!first || lineOf(&v) < firstLine) {
      first = &k;
      firstLine = lineOf(&v);
    }
  }
  if (!first) return;
  const std::string reason = fmt::format("unknown key{}{}", path_.empty() ? "" : fmt::format(" in [{}]", path_),
                                         note.empty() ? std::string() : fmt::format(" {}", note));
  ctx_->fail(firstLine, keyPath(first->str()), reason,
             suggestion(first->str(), allowed, "allowed keys"));
}

void TableReader::fail(std::string_view key, const std::string& reason,
                       const std::string& hint) const {
  const toml::node* node = find(key);
  ctx_->fail(node ? lineOf(node) : line(), keyPath(key), reason, hint);
}

void TableReader::failElement(std::string_view key, std::size_t index,
                              const std::string& reason) const {
  const toml::node* node = find(key);
  int elementLine = lineOf(node);
  if (node && node->is_array() && index < node->as_array()->size()) {
    elementLine = lineOf(node->as_array()->get(index));
  }
  ctx_->fail(node ? elementLine : line(), elementPath(keyPath(key), index), reason);
}

void TableReader::failMissing(std::string_view key, std::string_view what) const {
  std::string reason = "missing required " + std::string(what);
  reason += path_.empty() ? " at the top level" : " in [" + path_ + "]";
  ctx_->fail(line(), keyPath(key), reason);
}

double TableReader::toNumber(std::string_view key, const toml::node& node,
                             const Range& range) const {
  double v = 0.0;
  if (auto i = node.value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else if (auto d = node.value_exact<double>()) {
    v = *d;
  } else {
    fail(key, "expected a number, got " + describeNode(node));
  }
  if (!std::isfinite(v)) fail(key, "must be a finite number, got " + formatNumber(v));
  if (!range.contains(v)) fail(key, "must be " + range.describe() + ", got " + formatNumber(v));
  return v;
}

double TableReader::requireNumber(std::string_view key, const Range& range) const {
  const toml::node* node = find(key);
  if (!node) failMissing(key, "key");
  return toNumber(key, *node, range);
}

double TableReader::number(std::string_view key, double fallback, const Range& range) const {
  const toml::node* node = find(key);
  return node ? toNumber(key, *node, range) : fallback;
}

std::optional<double> TableReader::optionalNumber(std::string_view key, const Range& range) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  return toNumber(key, *node, range);
}

long TableReader::integer(std::string_view key, long fallback, const Range& range) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  if (auto i = node->value_exact<int64_t>()) {
    if (!range.contains(static_cast<double>(*i))) {
      fail(key, "must be " + range.describe() + ", got " + std::to_string(*i));
    }
    return static_cast<long>(*i);
  }
  // A float with an integral value (max_steps = 1e5) is taken as that integer.
  if (auto d = node->value_exact<double>();
      d && std::isfinite(*d) && std::floor(*d) == *d && std::fabs(*d) < 9.0e18) {
    if (!range.contains(*d)) fail(key, "must be " + range.describe() + ", got " + formatNumber(*d));
    return static_cast<long>(*d);
  }
  fail(key, "expected an integer, got " + describeNode(*node));
}

bool TableReader::boolean(std::string_view key, bool fallback) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  if (auto b = node->value_exact<bool>()) return *b;
  fail(key, "expected a boolean (true or false), got " + describeNode(*node));
}

std::string TableReader::requireString(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) failMissing(key, "key");
  if (auto s = node->value_exact<std::string>()) return *s;
  fail(key, "expected a string, got " + describeNode(*node));
}

std::string TableReader::string(std::string_view key, std::string fallback) const {
  return has(key) ? requireString(key) : fallback;
}

std::string TableReader::choice(std::string_view key, const std::vector<std::string>& choices,
                                std::optional<std::string> fallback) const {
  if (!has(key) && fallback) return *fallback;
  std::string value = requireString(key);
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    fail(key, "unknown value '" + value + "' (allowed: " + joinQuoted(choices) + ")",
         suggestion(value, choices));
  }
  return value;
}

std::vector<double> TableReader::toNumbers(std::string_view key, const toml::node& node,
                                           std::size_t count, std::string_view countNote) const {
  const toml::array* arr = node.as_array();
  if (!arr) fail(key, "expected an array of numbers, got " + describeNode(node));
  if (count > 0 && arr->size() != count) {
    std::string reason = fmt::format("expected {} number{}", count, count == 1 ? "" : "s");
    if (!countNote.empty()) reason += " (" + std::string(countNote) + ")";
    fail(key, reason + fmt::format(", got {}", arr->size()));
  }
  std::vector<double> values;
  values.reserve(arr->size());
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& element = *arr->get(i);
    double v = 0.0;
    if (auto n = element.value_exact<int64_t>()) {
      v = static_cast<double>(*n);
    } else if (auto d = element.value_exact<double>()) {
      v = *d;
    } else {
      failElement(key, i, "expected a number, got " + describeNode(element));
    }
    if (!std::isfinite(v)) failElement(key, i, "must be a finite number, got " + formatNumber(v));
    values.push_back(v);
  }
  return values;
}

std::vector<double> TableReader::requireNumbers(std::string_view key, std::size_t count,
                                                std::string_view countNote) const {
  const toml::node* node = find(key);
  if (!node) failMissing(key, "key");
  return toNumbers(key, *node, count, countNote);
}

std::vector<double> TableReader::numbers(std::string_view key, std::vector<double> fallback,
                                         std::size_t count, std::string_view countNote) const {
  const toml::node* node = find(key);
  return node ? toNumbers(key, *node, count, countNote) : fallback;
}

TableReader TableReader::requireTable(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) failMissing(key, "table [" + keyPath(key) + "]");
  if (!node->is_table()) fail(key, "expected a table, got " + describeNode(*node));
  return TableReader(*node->as_table(), keyPath(key), *ctx_);
}

std::optional<TableReader> TableReader::optionalTable(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return requireTable(key);
}

}  // namespace undex
