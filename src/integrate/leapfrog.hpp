// Leap-frog (kick-drift-kick) time integration of x, v, ρ, e and h.
#pragma once

#include <array>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "integrate/compatible_energy.hpp"

namespace undex {

/// Kick-drift-kick leap-frog (e.g. Springel 2005, MNRAS 364, §2.5 ; the paper §2):
///   u^{n+½} = u^n + ½dt u̇^n,  x^{n+1} = x^n + dt v^{n+½},
///   u^{n+1} = u^{n+½} + ½dt u̇^{n+1}   for u ∈ {v, ρ, e, h}.
/// The right-hand side at n+1 is evaluated with the predicted u^{n+½} + ½dt u̇^n.
template <int D>
class LeapFrog {
 public:
  /// Whether the closing kick adds compatibleHeat (solver.compatible_energy).
  void setCompatibleEnergy(bool on) { compatible_ = on; }
  /// First half kick, drift, and prediction of the state at n+1.
  void kickDrift(Particles<D>& P, double dt) {
    const std::size_t n = P.nReal;
    resize(n);
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static) if (static_cast<long>(n) > kParallelThreshold)
    for (long li = 0; li < static_cast<long>(n); ++li) {
      const auto i = static_cast<std::size_t>(li);
      if (compatible_) {
        kinetic0_[i] = 0.5 * norm2(P.velocity(i));
        workRate0_[i] = P.workRate[i];
      }
      for (int k = 0; k < D; ++k) {
        vHalf_[k][i] = P.v[k][i] + half * P.a[k][i];
        P.x[k][i] += dt * vHalf_[k][i];
        P.v[k][i] = vHalf_[k][i] + half * P.a[k][i];
      }
      rhoHalf_[i] = P.rho[i] + half * P.drho[i];
      eHalf_[i] = P.e[i] + half * P.de[i];
      hHalf_[i] = P.h[i] + half * P.dh[i];
      P.rho[i] = rhoHalf_[i] + half * P.drho[i];
      P.e[i] = eHalf_[i] + half * P.de[i];
      P.h[i] = hHalf_[i] + half * P.dh[i];
    }
  }

  /// Second half kick with the derivatives at n+1.
  void finalKick(Particles<D>& P, double dt) const {
    const std::size_t n = P.nReal;
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static) if (static_cast<long>(n) > kParallelThreshold)
    for (long li = 0; li < static_cast<long>(n); ++li) {
      const auto i = static_cast<std::size_t>(li);
      for (int k = 0; k < D; ++k) P.v[k][i] = vHalf_[k][i] + half * P.a[k][i];
      P.rho[i] = rhoHalf_[i] + half * P.drho[i];
      P.e[i] = eHalf_[i] + half * P.de[i];
      if (compatible_)
        P.e[i] += compatibleHeat(half, workRate0_[i], P.workRate[i], kinetic0_[i], 0.5 * norm2(P.velocity(i)));
      P.h[i] = hHalf_[i] + half * P.dh[i];
    }
  }

 private:
  void resize(std::size_t n) {
    for (int k = 0; k < D; ++k) vHalf_[k].resize(n);
    rhoHalf_.resize(n);
    eHalf_.resize(n);
    hHalf_.resize(n);
    kinetic0_.resize(n);
    workRate0_.resize(n);
  }
  std::array<std::vector<double>, D> vHalf_;
  std::vector<double> rhoHalf_, eHalf_, hHalf_;
  bool compatible_ = true;
  std::vector<double> kinetic0_, workRate0_;  ///< ½|v|² and v·a at the step's start
};

}  // namespace undex
