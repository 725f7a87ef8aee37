// Conservation sums: total mass, momentum and energy of the real particles.
#pragma once

#include <array>
#include <vector>

#include "core/particles.hpp"

namespace undex {

template <int D>
struct ConservationSums {
  double mass = 0.0;               ///< Σ m
  std::array<double, D> momentum{};  ///< Σ m v
  double kinetic = 0.0;            ///< Σ ½ m |v|²
  double internal = 0.0;           ///< Σ m e
  double energy() const { return kinetic + internal; }
};

/// Sums over the real particles in their initial order (by id), sequentially, so the
/// result depends neither on the thread count nor on the current sort. Masses are true masses (rings and shells carry their
/// 2πr and 4πr² factors), per unit area in 1D planar and per unit length in 2D Cartesian.
template <int D>
ConservationSums<D> conservationSums(const Particles<D>& P) {
  ConservationSums<D> s;
  const std::vector<std::size_t> byId = orderById(P);
  for (const std::size_t i : byId) {
    const double m = P.m[i];
    double v2 = 0.0;
    for (int k = 0; k < D; ++k) {
      s.momentum[k] += m * P.v[k][i];
      v2 += P.v[k][i] * P.v[k][i];
    }
    s.mass += m;
    s.kinetic += 0.5 * m * v2;
    s.internal += m * P.e[i];
  }
  return s;
}

}  // namespace undex
