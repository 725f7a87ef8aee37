// The conservative SPH pass (rhs_conservative.hpp): its flat cached loop agrees with its
// general one-by-one loop, in 3D with mirrors and in (r, z) with two materials; the pair
// forces obey Newton's third law; and the candidate filter both loops start from keeps exactly
// the neighbours a brute-force search finds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "physics/mls_pair_sums.hpp"
#include "physics/rhs_conservative.hpp"
#include "support/rhs_fixtures.hpp"

namespace undex {
namespace {

constexpr double kDx = 1e-3;

/// A jittered lattice of `side`^D sites of a gas with strongly varying p, ρ, c and v
/// (approaching pairs, so the viscosity acts), h within ±20 % of 1.6 dx and two materials;
/// the last `ghosts` sites are counted as mirrors (beyond nReal). m = ρ × the site's volume
/// (a ring for alpha = 1).
template <int D>
Particles<D> disorderedGas(int side, int alpha, std::size_t ghosts, std::uint64_t seed = 11) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles<D> P;
  std::size_t n = 1;
  for (int k = 0; k < D; ++k) n *= static_cast<std::size_t>(side);
  P.resizeState(n);
  for (std::size_t s = 0; s < n; ++s) {
    std::size_t rem = s;
    for (int k = 0; k < D; ++k) {
      P.x[k][s] = (static_cast<double>(rem % static_cast<std::size_t>(side)) + 0.5 + 0.3 * u(rng)) * kDx;
      rem /= static_cast<std::size_t>(side);
      P.v[k][s] = 100.0 * u(rng);
    }
    P.rho[s] = 1000.0 * (1.0 + 0.3 * u(rng));
    P.p[s] = 1e9 * (1.0 + 0.5 * u(rng));
    P.c[s] = 1500.0 * (1.0 + 0.1 * u(rng));
    P.e[s] = 1e5;
    P.h[s] = 1.6 * kDx * (1.0 + 0.2 * u(rng));
    double volume = std::pow(kDx, D);
    if (alpha == 1) volume *= 2.0 * std::numbers::pi * P.x[0][s];
    P.m[s] = P.rho[s] * volume;
    P.mat[s] = static_cast<std::int32_t>(s % 3 == 0 ? 1 : 0);
  }
  P.nReal = n - ghosts;
  P.resizeDerivatives();
  return P;
}

using testing::twoMaterials;

template <int D>
CellList<D> binned(const Particles<D>& P) {
  const double hMax = *std::max_element(P.h.begin(), P.h.begin() + static_cast<long>(P.size()));
  CellList<D> cells;
  cells.build(P.x, P.size(), 1.4 * 1.6 * kDx, 2.0 * hMax);
  return cells;
}

template <int D>
void expectSameRates(const Particles<D>& P, const Particles<D>& Q) {
  for (std::size_t i = 0; i < P.nReal; ++i) {
    double aNorm = 0.0;
    for (int k = 0; k < D; ++k) aNorm += Q.a[k][i] * Q.a[k][i];
    // The same terms summed in another order (the flat loop's lanes): round-off of the
    // ~60 terms of size p/(ρ dx), each ~1e-16 of itself.
    const double aScale = std::sqrt(aNorm) + 1e-3 * Q.p[i] / (Q.rho[i] * kDx);
    for (int k = 0; k < D; ++k) EXPECT_NEAR(P.a[k][i], Q.a[k][i], 1e-11 * aScale) << i;
    EXPECT_NEAR(P.de[i], Q.de[i], 1e-11 * std::fabs(Q.de[i]) + 1e-6) << i;
    EXPECT_NEAR(P.drho[i], Q.drho[i], 1e-11 * std::fabs(Q.drho[i]) + 1e-6) << i;
    EXPECT_NEAR(P.dh[i], Q.dh[i], 1e-11 * std::fabs(Q.dh[i]) + 1e-18) << i;
    EXPECT_NEAR(P.boundaryPower[i], Q.boundaryPower[i], 1e-11 * std::fabs(Q.boundaryPower[i]) + 1e-6) << i;
    EXPECT_EQ(P.maxMu[i], Q.maxMu[i]) << i;  // a max, not a sum: the same pair's μ
  }
}

TEST(ConservativeSph, CachedAndGeneralLoopsAgreeIn3DWithMirrors) {
  auto P = disorderedGas<3>(9, 0, 120);  // 729 sites, the last 120 as mirrors
  auto Q = P;
  const RhsOptions opt = twoMaterials(0);
  const auto sp = computeRhsConservative(P, binned(P), opt, ActiveSpan::everyone(), PairPath::Cached);
  const auto sq = computeRhsConservative(Q, binned(Q), opt, ActiveSpan::everyone(), PairPath::General);
  EXPECT_EQ(sp.pairs, sq.pairs);
  EXPECT_GT(sp.pairs, 20 * P.nReal);  // ~30 neighbours a particle at 1.6 dx in 3D (fewer near the edges)
  expectSameRates(P, Q);
  double boundary = 0.0;
  for (std::size_t i = 0; i < P.nReal; ++i) boundary += std::fabs(P.boundaryPower[i]);
  EXPECT_GT(boundary, 0.0);  // the mirrors' term is exercised
}

TEST(ConservativeSph, CachedAndGeneralLoopsAgreeInRzWithTwoMaterials) {
  auto P = disorderedGas<2>(20, 1, 0);
  auto Q = P;
  const RhsOptions opt = twoMaterials(1);
  const auto sp = computeRhsConservative(P, binned(P), opt, ActiveSpan::everyone(), PairPath::Cached);
  const auto sq = computeRhsConservative(Q, binned(Q), opt, ActiveSpan::everyone(), PairPath::General);
  EXPECT_EQ(sp.pairs, sq.pairs);
  expectSameRates(P, Q);
}

TEST(ConservativeSph, PairForcesCancelAndTheirWorkIsTheHeatIn3D) {
  // Planar, no mirrors: Σ m a = 0 (Newton's third law pair by pair) and Σ m (ė + v·a) = 0.
  auto P = disorderedGas<3>(8, 0, 0);
  computeRhsConservative(P, binned(P), twoMaterials(0));
  double momentum[3] = {0, 0, 0}, momentumScale = 0.0, power = 0.0, powerScale = 0.0;
  for (std::size_t i = 0; i < P.nReal; ++i) {
    double va = 0.0, aNorm = 0.0;
    for (int k = 0; k < 3; ++k) {
      momentum[k] += P.m[i] * P.a[k][i];
      va += P.v[k][i] * P.a[k][i];
      aNorm += P.a[k][i] * P.a[k][i];
    }
    momentumScale += P.m[i] * std::sqrt(aNorm);
    power += P.m[i] * (P.de[i] + va);
    powerScale += P.m[i] * (std::fabs(P.de[i]) + std::fabs(va));
  }
  // Round-off of sums of ~3e4 pair terms: ~1e-16 × √(pairs) of the scale, with room.
  for (const double m : momentum) EXPECT_LT(std::fabs(m), 1e-12 * momentumScale);
  EXPECT_LT(std::fabs(power), 1e-12 * powerScale);
}

template <int D>
void expectTheFilterKeepsExactlyTheNeighbours(double radius) {
  auto P = disorderedGas<D>(D == 3 ? 9 : (D == 2 ? 30 : 200), 0, 0, 5);
  const auto cells = binned(P);
  for (std::size_t i = 0; i < P.size(); i += 7) {
    const Vec<D> xi = P.position(i);
    detail::NeighbourCache<D> nb;
    cells.forEachCandidateRun(xi, radius, [&](const std::uint32_t* first, const std::uint32_t* last) {
      nb.keepWithin(cells, xi, radius * radius, first, last);
    });
    ASSERT_FALSE(nb.overflow);
    std::vector<std::uint32_t> kept(nb.j, nb.j + nb.count), brute;
    for (std::size_t j = 0; j < P.size(); ++j) {
      double r2 = 0.0;
      for (int k = 0; k < D; ++k) r2 += (P.x[k][j] - xi[k]) * (P.x[k][j] - xi[k]);
      if (r2 < radius * radius) brute.push_back(static_cast<std::uint32_t>(j));
    }
    for (int c = 0; c < nb.count; ++c) {
      double r2 = 0.0;
      for (int k = 0; k < D; ++k) {
        EXPECT_EQ(nb.dx[k][c], P.x[k][nb.j[c]] - xi[k]);
        r2 += nb.dx[k][c] * nb.dx[k][c];
      }
      EXPECT_NEAR(nb.r2[c], r2, 1e-15 * radius * radius);  // fused or not: one rounding apart
    }
    std::sort(kept.begin(), kept.end());
    EXPECT_EQ(kept, brute) << "particle " << i;
  }
}

TEST(NeighbourCache, KeepsExactlyTheParticlesWithinTheRadius) {
  expectTheFilterKeepsExactlyTheNeighbours<1>(3.3 * kDx);
  expectTheFilterKeepsExactlyTheNeighbours<2>(3.3 * kDx);
  expectTheFilterKeepsExactlyTheNeighbours<3>(3.3 * kDx);
}

}  // namespace
}  // namespace undex
