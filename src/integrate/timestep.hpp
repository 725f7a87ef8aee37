// Time-step control (DESIGN §2).
#pragma once

#include <algorithm>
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

/// dt = min_i min( C h_i / (c_i + |v_i| + 1.2(α_i c_i + β_i max_j|μ_ij|)),
///                 accelFactor √(h_i/|a_i|) )   (DESIGN §2; Monaghan 1992 §10.3).
/// A min-reduction: the result does not depend on the thread count.
/// While an explosive particle burns (F < 1), also dt ≤ h_i / D (DESIGN §2); `burnSpeed`
/// holds D per material, 0 for inert ones.
template <int D>
double stableTimeStep(const Particles<D>& P, const ViscosityTable& visc, const TimeStepLimits& lim,
                      const std::vector<double>& burnSpeed = {}) {
  double dt = std::numeric_limits<double>::infinity();
  const auto n = static_cast<long>(P.nReal);
#pragma omp parallel for schedule(static) reduction(min : dt) if (n > kParallelThreshold)
  for (long li = 0; li < n; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const int m = P.mat[i];
    double v2 = 0.0, a2 = 0.0;
    for (int k = 0; k < D; ++k) {
      v2 += P.v[k][i] * P.v[k][i];
      a2 += P.a[k][i] * P.a[k][i];
    }
    const double ci = P.c[i];
    const double signal = ci + std::sqrt(v2) + 1.2 * (visc.alpha[m] * ci + visc.beta[m] * P.maxMu[i]);
    double dti = lim.cfl * P.h[i] / signal;
    if (a2 > 0.0) dti = std::min(dti, lim.accelFactor * std::sqrt(P.h[i] / std::sqrt(a2)));
    if (!burnSpeed.empty() && P.burn[i] < 1.0 && burnSpeed[m] > 0.0) dti = std::min(dti, P.h[i] / burnSpeed[m]);
    dt = std::min(dt, dti);
  }
  return dt;
}

}  // namespace undex
