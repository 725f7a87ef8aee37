// The fluid state at any point, interpolated from the particles: what gauges and line
// probes record (docs/outputs.md, gauge_<name>.csv and probe_<name>.csv).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "mls/moment_matrix.hpp"
#include "neighbors/cell_list.hpp"

namespace undex {

/// Pressure, density and velocity at a point.
template <int D>
struct PointState {
  double p = std::numeric_limits<double>::quiet_NaN();
  double rho = std::numeric_limits<double>::quiet_NaN();
  Vec<D> v;
  bool linear = false;  ///< by MLS (exact for linear fields); false: Shepard, or NaN where no particle covers x
};

/// The state at x by linear moving least squares (Dilts 1999, Int. J. Numer. Meth. Eng.
/// 44:1115, Eq. 10, with the basis of mls/moment_matrix.hpp): over the real and mirror
/// particles j, of any material, whose support covers x, w_j = W(|x_j − x|, h_j),
/// q_j = [1, (x_j − x)/H] with H the w-weighted mean h_j, M = Σ w_j q_j q_jᵀ and
/// f(x) = [M⁻¹ Σ w_j q_j f_j]_0, which is exact for fields linear in x. Where the
/// condition estimate of M exceeds `conditionLimit` (fewer than D + 1 particles, or all on
/// a line) the Shepard average Σ w_j f_j / Σ w_j; NaN where no particle covers x.
template <int D>
PointState<D> interpolateState(const Particles<D>& P, const CellList<D>& cells, const Vec<D>& x,
                               double conditionLimit = 1e8) {
  constexpr int kFields = D + 2;  // p, ρ, v
  auto fieldsOf = [&P](std::uint32_t j) {
    std::array<double, kFields> f;
    f[0] = P.p[j];
    f[1] = P.rho[j];
    for (int k = 0; k < D; ++k) f[k + 2] = P.v[k][j];
    return f;
  };
  auto weight = [&](std::uint32_t j) {
    const double r = norm(P.position(j) - x);
    return r < CubicSpline<D>::kSupport * P.h[j] ? CubicSpline<D>::value(r, P.h[j]) : 0.0;
  };

  double ws = 0.0, wh = 0.0;
  std::array<double, kFields> shepard{};
  cells.forEachCandidate(x, [&](std::uint32_t j) {
    const double w = weight(j);
    if (w == 0.0) return;
    ws += w;
    wh += w * P.h[j];
    const auto f = fieldsOf(j);
    for (int a = 0; a < kFields; ++a) shepard[a] += w * f[a];
  });
  PointState<D> s;
  if (!(ws > 0.0)) {
    for (int k = 0; k < D; ++k) s.v[k] = std::numeric_limits<double>::quiet_NaN();
    return s;
  }

  // Scaling the offsets by H keeps M of order one, so its condition measures the geometry.
  const double invH = ws / wh;
  MomentMatrix<D> M;
  std::array<typename MomentMatrix<D>::Basis, kFields> rhs{};
  cells.forEachCandidate(x, [&](std::uint32_t j) {
    const double w = weight(j);
    if (w == 0.0) return;
    const auto q = MomentMatrix<D>::basis(invH * (P.position(j) - x));
    M.add(q, w);
    const auto f = fieldsOf(j);
    for (int a = 0; a < kFields; ++a)
      for (int b = 0; b <= D; ++b) rhs[a][b] += w * q[b] * f[a];
  });
  std::array<double, kFields> value;
  s.linear = M.invert() <= conditionLimit;
  for (int a = 0; a < kFields; ++a) {
    if (s.linear) {
      value[a] = 0.0;
      for (int b = 0; b <= D; ++b) value[a] += M.inv[b] * rhs[a][b];  // row 0 of M⁻¹
    } else {
      value[a] = shepard[a] / ws;
    }
  }
  s.p = value[0];
  s.rho = value[1];
  for (int k = 0; k < D; ++k) s.v[k] = value[k + 2];
  return s;
}

}  // namespace undex
