// Fictitious interface particles between an explosive and its surroundings (DESIGN §2).
#pragma once

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "mls/moment_matrix.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/rhs_options.hpp"

namespace undex {

/// A layer of massless markers laid on the explosive's surface. They move with the
/// MLS-interpolated velocity of the real (and mirror) particles around them and push real
/// particles away with Monaghan's boundary force (Monaghan 1994, J. Comput. Phys. 110:399,
/// Eq. 4.3), per unit mass:
///   a_i += Σ_f K [(r0/r)^n1 − (r0/r)^n2] x_if / r²   for r = |x_if| < r0,
/// so neither material can cross the layer. They never enter the MLS sums.
template <int D>
class InterfaceLayer {
 public:
  struct Params {
    double strength = 1e6;  ///< K [m²/s²]; 0: passive markers that only trace the boundary
    double range = 0.0;     ///< r0 [m]
    int n1 = 12, n2 = 4;
  };

  InterfaceLayer() = default;
  InterfaceLayer(std::vector<Vec<D>> sites, Params p) : params_(p) {
    for (int k = 0; k < D; ++k) {
      x_[k].resize(sites.size());
      v_[k].assign(sites.size(), 0.0);
    }
    for (std::size_t f = 0; f < sites.size(); ++f)
      for (int k = 0; k < D; ++k) x_[k][f] = sites[f][k];
  }

  std::size_t size() const { return x_[0].size(); }
  bool empty() const { return size() == 0; }
  Vec<D> position(std::size_t f) const {
    Vec<D> r;
    for (int k = 0; k < D; ++k) r[k] = x_[k][f];
    return r;
  }
  const Params& params() const { return params_; }
  /// Marker positions and velocities, x[k][f] (for checkpoints).
  const std::array<std::vector<double>, D>& positions() const { return x_; }
  const std::array<std::vector<double>, D>& velocities() const { return v_; }
  /// Put the markers where a checkpoint had them (the same number of markers).
  void restore(std::array<std::vector<double>, D> x, std::array<std::vector<double>, D> v) {
    x_ = std::move(x);
    v_ = std::move(v);
  }

  /// Move the markers by dt with the mean of their velocity before and after, the latter
  /// the MLS interpolant u(x_f) = Σ_j φ_j(x_f) v_j (linear basis, cubic-spline weight,
  /// paper Eq. 4) of the particles binned in `cells`.
  void advect(const Particles<D>& P, const CellList<D>& cells, double dt) {
    const auto n = static_cast<long>(size());
    // Each marker is an MLS interpolation over ~30 particles (1–2 µs): from 64 markers the
    // work is worth the team's wake-up. The SEP case's 262 markers ran serially at 512, 4 %
    // of its samples on 2 threads while the other thread waited.
#pragma omp parallel for schedule(static) if (n > 64)
    for (long lf = 0; lf < n; ++lf) {
      const auto f = static_cast<std::size_t>(lf);
      const Vec<D> xf = position(f);
      const Vec<D> u = interpolateVelocity(P, cells, xf);
      for (int k = 0; k < D; ++k) {
        x_[k][f] += dt * 0.5 * (v_[k][f] + u[k]);
        v_[k][f] = u[k];
      }
    }
  }

  /// Start the markers with the interpolated velocity (no motion).
  void initialise(const Particles<D>& P, const CellList<D>& cells) {
    for (std::size_t f = 0; f < size(); ++f) {
      const Vec<D> u = interpolateVelocity(P, cells, position(f));
      for (int k = 0; k < D; ++k) v_[k][f] = u[k];
    }
  }

  /// Add the repulsion to the real particles' accelerations and its rate of work on each,
  /// m_i a_i·v_i [W], to P.boundaryPower (summed by the caller in a fixed order, so the
  /// total does not depend on the thread count).
  /// Only the particles in `active` (all by default) are pushed.
  void addForce(Particles<D>& P, ActiveSpan active = ActiveSpan::everyone()) {
    if (empty() || params_.strength == 0.0) return;
    markers_.build(x_, size(), params_.range);
    const double r0 = params_.range;
    const auto n = static_cast<long>(active.size(P.nReal));
#pragma omp parallel for schedule(static) if (n > 2048)
    for (long li = 0; li < n; ++li) {
      const std::size_t i = active(static_cast<std::size_t>(li));
      const Vec<D> xi = P.position(i);
      Vec<D> acc{};
      markers_.forEachCandidate(xi, [&](std::uint32_t f) {
        Vec<D> d;
        for (int k = 0; k < D; ++k) d[k] = xi[k] - x_[k][f];
        const double r2 = norm2(d);
        if (r2 >= r0 * r0 || r2 == 0.0) return;
        // Below r0/2 the force is held at its value there: a particle that starts on a
        // marker (a face between lattice sites) must not get an unbounded kick.
        const double r = std::sqrt(r2), rEff = std::max(r, 0.5 * r0);
        const double q = r0 / rEff;
        const double mag = params_.strength * (std::pow(q, params_.n1) - std::pow(q, params_.n2)) / (rEff * r);
        acc += mag * d;
      });
      for (int k = 0; k < D; ++k) P.a[k][i] += acc[k];
      P.boundaryPower[i] += P.m[i] * dot(acc, P.velocity(i));
    }
  }

  /// Distance from marker f to the nearest particle of material `mat` in `cells` (∞ if
  /// none within the cells around it).
  double nearest(const Particles<D>& P, const CellList<D>& cells, std::size_t f, int mat) const {
    const Vec<D> xf = position(f);
    double best = INFINITY;
    cells.forEachCandidate(xf, [&](std::uint32_t j) {
      if (P.mat[j] != mat) return;
      Vec<D> d;
      for (int k = 0; k < D; ++k) d[k] = P.x[k][j] - xf[k];
      best = std::min(best, norm2(d));
    });
    return std::sqrt(best);
  }

 private:
  Vec<D> interpolateVelocity(const Particles<D>& P, const CellList<D>& cells, const Vec<D>& xf) const {
    using Mm = MomentMatrix<D>;
    // A marker has no h of its own: it gathers with the largest h of the particles whose
    // support covers it.
    double h = 0.0;
    cells.forEachCandidate(xf, [&](std::uint32_t j) {
      Vec<D> d;
      for (int k = 0; k < D; ++k) d[k] = P.x[k][j] - xf[k];
      if (norm2(d) < 4.0 * P.h[j] * P.h[j]) h = std::max(h, P.h[j]);
    });
    Vec<D> u{};
    if (h == 0.0) return u;
    const double invH = 1.0 / h, supp2 = 4.0 * h * h;
    // One gather: the MLS sums and, for a marker with too few neighbours, the Shepard sums.
    Mm mm;
    std::array<typename Mm::Basis, D> sv{};
    Vec<D> shepard{};
    double ws = 0.0;
    cells.forEachCandidate(xf, [&](std::uint32_t j) {
      Vec<D> d;
      for (int k = 0; k < D; ++k) d[k] = P.x[k][j] - xf[k];
      const double r2 = norm2(d);
      if (r2 >= supp2) return;
      const double w = CubicSpline<D>::shape(std::sqrt(r2) * invH);
      const auto q = Mm::basis(invH * d);
      mm.add(q, w);
      ws += w;
      for (int k = 0; k < D; ++k) {
        shepard[k] += w * P.v[k][j];
        for (int b = 0; b < Mm::N; ++b) sv[k][b] += P.v[k][j] * w * q[b];
      }
    });
    if (!(mm.invert() < 1e8)) {  // too few neighbours: Shepard average
      if (ws > 0) shepard *= 1.0 / ws;
      return shepard;
    }
    // u(x_f) = Σ_j [M⁻¹ q_j w_j]_0 v_j = row 0 of M⁻¹ applied to S_v.
    for (int k = 0; k < D; ++k) {
      double acc = 0.0;
      for (int b = 0; b < Mm::N; ++b) acc += mm.inv[b] * sv[k][b];
      u[k] = acc;
    }
    return u;
  }

  Params params_;
  std::array<std::vector<double>, D> x_, v_;
  CellList<D> markers_;
};

}  // namespace undex
