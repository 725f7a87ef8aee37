// Small particle fixtures shared by the boundary tests.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/particles.hpp"

namespace undex::testing {

/// Gives particle i scalars that are all distinct functions of its index, so a mirror
/// can be traced back to its source (by its mass) and every copied field checked.
template <int D>
void setIdentifyingScalars(Particles<D>& P, std::size_t i) {
  const double k = static_cast<double>(i);
  P.m[i] = 1.0 + k;
  P.rho[i] = 1000.0 + 10.0 * k;
  P.e[i] = 2e5 + k;
  P.h[i] = 0.01 * (1.0 + k);
  P.p[i] = 1e5 * (1.0 + k);
  P.c[i] = 300.0 + k;
  P.mat[i] = static_cast<std::int32_t>(i % 3);
  P.id[i] = static_cast<std::int64_t>(i);
}

}  // namespace undex::testing
