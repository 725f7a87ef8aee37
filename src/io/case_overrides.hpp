// --set overrides: "dotted.key=VALUE" applied to a parsed case table before validation.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "io/toml_table_reader.hpp"

namespace undex {

/// Applies each override in order. VALUE is TOML syntax (0.1, [0.1, 0.2], "mls", true);
/// text that does not parse as a TOML value is taken as a bare string. Integer path
/// segments index arrays (regions.0.density=2); missing tables on the way are created.
/// Records every written path in `ctx` so later errors name "--set". Throws CaseError
/// (source "--set") for a malformed override, an index out of range, or a path through
/// a value that is not a table or array.
void applyOverrides(toml::table& root, const std::vector<std::string>& overrides, ReadContext& ctx);

}  // namespace undex
