// The cubic-spline (M4) kernel with support 2h.
#pragma once

#include <numbers>

namespace undex {

/// Monaghan & Lattanzio (1985) M4 spline, W(q, h) = σ_D / h^D · f(q), q = r/h,
/// f = 1 − 1.5q² + 0.75q³ (q < 1), 0.25(2 − q)³ (1 ≤ q < 2), 0 beyond;
/// σ_1 = 2/3, σ_2 = 10/(7π), σ_3 = 1/π (Monaghan 1992, ARA&A 30, Eq. 2.6).
template <int D>
struct CubicSpline {
  static constexpr double kSupport = 2.0;  ///< support radius in units of h

  static constexpr double sigma() {
    if constexpr (D == 1) return 2.0 / 3.0;
    if constexpr (D == 2) return 10.0 / (7.0 * std::numbers::pi);
    return 1.0 / std::numbers::pi;
  }
  static constexpr double hPowD(double h) {
    if constexpr (D == 1) return h;
    if constexpr (D == 2) return h * h;
    return h * h * h;
  }

  /// The dimensionless shape f(q). Both pieces are evaluated and one selected, with no
  /// branch, so that the flat neighbour loops that call it vectorise (for f, not a copy).
  [[gnu::always_inline]] static constexpr double shape(double q) {
    const double t = 2.0 - q;
    return q < 1.0 ? 1.0 - 1.5 * q * q + 0.75 * q * q * q : (q < 2.0 ? 0.25 * t * t * t : 0.0);
  }
  /// df/dq.
  static constexpr double shapeDerivative(double q) {
    if (q < 1.0) return -3.0 * q + 2.25 * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t;
    }
    return 0.0;
  }

  /// W(r, h) [1/m^D].
  static constexpr double value(double r, double h) { return sigma() / hPowD(h) * shape(r / h); }
  /// (1/q) df/dq, finite at q = 0 (−3 + 2.25q below q = 1). Branch-free like shape(), so the
  /// flat pair loops that call gradFactor vectorise; the unselected piece may be ±inf at
  /// q = 0 and is discarded.
  [[gnu::always_inline]] static constexpr double gradientShape(double q) {
    const double t = 2.0 - q;
    return q < 1.0 ? -3.0 + 2.25 * q : (q < 2.0 ? -0.75 * t * t / q : 0.0);
  }

  /// (1/r) dW/dr = σ_D/h^(D+2) · (1/q) df/dq, so that ∇_i W_ij = x_ij · gradFactor
  /// (x_ij = x_i − x_j); finite at r = 0, 0 from r = 2h on.
  [[gnu::always_inline]] static constexpr double gradFactor(double r, double h) {
    const double invH = 1.0 / h;
    return sigma() * hPowD(invH) * (invH * invH) * gradientShape(r * invH);
  }
};

}  // namespace undex
