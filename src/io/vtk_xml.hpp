// The VTK XML formats the snapshots use: an UnstructuredGrid of vertex cells with its data
// appended raw (binary) after the XML header, and the Collection (.pvd) that lists the
// files of a time series. Format: "VTK File Formats", VTK User's Guide 11th ed., §19.3.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace undex::vtk {

/// Fills a DataArray's values, tuple-major (tuple t, component c at t·components + c).
/// The alternative chosen sets the VTK type: Float64, Int32, Int64 or UInt8.
using Fill = std::variant<std::function<void(std::span<double>)>, std::function<void(std::span<std::int32_t>)>,
                          std::function<void(std::span<std::int64_t>)>, std::function<void(std::span<std::uint8_t>)>>;

/// One DataArray: its name, its number of components, and how to fill it. Arrays are
/// filled one at a time while the file is written, so only one is ever held in memory.
struct DataArray {
  std::string name;
  int components = 1;
  Fill fill;
};

/// Writes `file` atomically: an UnstructuredGrid of `nPoints` points, each its own
/// VTK_VERTEX cell, with `points` (3 Float64 components) and `pointData`, every array
/// appended raw with a UInt64 byte count in front; `time` goes into the field data as
/// TimeValue, so a single file opened alone still knows its time.
void writeVertexGrid(const std::filesystem::path& file, std::size_t nPoints, const DataArray& points,
                     const std::vector<DataArray>& pointData, double time);

struct CollectionEntry {
  double time;       ///< the DataSet's timestep [s]
  std::string file;  ///< its path relative to the collection file
};

/// Writes `file` atomically: a VTK Collection (.pvd) listing `entries` in order.
void writeCollection(const std::filesystem::path& file, const std::vector<CollectionEntry>& entries);

}  // namespace undex::vtk
