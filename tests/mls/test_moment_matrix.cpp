// MLS moment matrix: linear reproduction, partition of the gradient, conditioning.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

#include "core/vec.hpp"
#include "kernel/cubic_spline.hpp"
#include "mls/moment_matrix.hpp"

namespace undex {
namespace {

/// One particle's gather, done exactly as src/physics/rhs_mls.hpp does it: neighbours
/// within 2h (i included), w = shape(r/h), q = basis((x_j − x_i)/h).
template <int D>
struct Gather {
  using Mm = MomentMatrix<D>;
  Mm mm;
  std::vector<typename Mm::Basis> q;
  std::vector<double> w;
  std::vector<Vec<D>> x;  ///< neighbour positions
  double cond = 0.0;
};

template <int D>
Gather<D> gather(const std::vector<Vec<D>>& pts, const Vec<D>& xi, double h) {
  using K = CubicSpline<D>;
  Gather<D> g;
  const double invH = 1.0 / h, supp2 = (K::kSupport * h) * (K::kSupport * h);
  for (const auto& xj : pts) {
    const Vec<D> dx = xj - xi;
    const double r2 = norm2(dx);
    if (r2 >= supp2) continue;
    const double w = K::shape(std::sqrt(r2) * invH);
    const auto q = MomentMatrix<D>::basis(invH * dx);
    g.mm.add(q, w);
    g.q.push_back(q);
    g.w.push_back(w);
    g.x.push_back(xj);
  }
  g.cond = g.mm.invert();
  return g;
}

/// A lattice of n^D points with spacing dx from the origin, each jittered by ±0.3 dx
/// per axis (fixed seed).
template <int D>
std::vector<Vec<D>> jitteredLattice(int n, double dx, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx);
  std::vector<Vec<D>> pts;
  int total = 1;
  for (int k = 0; k < D; ++k) total *= n;
  for (int idx = 0; idx < total; ++idx) {
    Vec<D> p;
    int rest = idx;
    for (int k = 0; k < D; ++k) {
      p[k] = (rest % n) * dx + jitter(rng);
      rest /= n;
    }
    pts.push_back(p);
  }
  return pts;
}

template <class T>
class MlsLattice : public ::testing::Test {};

using Dims = ::testing::Types<std::integral_constant<int, 1>, std::integral_constant<int, 2>,
                              std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(MlsLattice, Dims);

constexpr double kDx = 2.5e-3;
constexpr double kH = 1.6 * kDx;
// 2h = 3.2 dx, so a particle at least 4 lattice sites (+ jitter) from every edge has its
// full support inside the lattice.
constexpr int kSites = 13;
constexpr int kMargin = 4;

template <int D>
bool isInterior(const Vec<D>& p, int sites) {
  for (int k = 0; k < D; ++k)
    if (p[k] < (kMargin - 0.5) * kDx || p[k] > (sites - 1 - kMargin + 0.5) * kDx) return false;
  return true;
}

TYPED_TEST(MlsLattice, ReproducesLinearFieldAndGradientsSumToZero) {
  constexpr int D = TypeParam::value;
  const int sites = D == 3 ? 11 : kSites;  // 11³ keeps the 3D case quick
  const auto pts = jitteredLattice<D>(sites, kDx, 1234u + D);
  // f = a + b·x with an offset comparable to the variation over the support.
  const double a = 0.7;
  Vec<D> b;
  for (int k = 0; k < D; ++k) b[k] = (k == 1 ? -130.0 : 90.0 + 40.0 * k);
  const double bNorm = norm(b);
  std::size_t checked = 0, interior = 0;
  for (const auto& xi : pts) {
    const auto g = gather<D>(pts, xi, kH);
    if (isInterior<D>(xi, sites)) {
      ++interior;
      // A jittered lattice with ~(3.2 × 2)^D neighbours is well conditioned.
      EXPECT_LT(g.cond, 1e3);
    }
    // Linear reproduction is exact for any particle whose M_i is well conditioned, edge
    // particles included.
    if (!(g.cond < 1e3)) continue;
    ++checked;
    typename MomentMatrix<D>::Basis s{};
    Vec<D> sumGrad, sumAbs, direct;
    for (std::size_t j = 0; j < g.q.size(); ++j) {
      const double fj = a + dot(b, g.x[j]);
      for (int c = 0; c < D + 1; ++c) s[c] += fj * g.w[j] * g.q[j][c];
      const Vec<D> gp = g.mm.shapeGradient(g.q[j], g.w[j], 1.0 / kH);
      sumGrad += gp;
      direct += fj * gp;
      for (int k = 0; k < D; ++k) sumAbs[k] += std::fabs(gp[k]);
    }
    const Vec<D> grad = g.mm.gradientOf(s, 1.0 / kH);
    for (int k = 0; k < D; ++k) {
      // Exact in exact arithmetic; round-off ~ cond·ε·(|a| + |b||x|)/(h|b|), observed
      // ≤ 2e-13 relative on this fixture, so 1e-12 relative to |b|.
      EXPECT_NEAR(grad[k], b[k], 1e-12 * bNorm) << "axis " << k;
      // Σ_j ∇φ_j = 0: cancellation among terms of size Σ|∇φ_j|, so round-off is ~ε of that.
      EXPECT_NEAR(sumGrad[k], 0.0, 1e-13 * sumAbs[k]) << "axis " << k;
      // gradientOf(Σ f w q) and Σ f shapeGradient(q, w) are the same linear map.
      EXPECT_NEAR(grad[k], direct[k], 1e-12 * bNorm) << "axis " << k;
    }
  }
  EXPECT_GT(interior, 0u);
  EXPECT_GT(checked, interior);  // edge particles were exercised too
}

TYPED_TEST(MlsLattice, LoneParticleIsSingular) {
  constexpr int D = TypeParam::value;
  const std::vector<Vec<D>> pts{Vec<D>{}};
  const auto g = gather<D>(pts, Vec<D>{}, kH);
  ASSERT_EQ(g.q.size(), 1u);
  // M = diag(1, 0, …): the pivot is exactly zero.
  EXPECT_TRUE(std::isinf(g.cond));
}

TEST(MlsMomentMatrix, CollinearNeighboursIn2DAreIllConditioned) {
  // All neighbours on a line: M has rank 2 of 3. Along an axis the zero is exact;
  // along a diagonal it is zero up to round-off, so the estimate is ~1/ε or infinite.
  for (const Vec<2> dir : {Vec<2>{{1.0, 0.0}}, Vec<2>{{0.0, 1.0}}, Vec<2>{{0.6, 0.8}},
                           Vec<2>{{1.0 / std::sqrt(2.0), 1.0 / std::sqrt(2.0)}}}) {
    std::vector<Vec<2>> pts;
    for (int k = -3; k <= 3; ++k) pts.push_back((k * kDx) * dir);
    const auto g = gather<2>(pts, Vec<2>{}, kH);
    ASSERT_EQ(g.q.size(), 7u);
    EXPECT_GT(g.cond, 1e10) << "direction (" << dir[0] << ", " << dir[1] << ")";
  }
}

TEST(MlsMomentMatrix, ThreePointsIn1DByHand) {
  // x = −1, 0, 1 with h = 1: w = 1/4, 1, 1/4, q = [1, ∓1], [1, 0].
  // M = [[3/2, 0], [0, 1/2]], M⁻¹ = [[2/3, 0], [0, 2]], ‖M‖₁‖M⁻¹‖₁ = 3/2 · 2 = 3.
  // ∇φ_j = (M⁻¹ q_j w_j)[1] = 2 s_j w_j = ∓1/2, 0: the central difference.
  const std::vector<Vec<1>> pts{Vec<1>{{-1.0}}, Vec<1>{{0.0}}, Vec<1>{{1.0}}};
  const auto g = gather<1>(pts, Vec<1>{{0.0}}, 1.0);
  ASSERT_EQ(g.q.size(), 3u);
  EXPECT_DOUBLE_EQ(g.mm.m[0], 1.5);
  EXPECT_DOUBLE_EQ(g.mm.m[1], 0.0);
  EXPECT_DOUBLE_EQ(g.mm.m[3], 0.5);
  EXPECT_DOUBLE_EQ(g.cond, 3.0);
  EXPECT_DOUBLE_EQ(g.mm.inv[0], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(g.mm.inv[3], 2.0);
  EXPECT_DOUBLE_EQ(g.mm.shapeGradient(g.q[0], g.w[0], 1.0)[0], -0.5);
  EXPECT_DOUBLE_EQ(g.mm.shapeGradient(g.q[1], g.w[1], 1.0)[0], 0.0);
  EXPECT_DOUBLE_EQ(g.mm.shapeGradient(g.q[2], g.w[2], 1.0)[0], 0.5);
  // With h = 2 the same points give q = ∓1/2, w = f(1/2) = 23/32, M = [[1 + 23/16, 0],
  // [0, 23/64]]; ∇φ_{+1} = (1/2)(64/23)(1/2)(23/32) = 1/2: still the central difference,
  // independent of h.
  const auto g2 = gather<1>(pts, Vec<1>{{0.0}}, 2.0);
  EXPECT_DOUBLE_EQ(g2.mm.m[3], 23.0 / 64.0);
  EXPECT_DOUBLE_EQ(g2.mm.shapeGradient(g2.q[2], g2.w[2], 0.5)[0], 0.5);
}

TEST(MlsMomentMatrix, AddFillsUpperTriangleAndInvertMirrorsIt) {
  // Two neighbours off-axis in 2D plus the particle: M_01 = Σ w s_x ≠ 0 exercises the
  // symmetric fill; M M⁻¹ must be the identity.
  MomentMatrix<2> mm;
  mm.add(MomentMatrix<2>::basis(Vec<2>{{0.0, 0.0}}), 1.0);
  mm.add(MomentMatrix<2>::basis(Vec<2>{{0.5, 0.2}}), 0.6);
  mm.add(MomentMatrix<2>::basis(Vec<2>{{-0.1, 0.7}}), 0.4);
  mm.add(MomentMatrix<2>::basis(Vec<2>{{0.3, -0.4}}), 0.5);
  const double cond = mm.invert();
  EXPECT_TRUE(std::isfinite(cond));
  EXPECT_GE(cond, 1.0);  // any condition number is ≥ 1
  auto full = [&](int r, int c) { return r <= c ? mm.m[r * 3 + c] : mm.m[c * 3 + r]; };
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double acc = 0.0;
      for (int k = 0; k < 3; ++k) acc += full(r, k) * mm.inv[k * 3 + c];
      // Round-off of a 3 × 3 solve with cond ~ 1e2: ~1e-14.
      EXPECT_NEAR(acc, r == c ? 1.0 : 0.0, 1e-13) << r << "," << c;
    }
}

/// κ of a particle at the origin of a D-dimensional lattice with spacing `dx[k]` along
/// axis k, rotated by `angle` in the first plane, weighed at smoothing length h.
template <int D>
double latticeSamplingQuality(const std::array<double, D>& dx, double h, double angle = 0.0) {
  MomentMatrix<D> mm;
  std::array<int, D> n{};
  for (int k = 0; k < D; ++k) n[k] = static_cast<int>(std::ceil(2.0 * h / dx[k]));
  std::array<int, D> idx{};
  for (int k = 0; k < D; ++k) idx[k] = -n[k];
  while (true) {
    Vec<D> s;
    for (int k = 0; k < D; ++k) s[k] = idx[k] * dx[k] / h;
    if constexpr (D > 1) {
      const double a = s[0], b = s[1];
      s[0] = std::cos(angle) * a - std::sin(angle) * b;
      s[1] = std::sin(angle) * a + std::cos(angle) * b;
    }
    const double q = norm(s);
    if (q < 2.0) mm.add(s, CubicSpline<D>::shape(q));
    int k = 0;  // the next lattice site: an odometer over the D indices
    for (; k < D; ++k) {
      if (++idx[k] <= n[k]) break;
      idx[k] = -n[k];
    }
    if (k == D) break;
  }
  return mm.samplingQuality();
}

TEST(MlsSamplingQuality, IsOneOnWellSampledLatticesInEveryDimension) {
  // The discrete second moments of a lattice at h = 1.6 dx are the continuum ones to the
  // quadrature error of a smooth kernel (python check of the sums: 1.003 in 2D): 2 %.
  EXPECT_NEAR(latticeSamplingQuality<1>({1.0}, 1.6), 1.0, 0.02);
  EXPECT_NEAR(latticeSamplingQuality<2>({1.0, 1.0}, 1.6), 1.0, 0.02);
  EXPECT_NEAR(latticeSamplingQuality<3>({1.0, 1.0, 1.0}, 1.6), 1.0, 0.02);
  // Rotating the lattice changes the sums but not their quality (the measure is the
  // covariance's smallest eigenvalue, not a per-axis moment).
  EXPECT_NEAR(latticeSamplingQuality<2>({1.0, 1.0}, 1.6, 0.4), 1.0, 0.02);
  EXPECT_NEAR(latticeSamplingQuality<3>({1.0, 1.0, 1.0}, 1.6, 0.7), 1.0, 0.02);
}

TEST(MlsSamplingQuality, FallsWhereOneDirectionIsSparse) {
  // Rows compressed 4× along x, unchanged along z: at h = 0.6 dz only the particle's own
  // row and the rows at ±dz (q = 1.67) are in the support: κ = 0.105 (python check of the
  // sums). At h = 0.7 dz it is 0.450, at 0.8 dz 0.770, from 0.9 dz on above 0.94.
  const double k06 = latticeSamplingQuality<2>({0.25, 1.0}, 0.6), k07 = latticeSamplingQuality<2>({0.25, 1.0}, 0.7);
  const double k08 = latticeSamplingQuality<2>({0.25, 1.0}, 0.8), k10 = latticeSamplingQuality<2>({0.25, 1.0}, 1.0);
  EXPECT_NEAR(k06, 0.105, 0.002);
  EXPECT_NEAR(k07, 0.450, 0.002);
  EXPECT_NEAR(k08, 0.770, 0.002);
  EXPECT_NEAR(k10, 1.0, 0.02);
  // The same in any orientation, and in 3D with one sparse axis.
  EXPECT_NEAR(latticeSamplingQuality<2>({0.25, 1.0}, 0.7, 0.9), k07, 0.03);
  EXPECT_LT(latticeSamplingQuality<3>({0.25, 0.25, 1.0}, 0.6, 0.3), 0.2);
  // A lone row (no neighbour across it at all) has no spread across: κ = 0.
  EXPECT_NEAR(latticeSamplingQuality<2>({0.25, 1.0}, 0.45), 0.0, 1e-12);
}

}  // namespace
}  // namespace undex
