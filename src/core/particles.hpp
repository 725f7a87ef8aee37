// Particle state in structure-of-arrays form: real particles first, mirror particles after.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace undex {

/// Everything a particle carries. Indices [0, nReal) are real particles; [nReal, size())
/// are mirror ("dummy") particles rebuilt every step by the boundaries. Derivatives and
/// half-step values exist for real particles only.
template <int D>
struct Particles {
  std::size_t nReal = 0;

  // State (real and mirror).
  std::array<std::vector<double>, D> x, v;
  std::vector<double> m;    ///< mass [kg] (per unit area/length in 1D/2D Cartesian)
  std::vector<double> rho;  ///< density [kg/m³]
  std::vector<double> e;    ///< specific internal energy [J/kg]
  std::vector<double> h;    ///< smoothing length [m]
  std::vector<double> p;    ///< pressure [Pa], from the EOS
  std::vector<double> c;    ///< sound speed [m/s], from the EOS
  std::vector<std::int32_t> mat;  ///< material index
  std::vector<std::int64_t> id;   ///< initial index, kept through re-sorting (−1 for mirrors)
  std::vector<double> burn;       ///< burn fraction F ∈ [0, 1] (1 for inert materials)
  std::vector<double> tLight;     ///< lighting time [s] (∞ for inert materials)

  // Time derivatives (real only).
  std::array<std::vector<double>, D> a;
  std::vector<double> drho, de, dh;
  std::vector<double> maxMu;  ///< largest |μ_ij| of the particle's pairs, for dt
  /// Rate of work done on the particle by mirror particles (walls, axis, pistons) and by
  /// the interface repulsion [W]: the part of d/dt[m(e + v²/2)] that they cause.
  std::vector<double> boundaryPower;
  std::vector<std::uint8_t> fallback;  ///< 1 when the MLS matrix was ill-conditioned

  std::size_t size() const { return rho.size(); }

  Vec<D> position(std::size_t i) const {
    Vec<D> r;
    for (int k = 0; k < D; ++k) r[k] = x[k][i];
    return r;
  }
  Vec<D> velocity(std::size_t i) const {
    Vec<D> r;
    for (int k = 0; k < D; ++k) r[k] = v[k][i];
    return r;
  }

  /// Resize the state arrays to n entries (real + mirror), keeping the first ones.
  void resizeState(std::size_t n) {
    for (int k = 0; k < D; ++k) {
      x[k].resize(n);
      v[k].resize(n);
    }
    m.resize(n);
    rho.resize(n);
    e.resize(n);
    h.resize(n);
    p.resize(n);
    c.resize(n);
    mat.resize(n);
    id.resize(n);
    burn.resize(n, 1.0);
    tLight.resize(n, 0.0);
  }
  /// Resize the per-real-particle arrays to nReal.
  void resizeDerivatives() {
    for (int k = 0; k < D; ++k) a[k].assign(nReal, 0.0);
    drho.assign(nReal, 0.0);
    de.assign(nReal, 0.0);
    dh.assign(nReal, 0.0);
    maxMu.assign(nReal, 0.0);
    boundaryPower.assign(nReal, 0.0);
    fallback.assign(nReal, 0);
  }
  /// Copy the state of particle `from` to slot `to` (used to make mirror particles).
  void copyState(std::size_t from, std::size_t to) {
    for (int k = 0; k < D; ++k) {
      x[k][to] = x[k][from];
      v[k][to] = v[k][from];
    }
    m[to] = m[from];
    rho[to] = rho[from];
    e[to] = e[from];
    h[to] = h[from];
    p[to] = p[from];
    c[to] = c[from];
    mat[to] = mat[from];
    id[to] = -1;
    burn[to] = burn[from];
    tLight[to] = tLight[from];
  }

  /// A new set holding the state of the particles listed in `slots`, in that order, all
  /// real (ids copied), with zeroed derivatives.
  template <class Slots>
  Particles select(const Slots& slots) const {
    Particles q;
    q.resizeState(slots.size());
    for (std::size_t s = 0; s < slots.size(); ++s) {
      const auto i = static_cast<std::size_t>(slots[s]);
      for (int k = 0; k < D; ++k) {
        q.x[k][s] = x[k][i];
        q.v[k][s] = v[k][i];
      }
      q.m[s] = m[i];
      q.rho[s] = rho[i];
      q.e[s] = e[i];
      q.h[s] = h[i];
      q.p[s] = p[i];
      q.c[s] = c[i];
      q.mat[s] = mat[i];
      q.id[s] = id[i];
      q.burn[s] = burn[i];
      q.tLight[s] = tLight[i];
    }
    q.nReal = slots.size();
    q.resizeDerivatives();
    return q;
  }
};

/// Slots of the real particles listed in their initial order: orderById(P)[id] = slot.
template <int D>
std::vector<std::size_t> orderById(const Particles<D>& P) {
  std::vector<std::size_t> slots(P.nReal);
  for (std::size_t i = 0; i < P.nReal; ++i) slots[static_cast<std::size_t>(P.id[i])] = i;
  return slots;
}

}  // namespace undex
