// Moving-least-squares gradients with a linear basis (DESIGN §2, paper Eq. 4).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "core/vec.hpp"

namespace undex {

/// Linear basis q_j = [1, s_j], s_j = (x_j − x_i)/h_i. Accumulates
/// M_i = Σ_j w_ij q_j q_jᵀ; after invert(), gradientOf(S) with S = Σ_j f_j w_ij q_j gives
/// Σ_j f_j ∇φ_j(x_i) = (1/h_i) E M_i⁻¹ S (E drops the first row). Because ∇φ_j is linear in
/// q_j w_ij, one gather pass and one solve serve every sum of the right-hand side.
template <int D>
struct MomentMatrix {
  static constexpr int N = D + 1;
  using Basis = std::array<double, N>;

  std::array<double, N * N> m{};    ///< M_i, row-major
  std::array<double, N * N> inv{};  ///< M_i⁻¹ after invert()

  static Basis basis(const Vec<D>& s) {
    Basis q;
    q[0] = 1.0;
    for (int k = 0; k < D; ++k) q[k + 1] = s[k];
    return q;
  }

  /// M += w q qᵀ (upper triangle; invert() mirrors it).
  void add(const Basis& q, double w) {
    for (int a = 0; a < N; ++a) {
      const double wqa = w * q[a];
      for (int b = a; b < N; ++b) m[a * N + b] += wqa * q[b];
    }
  }

  /// M += w q qᵀ with q = [1, s], written out so that no basis vector is built in memory
  /// (the hot loop of the gather: building q then loading it as a pair stalls on store
  /// forwarding).
  void add(const Vec<D>& s, double w) {
    m[0] += w;
    for (int a = 0; a < D; ++a) {
      const double ws = w * s[a];
      m[a + 1] += ws;
      for (int b = a; b < D; ++b) m[(a + 1) * N + b + 1] += ws * s[b];
    }
  }

  /// M⁻¹ and the 1-norm condition estimate ‖M‖₁‖M⁻¹‖₁ (infinity when singular). M is
  /// symmetric: in 1D and 2D by the adjugate (M⁻¹ = adj M / det M, a few dozen flops, the
  /// common case), in 3D by Gauss–Jordan elimination with partial pivoting.
  double invert() {
    std::array<double, N * N> a;
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) a[r * N + c] = r <= c ? m[r * N + c] : m[c * N + r];
    const double normM = oneNorm(a);
    if constexpr (N == 2) {
      const double det = a[0] * a[3] - a[1] * a[1];
      if (!(std::fabs(det) > 1e-300)) return INFINITY;
      const double id = 1.0 / det;
      inv = {a[3] * id, -a[1] * id, -a[1] * id, a[0] * id};
    } else if constexpr (N == 3) {
      // Cofactors of the symmetric matrix [a0 a1 a2; a1 a4 a5; a2 a5 a8].
      const double c00 = a[4] * a[8] - a[5] * a[5], c01 = a[2] * a[5] - a[1] * a[8], c02 = a[1] * a[5] - a[2] * a[4];
      const double c11 = a[0] * a[8] - a[2] * a[2], c12 = a[1] * a[2] - a[0] * a[5], c22 = a[0] * a[4] - a[1] * a[1];
      const double det = a[0] * c00 + a[1] * c01 + a[2] * c02;
      if (!(std::fabs(det) > 1e-300)) return INFINITY;
      const double id = 1.0 / det;
      inv = {c00 * id, c01 * id, c02 * id, c01 * id, c11 * id, c12 * id, c02 * id, c12 * id, c22 * id};
    } else {
      if (!gaussJordan(a)) return INFINITY;
    }
    return normM * oneNorm(inv);
  }

  /// Σ_j f_j ∇φ_j(x_i) from S = Σ_j f_j w_ij q_j: (1/h) E M⁻¹ S.
  Vec<D> gradientOf(const Basis& s, double invH) const {
    Vec<D> g;
    for (int k = 0; k < D; ++k) {
      double acc = 0.0;
      for (int b = 0; b < N; ++b) acc += inv[(k + 1) * N + b] * s[b];
      g[k] = acc * invH;
    }
    return g;
  }

  /// How well the neighbours sample the support in its worst direction:
  ///   κ = λ_min(C) / σ²,   C = M₂/m₀ − (m₁/m₀)(m₁/m₀)ᵀ,
  /// the smallest eigenvalue of the neighbours' w-weighted covariance (in units of h²; m₀,
  /// m₁, M₂ the blocks of M) over its continuum value σ² = ∫w q_x² / ∫w, which is 1/3,
  /// 31/98 and 3/10 for the cubic spline in 1, 2 and 3D. κ ≈ 1 when the neighbours are
  /// spread at a spacing below ~0.9 h in every direction (0.97–1.01 on lattices and lightly
  /// disordered sets at h = 1.2–2 spacings); it falls towards 0 as the spacing along some
  /// direction approaches 2 h, where no neighbour row is left in the support (0.77 at a
  /// spacing of 1.25 h, 0.45 at 1.43 h, 0.10 at 1.67 h). Call before or after invert() (M is kept).
  double samplingQuality() const {
    constexpr double kSigma2 = D == 1 ? 1.0 / 3.0 : (D == 2 ? 31.0 / 98.0 : 0.3);
    const double m0 = m[0];
    if (!(m0 > 0.0)) return 0.0;
    double c[D][D];
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) {
        const double mean = m[a + 1] * m[b + 1] / (m0 * m0);
        c[a][b] = c[b][a] = m[(a + 1) * N + b + 1] / m0 - mean;
      }
    return smallestEigenvalue(c) / kSigma2;
  }

  /// Row k + 1 of M⁻¹ times 1/h: ∇φ_j(x_i)_k = w_ij Σ_b G[k][b] q_j[b] (after invert()).
  std::array<Basis, D> gradientRows(double invH) const {
    std::array<Basis, D> g;
    for (int k = 0; k < D; ++k)
      for (int b = 0; b < N; ++b) g[k][b] = inv[(k + 1) * N + b] * invH;
    return g;
  }

  /// The shape-function gradient of one neighbour, ∇φ_j(x_i) = (1/h) E M⁻¹ q_j w_ij.
  Vec<D> shapeGradient(const Basis& q, double w, double invH) const {
    Basis s;
    for (int b = 0; b < N; ++b) s[b] = q[b] * w;
    return gradientOf(s, invH);
  }

 private:
  /// The smallest eigenvalue of a symmetric D×D matrix: directly in 1D, from the
  /// quadratic in 2D, by the trigonometric form of the cubic's roots in 3D (Smith 1961,
  /// Comm. ACM 4:168).
  static double smallestEigenvalue(const double (&c)[D][D]) {
    if constexpr (D == 1) {
      return c[0][0];
    } else if constexpr (D == 2) {
      const double mean = 0.5 * (c[0][0] + c[1][1]), half = 0.5 * (c[0][0] - c[1][1]);
      return mean - std::sqrt(half * half + c[0][1] * c[0][1]);
    } else {
      const double p1 = c[0][1] * c[0][1] + c[0][2] * c[0][2] + c[1][2] * c[1][2];
      const double q = (c[0][0] + c[1][1] + c[2][2]) / 3.0;
      const double d0 = c[0][0] - q, d1 = c[1][1] - q, d2 = c[2][2] - q;
      const double p2 = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * p1;
      if (!(p2 > 0.0)) return q;
      const double p = std::sqrt(p2 / 6.0);
      // det((C − qI)/p) / 2, clamped to [−1, 1] against round-off.
      const double b00 = d0 / p, b11 = d1 / p, b22 = d2 / p, b01 = c[0][1] / p, b02 = c[0][2] / p, b12 = c[1][2] / p;
      double r = 0.5 * (b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02));
      r = std::clamp(r, -1.0, 1.0);
      const double phi = std::acos(r) / 3.0;
      return q + 2.0 * p * std::cos(phi + 2.0 * M_PI / 3.0);  // the smallest of the three
    }
  }

  static double oneNorm(const std::array<double, N * N>& a) {
    double norm = 0.0;
    for (int c = 0; c < N; ++c) {
      double col = 0.0;
      for (int r = 0; r < N; ++r) col += std::fabs(a[r * N + c]);
      norm = col > norm ? col : norm;
    }
    return norm;
  }

  /// inv = a⁻¹ by Gauss–Jordan with partial pivoting; false when a pivot vanishes.
  bool gaussJordan(std::array<double, N * N>& a) {
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) inv[r * N + c] = r == c ? 1.0 : 0.0;
    for (int col = 0; col < N; ++col) {
      int piv = col;
      for (int r = col + 1; r < N; ++r)
        if (std::fabs(a[r * N + col]) > std::fabs(a[piv * N + col])) piv = r;
      const double pv = a[piv * N + col];
      if (!(std::fabs(pv) > 1e-300)) return false;
      if (piv != col)
        for (int c = 0; c < N; ++c) {
          std::swap(a[piv * N + c], a[col * N + c]);
          std::swap(inv[piv * N + c], inv[col * N + c]);
        }
      const double invPv = 1.0 / pv;
      for (int c = 0; c < N; ++c) {
        a[col * N + c] *= invPv;
        inv[col * N + c] *= invPv;
      }
      for (int r = 0; r < N; ++r) {
        if (r == col) continue;
        const double f = a[r * N + col];
        if (f == 0.0) continue;
        for (int c = 0; c < N; ++c) {
          a[r * N + c] -= f * a[col * N + c];
          inv[r * N + c] -= f * inv[col * N + c];
        }
      }
    }
    return true;
  }
};

}  // namespace undex
