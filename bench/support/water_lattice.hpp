// The particles of the micro-benchmarks: water near rest on a jittered lattice, binned as
// the simulation bins them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "core/particles.hpp"
#include "eos/eos.hpp"
#include "kernel/cubic_spline.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/rhs_options.hpp"

namespace undex::bench {

inline constexpr double kSpacing = 1e-3;  ///< lattice spacing dx [m]
inline constexpr double kHFactor = 1.6;   ///< h = 1.6 dx, as the cases
inline constexpr double kJitter = 0.1;    ///< largest offset from a lattice site, per axis [dx]
/// Cell side / mean h: the value of Simulation::kCellPerH (src/sim/simulation.hpp).
inline constexpr double kCellPerH = 1.4;

/// Sites per side of the lattice closest to n particles in D dimensions.
template <int D>
std::size_t sitesPerSide(std::size_t n) {
  return static_cast<std::size_t>(std::lround(std::pow(static_cast<double>(n), 1.0 / D)));
}

/// Bin the particles as Simulation::binParticles does: cells of kCellPerH · mean h,
/// queries without a radius at 2 h_max.
template <int D>
void binLikeTheSimulation(const Particles<D>& P, CellList<D>& cells) {
  double hMax = 0.0, hSum = 0.0;
  for (std::size_t i = 0; i < P.nReal; ++i) {
    hMax = std::max(hMax, P.h[i]);
    hSum += P.h[i];
  }
  cells.build(P.x, P.size(), kCellPerH * hSum / static_cast<double>(P.nReal), CubicSpline<D>::kSupport * hMax);
}

/// Water near rest on a lattice of sitesPerSide<D>(n)^D sites dx apart (from dx/2 off the
/// origin, so r > 0 in r–z), each moved by up to ±kJitter dx per axis: ρ = 1000 (1 ± 1e-3)
/// kg/m³, p = 1e5 (1 ± 1e-2) Pa, e and c from the paper's Mie–Grüneisen water, |v_k| ≤ 1 m/s,
/// h = 1.6 dx, m = ρ × the site's volume (a ring of 2πr dx² for alpha = 1). No mirrors
/// (nReal = size). Re-ordered by cell, as the simulation keeps its particles.
template <int D>
Particles<D> waterLattice(std::size_t n, int alpha, std::uint64_t seed = 20240601) {
  const Eos water = MieGruneisen{};
  const std::size_t side = sitesPerSide<D>(n);
  std::size_t total = 1;
  for (int k = 0; k < D; ++k) total *= side;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);

  Particles<D> Q;
  Q.resizeState(total);
  for (std::size_t s = 0; s < total; ++s) {
    std::size_t rem = s;
    for (int k = 0; k < D; ++k) {
      const auto site = static_cast<double>(rem % side);
      rem /= side;
      Q.x[k][s] = (site + 0.5 + kJitter * unit(rng)) * kSpacing;
      Q.v[k][s] = unit(rng);
    }
    Q.rho[s] = 1000.0 * (1.0 + 1e-3 * unit(rng));
    Q.p[s] = 1e5 * (1.0 + 1e-2 * unit(rng));
    Q.e[s] = energyFromPressure(water, Q.rho[s], Q.p[s]);
    Q.c[s] = soundSpeed(water, Q.rho[s], Q.e[s]);
    Q.h[s] = kHFactor * kSpacing;
    double volume = std::pow(kSpacing, D);
    if (alpha == 1) volume *= 2.0 * std::numbers::pi * Q.x[0][s];
    Q.m[s] = Q.rho[s] * volume;
    Q.mat[s] = 0;
    Q.id[s] = static_cast<std::int64_t>(s);
    Q.burn[s] = 1.0;
    Q.tLight[s] = 0.0;
  }
  Q.nReal = total;

  CellList<D> cells;
  binLikeTheSimulation(Q, cells);
  // In the order Simulation::sortByCell leaves them: along a Z-order curve over the cells.
  std::vector<std::uint32_t> order;
  std::vector<std::uint64_t> keys;
  cells.curveOrder(order, keys);
  return Q.select(order);
}

/// Right-hand-side options for one material, the paper's water (α = 0.5, β = 2, η = 0.01).
inline RhsOptions waterOptions(int alpha) {
  RhsOptions opt;
  opt.alpha = alpha;
  opt.setViscosity({.alpha = {0.5}, .beta = {2.0}, .eta = {0.01}});
  return opt;
}

}  // namespace undex::bench
