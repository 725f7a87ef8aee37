// STL surfaces for the tests that read them (ClosedSurface, the stl shape, the STL module).
#pragma once

#include <string>
#include <utility>

namespace undex::testing {

/// An ASCII STL of the cube [0, a]³, two triangles per face; `flip` reverses the winding of
/// every other triangle (orientation is then VTK's to fix), `drop` leaves one out.
inline std::string cubeStl(double a, bool flip = false, bool drop = false) {
  const double v[8][3] = {{0, 0, 0}, {a, 0, 0}, {a, a, 0}, {0, a, 0}, {0, 0, a}, {a, 0, a}, {a, a, a}, {0, a, a}};
  const int tri[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  std::string s = "solid cube\n";
  for (int t = 0; t < 12; ++t) {
    if (drop && t == 5) continue;
    int i0 = tri[t][0], i1 = tri[t][1], i2 = tri[t][2];
    if (flip && t % 2 == 1) std::swap(i1, i2);
    s += " facet normal 0 0 0\n  outer loop\n";
    for (const int i : {i0, i1, i2}) s += "   vertex " + std::to_string(v[i][0]) + " " + std::to_string(v[i][1]) + " " +
                                          std::to_string(v[i][2]) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid cube\n";
}

}  // namespace undex::testing
