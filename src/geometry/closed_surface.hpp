// A closed triangulated surface read from an STL file (VTK, in a module loaded on demand, behind a small interface).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>

namespace undex {

/// A watertight, consistently oriented triangle mesh and what a region needs of it: the
/// signed distance of a point (for the inside test and the edge smoothing), the enclosed
/// volume and the bounds. VTK does the work (vtkSTLReader, vtkFeatureEdges,
/// vtkPolyDataNormals, vtkImplicitPolyDataDistance, vtkMassProperties): it is the library
/// the project's plots already use, and it gives the reader, the orientation, the signed
/// distance and the volume in one well-kept package. It lives in a module of its own
/// (undex_stl.so beside the executable, geometry/stl_module/), loaded when the first
/// surface is read: linked into undex, VTK's libraries took 18 MB of every process's
/// memory. Not thread-safe: the distance query reuses one cell locator, so set-up calls it
/// from one thread.
class ClosedSurface {
 public:
  /// Reads and checks `path` (ASCII or binary STL). Throws std::runtime_error with the
  /// reason when it cannot be read, has no triangles, or is not closed (boundary or
  /// non-manifold edges), since a point's inside is then undefined.
  static std::shared_ptr<const ClosedSurface> readStl(const std::string& path);

  ~ClosedSurface();
  ClosedSurface(const ClosedSurface&) = delete;
  ClosedSurface& operator=(const ClosedSurface&) = delete;

  /// Distance to the nearest triangle, negative inside (outward normals) [m].
  double signedDistance(const double x[3]) const;
  /// Enclosed volume (divergence theorem over the triangles, vtkMassProperties) [m³].
  double volume() const { return volume_; }
  /// xmin, xmax, ymin, ymax, zmin, zmax [m].
  const std::array<double, 6>& bounds() const { return bounds_; }
  std::size_t triangles() const { return triangles_; }

 private:
  struct Impl;
  ClosedSurface();
  std::unique_ptr<Impl> impl_;
  double volume_ = 0.0;
  std::array<double, 6> bounds_{};
  std::size_t triangles_ = 0;
};

}  // namespace undex
