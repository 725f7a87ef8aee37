// Standard (conservative) SPH with symmetric pair forces, selectable beside the MLS form,
// in planar, cylindrical/axisymmetric and spherical geometry.
#pragma once

#include <cassert>
#include <cmath>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "neighbors/cell_list.hpp"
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
template <int D, int Alpha>
inline std::size_t conservativeParticleRhs(Particles<D>& P, const CellList<D>& cells,
                                           const RhsOptions& opt, std::size_t i) {
  using Kernel = CubicSpline<D>;
  static constexpr double kPerRadian = Alpha == 0 ? 1.0 : Alpha == 1 ? 1.0 / (2.0 * std::numbers::pi)
                                                                     : 1.0 / (4.0 * std::numbers::pi);
  auto radialWeight = [](double r) {  // r^−α
    if constexpr (Alpha == 0) return 1.0;
    const double a = std::fabs(r);
    if constexpr (Alpha == 1) return 1.0 / a;
    return 1.0 / (a * a);
  };
  const Vec<D> xi = P.position(i);
  const Vec<D> vi = P.velocity(i);
  const double hi = P.h[i];
  const double rhoi = P.rho[i], ci = P.c[i];
  const double wi = radialWeight(xi[0]);
  const double pTermI = P.p[i] / (rhoi * rhoi) * wi;
  const int mi = P.mat[i];
  const ViscosityPairs& visc = opt.viscosityPairs;  // the pair means, resolved at set-up
  assert(visc.materials() == opt.viscosity.alpha.size() && "RhsOptions::setViscosity not called");
  const std::size_t nReal = P.nReal;

  Vec<D> acc{};
  double divTerm = 0.0;  // Σ ν_j v_ij·∇W_ij
  double heat = 0.0;     // ½ Σ ν_j Q_ij v_ij·∇W_ij
  double maxMu = 0.0, boundary = 0.0;
  std::size_t pairs = 0;
  // Pairs interact within 2 h̄ = h_i + h_j ≤ h_i + h_max (the list's default radius is 2 h_max).
  const double reach = 0.5 * (Kernel::kSupport * hi + cells.defaultRadius());
  cells.forEachCandidate(xi, reach, [&](std::uint32_t j) {
    if (j == i) return;
    Vec<D> xij, vij;
    for (int k = 0; k < D; ++k) {
      xij[k] = xi[k] - P.x[k][j];
      vij[k] = vi[k] - P.v[k][j];
    }
    const double r2 = norm2(xij);
    const double hBar = 0.5 * (hi + P.h[j]);
    const double supp = Kernel::kSupport * hBar;
    if (r2 >= supp * supp) return;
    ++pairs;
    const Vec<D> gradW = Kernel::gradFactor(std::sqrt(r2), hBar) * xij;
    const int mj = P.mat[j];
    const double rhoj = P.rho[j];
    const double wj = radialWeight(P.x[0][j]);
    // Receding pairs skip viscosityMu's division: this scalar loop does not vectorise.
    const double vDotX = dot(vij, xij);
    const ViscosityPairs::Coefficients& vc = visc(mi, mj);
    const double mu = vDotX < 0.0 ? viscosityMu(vDotX, r2, hBar, vc.eta) : 0.0;
    double q = 0.0;
    if (mu != 0.0) {
      const double rhoBar = 0.5 * (rhoi + rhoj);
      q = -viscosityPi(mu, rhoBar, 0.5 * (ci + P.c[j]), vc.alpha, vc.beta) / (rhoBar * rhoBar) * 0.5 * (wi + wj);
      maxMu = std::max(maxMu, std::fabs(mu));
    }
    const double nuj = kPerRadian * P.m[j];
    const double pair = pTermI + P.p[j] / (rhoj * rhoj) * wj + q;
    const double vDotGrad = dot(vij, gradW);
    for (int k = 0; k < D; ++k) acc[k] -= nuj * pair * gradW[k];
    divTerm += nuj * vDotGrad;
    heat += 0.5 * nuj * q * vDotGrad;
    // What the mirror j does to m_i(e_i + v_i²/2): m_i ν_j [−pair v_i + (p_i/ρ_i² r_i^α + Q/2) v_ij]·∇W.
    if (j >= nReal) boundary += nuj * (-pair * dot(vi, gradW) + (pTermI + 0.5 * q) * vDotGrad);
  });
  double drho = wi * divTerm;  // (1/r^α) Σ ν v_ij·∇W
  double hoopForce = 0.0;
  if constexpr (Alpha > 0) {
    const double r = xi[0];
    drho -= Alpha * rhoi * vi[0] / r;
    hoopForce = Alpha * P.p[i] / (rhoi * r);
  }
  P.drho[i] = drho;
  for (int k = 0; k < D; ++k) P.a[k][i] = acc[k];
  P.a[0][i] += hoopForce;
  P.de[i] = P.p[i] / (rhoi * rhoi) * drho + heat;
  // In-plane ∇·v = −(1/η) Σ ν v_ij·∇W = −(r^−α/ρ) Σ ν v_ij·∇W; ḣ = (h/d) ∇·v.
  P.dh[i] = -hi / D * wi * divTerm / rhoi;
  P.maxMu[i] = maxMu;
  P.boundaryPower[i] = P.m[i] * boundary;
  P.fallback[i] = 0;
  (void)opt.alpha;
  return pairs;
}

template <int D, int Alpha>
RhsStats computeRhsConservative(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt, ActiveSpan active) {
  std::size_t pairs = 0;
  const auto n = static_cast<long>(active.size(P.nReal));
#pragma omp parallel for schedule(static) reduction(+ : pairs) if (n > kParallelThreshold)
  for (long a = 0; a < n; ++a) pairs += conservativeParticleRhs<D, Alpha>(P, cells, opt, active(static_cast<std::size_t>(a)));
  return RhsStats{pairs, 0};
}

/// Dispatch on the radial index once per call (resolved at set-up in the caller's hands);
/// updates the real particles in `active` (all by default).
template <int D>
RhsStats computeRhsConservative(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt,
                                ActiveSpan active = ActiveSpan::everyone()) {
  switch (opt.alpha) {
    case 0: return computeRhsConservative<D, 0>(P, cells, opt, active);
    case 1: return computeRhsConservative<D, 1>(P, cells, opt, active);
    default: return computeRhsConservative<D, 2>(P, cells, opt, active);
  }
}

}  // namespace undex
