// Set-up: the fictitious interface particles on the faces of the explosives' regions.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "boundary/interface_layer.hpp"
#include "core/particles.hpp"
#include "io/case.hpp"

namespace undex {

/// The interface markers, laid on the faces of the explosives' regions that face another
/// material: faces inside the domain (not on its boundary or the axis), dx apart, with
/// the corners where two such faces meet.
template <int D>
InterfaceLayer<D> seedInterface(const Particles<D>& P, const CaseSpec& c, const std::vector<int>& burnOf) {
  // Without the repulsion (interface.enabled = false) the markers still ride with the
  // flow, as passive tracers of the boundary, so that mixing can be measured either way.
  const auto explosives = std::count_if(burnOf.begin(), burnOf.end(), [](int b) { return b >= 0; });
  if (explosives == 0 || static_cast<std::size_t>(explosives) == c.materials.size()) return {};
  const double dx = c.particles.dx;
  const auto& g = c.geometry;
  std::vector<Vec<D>> sites;
  for (const auto& r : c.regions) {
    const int m = static_cast<int>(std::find_if(c.materials.begin(), c.materials.end(),
                                                [&](const auto& mm) { return mm.name == r.material; }) -
                                   c.materials.begin());
    if (burnOf[static_cast<std::size_t>(m)] < 0) continue;
    // The faces where the lattice puts them: half a spacing beyond the outermost
    // particles of the region, so that no marker sits on a particle when a face of the
    // box falls on a lattice site (a particle on a marker gets an enormous kick).
    std::array<double, D> boxMin{}, boxMax{};
    for (int k = 0; k < D; ++k) {
      boxMin[k] = std::numeric_limits<double>::max();
      boxMax[k] = std::numeric_limits<double>::lowest();
    }
    for (std::size_t i = 0; i < P.nReal; ++i) {
      if (P.mat[i] != m) continue;
      bool inside = true;
      for (int k = 0; k < D; ++k)
        inside = inside && P.x[k][i] >= r.boxMin[k] - 0.5 * dx && P.x[k][i] <= r.boxMax[k] + 0.5 * dx;
      if (!inside) continue;
      for (int k = 0; k < D; ++k) {
        boxMin[k] = std::min(boxMin[k], P.x[k][i] - 0.5 * dx);
        boxMax[k] = std::max(boxMax[k], P.x[k][i] + 0.5 * dx);
      }
    }
    for (int k = 0; k < D; ++k)
      if (boxMin[k] > boxMax[k]) boxMin[k] = r.boxMin[k], boxMax[k] = r.boxMax[k];  // no particles
    auto interior = [&](int k, int side) {
      const double x = side == 0 ? r.boxMin[k] : r.boxMax[k];
      const double tol = 1e-9 * (g.max[k] - g.min[k]);
      return x > g.min[k] + tol && x < g.max[k] - tol;
    };
    for (int k = 0; k < D; ++k)
      for (int side = 0; side < 2; ++side) {
        if (!interior(k, side)) continue;
        const double xk = side == 0 ? boxMin[k] : boxMax[k];
        if constexpr (D == 1) {
          sites.push_back(Vec<D>{{xk}});
        } else {
          // A grid on the face over the other axes, clipped to the domain.
          std::array<long, D> count{};
          std::array<double, D> lo{}, step{};
          long total = 1;
          for (int b = 0; b < D; ++b) {
            if (b == k) {
              count[b] = 1;
              continue;
            }
            lo[b] = std::max(boxMin[b], g.min[b]);
            const double hi = std::min(boxMax[b], g.max[b]);
            count[b] = std::max(1L, std::lround((hi - lo[b]) / dx));
            step[b] = (hi - lo[b]) / static_cast<double>(count[b]);
            total *= count[b];
          }
          for (long lin = 0; lin < total; ++lin) {
            long rem = lin;
            Vec<D> x;
            for (int b = 0; b < D; ++b) {
              if (b == k) {
                x[b] = xk;
                continue;
              }
              x[b] = lo[b] + (static_cast<double>(rem % count[b]) + 0.5) * step[b];
              rem /= count[b];
            }
            sites.push_back(x);
          }
          if constexpr (D == 2) {  // corners with the other axis' interior faces
            const int b = 1 - k;
            for (int sb = 0; sb < 2; ++sb)
              if (interior(b, sb) && k == 0) {
                Vec<D> x;
                x[k] = xk;
                x[b] = sb == 0 ? boxMin[b] : boxMax[b];
                sites.push_back(x);
              }
          }
        }
      }
  }
  if constexpr (D == 2) {
    // Polygon order: by angle about the centre of the explosive's boxes, so the markers
    // trace its outline (closed across the axis in axisymmetric runs).
    Vec<D> centre{};
    for (const auto& x : sites) centre += x;
    centre *= 1.0 / static_cast<double>(std::max<std::size_t>(1, sites.size()));
    std::sort(sites.begin(), sites.end(), [&](const Vec<D>& a, const Vec<D>& b) {
      return std::atan2(a[1] - centre[1], a[0] - centre[0]) < std::atan2(b[1] - centre[1], b[0] - centre[0]);
    });
  }
  typename InterfaceLayer<D>::Params p;
  p.strength = c.interface.enabled ? c.interface.strength : 0.0;
  p.range = c.interface.range * dx;
  p.n1 = c.interface.n1;
  p.n2 = c.interface.n2;
  return InterfaceLayer<D>(std::move(sites), p);
}

}  // namespace undex
