// Standard (conservative) SPH with symmetric pair forces, selectable beside the MLS form,
// in planar, cylindrical/axisymmetric and spherical geometry.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/mls_pair_sums.hpp"
#include "physics/rhs_options.hpp"
#include "physics/viscosity.hpp"

namespace undex {

/// The equations that follow from the SPH Lagrangian L = Σ m (v²/2 − e(ρ)) with
/// ρ_i = η_i / r_i^α, η the density in the particles' own space (Monaghan 1992, ARA&A 30,
/// §2.4, generalised to curvilinear coordinates as in Petschek & Libersky 1993, J. Comput.
/// Phys. 109:76, and García-Senz et al. 2009, MNRAS 392:346), with ν_j = m_j/(2π)^[α=1]
/// (4π)^[α=2] the mass per radian (per steradian), the symmetrised kernel W(|x_ij|, h̄) and
/// P_ij = p_i/(ρ_i² r_i^α) + p_j/(ρ_j² r_j^α):
///   ρ̇_i = (1/r_i^α) Σ_j ν_j v_ij·∇_i W_ij − α ρ_i v_r,i / r_i
///   v̇_i = −Σ_j ν_j (P_ij + Q_ij) ∇_i W_ij + α p_i/(ρ_i r_i) ê_r
///   ė_i = (p_i/ρ_i²) ρ̇_i + ½ Σ_j ν_j Q_ij v_ij·∇_i W_ij
/// with the artificial viscosity Q_ij = Π^M_ij ½(r_i^−α + r_j^−α), Π^M_ij = −Π_ij/ρ̄² (Π_ij of
/// paper Eq. 7, so both formulations share one viscosity). Pair terms are antisymmetric, so
/// Σ m (e + v²/2) is conserved by the semi-discrete equations (and, in planar geometry,
/// momentum to round-off); in planar geometry (α = 0, r^α = 1, ν = m) this is the standard
/// form. Mirror particles across the axis use |r|.
/// r^−α, the radial weight of a particle at radial coordinate r (mirrors across the axis
/// use |r|).
template <int Alpha>
[[gnu::always_inline]] inline double radialWeight(double r) {
  if constexpr (Alpha == 0) return 1.0;
  const double a = std::fabs(r);
  if constexpr (Alpha == 1) return 1.0 / a;
  return 1.0 / (a * a);
}

/// What particle i brings to each of its pairs.
struct ConservativeSelf {
  double h, rho, c, pTerm, w;  ///< pTerm = p/(ρ² r^α), w = r^−α
};

/// One pair's terms for particle i (the formulas above), from r² = |x_ij|², x_ij·v_ij and
/// x_ij·v_i, j's fields and the pair's viscosity coefficients: ∇_i W_ij = F x_ij with
/// F = gradFactor(|x_ij|, h̄), and
///   force    = −ν_j (P_ij + Q_ij) F            (v̇_i gains force · x_ij)
///   div      = ν_j v_ij·∇_i W_ij
///   heat     = ½ ν_j Q_ij v_ij·∇_i W_ij
///   boundary = ν_j [−(P_ij + Q_ij) v_i + (p_i/(ρ_i² r_i^α) + Q_ij/2) v_ij]·∇_i W_ij
/// (what a mirror j does to m_i(e_i + v_i²/2) per unit m_i), and μ_ij. Every term is 0 from
/// |x_ij| = 2 h̄ on except μ, which the caller masks. The one pair form of this formulation:
/// the flat cached loop and the general loop both call it. It takes the dot products, not the
/// vectors, so that the flat loop's callee stays vectorisable.
struct ConservativePairTerms {
  double force, div, heat, boundary, mu;
};
template <int D>
[[gnu::always_inline]] inline ConservativePairTerms conservativePair(const ConservativeSelf& self, double r2,
                                                                     double vDotX, double viDotX, double hj,
                                                                     double rhoj, double cj, double pTermJ, double wj,
                                                                     double nuj, double alpha, double beta,
                                                                     double eta) {
  const double hBar = 0.5 * (self.h + hj);
  const double F = CubicSpline<D>::gradFactor(std::sqrt(r2), hBar);
  const double mu = viscosityMu(vDotX, r2, hBar, eta);
  const double rhoBar = 0.5 * (self.rho + rhoj);
  const double q =
      -viscosityPi(mu, rhoBar, 0.5 * (self.c + cj), alpha, beta) / (rhoBar * rhoBar) * (0.5 * (self.w + wj));
  const double pair = self.pTerm + pTermJ + q;
  const double vDotGrad = F * vDotX;
  ConservativePairTerms t;
  t.force = -nuj * pair * F;
  t.div = nuj * vDotGrad;
  t.heat = 0.5 * nuj * q * vDotGrad;
  t.boundary = nuj * (-pair * F * viDotX + (self.pTerm + 0.5 * q) * vDotGrad);
  t.mu = mu;
  return t;
}

/// Which loop conservativeParticleRhs takes.
enum class PairPath {
  Cached,   ///< the candidates cached on the stack and summed by one flat loop (the general
            ///< loop for a particle whose candidates overflow the cache)
  General,  ///< every candidate one by one (for the tests that the two agree)
};

/// The sums of one particle's pairs, and its rates from them.
template <int D>
struct ConservativeSums {
  Vec<D> acc{};
  double div = 0.0, heat = 0.0, boundary = 0.0, maxMu = 0.0;
  std::size_t pairs = 0;
};

template <int D, int Alpha>
inline void finishConservative(Particles<D>& P, std::size_t i, const ConservativeSums<D>& s) {
  const double rhoi = P.rho[i], hi = P.h[i];
  const double wi = radialWeight<Alpha>(P.x[0][i]);
  double drho = wi * s.div;  // (1/r^α) Σ ν v_ij·∇W
  double hoopForce = 0.0;
  if constexpr (Alpha > 0) {
    const double r = P.x[0][i];
    drho -= Alpha * rhoi * P.v[0][i] / r;
    hoopForce = Alpha * P.p[i] / (rhoi * r);
  }
  P.drho[i] = drho;
  for (int k = 0; k < D; ++k) P.a[k][i] = s.acc[k];
  P.a[0][i] += hoopForce;
  P.de[i] = P.p[i] / (rhoi * rhoi) * drho + s.heat;
  // In-plane ∇·v = −(1/η) Σ ν v_ij·∇W = −(r^−α/ρ) Σ ν v_ij·∇W; ḣ = (h/d) ∇·v.
  P.dh[i] = -hi / D * wi * s.div / rhoi;
  P.maxMu[i] = s.maxMu;
  P.boundaryPower[i] = P.m[i] * s.boundary;
  P.fallback[i] = 0;
}

/// The reach of real particle i's candidates. Pairs interact within 2 h̄ = h_i + h_j ≤
/// h_i + h_max (the list's default radius is 2 h_max).
template <int D>
inline double conservativeReach(const Particles<D>& P, const CellList<D>& cells, std::size_t i) {
  return 0.5 * (CubicSpline<D>::kSupport * P.h[i] + cells.defaultRadius());
}

/// The rates of real particle i, from its candidates within conservativeReach: those of
/// `block` when given (the candidates of i's cell, gathered once for all its particles),
/// else its own walk over the cells.
template <int D, int Alpha>
inline std::size_t conservativeParticleRhs(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt,
                                           std::size_t i, PairPath path = PairPath::Cached,
                                           const detail::CandidateBlock<D>* block = nullptr) {
  using Kernel = CubicSpline<D>;
  static constexpr double kPerRadian = Alpha == 0 ? 1.0 : Alpha == 1 ? 1.0 / (2.0 * std::numbers::pi)
                                                                     : 1.0 / (4.0 * std::numbers::pi);
  const Vec<D> xi = P.position(i);
  const Vec<D> vi = P.velocity(i);
  const double wi = radialWeight<Alpha>(xi[0]);
  const ConservativeSelf self{P.h[i], P.rho[i], P.c[i], P.p[i] / (P.rho[i] * P.rho[i]) * wi, wi};
  const int mi = P.mat[i];
  const ViscosityPairs& visc = opt.viscosityPairs;  // the pair means, resolved at set-up
  assert(visc.materials() == opt.viscosity.alpha.size() && "RhsOptions::setViscosity not called");
  const std::size_t nReal = P.nReal;
  const double reach = conservativeReach(P, cells, i);
  ConservativeSums<D> s;

  detail::NeighbourCache<D> nb;
  if (path == PairPath::Cached && block != nullptr && !block->overflow)
    block->keepWithin(nb, xi, reach * reach);
  else if (path == PairPath::Cached)
    cells.forEachCandidateRun(xi, reach, [&](const std::uint32_t* first, const std::uint32_t* last) {
      nb.keepWithin(cells, xi, reach * reach, first, last);
    });
  if (path == PairPath::Cached && !nb.overflow) {
    // Gather j's fields, then one branch-free loop over the kept candidates (i among them:
    // x_ii = 0 adds nothing, and the pair count leaves it out).
    constexpr int kCap = detail::NeighbourCache<D>::kCapacity;
    const int n = nb.count;
    alignas(64) double vj[D][kCap], hj[kCap], rhoj[kCap], cj[kCap], pj[kCap], xr[kCap], nuj[kCap], other[kCap],
        mirror[kCap], alpha[kCap], beta[kCap], eta[kCap];
    for (int c = 0; c < n; ++c) {
      const std::uint32_t j = nb.j[c];
      for (int k = 0; k < D; ++k) vj[k][c] = P.v[k][j];
      hj[c] = P.h[j];
      rhoj[c] = P.rho[j];
      cj[c] = P.c[j];
      pj[c] = P.p[j];
      if constexpr (Alpha > 0) xr[c] = P.x[0][j];
      nuj[c] = kPerRadian * P.m[j];
      other[c] = j != i ? 1.0 : 0.0;
      mirror[c] = j >= nReal ? 1.0 : 0.0;
    }
    detail::fillViscosity(P, visc, mi, nb, alpha, beta, eta);
    double a0 = 0.0, a1 = 0.0, a2 = 0.0;  // scalar sums: the vectoriser takes no array reduction
    double sDiv = 0.0, sHeat = 0.0, sBnd = 0.0, sMu = 0.0, sPairs = 0.0;
#pragma omp simd reduction(+ : a0, a1, a2, sDiv, sHeat, sBnd, sPairs) reduction(max : sMu)
    for (int c = 0; c < n; ++c) {
      // The cache holds x_j − x_i: x_ij is its negative, v_ij = v_i − v_j.
      double vDotX = 0.0, viDotX = 0.0;
      for (int k = 0; k < D; ++k) {
        vDotX += (vj[k][c] - vi[k]) * nb.dx[k][c];
        viDotX -= vi[k] * nb.dx[k][c];
      }
      const double r2 = nb.r2[c];
      const double wj = Alpha > 0 ? radialWeight<Alpha>(xr[c]) : 1.0;
      const ConservativePairTerms t = conservativePair<D>(self, r2, vDotX, viDotX, hj[c], rhoj[c], cj[c],
                                                          pj[c] / (rhoj[c] * rhoj[c]) * wj, wj, nuj[c], alpha[c],
                                                          beta[c], eta[c]);
      const double supp = Kernel::kSupport * 0.5 * (self.h + hj[c]);
      const double inside = r2 < supp * supp ? other[c] : 0.0;
      a0 -= t.force * nb.dx[0][c];
      if constexpr (D > 1) a1 -= t.force * nb.dx[D > 1 ? 1 : 0][c];
      if constexpr (D > 2) a2 -= t.force * nb.dx[D > 2 ? 2 : 0][c];
      sDiv += t.div;
      sHeat += t.heat;
      sBnd += mirror[c] * t.boundary;
      sMu = std::max(sMu, inside * std::fabs(t.mu));
      sPairs += inside;
    }
    const double acc[3] = {a0, a1, a2};
    for (int k = 0; k < D; ++k) s.acc[k] = acc[k];
    s.div = sDiv;
    s.heat = sHeat;
    s.boundary = sBnd;
    s.maxMu = sMu;
    s.pairs = static_cast<std::size_t>(sPairs);
  } else {
    cells.forEachCandidate(xi, reach, [&](std::uint32_t j) {
      if (j == i) return;
      Vec<D> xij;
      double vDotX = 0.0, viDotX = 0.0;
      for (int k = 0; k < D; ++k) {
        xij[k] = xi[k] - P.x[k][j];
        vDotX += (vi[k] - P.v[k][j]) * xij[k];
        viDotX += vi[k] * xij[k];
      }
      const double r2 = norm2(xij);
      const double supp = Kernel::kSupport * 0.5 * (self.h + P.h[j]);
      if (r2 >= supp * supp) return;
      ++s.pairs;
      const double wj = radialWeight<Alpha>(P.x[0][j]);
      const ViscosityPairs::Coefficients& vc = visc(mi, P.mat[j]);
      const ConservativePairTerms t =
          conservativePair<D>(self, r2, vDotX, viDotX, P.h[j], P.rho[j], P.c[j],
                              P.p[j] / (P.rho[j] * P.rho[j]) * wj, wj, kPerRadian * P.m[j], vc.alpha, vc.beta, vc.eta);
      for (int k = 0; k < D; ++k) s.acc[k] += t.force * xij[k];
      s.div += t.div;
      s.heat += t.heat;
      if (j >= nReal) s.boundary += t.boundary;
      s.maxMu = std::max(s.maxMu, std::fabs(t.mu));
    });
  }
  finishConservative<D, Alpha>(P, i, s);
  return s.pairs;
}

template <int D, int Alpha>
RhsStats computeRhsConservative(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt, ActiveSpan active,
                                PairPath path) {
  std::size_t pairs = 0;
  const auto n = static_cast<long>(active.size(P.nReal));
  if (!active.all || path != PairPath::Cached) {
#pragma omp parallel for schedule(static) reduction(+ : pairs) if (n > kParallelThreshold)
    for (long a = 0; a < n; ++a)
      pairs += conservativeParticleRhs<D, Alpha>(P, cells, opt, active(static_cast<std::size_t>(a)), path);
    return RhsStats{pairs, 0};
  }
  // Every particle: cell by cell, the cell's candidates gathered once for all its particles
  // (the same neighbours in the same order as each particle's own walk, so the same sums).
  const auto nCells = static_cast<long>(cells.cellCount());
  const std::size_t nReal = P.nReal;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : pairs) if (n > kParallelThreshold)
  for (long lc = 0; lc < nCells; ++lc) {
    const auto c = static_cast<std::size_t>(lc);
    double reach = -1.0;
    for (const std::uint32_t i : cells.particlesOf(c))
      if (i < nReal) reach = std::max(reach, conservativeReach(P, cells, i));
    if (!(reach >= 0.0)) continue;  // no real particle here
    detail::CandidateBlock<D> block;
    block.gather(cells, c, reach);
    for (const std::uint32_t i : cells.particlesOf(c))
      if (i < nReal) pairs += conservativeParticleRhs<D, Alpha>(P, cells, opt, i, path, &block);
  }
  return RhsStats{pairs, 0};
}

/// Dispatch on the radial index once per call (resolved at set-up in the caller's hands);
/// updates the real particles in `active` (all by default).
template <int D>
RhsStats computeRhsConservative(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt,
                                ActiveSpan active = ActiveSpan::everyone(), PairPath path = PairPath::Cached) {
  switch (opt.alpha) {
    case 0: return computeRhsConservative<D, 0>(P, cells, opt, active, path);
    case 1: return computeRhsConservative<D, 1>(P, cells, opt, active, path);
    default: return computeRhsConservative<D, 2>(P, cells, opt, active, path);
  }
}

}  // namespace undex
