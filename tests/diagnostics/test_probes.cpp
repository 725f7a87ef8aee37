// Point interpolation for gauges and probes: MLS reproduces linear fields to round-off
// (the oracle), falls back to Shepard where the particles cannot fit a plane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "diagnostics/probes.hpp"

namespace undex {
namespace {

/// A field linear in x: f(x) = f0 + g · x.
template <int D>
struct Linear {
  double f0;
  Vec<D> g;
  double operator()(const Vec<D>& x) const { return f0 + dot(g, x); }
};

template <int D>
Vec<D> vec(std::initializer_list<double> c) {
  Vec<D> v;
  int k = 0;
  for (const double x : c)
    if (k < D) v[k++] = x;
  return v;
}

/// A lattice of spacing dx on [0, 1]^D, each particle moved by up to 0.3 dx and given its
/// own h in [1.3, 1.7] dx (a deterministic pseudo-random pattern), with p, ρ and v linear.
template <int D>
struct LinearCloud {
  static constexpr double dx = 0.1;
  Particles<D> P;
  CellList<D> cells;
  Linear<D> p{2e5, vec<D>({3e6, -1e6, 5e5})}, rho{1000.0, vec<D>({50.0, 20.0, -35.0})};
  std::array<Linear<D>, D> v;

  LinearCloud() {
    for (int k = 0; k < D; ++k) v[k] = {10.0 * (k + 1), vec<D>({-40.0 + k, 7.0, 100.0 * k})};
    const int m = 11;
    std::size_t n = 1;
    for (int k = 0; k < D; ++k) n *= m;
    P.resizeState(n);
    P.nReal = n;
    double hMax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t rest = i;
      Vec<D> x;
      for (int k = 0; k < D; ++k) {
        const double jitter = 0.3 * std::sin(12.9898 * static_cast<double>(i) + 78.233 * (k + 1));
        x[k] = dx * (static_cast<double>(rest % m) + jitter);
        rest /= m;
      }
      for (int k = 0; k < D; ++k) P.x[k][i] = x[k];
      P.h[i] = dx * (1.5 + 0.2 * std::cos(3.7 * static_cast<double>(i)));
      hMax = std::max(hMax, P.h[i]);
      P.p[i] = p(x);
      P.rho[i] = rho(x);
      for (int k = 0; k < D; ++k) P.v[k][i] = v[k](x);
      P.id[i] = static_cast<std::int64_t>(i);
    }
    cells.build(P.x, n, CubicSpline<D>::kSupport * hMax);
  }

  void expectExactAt(const Vec<D>& x) const {
    const PointState<D> s = interpolateState(P, cells, x);
    EXPECT_TRUE(s.linear);
    // Round-off: relative to the field's size over the cloud (|f0| + |g| · 1).
    auto tol = [](const Linear<D>& f) { return 1e-12 * (std::fabs(f.f0) + std::sqrt(norm2(f.g))); };
    EXPECT_NEAR(s.p, p(x), tol(p));
    EXPECT_NEAR(s.rho, rho(x), tol(rho));
    for (int k = 0; k < D; ++k) EXPECT_NEAR(s.v[k], v[k](x), tol(v[k])) << "v" << k;
  }
};

template <int D>
void expectLinearReproduction() {
  const LinearCloud<D> cloud;
  // Inside, between particles, and near the faces where the neighbours are one-sided.
  for (const double a : {0.5, 0.437, 0.05, 0.93, 0.0})
    for (const double b : {0.5, 0.21, 0.98}) {
      SCOPED_TRACE(testing::Message() << "D = " << D << ", at (" << a << ", " << b << ")");
      cloud.expectExactAt(vec<D>({a, b, 0.5 * (a + b)}));
    }
}

TEST(Probes, MlsReproducesLinearFieldsIn1D) { expectLinearReproduction<1>(); }
TEST(Probes, MlsReproducesLinearFieldsIn2D) { expectLinearReproduction<2>(); }
TEST(Probes, MlsReproducesLinearFieldsIn3D) { expectLinearReproduction<3>(); }

TEST(Probes, ShepardWhereThePointsCannotFitAPlaneAndNanWhereNoneCovers) {
  // Two particles on the x axis: M is singular in 2D, so the Shepard average.
  Particles<2> P;
  P.resizeState(2);
  P.nReal = 2;
  const double h = 0.1;
  for (std::size_t i = 0; i < 2; ++i) {
    P.x[0][i] = 0.1 * static_cast<double>(i);
    P.x[1][i] = 0.0;
    P.h[i] = h;
    P.p[i] = 1e5 * (1.0 + 3.0 * static_cast<double>(i));
    P.rho[i] = 1000.0 + static_cast<double>(i);
    P.v[0][i] = 1.0 + static_cast<double>(i);
    P.v[1][i] = -2.0;
  }
  CellList<2> cells;
  cells.build(P.x, 2, 2.0 * h);
  const Vec<2> x{{0.03, 0.02}};
  const double w0 = CubicSpline<2>::value(std::hypot(0.03, 0.02), h);
  const double w1 = CubicSpline<2>::value(std::hypot(0.07, 0.02), h);
  const PointState<2> s = interpolateState(P, cells, x);
  EXPECT_FALSE(s.linear);
  EXPECT_DOUBLE_EQ(s.p, (w0 * 1e5 + w1 * 4e5) / (w0 + w1));
  EXPECT_DOUBLE_EQ(s.rho, (w0 * 1000.0 + w1 * 1001.0) / (w0 + w1));
  EXPECT_DOUBLE_EQ(s.v[0], (w0 * 1.0 + w1 * 2.0) / (w0 + w1));
  EXPECT_DOUBLE_EQ(s.v[1], -2.0);

  // Beyond every particle's support 2h: nothing.
  const PointState<2> far = interpolateState(P, cells, Vec<2>{{0.05, 0.25}});
  EXPECT_FALSE(far.linear);
  EXPECT_TRUE(std::isnan(far.p));
  EXPECT_TRUE(std::isnan(far.rho));
  EXPECT_TRUE(std::isnan(far.v[0]));
  EXPECT_TRUE(std::isnan(far.v[1]));
}

}  // namespace
}  // namespace undex
