// The conservative MLS form: pair forces obey Newton's third law and their work is what
// the internal energies gain, on a disordered set of particles with unequal h; it
// reduces to the paper's form where the MLS gradients are antisymmetric. Both forms' flat
// cached loops agree with their general per-pair paths.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "physics/rhs_mls.hpp"
#include "physics/rhs_mls_conservative.hpp"
#include "support/rhs_fixtures.hpp"

namespace undex {
namespace {

constexpr double kDx = 1e-3;

/// A jittered 2D lattice (side × side sites, from `offset` dx off the origin) of a gas
/// with strongly varying p, ρ and v (approaching pairs, so the viscosity acts) and h
/// within ±20 % of 1.6 dx; m = ρ × the site's volume (a ring for alpha = 1).
Particles<2> disorderedGas(int side, int alpha, double jitter, double offset, std::uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles<2> P;
  const auto n = static_cast<std::size_t>(side * side);
  P.resizeState(n);
  for (std::size_t s = 0; s < n; ++s) {
    const double ix = static_cast<double>(s % static_cast<std::size_t>(side));
    const double iz = static_cast<double>(s / static_cast<std::size_t>(side));
    P.x[0][s] = (ix + offset + jitter * u(rng)) * kDx;
    P.x[1][s] = (iz + 0.5 + jitter * u(rng)) * kDx;
    P.v[0][s] = 100.0 * u(rng);
    P.v[1][s] = 100.0 * u(rng);
    P.rho[s] = 1000.0 * (1.0 + 0.3 * u(rng));
    P.p[s] = 1e9 * (1.0 + 0.5 * u(rng));
    P.c[s] = 1500.0 * (1.0 + 0.1 * u(rng));
    P.e[s] = 1e5;
    P.h[s] = 1.6 * kDx * (1.0 + 0.2 * u(rng));
    double volume = kDx * kDx;
    if (alpha == 1) volume *= 2.0 * std::numbers::pi * P.x[0][s];
    P.m[s] = P.rho[s] * volume;
    P.mat[s] = static_cast<std::int32_t>(s % 2);
  }
  P.nReal = n;
  P.resizeDerivatives();
  return P;
}

using testing::twoMaterials;

CellList<2> binned(const Particles<2>& P) {
  double hMax = 0.0;
  for (std::size_t i = 0; i < P.nReal; ++i) hMax = std::max(hMax, P.h[i]);
  CellList<2> cells;
  cells.build(P.x, P.size(), 1.4 * 1.6 * kDx, 2.0 * hMax);
  return cells;
}

/// Σ m a (per axis), Σ m (ė + v·a), and the scale Σ m |a| |v| + m |ė| they are compared to.
struct Totals {
  double momentum[2] = {0.0, 0.0};
  double momentumScale = 0.0;
  double power = 0.0, powerScale = 0.0;
};
Totals totals(const Particles<2>& P) {
  Totals t;
  for (std::size_t i = 0; i < P.nReal; ++i) {
    for (int k = 0; k < 2; ++k) t.momentum[k] += P.m[i] * P.a[k][i];
    t.momentumScale += P.m[i] * std::hypot(P.a[0][i], P.a[1][i]);
    const double va = P.v[0][i] * P.a[0][i] + P.v[1][i] * P.a[1][i];
    t.power += P.m[i] * (P.de[i] + va);
    t.powerScale += P.m[i] * (std::fabs(P.de[i]) + std::fabs(va));
  }
  return t;
}

TEST(ConservativeMls, PlanarConservesMomentumAndEnergyExactly) {
  auto P = disorderedGas(24, 0, 0.3, 0.5);
  const auto cells = binned(P);
  ConservativeMlsRhs<2> rhs;
  const auto st = rhs.compute(P, cells, twoMaterials(0));
  EXPECT_GT(st.pairs, 20u * P.nReal);
  const Totals t = totals(P);
  // Pair terms cancel in pairs: what is left is round-off of sums of ~1e3 terms.
  EXPECT_LT(std::fabs(t.momentum[0]), 1e-12 * t.momentumScale);
  EXPECT_LT(std::fabs(t.momentum[1]), 1e-12 * t.momentumScale);
  EXPECT_LT(std::fabs(t.power), 1e-12 * t.powerScale);
  // The paper's form on the same particles does not conserve (so the check can fail).
  auto Q = disorderedGas(24, 0, 0.3, 0.5);
  computeRhsMls(Q, binned(Q), twoMaterials(0));
  const Totals tq = totals(Q);
  EXPECT_GT(std::fabs(tq.power), 1e-6 * tq.powerScale);
}

TEST(ConservativeMls, AxisymmetricConservesEnergyAndAxialMomentum) {
  // Rings from r = 5 dx outward: no mirrors needed; the hoop terms are in play.
  auto P = disorderedGas(24, 1, 0.3, 5.0);
  const auto cells = binned(P);
  ConservativeMlsRhs<2> rhs;
  rhs.compute(P, cells, twoMaterials(1));
  const Totals t = totals(P);
  EXPECT_LT(std::fabs(t.momentum[1]), 1e-12 * t.momentumScale);
  EXPECT_LT(std::fabs(t.power), 1e-12 * t.powerScale);
}

/// Rings at rest under a uniform p = 1 GPa, ρ = 1000 and h = 1.6 dx, on the lattice of
/// disorderedGas (side² sites, ±jitter dx), and the largest |a_r| / (p/(ρ dx)) near the
/// axis (r < kAxisZone h) and in the interior (12–28 dx from the axis and the ends).
std::pair<double, double> radialForceAtRest(double jitter) {
  auto P = disorderedGas(40, 1, jitter, 0.5);
  for (std::size_t i = 0; i < P.nReal; ++i) {
    P.v[0][i] = P.v[1][i] = 0.0;
    P.p[i] = 1e9;
    P.rho[i] = 1000.0;
    P.h[i] = 1.6 * kDx;
    P.m[i] = 1000.0 * kDx * kDx * 2.0 * std::numbers::pi * P.x[0][i];
  }
  ConservativeMlsRhs<2> rhs;
  rhs.compute(P, binned(P), twoMaterials(1));
  double nearAxis = 0.0, interior = 0.0;
  int nNear = 0, nInterior = 0;
  for (std::size_t i = 0; i < P.nReal; ++i) {
    EXPECT_EQ(P.de[i], 0.0) << i;  // v = 0: no work
    const double a = std::fabs(P.a[0][i]) / (P.p[i] / (P.rho[i] * kDx));
    const double r = P.x[0][i], z = P.x[1][i];
    if (r < ConservativeMlsRhs<2>::kAxisZone * P.h[i]) {
      nearAxis = std::max(nearAxis, a);
      ++nNear;
    } else if (r > 12 * kDx && r < 28 * kDx && z > 12 * kDx && z < 28 * kDx) {
      interior = std::max(interior, a);
      ++nInterior;
    }
  }
  EXPECT_GT(nNear, 100);
  EXPECT_GT(nInterior, 100);
  return {nearAxis, interior};
}

TEST(ConservativeMls, UniformPressureExertsNoRadialForce) {
  // Next to the axis the hoop term is the exact discrete counterpart of the transposed
  // half's radial force, whatever the neighbours (no axis mirrors here, jittered sites).
  EXPECT_LT(radialForceAtRest(0.2).first, 1e-12);
  // Further out it is the continuum α p V / r, which the transposed half matches exactly
  // on a regular lattice (V ∝ r is linear there and MLS reproduces linear fields); under
  // disorder what is left is its zeroth-order error, as in standard SPH (0.26 measured at
  // ±0.2 dx; not bounded here).
  EXPECT_LT(radialForceAtRest(0.0).second, 1e-12);
}

TEST(ConservativeMls, EqualsThePapersFormWhereGradientsAreAntisymmetric) {
  // On a regular lattice with one h and one volume, an interior particle's neighbourhood
  // is symmetric, so V_j g_j(i) = −V_i g_i(j) and A_ij is the paper's V_i g_i(j).
  auto P = disorderedGas(20, 0, 0.0, 0.5);
  for (std::size_t i = 0; i < P.nReal; ++i) {
    P.h[i] = 1.6 * kDx;
    P.rho[i] = 1000.0;
    P.m[i] = 1000.0 * kDx * kDx;
  }
  auto Q = P;
  ConservativeMlsRhs<2> rhs;
  rhs.compute(P, binned(P), twoMaterials(0));
  computeRhsMls(Q, binned(Q), twoMaterials(0));
  int compared = 0;
  for (std::size_t i = 0; i < P.nReal; ++i) {
    const double x = P.x[0][i] / kDx, z = P.x[1][i] / kDx;
    if (x < 7.0 || x > 13.0 || z < 7.0 || z > 13.0) continue;  // 4 h from the edges
    ++compared;
    const double aRef = std::hypot(Q.a[0][i], Q.a[1][i]);
    EXPECT_NEAR(P.a[0][i], Q.a[0][i], 1e-10 * aRef) << i;
    EXPECT_NEAR(P.a[1][i], Q.a[1][i], 1e-10 * aRef) << i;
    EXPECT_NEAR(P.de[i], Q.de[i], 1e-10 * std::fabs(Q.de[i]) + 1e-12) << i;
    EXPECT_NEAR(P.drho[i], Q.drho[i], 1e-12 * std::fabs(Q.drho[i]) + 1e-12) << i;  // summed in another order
  }
  EXPECT_EQ(compared, 36);
}

TEST(ConservativeMls, CompressingSmoothingLengthKeepsRowsInItsSupport) {
  // A lattice compressed 4× along x (spacing dx/4) with the spacing dx along z unchanged,
  // h = 0.8 dx (what ḣ = (h/2)∇·v leaves of 1.6 dx after that compression), still
  // compressing along x. The paper's rule would go on shrinking h; with the sampling floor
  // the support already misses the rows along z (κ at h/1.6 is 0: only a particle's own
  // row lies within 2 · 0.5 dx), so h must hold. An isotropic lattice at h = 1.6 dx under
  // an isotropic compression (κ ≈ 1) keeps the paper's rate exactly.
  const int nx = 48, nz = 24;  // the anisotropic lattice spans 12 × 24 dx, the isotropic 48 × 24
  auto lattice = [&](double sx, double sz, double h, double rate, bool isotropic) {
    Particles<2> P;
    P.resizeState(static_cast<std::size_t>(nx * nz));
    for (int s = 0; s < nx * nz; ++s) {
      const auto u = static_cast<std::size_t>(s);
      P.x[0][u] = (s % nx + 0.5) * sx;
      P.x[1][u] = (s / nx + 0.5) * sz;
      P.v[0][u] = -rate * P.x[0][u];
      P.v[1][u] = isotropic ? -rate * P.x[1][u] : 0.0;
      P.rho[u] = 1000.0;
      P.p[u] = 1e9;
      P.c[u] = 1500.0;
      P.e[u] = 1e5;
      P.h[u] = h;
      P.m[u] = 1000.0 * sx * sz;
      P.mat[u] = 0;
    }
    P.nReal = P.size();
    P.resizeDerivatives();
    return P;
  };
  auto rates = [&](Particles<2>& P, double floor, double sx, double sz) {
    RhsOptions opt = twoMaterials(0);
    opt.hSamplingFloor = floor;
    CellList<2> cells;
    cells.build(P.x, P.size(), 1.4 * P.h[0], 2.0 * P.h[0]);
    ConservativeMlsRhs<2> rhs;
    rhs.compute(P, cells, opt);
    std::vector<double> dh;  // the interior, 4 h from the lattice's edges
    const double xMax = nx * sx, zMax = nz * sz;
    for (std::size_t i = 0; i < P.nReal; ++i)
      if (P.x[0][i] > 4 * P.h[i] && P.x[0][i] < xMax - 4 * P.h[i] && P.x[1][i] > 4 * P.h[i] &&
          P.x[1][i] < zMax - 4 * P.h[i])
        dh.push_back(P.dh[i]);
    return dh;
  };
  const double rate = 1e3;  // 1/s
  auto A = lattice(0.25 * kDx, kDx, 0.8 * kDx, rate, false);
  auto B = A;
  const auto held = rates(A, 0.8, 0.25 * kDx, kDx), paper = rates(B, 0.0, 0.25 * kDx, kDx);
  ASSERT_GT(held.size(), 20u);
  for (std::size_t k = 0; k < held.size(); ++k) {
    EXPECT_EQ(held[k], 0.0) << k;
    // ∇·v = −rate exactly (MLS reproduces a linear field): ḣ = −h rate / 2.
    EXPECT_NEAR(paper[k], -0.5 * 0.8 * kDx * rate, 1e-9 * 0.8 * kDx * rate) << k;
  }
  auto C = lattice(kDx, kDx, 1.6 * kDx, rate, true);
  auto E = C;
  const auto iso = rates(C, 0.8, kDx, kDx), isoPaper = rates(E, 0.0, kDx, kDx);
  ASSERT_GT(iso.size(), 20u);
  for (std::size_t k = 0; k < iso.size(); ++k) {
    EXPECT_EQ(iso[k], isoPaper[k]) << k;
    EXPECT_NEAR(iso[k], -1.6 * kDx * rate, 1e-9 * 1.6 * kDx * rate) << k;  // (h/2)(−2 rate)
  }
}

TEST(ConservativeMls, KernelGradientFallbackStaysConservative) {
  // A condition limit every M_i exceeds puts every particle on the kernel gradient (and
  // the pair sums on their general path): the antisymmetrised pairs still cancel.
  auto P = disorderedGas(16, 0, 0.3, 0.5);
  auto opt = twoMaterials(0);
  opt.conditionLimit = 1.0 + 1e-12;
  ConservativeMlsRhs<2> rhs;
  const auto st = rhs.compute(P, binned(P), opt);
  EXPECT_EQ(st.fallbacks, P.nReal);
  const Totals t = totals(P);
  EXPECT_LT(std::fabs(t.momentum[0]), 1e-12 * t.momentumScale);
  EXPECT_LT(std::fabs(t.momentum[1]), 1e-12 * t.momentumScale);
  EXPECT_LT(std::fabs(t.power), 1e-12 * t.powerScale);
}

/// The rates of two evaluations of the same particles by two paths that sum the same
/// terms in another order: equal to round-off (max|μ| exactly, a maximum of the same values).
void expectSameRates(const Particles<2>& P, const Particles<2>& Q, bool boundaryPower) {
  for (std::size_t i = 0; i < P.nReal; ++i) {
    const double aScale = std::hypot(Q.a[0][i], Q.a[1][i]) + 1e-3 * Q.p[i] / (Q.rho[i] * kDx);
    EXPECT_NEAR(P.a[0][i], Q.a[0][i], 1e-11 * aScale) << i;  // summed in another order
    EXPECT_NEAR(P.a[1][i], Q.a[1][i], 1e-11 * aScale) << i;
    EXPECT_NEAR(P.de[i], Q.de[i], 1e-11 * std::fabs(Q.de[i]) + 1e-6) << i;
    EXPECT_NEAR(P.drho[i], Q.drho[i], 1e-11 * std::fabs(Q.drho[i]) + 1e-6) << i;
    if (boundaryPower) {
      EXPECT_NEAR(P.boundaryPower[i], Q.boundaryPower[i], 1e-11 * std::fabs(Q.boundaryPower[i]) + 1e-6) << i;
    }
    EXPECT_EQ(P.maxMu[i], Q.maxMu[i]) << i;
  }
}

TEST(ConservativeMls, CachedAndGeneralPathsAgree) {
  // The flat cached loop and the general one-by-one path are the same formulas.
  auto P = disorderedGas(16, 1, 0.3, 0.5);
  auto Q = P;
  ConservativeMlsRhs<2> cached, general;
  general.useGeneralPathOnly(true);
  cached.compute(P, binned(P), twoMaterials(1));
  general.compute(Q, binned(Q), twoMaterials(1));
  expectSameRates(P, Q, /*boundaryPower=*/false);
}

TEST(PaperMls, CachedAndGeneralPathsAgree) {
  // The paper's form (rhs_mls.hpp): sumMlsPairs' flat loop and the general per-pair path sum
  // the same pairTerms. Axisymmetric, two materials, approaching pairs: every term acts.
  auto P = disorderedGas(16, 1, 0.3, 0.5);
  auto Q = P;
  const RhsOptions opt = twoMaterials(1);
  const ViscosityPairs visc(opt.viscosity);
  const auto cellsP = binned(P), cellsQ = binned(Q);
  std::size_t fallbacks = 0;
  for (std::size_t i = 0; i < P.nReal; ++i) {
    mlsParticleRhs(P, cellsP, opt, visc, i);
    mlsParticleRhs(Q, cellsQ, opt, visc, i, /*generalOnly=*/true);
    fallbacks += P.fallback[i];
  }
  EXPECT_LT(fallbacks, P.nReal / 4);  // most particles take the flat loop
  expectSameRates(P, Q, /*boundaryPower=*/true);
}

}  // namespace
}  // namespace undex
