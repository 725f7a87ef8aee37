// The case reader's section readers shared between its files (src/io/case_reader.cpp reads
// the file and the geometry, time, output, particles, solver, boundaries and probes;
// src/io/case_reader_matter.cpp the materials, their detonation and the regions).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/case.hpp"
#include "io/toml_table_reader.hpp"

namespace undex::case_reader {

/// "a, b, c".
std::string join(const std::vector<std::string>& items, std::string_view sep = ", ");
/// "one per axis x, y" for the geometry's axes (the count note of an array per axis).
std::string perAxis(GeometryType g);

/// [materials.NAME]: equation of state, viscosity, detonation (docs/case-file.md).
std::vector<MaterialSpec> readMaterials(const TableReader& root, const ReadContext& ctx, const GeometrySpec& geometry);
/// [[regions]]: boxes or cylinders of one material and its initial state.
std::vector<RegionSpec> readRegions(const TableReader& root, const GeometrySpec& geometry,
                                    const std::vector<MaterialSpec>& materials, const ReadContext& ctx);

}  // namespace undex::case_reader
