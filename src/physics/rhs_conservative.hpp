// Standard (conservative) SPH with symmetric pair forces, selectable beside the MLS form.
#pragma once

#include <cmath>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/rhs_options.hpp"
#include "physics/viscosity.hpp"

namespace undex {

/// Monaghan (1992, ARA&A 30, Eqs. 2.15, 2.21, 2.27–2.29) with the symmetrised kernel
/// W(|x_ij|, h̄), h̄ = (h_i + h_j)/2:
///   ρ̇_i = Σ_j m_j v_ij·∇_i W_ij
///   v̇_i = −Σ_j m_j (p_i/ρ_i² + p_j/ρ_j² + Π^M_ij) ∇_i W_ij
///   ė_i = ½ Σ_j m_j (p_i/ρ_i² + p_j/ρ_j² + Π^M_ij) v_ij·∇_i W_ij
/// with Π^M_ij = −Π_ij / ρ̄² (Π_ij of paper Eq. 7), so the two formulations share one
/// viscosity. Pair terms are antisymmetric to the bit, so momentum is conserved to
/// round-off and Σ m (e + v²/2) is conserved by the semi-discrete equations. Planar only.
template <int D>
inline std::size_t conservativeParticleRhs(Particles<D>& P, const CellList<D>& cells,
                                           const RhsOptions& opt, std::size_t i) {
  using Kernel = CubicSpline<D>;
  const Vec<D> xi = P.position(i);
  const Vec<D> vi = P.velocity(i);
  const double hi = P.h[i];
  const double rhoi = P.rho[i], pOverRho2i = P.p[i] / (rhoi * rhoi), ci = P.c[i];
  const int mi = P.mat[i];
  const auto& visc = opt.viscosity;

  Vec<D> acc{};
  double drho = 0.0, de = 0.0, maxMu = 0.0, boundary = 0.0;
  const std::size_t nReal = P.nReal;
  std::size_t pairs = 0;
  cells.forEachCandidate(xi, [&](std::uint32_t j) {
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
    const double mu = viscosityMu(dot(vij, xij), r2, hBar, 0.5 * (visc.eta[mi] + visc.eta[mj]));
    double piM = 0.0;
    if (mu != 0.0) {
      const double rhoBar = 0.5 * (rhoi + rhoj);
      piM = -viscosityPi(mu, rhoBar, 0.5 * (ci + P.c[j]), 0.5 * (visc.alpha[mi] + visc.alpha[mj]),
                         0.5 * (visc.beta[mi] + visc.beta[mj])) /
            (rhoBar * rhoBar);
      maxMu = std::max(maxMu, std::fabs(mu));
    }
    const double pair = pOverRho2i + P.p[j] / (rhoj * rhoj) + piM;
    const double mj_ = P.m[j];
    const double vDotGrad = dot(vij, gradW);
    for (int k = 0; k < D; ++k) acc[k] -= mj_ * pair * gradW[k];
    drho += mj_ * vDotGrad;
    de += 0.5 * mj_ * pair * vDotGrad;
    // d/dt of m_i(e_i + v_i²/2) from a mirror j: −½ m_i m_j P_ij (v_i + v_j)·∇W_ij.
    if (j >= nReal) {
      double vsum = 0.0;
      for (int k = 0; k < D; ++k) vsum += (2.0 * vi[k] - vij[k]) * gradW[k];
      boundary -= 0.5 * mj_ * pair * vsum;
    }
  });
  P.drho[i] = drho;
  for (int k = 0; k < D; ++k) P.a[k][i] = acc[k];
  P.de[i] = de;
  // ∇·v_i = −ρ̇_i/ρ_i in this form; ḣ = (h/d) ∇·v.
  P.dh[i] = -hi / D * drho / rhoi;
  P.maxMu[i] = maxMu;
  P.boundaryPower[i] = P.m[i] * boundary;
  P.fallback[i] = 0;
  (void)opt.alpha;
  return pairs;
}

template <int D>
RhsStats computeRhsConservative(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt) {
  std::size_t pairs = 0;
  const auto n = static_cast<long>(P.nReal);
#pragma omp parallel for schedule(static) reduction(+ : pairs) if (n > kParallelThreshold)
  for (long i = 0; i < n; ++i) pairs += conservativeParticleRhs(P, cells, opt, static_cast<std::size_t>(i));
  return RhsStats{pairs, 0};
}

}  // namespace undex
