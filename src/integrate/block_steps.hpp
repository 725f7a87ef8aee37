// Hierarchical (block) time steps: each particle advances on a power-of-two rung of its own.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "integrate/compatible_energy.hpp"

namespace undex {

/// Individual time steps on power-of-two rungs (GADGET-2: Springel 2005, MNRAS 364:1105,
/// §5; SWIFT: Schaller et al. 2024, MNRAS 530:2378, §4). The big step Δ from one
/// synchronisation to the next is split into kTicks ticks; a particle on rung r steps
/// 2^−r Δ, and a step starts only at a multiple of its own length, so the rungs nest.
/// Each particle's step [t0, t0 + τ] is the kick-drift-kick of LeapFrog on its own:
///   at t0:       u½ = u(t0) + ½τ u̇(t0)                          (u ∈ {v, ρ, e, h})
///   in between:  x drifts with v½; the neighbours see u(t) = u½ + (t − t0 − ½τ) u̇(t0)
///   at t0 + τ:   u̇ from every particle's state at that time, then u = u½ + ½τ u̇.
/// With every particle on rung 0 this is LeapFrog operation for operation, so the two
/// give the same bits. The arrays are indexed by real-particle slot and are dead between
/// big steps: at a synchronisation every particle has closed its step.
template <int D>
class BlockSteps {
 public:
  /// Whether the closing kick adds compatibleHeat (solver.compatible_energy).
  void setCompatibleEnergy(bool on) { compatible_ = on; }
  static constexpr int kTickBits = 40;
  static constexpr std::int64_t kTicks = std::int64_t{1} << kTickBits;  ///< one big step
  static constexpr double kTickSeconds = 1.0 / static_cast<double>(kTicks);  ///< 2^−40: scaling by it is exact

  /// Start a big step of dtBig seconds for n particles, at tick 0.
  void startBigStep(std::size_t n, double dtBig) {
    for (int k = 0; k < D; ++k) vHalf_[k].resize(n);
    rhoHalf_.resize(n);
    eHalf_.resize(n);
    hHalf_.resize(n);
    powerBegin_.resize(n);
    kinetic0_.resize(n);
    workRate0_.resize(n);
    begin_.assign(n, 0);
    end_.assign(n, 0);
    dtBig_ = dtBig;
    now_ = 0;
  }

  double dtBig() const { return dtBig_; }
  std::int64_t now() const { return now_; }
  std::int64_t begin(std::size_t i) const { return begin_[i]; }
  std::int64_t end(std::size_t i) const { return end_[i]; }
  /// Particle i's step is due to close now (it is active).
  bool due(std::size_t i) const { return end_[i] == now_; }
  /// Particle i's boundary power at the start of its step [W].
  double powerAtBegin(std::size_t i) const { return powerBegin_[i]; }

  /// Ticks to seconds: exact for the power-of-two lengths (a scaling of Δ).
  double seconds(std::int64_t ticks) const { return dtBig_ * (static_cast<double>(ticks) * kTickSeconds); }

  /// The length in ticks of a step that starts at tick `at` for a particle whose own
  /// stable step is dt: the longest 2^−r Δ ≤ dt of which `at` is a multiple; 0 when dt is
  /// shorter than a tick.
  std::int64_t lengthFor(double dt, std::int64_t at) const {
    int r = 0;
    while (r < kTickBits && std::ldexp(dtBig_, -r) > dt) ++r;
    if (std::ldexp(dtBig_, -r) > dt) return 0;
    return alignedLength(kTicks >> r, at);
  }

  /// The longest power-of-two length ≤ len of which tick `at` is a multiple.
  static std::int64_t alignedLength(std::int64_t len, std::int64_t at) {
    while (len > 1 && at % len != 0) len >>= 1;
    return len;
  }

  /// Open particle i's step of `len` ticks now: the first half kick.
  void open(Particles<D>& P, std::size_t i, std::int64_t len) {
    begin_[i] = now_;
    end_[i] = now_ + len;
    const double half = 0.5 * seconds(len);
    if (compatible_) {
      kinetic0_[i] = 0.5 * norm2(P.velocity(i));
      workRate0_[i] = P.workRate[i];
    }
    for (int k = 0; k < D; ++k) vHalf_[k][i] = P.v[k][i] + half * P.a[k][i];
    rhoHalf_[i] = P.rho[i] + half * P.drho[i];
    eHalf_[i] = P.e[i] + half * P.de[i];
    hHalf_[i] = P.h[i] + half * P.dh[i];
    powerBegin_[i] = P.boundaryPower[i];
  }

  /// Drift every real particle to tick `to`: x with its half-kicked velocity, v, ρ, e and
  /// h to their predicted values there (for the particles due then, the predictions of
  /// LeapFrog::kickDrift).
  void driftTo(Particles<D>& P, std::int64_t to) {
    const double dt = seconds(to - now_);
    const auto n = static_cast<long>(P.nReal);
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
    for (long li = 0; li < n; ++li) {
      const auto i = static_cast<std::size_t>(li);
      const double off = 0.5 * seconds(2 * to - begin_[i] - end_[i]);  // t − t0 − ½τ
      for (int k = 0; k < D; ++k) {
        P.x[k][i] += dt * vHalf_[k][i];
        P.v[k][i] = vHalf_[k][i] + off * P.a[k][i];
      }
      P.rho[i] = rhoHalf_[i] + off * P.drho[i];
      P.e[i] = eHalf_[i] + off * P.de[i];
      P.h[i] = hHalf_[i] + off * P.dh[i];
    }
    now_ = to;
  }

  /// Close particle i's step, due now: the second half kick with the derivatives just
  /// evaluated (LeapFrog::finalKick).
  void close(Particles<D>& P, std::size_t i) const {
    const double half = 0.5 * seconds(end_[i] - begin_[i]);
    for (int k = 0; k < D; ++k) P.v[k][i] = vHalf_[k][i] + half * P.a[k][i];
    P.rho[i] = rhoHalf_[i] + half * P.drho[i];
    P.e[i] = eHalf_[i] + half * P.de[i];
    if (compatible_)
      P.e[i] += compatibleHeat(half, workRate0_[i], P.workRate[i], kinetic0_[i], 0.5 * norm2(P.velocity(i)));
    P.h[i] = hHalf_[i] + half * P.dh[i];
  }

  /// End particle j's open step early, at tick newEnd (now < newEnd < its end): the first
  /// half kick is redone for the shorter step, and so is the drift since its start, as if
  /// the step had been that short from the outset (the limiter's wake-up).
  void shorten(Particles<D>& P, std::size_t j, std::int64_t newEnd) {
    const double dHalf = 0.5 * seconds(newEnd - end_[j]);  // < 0
    const double since = seconds(now_ - begin_[j]);
    for (int k = 0; k < D; ++k) {
      vHalf_[k][j] += dHalf * P.a[k][j];
      P.x[k][j] += since * dHalf * P.a[k][j];
    }
    rhoHalf_[j] += dHalf * P.drho[j];
    eHalf_[j] += dHalf * P.de[j];
    hHalf_[j] += dHalf * P.dh[j];
    end_[j] = newEnd;
  }

  /// The earliest end of an open step.
  std::int64_t nextEnd() const {
    std::int64_t t = std::numeric_limits<std::int64_t>::max();
    const auto n = static_cast<long>(end_.size());
#pragma omp parallel for schedule(static) reduction(min : t) if (n > kParallelThreshold)
    for (long i = 0; i < n; ++i) t = std::min(t, end_[static_cast<std::size_t>(i)]);
    return t;
  }

 private:
  double dtBig_ = 0.0;
  std::int64_t now_ = 0;
  std::vector<std::int64_t> begin_, end_;  ///< each particle's open step [ticks]
  std::array<std::vector<double>, D> vHalf_;
  std::vector<double> rhoHalf_, eHalf_, hHalf_;
  std::vector<double> powerBegin_;
  bool compatible_ = true;
  std::vector<double> kinetic0_, workRate0_;  ///< ½|v|² and v·a at each step's start
};

}  // namespace undex
