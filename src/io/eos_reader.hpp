// The case-file names of the EOS models and how each reads its parameters.
// Adding a model: one entry in eosReaders() (eos_reader.cpp) listing its parameters.
#pragma once

#include <toml++/toml.h>

#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "eos/eos.hpp"
#include "io/toml_table_reader.hpp"

namespace undex {

struct EosReader {
  std::string_view name;                        ///< the case-file spelling, e.g. "ideal-gas"
  std::vector<std::string> keys;                ///< its parameter keys in [materials.X]
  std::function<Eos(const TableReader&)> read;  ///< reads and range-checks the parameters
  std::function<void(const Eos&, toml::table&)> write;  ///< writes the parameters back
  /// Smallest initial pressure [Pa] and specific energy [J/kg] a region may give.
  double minPressure = -std::numeric_limits<double>::infinity();
  double minEnergy = -std::numeric_limits<double>::infinity();
};

/// Every EOS the case file knows, by name.
const std::vector<EosReader>& eosReaders();

/// The entry called `name`, or nullptr.
const EosReader* findEosReader(std::string_view name);

/// Every reader's name, for messages.
std::vector<std::string> eosNames();

}  // namespace undex
