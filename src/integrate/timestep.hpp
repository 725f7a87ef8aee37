// Time-step control (DESIGN §2).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "physics/viscosity.hpp"

namespace undex {

struct TimeStepLimits {
  double cfl = 0.3;          ///< C
  double accelFactor = 0.25;  ///< dt ≤ accelFactor √(h/|a|)
};

/// Which term of particleStep's rule sets a particle's step.
enum class StepLimit {
  signal,        ///< C h / (c + |v| + 1.2(α c + β max|μ|)), the CFL condition on the signal speed
  acceleration,  ///< accelFactor √(h/|a|)
  burn,          ///< h / D while the particle burns
};

/// A particle's stable step and the term of the rule that set it.
struct ParticleStep {
  double dt;
  StepLimit limit;
};

/// The stable step of particle i on its own:
///   dt_i = min( C h_i / (c_i + |v_i| + 1.2(α_i c_i + β_i max_j|μ_ij|)), accelFactor √(h_i/|a_i|) )
/// (DESIGN §2; Monaghan 1992 §10.3), and dt_i ≤ h_i / D while it burns (F < 1); `burnSpeed`
/// holds D per material, 0 for inert ones. A later term sets the step only if it is shorter.
template <int D>
inline ParticleStep particleStep(const Particles<D>& P, const ViscosityTable& visc, const TimeStepLimits& lim,
                                 const std::vector<double>& burnSpeed, std::size_t i) {
  const int m = P.mat[i];
  double v2 = 0.0, a2 = 0.0;
  for (int k = 0; k < D; ++k) {
    v2 += P.v[k][i] * P.v[k][i];
    a2 += P.a[k][i] * P.a[k][i];
  }
  const double ci = P.c[i];
  const double signal = ci + std::sqrt(v2) + 1.2 * (visc.alpha[m] * ci + visc.beta[m] * P.maxMu[i]);
  ParticleStep s{lim.cfl * P.h[i] / signal, StepLimit::signal};
  if (a2 > 0.0) {
    const double dtAccel = lim.accelFactor * std::sqrt(P.h[i] / std::sqrt(a2));
    if (dtAccel < s.dt) s = {dtAccel, StepLimit::acceleration};
  }
  if (!burnSpeed.empty() && P.burn[i] < 1.0 && burnSpeed[m] > 0.0) {
    const double dtBurn = P.h[i] / burnSpeed[m];
    if (dtBurn < s.dt) s = {dtBurn, StepLimit::burn};
  }
  return s;
}

/// dt_i of particleStep (the one rule), without the term that set it.
template <int D>
inline double particleTimeStep(const Particles<D>& P, const ViscosityTable& visc, const TimeStepLimits& lim,
                               const std::vector<double>& burnSpeed, std::size_t i) {
  return particleStep(P, visc, lim, burnSpeed, i).dt;
}

/// A StepLimit's short name, for outputs: "signal", "acceleration", "burn".
inline const char* stepLimitName(StepLimit limit) {
  switch (limit) {
    case StepLimit::signal: return "signal";
    case StepLimit::acceleration: return "acceleration";
    case StepLimit::burn: return "burn";
  }
  return "?";
}

/// The name of a StepLimit's term, for messages.
inline const char* describe(StepLimit limit) {
  switch (limit) {
    case StepLimit::signal: return "the signal speed (C h / (c + |v| + 1.2(α c + β max|μ|)))";
    case StepLimit::acceleration: return "the acceleration (accel_factor √(h/|a|))";
    case StepLimit::burn: return "the burn (h / D while it burns)";
  }
  return "?";
}

/// The global step dt = min_i dt_i (particleTimeStep). A min-reduction: the result does
/// not depend on the thread count.
template <int D>
double stableTimeStep(const Particles<D>& P, const ViscosityTable& visc, const TimeStepLimits& lim,
                      const std::vector<double>& burnSpeed = {}) {
  double dt = std::numeric_limits<double>::infinity();
  const auto n = static_cast<long>(P.nReal);
#pragma omp parallel for schedule(static) reduction(min : dt) if (n > kParallelThreshold)
  for (long li = 0; li < n; ++li)
    dt = std::min(dt, particleTimeStep(P, visc, lim, burnSpeed, static_cast<std::size_t>(li)));
  return dt;
}

/// How the particles' own steps dt_i compare with the global one, dt = min_i dt_i: class k
/// holds the real particles with 2^k dt ≤ dt_i < 2^(k+1) dt (the last class also every
/// longer step). `work` is what ideal power-of-two individual time steps would cost against
/// the global step, Σ_i 2^(−k_i) / N: what ideal block time steps would save (the real ones,
/// solver.time_stepping = "individual", also pay for the limiter and the big step's rounding).
struct StepClasses {
  static constexpr int kClasses = 8;
  std::array<double, kClasses> fraction{};  ///< of the real particles, per class
  double work = 1.0;
};

template <int D>
StepClasses stepClasses(const Particles<D>& P, const ViscosityTable& visc, const TimeStepLimits& lim,
                        const std::vector<double>& burnSpeed = {}) {
  StepClasses out;
  if (P.nReal == 0) return out;
  const double dt = stableTimeStep(P, visc, lim, burnSpeed);
  double work = 0.0;
  for (std::size_t i = 0; i < P.nReal; ++i) {
    const double ratio = particleTimeStep(P, visc, lim, burnSpeed, i) / dt;
    int k = 0;
    while (k + 1 < StepClasses::kClasses && ratio >= std::ldexp(1.0, k + 1)) ++k;
    out.fraction[static_cast<std::size_t>(k)] += 1.0;
    work += std::ldexp(1.0, -k);
  }
  const auto n = static_cast<double>(P.nReal);
  for (double& f : out.fraction) f /= n;
  out.work = work / n;
  return out;
}

}  // namespace undex
