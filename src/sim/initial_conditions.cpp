#include "sim/initial_conditions.hpp"

#include <algorithm>

namespace undex {

Lattice makeLattice(const CaseSpec& c) {
  Lattice lat;
  const int dim = dimension(c.geometry.type);
  for (int k = 0; k < dim; ++k) {
    const double extent = c.geometry.max[k] - c.geometry.min[k];
    const long n = std::max(1L, std::lround(extent / c.particles.dx));
    lat.count.push_back(n);
    lat.spacing.push_back(extent / static_cast<double>(n));
  }
  return lat;
}

double latticeVolume(const std::vector<double>& spacing, int alpha, double r) {
  double v = 1.0;
  for (const double s : spacing) v *= s;
  if (alpha == 1) return v * 2.0 * std::numbers::pi * r;
  if (alpha == 2) {
    // Exact shell: 4π/3 (r₊³ − r₋³) = 4π r² dr + π dr³/3.
    const double dr = spacing[0];
    return 4.0 * std::numbers::pi * r * r * dr + std::numbers::pi * dr * dr * dr / 3.0;
  }
  return v;
}

bool regionContains(const RegionSpec& r, const double* x, int dim) {
  for (int k = 0; k < dim; ++k)
    if (x[k] < r.boxMin[k] || x[k] > r.boxMax[k]) return false;
  return true;
}

double regionWeight(const RegionSpec& r, const GeometrySpec& g, const double* x, int dim, double width) {
  if (width <= 0.0) return regionContains(r, x, dim) ? 1.0 : 0.0;
  double w = 1.0;
  for (int k = 0; k < dim; ++k) {
    const double tol = 1e-9 * (g.max[k] - g.min[k]);
    if (r.boxMin[k] > g.min[k] + tol) w *= 0.5 * (1.0 + std::tanh((x[k] - r.boxMin[k]) / width));
    if (r.boxMax[k] < g.max[k] - tol) w *= 0.5 * (1.0 + std::tanh((r.boxMax[k] - x[k]) / width));
  }
  return w;
}

}  // namespace undex
