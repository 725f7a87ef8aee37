// Shapes: signed distances against hand-computed values, volumes by quadrature against the
// closed forms, and the STL surface through VTK.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/closed_surface.hpp"
#include "geometry/shape.hpp"
#include "support/stl_files.hpp"
#include "support/temp_dir.hpp"

namespace undex {
namespace {

constexpr double kPi = std::numbers::pi;

Shape box(std::vector<double> lo, std::vector<double> hi) {
  Shape s;
  s.min = std::move(lo);
  s.max = std::move(hi);
  return s;
}

Shape sphere(std::vector<double> c, double r) {
  Shape s;
  s.kind = ShapeKind::Sphere;
  s.center = std::move(c);
  s.radius = r;
  return s;
}

Shape cylinder(std::vector<double> c, std::vector<double> axis, double r, double length) {
  Shape s;
  s.kind = ShapeKind::Cylinder;
  s.center = std::move(c);
  double n = 0.0;
  for (double a : axis) n += a * a;
  for (double& a : axis) a /= std::sqrt(n);
  s.axis = std::move(axis);
  s.radius = r;
  s.length = length;
  return s;
}

TEST(Shape, SignedDistancesOfTheBoxSphereCylinderAndHalfSpace) {
  const Shape b = box({0.0, 0.0, 0.0}, {2.0, 1.0, 1.0});
  const double centre[3] = {1.0, 0.5, 0.5}, face[3] = {3.0, 0.5, 0.5}, corner[3] = {3.0, 2.0, 0.5};
  EXPECT_DOUBLE_EQ(signedDistance(b, centre, 3), -0.5);  // nearest faces y, z at 0.5
  EXPECT_DOUBLE_EQ(signedDistance(b, face, 3), 1.0);
  EXPECT_DOUBLE_EQ(signedDistance(b, corner, 3), std::sqrt(2.0));  // to the edge (2, 1, z)
  EXPECT_TRUE(contains(b, centre, 3));
  const double onFace[3] = {2.0, 0.5, 0.5};
  EXPECT_TRUE(contains(b, onFace, 3));  // a box holds its faces

  const Shape s = sphere({0.0, 0.0}, 1.0);
  const double p[2] = {3.0, 4.0};
  EXPECT_DOUBLE_EQ(signedDistance(s, p, 2), 4.0);

  // A cylinder along (1, 1, 0)/√2 through the origin, R = 1, L = 4.
  const Shape c = cylinder({0.0, 0.0, 0.0}, {1.0, 1.0, 0.0}, 1.0, 4.0);
  const double onAxis[3] = {0.5, 0.5, 0.0};      // inside, 1 from the curved side
  const double beyondEnd[3] = {2.0, 2.0, 0.0};   // along the axis at 2√2 > L/2 = 2
  const double across[3] = {0.0, 0.0, 3.0};      // 3 from the axis at its middle
  const double rim[3] = {2.0 * std::sqrt(0.5) + 0.0, 2.0 * std::sqrt(0.5), 2.0};  // end cap centre + 2 z
  EXPECT_NEAR(signedDistance(c, onAxis, 3), -1.0, 1e-15);
  EXPECT_NEAR(signedDistance(c, beyondEnd, 3), 2.0 * std::sqrt(2.0) - 2.0, 1e-15);
  EXPECT_NEAR(signedDistance(c, across, 3), 2.0, 1e-15);
  EXPECT_NEAR(signedDistance(c, rim, 3), 1.0, 1e-15);  // 1 beyond the rim, in the end plane

  Shape h;
  h.kind = ShapeKind::HalfSpace;
  h.point = {0.0, 1.0};
  h.normal = {0.0, 1.0};
  const double below[2] = {5.0, 0.25};
  EXPECT_DOUBLE_EQ(signedDistance(h, below, 2), -0.75);  // inside: the side the normal points away from
}

TEST(Shape, BoundingBoxOfATiltedCylinder) {
  const Shape c = cylinder({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 1.0, 4.0);
  std::vector<double> lo, hi;
  boundingBox(c, 3, lo, hi);
  EXPECT_EQ(lo, (std::vector<double>{-1.0, -1.0, -2.0}));
  EXPECT_EQ(hi, (std::vector<double>{1.0, 1.0, 2.0}));
  const Shape t = cylinder({0.0, 0.0}, {1.0, 1.0}, 1.0, 2.0);  // 2D: a rotated 2 × 2 square
  boundingBox(t, 2, lo, hi);
  EXPECT_NEAR(hi[0], std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(lo[1], -std::sqrt(2.0), 1e-15);
}

// The quadrature against the closed forms. Its error is that of the cut cells' sub-samples:
// with k = 16 (2D) or 8 (3D) sub-cells per side, 10 cells across the radius, the relative
// error is a few 1e-5; 2e-4 bounds it with margin.
constexpr double kQuadratureTol = 2e-4;

TEST(Shape, VolumesByQuadratureMatchTheClosedForms) {
  const double R = 1.0, dx = 0.1;
  // 3D, wholly inside, off the lattice.
  const Shape s3 = sphere({0.013, -0.021, 0.007}, R);
  const double v3 = volumeInBox(s3, 3, 0, {-2.0, -2.0, -2.0}, {2.0, 2.0, 2.0}, dx);
  EXPECT_NEAR(v3 / (4.0 / 3.0 * kPi), 1.0, kQuadratureTol);
  EXPECT_DOUBLE_EQ(*exactVolume(s3, 3, 0), 4.0 / 3.0 * kPi);
  // An octant of it: the sphere at the origin of a domain [0, 2]³.
  const Shape o = sphere({0.0, 0.0, 0.0}, R);
  EXPECT_NEAR(volumeInBox(o, 3, 0, {0.0, 0.0, 0.0}, {2.0, 2.0, 2.0}, dx) / (kPi / 6.0), 1.0, kQuadratureTol);
  // r–z: the half disc of a sphere on the axis, as the solid of revolution.
  const Shape rz = sphere({0.0, 0.3}, R);
  EXPECT_NEAR(volumeInBox(rz, 2, 1, {0.0, -2.0}, {2.0, 2.0}, dx) / (4.0 / 3.0 * kPi), 1.0, kQuadratureTol);
  // 1D spherical: shells.
  EXPECT_NEAR(volumeInBox(sphere({0.0}, R), 1, 2, {0.0}, {2.0}, dx) / (4.0 / 3.0 * kPi), 1.0, 1e-12);
  // A tilted cylinder in 3D; a cylinder along z in r–z.
  const Shape c3 = cylinder({0.0, 0.0, 0.0}, {1.0, 2.0, 2.0}, 0.5, 2.0);
  EXPECT_NEAR(volumeInBox(c3, 3, 0, {-2.0, -2.0, -2.0}, {2.0, 2.0, 2.0}, dx) / (kPi * 0.25 * 2.0), 1.0,
              kQuadratureTol);
  const Shape crz = cylinder({0.0, 0.0}, {0.0, 1.0}, 0.5, 1.0);
  EXPECT_NEAR(volumeInBox(crz, 2, 1, {0.0, -1.0}, {1.0, 1.0}, dx) / (kPi * 0.25), 1.0, kQuadratureTol);
  // A half space below z = 0.25 in the unit cube.
  Shape h;
  h.kind = ShapeKind::HalfSpace;
  h.point = {0.0, 0.0, 0.25};
  h.normal = {0.0, 0.0, 1.0};
  EXPECT_NEAR(volumeInBox(h, 3, 0, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, dx), 0.25, 1e-12);
  EXPECT_FALSE(exactVolume(h, 3, 0).has_value());
}

std::string write(const testing::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir.path / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(ClosedSurface, ReadsAnStlCubeWithAnyWinding) {
  const testing::TempDir dir("stl_cube");
  const auto s = ClosedSurface::readStl(write(dir, "cube.stl", testing::cubeStl(2.0, true, false)));
  EXPECT_EQ(s->triangles(), 12u);
  EXPECT_NEAR(s->volume(), 8.0, 1e-9);
  const double centre[3] = {1.0, 1.0, 1.0}, out[3] = {3.0, 1.0, 1.0}, near[3] = {1.0, 1.0, 1.75};
  EXPECT_NEAR(s->signedDistance(centre), -1.0, 1e-9);
  EXPECT_NEAR(s->signedDistance(out), 1.0, 1e-9);
  EXPECT_NEAR(s->signedDistance(near), -0.25, 1e-9);
  Shape shape;
  shape.kind = ShapeKind::Surface;
  shape.surface = s;
  EXPECT_NEAR(volumeInBox(shape, 3, 0, {-1.0, -1.0, -1.0}, {3.0, 3.0, 3.0}, 0.2), 8.0, 1e-9);
}

TEST(ClosedSurface, RefusesOpenMissingAndForeignFiles) {
  const testing::TempDir dir("stl_bad");
  auto reason = [](const std::string& path) {
    try {
      (void)ClosedSurface::readStl(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string open = reason(write(dir, "open.stl", testing::cubeStl(1.0, false, true)));
  EXPECT_NE(open.find("is not a closed surface: 3 edges"), std::string::npos) << open;
  const std::string missing = reason((dir.path / "nothing.stl").string());
  EXPECT_NE(missing.find("no such file"), std::string::npos) << missing;
  const std::string foreign = reason(write(dir, "text.stl", "this is not an stl file\n"));
  EXPECT_NE(foreign.find("holds no triangles"), std::string::npos) << foreign;
}

}  // namespace
}  // namespace undex
