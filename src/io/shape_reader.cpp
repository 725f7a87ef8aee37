#include "io/shape_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "geometry/closed_surface.hpp"
#include "io/case_reader_sections.hpp"

namespace undex::case_reader {

namespace {

/// `key` as a unit vector (its norm must be positive and finite).
std::vector<double> readDirection(const TableReader& r, std::string_view key, std::size_t dim, GeometryType g) {
  std::vector<double> v = r.requireNumbers(key, dim, perAxis(g));
  double n2 = 0.0;
  for (const double a : v) n2 += a * a;
  const double n = std::sqrt(n2);
  if (!(n > 0.0) || !std::isfinite(n)) r.fail(key, "must be a direction: a non-zero vector of finite length");
  for (double& a : v) a /= n;
  return v;
}

/// The direction is ±the last axis (z in r–z) within round-off.
bool alongAxis(const std::vector<double>& u) {
  constexpr double tol = 1e-12;  // a unit vector's components, typed as 0 and ±1
  for (std::size_t k = 0; k + 1 < u.size(); ++k)
    if (std::fabs(u[k]) > tol) return false;
  return true;
}

void checkRepresentable(const TableReader& r, const Shape& s, GeometryType g) {
  const std::string geometry = geometryName(g);
  const int alpha = radialIndex(g), dim = dimension(g);
  if (s.kind == ShapeKind::Surface && g != GeometryType::Cartesian3D)
    r.fail("shape", fmt::format("an stl surface is a 3D solid: it needs geometry cartesian-3d, got {}", geometry));
  if (alpha == 0 || s.kind == ShapeKind::Box) return;
  // Radial geometries: the coordinates stand for a solid of revolution.
  if (dim == 1) {
    if (s.kind == ShapeKind::Sphere && alpha == 2) {
      if (s.center[0] != 0.0)
        r.fail("center", fmt::format("in the spherical geometry a sphere must be centred on r = 0 (an interval "
                                     "in r), got center = [{}]", formatNumber(s.center[0])));
      return;
    }
    r.fail("shape", fmt::format("a {} is not a solid the {} geometry can represent (a box in r is a {} shell)",
                                shapeName(s.kind), geometry, alpha == 2 ? "spherical" : "cylindrical"));
  }
  // r–z: about the z axis.
  switch (s.kind) {
    case ShapeKind::Sphere:
      if (s.center[0] != 0.0)
        r.fail("center", fmt::format("in r–z a sphere must be centred on the axis (center = [0, z]): one off it would "
                                     "be a torus, got r = {}", formatNumber(s.center[0])));
      return;
    case ShapeKind::Cylinder:
      if (!alongAxis(s.axis))
        r.fail("axis", "in r–z a cylinder must lie along the z axis (axis = [0, 1]): one across it is not a solid "
                       "of revolution");
      if (s.center[0] != 0.0)
        r.fail("center", fmt::format("in r–z a cylinder must be centred on the axis (center = [0, z]), got r = {}",
                                     formatNumber(s.center[0])));
      return;
    case ShapeKind::HalfSpace:
      if (!alongAxis(s.normal))
        r.fail("normal", "in r–z a half space must be bounded by a plane z = const (normal = [0, ±1]); another "
                         "normal would make a cone or a cylinder, not a half space");
      return;
    default: return;
  }
}

}  // namespace

std::vector<std::string> shapeKeys() {
  return {"shape", "min", "max", "center", "radius", "axis", "length", "point", "normal", "file"};
}

Shape readShape(const TableReader& r, const GeometrySpec& geometry) {
  const auto dim = geometry.min.size();
  const auto axes = axisNames(geometry.type);
  const std::string name = r.choice("shape", {"box", "sphere", "cylinder", "half_space", "stl"}, "box");
  Shape s;
  // Each shape's keys, and no other shape's.
  auto only = [&](std::vector<std::string> mine) {
    for (const std::string k : {"min", "max", "radius", "axis", "length", "point", "normal", "file"}) {
      if (std::find(mine.begin(), mine.end(), k) != mine.end() || !r.has(k)) continue;
      r.fail(k, fmt::format("not a key of shape = \"{}\" (its keys: {})", name, join(mine)));
    }
  };
  if (name == "box") {
    only({"min", "max"});
    s.kind = ShapeKind::Box;
    s.min = r.requireNumbers("min", dim, perAxis(geometry.type));
    s.max = r.requireNumbers("max", dim, perAxis(geometry.type));
    for (std::size_t k = 0; k < dim; ++k) {
      if (s.max[k] <= s.min[k]) {
        r.failElement("max", k,
                      fmt::format("must be greater than {}.min[{}] = {} (axis {}), got {}", r.path(), k,
                                  formatNumber(s.min[k]), axes[k], formatNumber(s.max[k])));
      }
    }
  } else if (name == "sphere") {
    only({"center", "radius"});
    s.kind = ShapeKind::Sphere;
    s.center = r.requireNumbers("center", dim, perAxis(geometry.type));
    s.radius = r.requireNumber("radius", Range::above(0.0));
  } else if (name == "cylinder") {
    only({"center", "axis", "radius", "length"});
    s.kind = ShapeKind::Cylinder;
    s.center = r.requireNumbers("center", dim, perAxis(geometry.type));
    s.axis = readDirection(r, "axis", dim, geometry.type);
    s.radius = r.requireNumber("radius", Range::above(0.0));
    s.length = r.requireNumber("length", Range::above(0.0));
  } else if (name == "half_space") {
    only({"point", "normal"});
    s.kind = ShapeKind::HalfSpace;
    s.point = r.requireNumbers("point", dim, perAxis(geometry.type));
    s.normal = readDirection(r, "normal", dim, geometry.type);
  } else {
    only({"file"});
    s.kind = ShapeKind::Surface;
    if (geometry.type != GeometryType::Cartesian3D) checkRepresentable(r, s, geometry.type);
    s.file = r.requireString("file");
    const std::filesystem::path given(s.file);
    const std::filesystem::path dir = std::filesystem::path(r.context().source()).parent_path();
    s.resolvedFile = (given.is_absolute() ? given : dir / given).lexically_normal().string();
    try {
      s.surface = ClosedSurface::readStl(s.resolvedFile);
    } catch (const std::bad_alloc&) {  // memory, not the file
      throw;
    } catch (const std::exception& e) {
      r.fail("file", e.what());
    }
  }
  checkRepresentable(r, s, geometry.type);

  std::vector<double> lo, hi;
  boundingBox(s, static_cast<int>(dim), lo, hi);
  for (std::size_t k = 0; k < dim; ++k) {
    if (hi[k] <= geometry.min[k] || lo[k] >= geometry.max[k]) {
      r.context().fail(r.line(), r.path(),
                       fmt::format("the {} does not overlap the domain along {}: region [{}, {}], domain [{}, {}]",
                                   name == "half_space" ? "half space" : name, axes[k], formatNumber(lo[k]),
                                   formatNumber(hi[k]), formatNumber(geometry.min[k]),
                                   formatNumber(geometry.max[k])));
    }
  }
  if (s.kind == ShapeKind::HalfSpace) {
    // Unbounded: it overlaps the domain when a corner of the domain lies inside.
    bool any = false;
    for (std::size_t corner = 0; corner < (std::size_t{1} << dim) && !any; ++corner) {
      double x[3];
      for (std::size_t k = 0; k < dim; ++k) x[k] = (corner >> k) & 1 ? geometry.max[k] : geometry.min[k];
      any = signedDistance(s, x, static_cast<int>(dim)) < 0.0;
    }
    if (!any) r.context().fail(r.line(), r.path(), "the half space does not overlap the domain: every corner of the "
                                                   "domain is on the side its normal points to");
  }
  return s;
}

}  // namespace undex::case_reader
