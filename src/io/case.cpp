#include "io/case.hpp"

namespace undex {

int dimension(GeometryType g) {
  switch (g) {
    case GeometryType::Planar:
    case GeometryType::Cylindrical:
    case GeometryType::Spherical:
      return 1;
    case GeometryType::Cartesian2D:
    case GeometryType::Axisymmetric:
      return 2;
    case GeometryType::Cartesian3D:
      return 3;
  }
  return 1;
}

int radialIndex(GeometryType g) {
  switch (g) {
    case GeometryType::Cylindrical:
    case GeometryType::Axisymmetric:
      return 1;
    case GeometryType::Spherical:
      return 2;
    case GeometryType::Planar:
    case GeometryType::Cartesian2D:
    case GeometryType::Cartesian3D:
      return 0;
  }
  return 0;
}

std::vector<std::string> axisNames(GeometryType g) {
  switch (g) {
    case GeometryType::Planar:
      return {"x"};
    case GeometryType::Cylindrical:
    case GeometryType::Spherical:
      return {"r"};
    case GeometryType::Cartesian2D:
      return {"x", "y"};
    case GeometryType::Axisymmetric:
      return {"r", "z"};
    case GeometryType::Cartesian3D:
      return {"x", "y", "z"};
  }
  return {"x"};
}

std::string geometryName(GeometryType g) {
  switch (g) {
    case GeometryType::Planar:
      return "planar";
    case GeometryType::Cylindrical:
      return "cylindrical";
    case GeometryType::Spherical:
      return "spherical";
    case GeometryType::Cartesian2D:
      return "cartesian-2d";
    case GeometryType::Axisymmetric:
      return "axisymmetric";
    case GeometryType::Cartesian3D:
      return "cartesian-3d";
  }
  return "planar";
}

}  // namespace undex
