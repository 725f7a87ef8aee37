// The paper's MLS right-hand side (Eq. 6 with DESIGN §2's signs), one gather pass per particle.
#pragma once

#include <cassert>
#include <cmath>
#include <numbers>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "mls/moment_matrix.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/mls_pair_sums.hpp"
#include "physics/rhs_options.hpp"
#include "physics/viscosity.hpp"

namespace undex {

namespace detail {

/// Volume of particle j in the particles' own space (its cross-section in r–z, its
/// thickness in 1D radial): m / (ρ g), g = 1, 2πr, 4πr² for α = 0, 1, 2; for the fallback.
template <int D>
inline double planeVolume(const Particles<D>& P, std::size_t j, int alpha) {
  double g = 1.0;
  if (alpha >= 1) {
    const double r = std::fabs(P.x[0][j]);
    g = alpha == 1 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r;
    if (g <= 0.0) g = 1e-300;
  }
  return P.m[j] / (P.rho[j] * g);
}

/// pairTerms of particles i and j, their fields read from P (the general paths).
template <int D>
inline PairTerms pairTermsOf(const Particles<D>& P, const ViscosityPairs& visc, std::size_t i, std::uint32_t j,
                             double vDotX, double dvG, double viG, double r2) {
  const auto& cf = visc(P.mat[i], P.mat[j]);
  return pairTerms(vDotX, dvG, viG, {P.p[i], P.rho[i], P.c[i], P.h[i]}, {P.p[j], P.rho[j], P.c[j], P.h[j]}, r2,
                   cf.alpha, cf.beta, cf.eta);
}

/// dx = x_j − x_i and dv = v_j − v_i.
template <int D>
inline void pairDeltas(const Particles<D>& P, std::uint32_t j, const Vec<D>& xi, const Vec<D>& vi, Vec<D>& dx,
                       Vec<D>& dv) {
  for (int k = 0; k < D; ++k) {
    dx[k] = P.x[k][j] - xi[k];
    dv[k] = P.v[k][j] - vi[k];
  }
}

}  // namespace detail

/// Right-hand side of particle i. Writes drho, a, de, dh, maxMu and fallback for i;
/// returns the pairs evaluated. Reads only; every write goes to i's own slots.
/// `generalOnly`: sum the pairs one by one even where the flat loop could (for the tests).
///
/// One gather of the neighbours within 2 h_i into a stack cache, then flat loops over it:
/// the moment matrix M_i; after one solve, each shape-function gradient
/// ∇φ_j = (1/h) E M_i⁻¹ q_j w_ij and sums f_ij ∇φ_j, (v_j − v_i)·∇φ_j, ... directly. By
/// linearity this equals solving once per sum of f_j w_ij q_j (DESIGN §2) with a handful of
/// accumulators instead of 7 D + 3 basis vectors.
template <int D>
inline std::size_t mlsParticleRhs(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt,
                                  const ViscosityPairs& visc, std::size_t i, bool generalOnly = false) {
  using Kernel = CubicSpline<D>;
  using Mm = MomentMatrix<D>;
  const Vec<D> xi = P.position(i);
  const Vec<D> vi = P.velocity(i);
  const double hi = P.h[i], invH = 1.0 / hi;
  const double radius = Kernel::kSupport * hi, supp2 = radius * radius;
  const double pi = P.p[i], rhoi = P.rho[i];
  const std::size_t nReal = P.nReal;

  detail::NeighbourCache<D> nb;
  Mm mm;
  const std::size_t pairs = detail::gatherMoments(P, cells, xi, invH, radius, nb, mm);
  // Calls g(j, dx, r², w) for every neighbour within the support, from the cache or, for a
  // particle with too many, from a second sweep of its cells.
  auto forEachNeighbour = [&](auto&& g) {
    if (!nb.overflow) {
      for (int c = 0; c < nb.count; ++c) {
        Vec<D> dx;
        for (int k = 0; k < D; ++k) dx[k] = nb.dx[k][c];
        g(nb.j[c], dx, nb.r2[c], nb.w[c]);
      }
      return;
    }
    cells.forEachCandidate(xi, radius, [&](std::uint32_t j) {
      Vec<D> dx;
      for (int k = 0; k < D; ++k) dx[k] = P.x[k][j] - xi[k];
      const double r2 = norm2(dx);
      if (r2 < supp2) g(j, dx, r2, Kernel::shape(std::sqrt(r2) * invH));
    });
  };

  const double cond = mm.invert();
  const bool ill = !(cond <= opt.conditionLimit);
  Vec<D> gradP;           // Σ f_ij ∇φ_j
  double divV = 0.0;      // Σ (v_j − v_i)·∇φ_j
  double work = 0.0;      // Σ ½ f_ij (v_j − v_i)·∇φ_j
  double dvrdr = 0.0;     // Σ (v_j − v_i)_r ∂φ_j/∂r
  double boundary = 0.0;  // Σ_{mirror j} ½ f_ij (v_i + v_j)·∇φ_j
  double maxMu = 0.0;
  // ∇φ_j for neighbour j: the MLS shape gradient or, when M_i is too ill-conditioned (too
  // few or collinear neighbours), the plain kernel gradient V_j ∇_i W_ij.
  const auto G = mm.gradientRows(invH);
  auto accumulate = [&](std::uint32_t j, const Vec<D>& dx, double r2, double w) {
    Vec<D> gradPhi;
    if (!ill) {
      for (int k = 0; k < D; ++k) {
        double g = G[k][0];
        for (int b = 0; b < D; ++b) g += G[k][b + 1] * (dx[b] * invH);
        gradPhi[k] = g * w;
      }
    } else {
      if (j == i) return;
      gradPhi = (-detail::planeVolume(P, j, opt.alpha) * Kernel::gradFactor(std::sqrt(r2), hi)) * dx;
    }
    Vec<D> dv;
    for (int k = 0; k < D; ++k) dv[k] = P.v[k][j] - vi[k];
    const double dvg = dot(dv, gradPhi);
    const detail::PairTerms t = detail::pairTermsOf(P, visc, i, j, dot(dv, dx), dvg, dot(vi, gradPhi), r2);
    maxMu = std::max(maxMu, std::fabs(t.mu));
    gradP += t.f * gradPhi;
    divV += dvg;
    work += t.work;
    dvrdr += dv[0] * gradPhi[0];
    if (j >= nReal) boundary += t.boundary;
  };
  if (!ill && !nb.overflow && !generalOnly) {
    detail::sumMlsPairs(P, visc, i, nb, G, invH, gradP, divV, work, dvrdr, boundary, maxMu);
  } else {
    forEachNeighbour(accumulate);
  }

  double hoop = 0.0;  // v_r / r, or its axis limit ∂v_r/∂r
  if (opt.alpha > 0) {
    const double r = xi[0];
    hoop = r > opt.axisEpsilon * hi ? vi[0] / r : dvrdr;
  }
  const double invRho = 1.0 / rhoi;
  P.drho[i] = -rhoi * (divV + opt.alpha * hoop);
  for (int k = 0; k < D; ++k) P.a[k][i] = gradP[k] * invRho;
  P.de[i] = work * invRho - opt.alpha * pi * hoop * invRho;
  P.dh[i] = hi / D * divV;
  P.maxMu[i] = maxMu;
  P.boundaryPower[i] = P.m[i] * invRho * boundary;
  P.fallback[i] = ill ? 1 : 0;
  return pairs;
}

/// Driver: the MLS right-hand side of the real particles in `active` (all by default).
/// Each particle owns its sums, so the threads never write to a shared slot.
template <int D>
RhsStats computeRhsMls(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt,
                       ActiveSpan active = ActiveSpan::everyone()) {
  RhsStats st;
  std::size_t pairs = 0, fallbacks = 0;
  const auto n = static_cast<long>(active.size(P.nReal));
  const ViscosityPairs& visc = opt.viscosityPairs;
  assert(visc.materials() == opt.viscosity.alpha.size() && "RhsOptions::setViscosity not called");
  // Dynamic chunks: a particle's cost grows with its h (the expanding products have many
  // more candidates than the water). Each particle still owns its sums, so the result
  // does not depend on the schedule or the thread count.
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : pairs, fallbacks) if (n > kParallelThreshold)
  for (long a = 0; a < n; ++a) {
    const std::size_t i = active(static_cast<std::size_t>(a));
    pairs += mlsParticleRhs(P, cells, opt, visc, i);
    fallbacks += P.fallback[i];
  }
  st.pairs = pairs;
  st.fallbacks = fallbacks;
  return st;
}

}  // namespace undex
