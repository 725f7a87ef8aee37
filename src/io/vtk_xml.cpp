#include "io/vtk_xml.hpp"

#include <bit>
#include <limits>
#include <ostream>

#include <fmt/format.h>

#include "io/atomic_file.hpp"

namespace undex::vtk {

namespace {

constexpr const char* kByteOrder = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

const char* typeName(const Fill& fill) {
  constexpr const char* kNames[] = {"Float64", "Int32", "Int64", "UInt8"};
  return kNames[fill.index()];
}
std::size_t valueBytes(const Fill& fill) {
  constexpr std::size_t kBytes[] = {sizeof(double), sizeof(std::int32_t), sizeof(std::int64_t), sizeof(std::uint8_t)};
  return kBytes[fill.index()];
}

/// The appended size of an array of `tuples` tuples: its values and the UInt64 count in front.
std::uint64_t blockBytes(const DataArray& a, std::size_t tuples) {
  return sizeof(std::uint64_t) + tuples * static_cast<std::size_t>(a.components) * valueBytes(a.fill);
}

/// Escapes the characters an XML attribute cannot hold.
std::string xmlAttribute(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string dataArrayTag(const DataArray& a, std::uint64_t offset, bool named) {
  std::string tag = fmt::format("<DataArray type=\"{}\"", typeName(a.fill));
  if (named) tag += fmt::format(" Name=\"{}\"", xmlAttribute(a.name));
  if (a.components != 1) tag += fmt::format(" NumberOfComponents=\"{}\"", a.components);
  return tag + fmt::format(" format=\"appended\" offset=\"{}\"/>\n", offset);
}

template <class T>
void writeValues(std::ostream& out, const std::function<void(std::span<T>)>& fill, std::size_t count) {
  std::vector<T> values(count);
  fill(std::span<T>(values));
  const std::uint64_t bytes = count * sizeof(T);
  out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(bytes));
}

/// Vertex k is point k: connectivity k, offset k + 1 (Int32 unless the count needs more).
DataArray indexArray(std::string name, std::int64_t first, std::size_t nPoints) {
  if (nPoints > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) - 1)
    return {std::move(name), 1, std::function<void(std::span<std::int64_t>)>([first](std::span<std::int64_t> v) {
              for (std::size_t k = 0; k < v.size(); ++k) v[k] = first + static_cast<std::int64_t>(k);
            })};
  return {std::move(name), 1, std::function<void(std::span<std::int32_t>)>([first](std::span<std::int32_t> v) {
            for (std::size_t k = 0; k < v.size(); ++k)
              v[k] = static_cast<std::int32_t>(first + static_cast<std::int64_t>(k));
          })};
}

}  // namespace

void writeVertexGrid(const std::filesystem::path& file, std::size_t nPoints, const DataArray& points,
                     const std::vector<DataArray>& pointData, double time) {
  const DataArray connectivity = indexArray("connectivity", 0, nPoints), offsets = indexArray("offsets", 1, nPoints);
  const DataArray types{"types", 1, std::function<void(std::span<std::uint8_t>)>([](std::span<std::uint8_t> v) {
                          for (auto& t : v) t = 1;  // VTK_VERTEX
                        })};
  const std::vector<const DataArray*> cells{&connectivity, &offsets, &types};

  AtomicFile f(file);
  auto& out = f.stream();
  out << "<?xml version=\"1.0\"?>\n"
      << fmt::format("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt64\">\n",
                     kByteOrder)
      << "<UnstructuredGrid>\n<FieldData>\n"
      << fmt::format("<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{}"
                     "</DataArray>\n",
                     time)
      << "</FieldData>\n"
      << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", nPoints, nPoints);
  // The offsets count from the byte after the '_' that opens the appended data.
  std::uint64_t offset = 0;
  auto tag = [&](const DataArray& a, bool named) {
    out << dataArrayTag(a, offset, named);
    offset += blockBytes(a, nPoints);
  };
  out << "<PointData>\n";
  for (const auto& a : pointData) tag(a, true);
  out << "</PointData>\n<Points>\n";
  tag(points, false);
  out << "</Points>\n<Cells>\n";
  for (const DataArray* a : cells) tag(*a, true);
  out << "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";

  // In the order of the offsets above.
  auto block = [&](const DataArray& a) {
    std::visit([&](const auto& fill) { writeValues(out, fill, nPoints * static_cast<std::size_t>(a.components)); },
               a.fill);
  };
  for (const auto& a : pointData) block(a);
  block(points);
  for (const DataArray* a : cells) block(*a);
  out << "\n</AppendedData>\n</VTKFile>\n";
  f.commit();
}

void writeCollection(const std::filesystem::path& file, const std::vector<CollectionEntry>& entries) {
  AtomicFile f(file);
  auto& out = f.stream();
  out << "<?xml version=\"1.0\"?>\n"
      << fmt::format("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"{}\">\n", kByteOrder)
      << "<Collection>\n";
  for (const auto& e : entries)
    out << fmt::format("<DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time, xmlAttribute(e.file));
  out << "</Collection>\n</VTKFile>\n";
  f.commit();
}

}  // namespace undex::vtk
