// The M4 cubic-spline kernel: normalisation, derivative, support and continuity, D = 1, 2, 3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <type_traits>

#include "kernel/cubic_spline.hpp"

namespace undex {
namespace {

template <class T>
class KernelCubicSpline : public ::testing::Test {};

using Dims = ::testing::Types<std::integral_constant<int, 1>, std::integral_constant<int, 2>,
                              std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(KernelCubicSpline, Dims);

/// Surface of the unit sphere in D dimensions: 2, 2π, 4π.
template <int D>
double unitSphereSurface() {
  if constexpr (D == 1) return 2.0;
  if constexpr (D == 2) return 2.0 * std::numbers::pi;
  return 4.0 * std::numbers::pi;
}

/// Composite Simpson rule of g on [a, b] with n (even) intervals.
template <class G>
double simpson(G&& g, double a, double b, int n) {
  const double dr = (b - a) / n;
  double s = g(a) + g(b);
  for (int k = 1; k < n; ++k) s += (k % 2 == 1 ? 4.0 : 2.0) * g(a + k * dr);
  return s * dr / 3.0;
}

TYPED_TEST(KernelCubicSpline, IntegratesToOne) {
  constexpr int D = TypeParam::value;
  using K = CubicSpline<D>;
  // Radial integral ∫ S_D r^(D−1) W(r, h) dr over [0, 2h], split at the kink r = h so each
  // piece is a polynomial of degree ≤ 5. A non-unit h checks the σ_D/h^D scaling.
  const double h = 0.37;
  auto integrand = [&](double r) {
    return unitSphereSurface<D>() * std::pow(r, D - 1) * K::value(r, h);
  };
  const double integral = simpson(integrand, 0.0, h, 2000) + simpson(integrand, h, 2.0 * h, 2000);
  // Simpson's error bound (b−a)Δ⁴ max|g⁗|/180 is ~1e-12 here (Δ = h/2000); 1e-6 leaves
  // a wide margin while any wrong σ_D is off by O(1).
  EXPECT_NEAR(integral, 1.0, 1e-6);
}

TYPED_TEST(KernelCubicSpline, IntegratesToOneOnCartesianGrid) {
  constexpr int D = TypeParam::value;
  using K = CubicSpline<D>;
  // Midpoint rule on a Cartesian grid of the cube [−2h, 2h]^D (a check independent of the
  // radial formula). W is C² with compact support, so the rule's generic O(Δ²) error bound
  // (~1e-4 at 80 cells a side in 3D) is pessimistic: observed ≤ 3e-9. Tolerance 1e-6.
  const double h = 1.3;
  const int n = D == 3 ? 80 : (D == 2 ? 400 : 20000);
  const double dx = 4.0 * h / n;
  double sum = 0.0;
  auto coord = [&](int k) { return -2.0 * h + (k + 0.5) * dx; };
  if constexpr (D == 1) {
    for (int a = 0; a < n; ++a) sum += K::value(std::fabs(coord(a)), h);
  } else if constexpr (D == 2) {
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) sum += K::value(std::hypot(coord(a), coord(b)), h);
  } else {
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c) {
          const double x = coord(a), y = coord(b), z = coord(c);
          sum += K::value(std::sqrt(x * x + y * y + z * z), h);
        }
  }
  EXPECT_NEAR(sum * std::pow(dx, D), 1.0, 1e-6);
}

TYPED_TEST(KernelCubicSpline, HandValues) {
  constexpr int D = TypeParam::value;
  using K = CubicSpline<D>;
  // f(0) = 1, f(1) = 1/4, f(1.5) = 1/32, f(0.5) = 1 − 3/8 + 3/32 = 23/32.
  EXPECT_DOUBLE_EQ(K::shape(0.0), 1.0);
  EXPECT_DOUBLE_EQ(K::shape(0.5), 23.0 / 32.0);
  EXPECT_DOUBLE_EQ(K::shape(1.0), 0.25);
  EXPECT_DOUBLE_EQ(K::shape(1.5), 1.0 / 32.0);
  const double h = 2.0;
  EXPECT_DOUBLE_EQ(K::value(0.0, h), K::sigma() / std::pow(h, D));
  EXPECT_DOUBLE_EQ(K::value(h, h), 0.25 * K::sigma() / std::pow(h, D));
}

TYPED_TEST(KernelCubicSpline, GradFactorMatchesFiniteDifference) {
  constexpr int D = TypeParam::value;
  using K = CubicSpline<D>;
  const double h = 0.8;
  // Away from the kinks at q = 1 and 2, where a central difference is only O(δ).
  for (const double q : {0.05, 0.3, 0.5, 0.9, 1.1, 1.4, 1.7, 1.95}) {
    const double r = q * h;
    const double d = 1e-6 * h;
    const double dWdr = (K::value(r + d, h) - K::value(r - d, h)) / (2.0 * d);
    const double scale = K::sigma() / std::pow(h, D + 1);  // typical |dW/dr|
    // Truncation ~δ²|W'''| ≈ 1e-12·scale, round-off ~ε W/δ ≈ 1e-10·scale.
    EXPECT_NEAR(K::gradFactor(r, h) * r, dWdr, 1e-7 * scale) << "q = " << q;
  }
}

TYPED_TEST(KernelCubicSpline, ZeroBeyondSupport) {
  constexpr int D = TypeParam::value;
  using K = CubicSpline<D>;
  const double h = 0.5;
  for (const double q : {2.0, 2.0000001, 2.5, 10.0, 1e10}) {
    EXPECT_EQ(K::value(q * h, h), 0.0) << "q = " << q;
    EXPECT_EQ(K::gradFactor(q * h, h), 0.0) << "q = " << q;
  }
  // Just inside the support the kernel is still (barely) positive.
  EXPECT_GT(K::value(1.99 * h, h), 0.0);
}

TYPED_TEST(KernelCubicSpline, ContinuousAtOneAndTwo) {
  constexpr int D = TypeParam::value;
  using K = CubicSpline<D>;
  // The left limits (the q < 1 and q < 2 branches evaluated one ulp below) against the
  // value at the breakpoint: both f and f' are continuous for M4, so the jump is O(ulp).
  const double below1 = std::nextafter(1.0, 0.0), below2 = std::nextafter(2.0, 0.0);
  EXPECT_NEAR(K::shape(below1), K::shape(1.0), 1e-15);
  EXPECT_NEAR(K::shape(below2), K::shape(2.0), 1e-15);
  EXPECT_NEAR(K::shapeDerivative(below1), K::shapeDerivative(1.0), 1e-15);
  EXPECT_NEAR(K::shapeDerivative(below2), K::shapeDerivative(2.0), 1e-15);
  const double h = 0.7, scale = K::sigma() / std::pow(h, D + 2);
  EXPECT_NEAR(K::gradFactor(below1 * h, h), K::gradFactor(h, h), 1e-13 * scale);
  EXPECT_NEAR(K::value(below1 * h, h), K::value(h, h), 1e-13 * scale * h * h);
}

TYPED_TEST(KernelCubicSpline, GradFactorFiniteAtOrigin) {
  constexpr int D = TypeParam::value;
  using K = CubicSpline<D>;
  const double h = 0.25;
  // (1/r) dW/dr → σ/h^(D+2) · f''(0) = −3σ/h^(D+2) as r → 0.
  const double limit = -3.0 * K::sigma() / std::pow(h, D + 2);
  for (const double r : {0.0, std::numeric_limits<double>::denorm_min(), 1e-300, 1e-12 * h}) {
    const double g = K::gradFactor(r, h);
    EXPECT_TRUE(std::isfinite(g)) << "r = " << r;
    EXPECT_NEAR(g, limit, 1e-10 * std::fabs(limit)) << "r = " << r;
  }
}

}  // namespace
}  // namespace undex
