// Moving-least-squares gradients with a linear basis (DESIGN §2, paper Eq. 4).
#pragma once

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

  /// Gauss–Jordan inversion with partial pivoting. Returns the 1-norm condition estimate
  /// ‖M‖₁‖M⁻¹‖₁ (infinity when singular).
  double invert() {
    std::array<double, N * N> a;
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) a[r * N + c] = r <= c ? m[r * N + c] : m[c * N + r];
    double normM = 0.0;
    for (int c = 0; c < N; ++c) {
      double col = 0.0;
      for (int r = 0; r < N; ++r) col += std::fabs(a[r * N + c]);
      normM = col > normM ? col : normM;
    }
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) inv[r * N + c] = r == c ? 1.0 : 0.0;
    for (int col = 0; col < N; ++col) {
      int piv = col;
      for (int r = col + 1; r < N; ++r)
        if (std::fabs(a[r * N + col]) > std::fabs(a[piv * N + col])) piv = r;
      const double pv = a[piv * N + col];
      if (!(std::fabs(pv) > 1e-300)) return INFINITY;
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
    double normInv = 0.0;
    for (int c = 0; c < N; ++c) {
      double col = 0.0;
      for (int r = 0; r < N; ++r) col += std::fabs(inv[r * N + c]);
      normInv = col > normInv ? col : normInv;
    }
    return normM * normInv;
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

  /// The shape-function gradient of one neighbour, ∇φ_j(x_i) = (1/h) E M⁻¹ q_j w_ij.
  Vec<D> shapeGradient(const Basis& q, double w, double invH) const {
    Basis s;
    for (int b = 0; b < N; ++b) s[b] = q[b] * w;
    return gradientOf(s, invH);
  }
};

}  // namespace undex
