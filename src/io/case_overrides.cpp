#include "io/case_overrides.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <limits>
#include <optional>
#include <string_view>

#include "core/error.hpp"
#include "io/toml_nesting.hpp"

namespace undex {

namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

std::vector<std::string> splitKey(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(trim(key.substr(start, dot == std::string_view::npos ? dot : dot - start)));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts;
}

/// `s` cut to its first `n` characters and "…" when longer: a message quotes a key or an
/// override of 100 000 parts so.
std::string abbreviated(const std::string& s, std::size_t n = 60) { return s.size() <= n ? s : s.substr(0, n) + "…"; }

std::optional<std::size_t> parseIndex(std::string_view s) {
  if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  std::size_t index = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), index);
  if (res.ec != std::errc{}) return std::numeric_limits<std::size_t>::max();
  return index;
}

/// The override's value as a one-key table {v = VALUE}: TOML if it parses as exactly
/// one value, else a bare string.
toml::table parseValue(const std::string& value) {
  try {
    toml::table t = toml::parse(std::string_view("v = " + value));  // no source path: see readCase
    if (t.size() == 1 && t.contains("v")) return t;
  } catch (const toml::parse_error&) {
    // Not a TOML value: taken as a bare string below.
  }
  toml::table t;
  t.insert("v", value);
  return t;
}

void applyOne(toml::table& root, const std::string& text, ReadContext& ctx) {
  auto bad = [&](const std::string& key, const std::string& reason) {
    throw CaseError("--set", 0, key, reason + " (in --set " + text + ")");
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) bad("", "expected KEY=VALUE, got '" + text + "'");
  const std::string keyText = trim(std::string_view(text).substr(0, eq));
  const std::vector<std::string> segments = splitKey(keyText);
  if (keyText.empty() ||
      std::any_of(segments.begin(), segments.end(), [](const auto& s) { return s.empty(); })) {
    bad(keyText, "malformed key '" + keyText + "' (expected dotted.key=VALUE)");
  }
  const std::string valueText = trim(std::string_view(text).substr(eq + 1));
  // Both are bounded before toml++ parses the value (it recurses once per level), and so
  // is the tree the override makes: the key's parts, then the value's own levels below v.
  const int valueDepth = std::max(0, tomlNesting("v = " + valueText).depth - 1);
  if (segments.size() + static_cast<std::size_t>(valueDepth) > static_cast<std::size_t>(kMaxTomlDepth)) {
    throw CaseError("--set", 0, abbreviated(keyText),
                    fmt::format("nested more than {} levels deep (the key has {} parts, the value {} levels; in "
                                "--set {})",
                                kMaxTomlDepth, segments.size(), valueDepth, abbreviated(text)));
  }
  toml::table parsed = parseValue(valueText);
  toml::node& value = *parsed.get("v");

  toml::node* current = &root;
  std::string path;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& seg = segments[i];
    const bool last = i + 1 == segments.size();
    std::string next;
    toml::node* child = nullptr;
    if (toml::table* tbl = current->as_table()) {
      next = childPath(path, seg);
      if (last) {
        value.visit([&](auto&& v) { tbl->insert_or_assign(seg, std::move(v)); });
        ctx.markOverridden(next, text);
        return;
      }
      child = tbl->get(seg);
      if (!child) {
        tbl->insert(seg, toml::table{});
        child = tbl->get(seg);
        ctx.markOverridden(next, text);
      }
    } else {
      toml::array* arr = current->as_array();
      const auto index = parseIndex(seg);
      if (!index) {
        bad(path, "'" + path + "' is an array: the next part of the key must be an index (e.g. " +
                      path + ".0), got '" + seg + "'");
      }
      next = elementPath(path, *index);
      if (*index >= arr->size()) {
        bad(next, fmt::format("index {} is out of range: '{}' has {} element{}", *index, path,
                              arr->size(), arr->size() == 1 ? "" : "s"));
      }
      if (last) {
        const auto pos = arr->cbegin() + static_cast<std::ptrdiff_t>(*index);
        value.visit([&](auto&& v) { arr->replace(pos, std::move(v)); });
        ctx.markOverridden(next, text);
        return;
      }
      child = arr->get(*index);
    }
    if (!child->is_table() && !child->is_array()) {
      bad(next,
          "cannot set a key below '" + next + "': it is " + describeNode(*child) + ", not a table");
    }
    current = child;
    path = next;
  }
}

}  // namespace

void applyOverrides(toml::table& root, const std::vector<std::string>& overrides,
                    ReadContext& ctx) {
  for (const auto& text : overrides) applyOne(root, text, ctx);
}

}  // namespace undex
