// The paper's MLS right-hand side (Eq. 6 with DESIGN §2's signs), one gather pass per particle.
#pragma once

#include <cmath>
#include <numbers>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "mls/moment_matrix.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/rhs_options.hpp"
#include "physics/viscosity.hpp"

namespace undex {

namespace detail {

/// Sums gathered for particle i: the moment matrix and, for each f the right-hand side
/// needs, S_f = Σ_j f_ij w_ij q_j.
template <int D>
struct MlsSums {
  using Basis = typename MomentMatrix<D>::Basis;
  MomentMatrix<D> moments;
  std::array<Basis, D> velocity{};  ///< f = (v_j − v_i)_k
  Basis force{};                    ///< f = −(p_i + p_j) + Π_ij
  std::array<Basis, D> work{};      ///< f = ½ (−(p_i + p_j) + Π_ij)(v_j − v_i)_k
  /// Mirror neighbours only: f = ½ (−(p_i + p_j) + Π_ij)(v_i + v_j)_k, whose divergence-like
  /// sum is the rate at which the mirrors change the particle's total energy.
  std::array<Basis, D> boundary{};
  double maxMu = 0.0;
  std::size_t pairs = 0;
};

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

/// The pair term f_ij = −(p_i + p_j) + Π_ij of the paper's Eq. 6, with dx = x_j − x_i,
/// dv = v_j − v_i; writes μ_ij (0 for receding pairs).
template <int D>
inline double pairStress(const Particles<D>& P, const ViscosityTable& visc, std::size_t i, std::uint32_t j,
                         const Vec<D>& dx, const Vec<D>& dv, double r2, double& mu) {
  const int mi = P.mat[i], mj = P.mat[j];
  const double hBar = 0.5 * (P.h[i] + P.h[j]);
  mu = viscosityMu(dot(dv, dx), r2, hBar, 0.5 * (visc.eta[mi] + visc.eta[mj]));
  double f = -(P.p[i] + P.p[j]);
  if (mu != 0.0)
    f += viscosityPi(mu, 0.5 * (P.rho[i] + P.rho[j]), 0.5 * (P.c[i] + P.c[j]), 0.5 * (visc.alpha[mi] + visc.alpha[mj]),
                     0.5 * (visc.beta[mi] + visc.beta[mj]));
  return f;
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
template <int D>
inline std::size_t mlsParticleRhs(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt,
                                  std::size_t i) {
  using Kernel = CubicSpline<D>;
  using Mm = MomentMatrix<D>;
  const Vec<D> xi = P.position(i);
  const Vec<D> vi = P.velocity(i);
  const double hi = P.h[i], invH = 1.0 / hi;
  const double supp2 = (Kernel::kSupport * hi) * (Kernel::kSupport * hi);
  const double pi = P.p[i], rhoi = P.rho[i];
  const auto& visc = opt.viscosity;
  const std::size_t nReal = P.nReal;

  detail::MlsSums<D> s;
  cells.forEachCandidate(xi, [&](std::uint32_t j) {
    Vec<D> dx, dv;
    detail::pairDeltas(P, j, xi, vi, dx, dv);
    const double r2 = norm2(dx);
    if (r2 >= supp2) return;
    ++s.pairs;
    const double w = Kernel::shape(std::sqrt(r2) * invH);
    const auto q = Mm::basis(invH * dx);
    s.moments.add(q, w);

    double mu = 0.0;
    const double f = detail::pairStress(P, visc, i, j, dx, dv, r2, mu);
    s.maxMu = std::max(s.maxMu, std::fabs(mu));
    const double fw = f * w;
    for (int b = 0; b < Mm::N; ++b) s.force[b] += fw * q[b];
    for (int k = 0; k < D; ++k) {
      const double vw = dv[k] * w, ew = 0.5 * fw * dv[k];
      for (int b = 0; b < Mm::N; ++b) {
        s.velocity[k][b] += vw * q[b];
        s.work[k][b] += ew * q[b];
      }
    }
    if (j >= nReal) {
      for (int k = 0; k < D; ++k) {
        const double bw = 0.5 * fw * (2.0 * vi[k] + dv[k]);
        for (int b = 0; b < Mm::N; ++b) s.boundary[k][b] += bw * q[b];
      }
    }
  });

  const double cond = s.moments.invert();
  Vec<D> gradP;      // Σ f_ij ∇φ_j
  double divV = 0.0;  // Σ (v_j − v_i)·∇φ_j
  double work = 0.0;  // Σ ½ f_ij (v_j − v_i)·∇φ_j
  double dvrdr = 0.0;
  double boundary = 0.0;  // Σ_{mirror j} ½ f_ij (v_i + v_j)·∇φ_j
  const bool ill = !(cond <= opt.conditionLimit);
  if (!ill) {
    gradP = s.moments.gradientOf(s.force, invH);
    for (int k = 0; k < D; ++k) {
      const double dvk = s.moments.gradientOf(s.velocity[k], invH)[k];
      if (k == 0) dvrdr = dvk;
      divV += dvk;
      work += s.moments.gradientOf(s.work[k], invH)[k];
      boundary += s.moments.gradientOf(s.boundary[k], invH)[k];
    }
  } else {
    // Too few or collinear neighbours: ∇φ_j ≈ V_j ∇_i W_ij, the plain kernel gradient.
    cells.forEachCandidate(xi, [&](std::uint32_t j) {
      if (j == i) return;
      Vec<D> dx, dv;
      detail::pairDeltas(P, j, xi, vi, dx, dv);
      const double r2 = norm2(dx);
      if (r2 >= supp2) return;
      const double g = -detail::planeVolume(P, j, opt.alpha) * Kernel::gradFactor(std::sqrt(r2), hi);
      const Vec<D> gradPhi = g * dx;
      double mu = 0.0;
      const double f = detail::pairStress(P, visc, i, j, dx, dv, r2, mu);
      gradP += f * gradPhi;
      const double dvg = dot(dv, gradPhi);
      divV += dvg;
      work += 0.5 * f * dvg;
      dvrdr += dv[0] * gradPhi[0];
      if (j >= nReal) boundary += 0.5 * f * (2.0 * dot(vi, gradPhi) + dvg);
    });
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
  P.maxMu[i] = s.maxMu;
  P.boundaryPower[i] = P.m[i] * invRho * boundary;
  P.fallback[i] = ill ? 1 : 0;
  return s.pairs;
}

/// Driver: the MLS right-hand side of every real particle. Each particle owns its sums,
/// so the threads never write to a shared slot.
template <int D>
RhsStats computeRhsMls(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt) {
  RhsStats st;
  std::size_t pairs = 0, fallbacks = 0;
  const auto n = static_cast<long>(P.nReal);
#pragma omp parallel for schedule(static) reduction(+ : pairs, fallbacks) if (n > kParallelThreshold)
  for (long i = 0; i < n; ++i) {
    pairs += mlsParticleRhs(P, cells, opt, static_cast<std::size_t>(i));
    fallbacks += P.fallback[static_cast<std::size_t>(i)];
  }
  st.pairs = pairs;
  st.fallbacks = fallbacks;
  return st;
}

}  // namespace undex
