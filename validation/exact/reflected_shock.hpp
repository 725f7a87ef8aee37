// The shock reflected when a planar C-J detonation meets a rigid wall head-on.
#pragma once

#include <cmath>
#include <stdexcept>

#include "eos/chapman_jouguet.hpp"
#include "eos/jwl.hpp"

namespace undex::exact {

struct ReflectedState {
  double p, rho, e;
  double speed;  ///< speed of the reflected shock in the lab frame, away from the wall [m/s]
};

/// The products at the C-J state (ρ1, p1, e1, u1 toward the wall) are brought to rest by
/// a shock off the wall. Rankine–Hugoniot across it (e.g. Cooper, Explosives Engineering,
/// §19; Fickett & Davis, Detonation, §2):
///   (u1 − 0)² = (p2 − p1)(v1 − v2),   e2 − e1 = ½ (p1 + p2)(v1 − v2),   p2 = p_JWL(ρ2, e2),
/// v = 1/ρ. The JWL pressure is linear in e, so for each v2 the energy equation gives p2 in
/// closed form; the velocity condition is then solved for v2 by bisection. This is the state
/// at the instant of reflection; the Taylor wave behind the C-J point weakens it afterwards.
inline ReflectedState reflectedShock(const Jwl& eos, const CjState& cj) {
  const double v1 = 1.0 / cj.rho, p1 = cj.p, e1 = cj.e, u1 = cj.u;
  auto p2Of = [&](double v2) {
    const double rho2 = 1.0 / v2;
    const double cold = eos.pressure(rho2, 0.0);  // p at e = 0; p = cold + ωρe
    const double dv = v1 - v2;
    return (cold + eos.omega * rho2 * (e1 + 0.5 * p1 * dv)) / (1.0 - 0.5 * eos.omega * rho2 * dv);
  };
  auto residual = [&](double v2) { return (p2Of(v2) - p1) * (v1 - v2) - u1 * u1; };
  double lo = 0.3 * v1, hi = v1 * (1.0 - 1e-12);  // residual(hi) ≈ −u1² < 0
  if (!(residual(lo) > 0.0)) throw std::runtime_error("reflectedShock: no bracket");
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0.0 ? lo : hi) = mid;
  }
  const double v2 = 0.5 * (lo + hi), p2 = p2Of(v2);
  // Mass: ρ1 (u1 + W) = ρ2 W for a shock moving at W away from the wall.
  const double rho2 = 1.0 / v2;
  const double w = cj.rho * u1 / (rho2 - cj.rho);
  return {p2, rho2, e1 + 0.5 * (p1 + p2) * (v1 - v2), w};
}

}  // namespace undex::exact
