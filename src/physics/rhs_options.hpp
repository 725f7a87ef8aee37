// What the right-hand side needs to know besides the particles, resolved once at set-up.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

#include "physics/viscosity.hpp"

namespace undex {

struct RhsOptions {
  int alpha = 0;              ///< radial index α: 0 planar, 1 cylindrical/axisymmetric, 2 spherical
  double conditionLimit = 1e8;  ///< MLS fallback threshold on the condition estimate
  /// Below r = axisEpsilon·h the hoop term uses the limit v_r/r → ∂v_r/∂r (DESIGN §2).
  double axisEpsilon = 0.01;
  /// The conservative MLS form's floor on a compressing h's sampling quality κ
  /// (SolverSpec::hSamplingFloor; 0: off).
  double hSamplingFloor = 0.0;
  ViscosityTable viscosity;
  /// The pair means of `viscosity`, which the passes read (set by setViscosity).
  ViscosityPairs viscosityPairs;

  void setViscosity(ViscosityTable table) {
    viscosity = std::move(table);
    viscosityPairs = ViscosityPairs(viscosity);
  }
};

/// The real particles a right-hand-side pass updates: all of them (global time steps), or
/// the listed ones (the active rungs of individual time steps). Every other particle is
/// read as a neighbour, never written.
struct ActiveSpan {
  std::span<const std::uint32_t> list;  ///< the active particles, in memory order, when !all
  bool all = true;
  static ActiveSpan everyone() { return {}; }
  static ActiveSpan of(std::span<const std::uint32_t> l) { return {l, false}; }
  std::size_t size(std::size_t nReal) const { return all ? nReal : list.size(); }
  /// The a-th particle of the span.
  std::size_t operator()(std::size_t a) const { return all ? a : list[a]; }
};

struct RhsStats {
  std::size_t pairs = 0;      ///< neighbour pairs evaluated (within the support)
  std::size_t fallbacks = 0;  ///< particles whose MLS matrix fell back to the kernel gradient
};

}  // namespace undex
