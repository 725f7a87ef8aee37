// Detonation: lighting times and the burn fraction (DESIGN §2, "Detonation").
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "io/case.hpp"

namespace undex {

/// What the burn needs of one detonating material, resolved at set-up.
struct BurnParams {
  BurnModel model = BurnModel::Max;
  double velocity = 0.0;  ///< D [m/s]
  double width = 1.0;     ///< k
  double rho0 = 0.0;      ///< unreacted density [kg/m³]
  double vCj = 1.0;       ///< V_CJ = ρ0/ρ_CJ
};

/// t_l = min over initiators of t_fire + d/D, d the distance to the point, plane or line.
inline double lightingTime(const DetonationSpec& det, double velocity, const double* x, int dim) {
  double tl = std::numeric_limits<double>::infinity();
  for (const auto& in : det.initiators) {
    double d2 = 0.0, along = 0.0;
    for (int k = 0; k < dim; ++k) {
      const double dk = x[k] - in.point[k];
      d2 += dk * dk;
      if (in.kind != InitiatorSpec::Kind::Point) along += dk * in.direction[k];
    }
    double d = 0.0;
    if (in.kind == InitiatorSpec::Kind::Point) d = std::sqrt(d2);
    else if (in.kind == InitiatorSpec::Kind::Plane) d = std::fabs(along);
    else d = std::sqrt(std::max(0.0, d2 - along * along));
    tl = std::min(tl, in.time + d / velocity);
  }
  return tl;
}

/// F = max(F_old, min(1, F_model)) with the programmed burn F1 = (t − t_l) D / (k h) and
/// the C-J volume burn F2 = (1 − V)/(1 − V_CJ), V = ρ0/ρ (DESIGN §2; e.g. Mader,
/// Numerical Modeling of Explosives and Propellants, §2.3). Never decreases.
inline double burnFraction(const BurnParams& b, double t, double tLight, double h, double rho, double fOld) {
  double f = 0.0;
  if (b.model != BurnModel::Volume && t > tLight) f = (t - tLight) * b.velocity / (b.width * h);
  if (b.model != BurnModel::Programmed) {
    const double v = b.rho0 / rho;
    f = std::max(f, (1.0 - v) / (1.0 - b.vCj));
  }
  return std::max(fOld, std::clamp(f, 0.0, 1.0));
}

}  // namespace undex
