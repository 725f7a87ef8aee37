// Planar impedance match of the C-J state of a JWL explosive onto a Mie–Grüneisen
// material at rest: the state at the products–target interface the instant a planar C-J
// detonation arrives head-on at the interface (DESIGN §4, "impedance matching of the C-J
// state onto water").
//
// References: P. W. Cooper, "Explosives Engineering" (Wiley-VCH 1996), ch. 18–19 (shock
// interactions and impedance matching in the p–u plane, explosive against an inert);
// M. A. Meyers, "Dynamic Behavior of Materials" (Wiley 1994), ch. 4 (Rankine–Hugoniot
// relations, impedance matching); W. Fickett, W. C. Davis, "Detonation" (1979), §2 (C-J
// state, isentrope); E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", 3rd ed. (Springer 2009), §4.2–4.3 (the γ-law wave curves used in the tests).
//
// The products (left, at the C-J state p1 = p_CJ, ρ1 = ρ_CJ, e1 = e_CJ, u1 = u_CJ toward
// the target) meet the target (right, at rest, p = 0, ρ = ρ0). A shock runs into the
// target and a wave runs back into the products; the interface state (p, u) lies on both
// wave curves in the p–u plane:
//   target shock Hugoniot (U_s = c0 + s u, Meyers ch. 4):
//     p = ρ0 (c0 + s u) u,   ρ = ρ0 U_s/(U_s − u),   U_s = c0 + s u;
//   products, a left-facing wave from the C-J point, chosen by the sign of
//     p_target(u_CJ) − p_CJ  (the target's Hugoniot at the products' velocity):
//   - < 0 (softer target, e.g. water): a rarefaction along the C-J isentrope, across which
//     the C+ Riemann invariant is constant:
//       u = u_CJ + ∫_p^{p_CJ} dp'/(ρc) = u_CJ − ∫_{ρ_CJ}^{ρ} (c/ρ) dρ',   p < p_CJ,
//     with the JWL isentrope through the C-J point (Lee, Hornig & Kury 1968; V = ρ0/ρ)
//       p_s(V) = A e^(−R1 V) + B e^(−R2 V) + C V^(−(1+ω)),
//     C from p_s(V_CJ) = p_CJ, and the integral as in taylor_wave.hpp (Gauss–Legendre in V);
//   - > 0 (stiffer target): a shock back into the products, Rankine–Hugoniot from the C-J
//     state (v = 1/ρ; as reflected_shock.hpp, which is the rigid-wall limit u = 0):
//       (u1 − u)² = (p − p1)(v1 − v),   e − e1 = ½ (p1 + p)(v1 − v),   p = p_JWL(ρ, e),
//     p explicit in v because p_JWL is linear in e:
//       p(v) = (f(V) + ωρ (e1 + ½ p1 (v1 − v))) / (1 − ½ ωρ (v1 − v)),
//     u = u1 − sqrt((p − p1)(v1 − v)), for v ∈ (v1 ω/(2 + ω), v1];
//   - = 0: the C-J point itself (both branches meet there, continuously).
// Each branch is one monotone equation in the products' V (rarefaction) or v (shock),
// solved by bisection to adjacent doubles; the returned p and u are evaluated at the root,
// so both curves pass through them to round-off.
//
// The target's ambient pressure (1 atm for water) is neglected against GPa: its Hugoniot
// starts at p = 0. The C-J state (and isentrope) is taylor_wave.hpp's, found from the JWL
// constants alone.
//
// For SEP into the paper's water this gives p ≈ 11.66 GPa, u ≈ 2170 m/s (tests/validation/
// test_impedance_match.cpp prints it): an upper bound for the water shock at the surface of
// the axisymmetric charge, where the detonation runs along the surface (grazing incidence)
// instead of head-on and the products expand sideways as well.
#pragma once

#include <cmath>
#include <stdexcept>

#include "eos/jwl.hpp"
#include "eos/mie_gruneisen.hpp"
#include "taylor_wave.hpp"

namespace undex::exact {

/// The interface state of the impedance match (header comment).
struct InterfaceState {
  double p;                ///< interface pressure [Pa]
  double u;                ///< interface velocity, + into the target [m/s]
  double waterDensity;     ///< target density behind its shock [kg/m³]
  double waterShockSpeed;  ///< target shock speed U_s = c0 + s u [m/s]
  double productsDensity;  ///< products' density at the interface [kg/m³]
  bool productsShocked;    ///< true: a shock runs back into the products; false: a rarefaction
};

/// Impedance match of the C-J state of `products` onto `target` at rest (header comment).
/// Throws std::invalid_argument for a target without ρ0, c0 > 0 and s ≥ 0 (and the
/// TaylorWave's exceptions for the JWL constants), std::runtime_error if no root is found.
inline InterfaceState impedanceMatch(const undex::Jwl& products,
                                     const undex::MieGruneisen& target) {
  if (!(target.rho0 > 0.0) || !(target.c0 > 0.0) || !(target.s >= 0.0) ||
      !std::isfinite(target.rho0 + target.c0 + target.s)) {
    throw std::invalid_argument("impedanceMatch: the target needs finite rho0, c0 > 0, s >= 0");
  }
  const TaylorWave wave(products);
  const TaylorState cj = wave.cjState();
  auto targetPressure = [&](double u) { return target.pistonShock(u).p; };
  auto result = [&](double p, double u, double rhoProducts, bool shocked) {
    const undex::ShockState w = target.pistonShock(u);
    return InterfaceState{p, u, w.rho, w.us, rhoProducts, shocked};
  };
  // Bisection of a function that changes sign between lo and hi, to adjacent doubles.
  auto bisect = [](double lo, double hi, auto&& positiveAtLo) {
    for (int it = 0; it < 400; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= std::fmin(lo, hi) || mid >= std::fmax(lo, hi)) break;
      (positiveAtLo(mid) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };

  const double mismatch = targetPressure(cj.u) - cj.p;
  if (mismatch == 0.0) return result(cj.p, cj.u, cj.rho, false);

  const double rho0 = products.rho0;
  if (mismatch < 0.0) {
    // Rarefaction: g(V) = p_s(V) − p_target(u(V)) falls from p_CJ − p_target(u_CJ) > 0 as V
    // grows (p_s falls, u rises); it ends below 0, since p_s → 0 and u stays > u_CJ.
    auto g = [&](double v) {
      const double rho = rho0 / v;
      return wave.isentropePressure(rho) - targetPressure(cj.u - wave.isentropeIntegral(rho));
    };
    const double vCj = rho0 / cj.rho;
    double hi = 1.5 * vCj;
    while (g(hi) > 0.0) {
      hi *= 1.5;
      if (hi > 1e3 * vCj) throw std::runtime_error("impedanceMatch: no rarefaction root");
    }
    const double v = bisect(vCj, hi, [&](double x) { return g(x) > 0.0; });
    const double rho = rho0 / v;
    return result(wave.isentropePressure(rho), cj.u - wave.isentropeIntegral(rho), rho, false);
  }

  // Shock: h(v) = p(v) − p_target(u(v)) rises from p_CJ − p_target(u_CJ) < 0 at v = v1 to +∞
  // at the Hugoniot's limit v1 ω/(2 + ω), where p(v) diverges.
  const double v1 = 1.0 / cj.rho, p1 = cj.p, e1 = wave.isentropeEnergy(cj.rho);
  const double omega = products.omega;
  auto shockPressure = [&](double v) {
    const double rho = 1.0 / v;
    const double dv = v1 - v;
    const double cold = products.pressure(rho, 0.0);  // p_JWL = cold + ωρe
    return (cold + omega * rho * (e1 + 0.5 * p1 * dv)) / (1.0 - 0.5 * omega * rho * dv);
  };
  auto shockVelocity = [&](double v, double p) { return cj.u - std::sqrt((p - p1) * (v1 - v)); };
  auto h = [&](double v) {
    const double p = shockPressure(v);
    const double u = shockVelocity(v, p);
    // u ≤ 0 would need tension in the target; p > 0 there, so the sign is already known.
    return u <= 0.0 ? p : p - targetPressure(u);
  };
  const double vLimit = v1 * omega / (2.0 + omega);
  double lo = v1;
  while (true) {
    lo = vLimit + 0.5 * (lo - vLimit);
    if (h(lo) > 0.0) break;
    if (lo - vLimit < 1e-12 * v1) throw std::runtime_error("impedanceMatch: no shock root");
  }
  const double v = bisect(v1, lo, [&](double x) { return !(h(x) > 0.0); });
  const double p = shockPressure(v);
  return result(p, shockVelocity(v, p), 1.0 / v, true);
}

}  // namespace undex::exact
