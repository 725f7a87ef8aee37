// The Chapman–Jouguet state of a JWL explosive: it checks the constants a user typed
// (DESIGN §2, "Detonation").
//
// Source: W. Fickett, W. C. Davis, "Detonation", Univ. of California Press 1979, §2A–2C.
// From the unreacted state (ρ0, p0, e = e0) the products' Hugoniot is
//   e − e0 = ½ (p + p0)(1/ρ0 − 1/ρ),
// and, p being linear in e (p = p(ρ, 0) + ωρe for JWL), it is explicit:
//   p_H(ρ) = (p(ρ, 0) + ωρ (e0 + ½ p0 Δv)) / (1 − ½ ωρ Δv),   Δv = 1/ρ0 − 1/ρ,
// defined for ρ0 < ρ < ρ0 (2 + ω)/ω, where the denominator vanishes. A steady front at
// speed D joins the two states along the Rayleigh line p − p0 = ρ0² D² Δv; the C-J
// detonation is the slowest one that reaches the Hugoniot, where the line is tangent to it:
//   D² = min over ρ of (p_H(ρ) − p0)/(ρ0² Δv),
// equivalently (Fickett & Davis §2B) the flow behind the front is sonic, D = u + c, with
// u = D (1 − ρ0/ρ) and c the products' sound speed at (ρ, e_H).
#pragma once

#include <string>

#include "eos/jwl.hpp"

namespace undex {

/// Chapman–Jouguet state behind a steady detonation front into explosive at rest.
struct CjState {
  double D;    ///< detonation speed [m/s]
  double p;    ///< pressure [Pa]
  double rho;  ///< density [kg/m³]
  double u;    ///< particle velocity in the lab frame (explosive at rest) [m/s]
  double e;    ///< specific internal energy (including e0's release) [J/kg]
  double c;    ///< products' sound speed [m/s]
};

/// The C-J state for unreacted explosive at (ρ0, p0 ≥ 0, e0) (header comment). A scan
/// brackets the minimum of D²(ρ), golden-section search narrows it, and a bracketed Newton
/// iteration on the sonic condition ρ0²D² = ρ²c² converges it to round-off (relative
/// change < 1e-14 in ρ). Throws std::invalid_argument for parameters outside
/// ρ0, R1, R2, ω > 0, A, B, e0 ≥ 0 or p0 < 0 (or non-finite), std::runtime_error if the
/// result fails its own checks (D = u + c and D² minimal, both to 1e-10 relative).
CjState chapmanJouguet(const Jwl& eos, double p0 = 0.0);

/// Relative mismatch between a computed C-J state and a user's D and P_CJ:
/// max(|D − D_user|/D_user, |p − P_user|/P_user). Both user values must be > 0.
double cjMismatch(const CjState& cj, double userD, double userPressure);

/// Above this cjMismatch the case reader warns that the constants and the typed D, P_CJ
/// disagree: 2 %, twice the 1 % to which published JWL fits reproduce their own C-J state
/// (TNT: 0.01 % in D, 0.002 % in p; see tests/eos/test_chapman_jouguet.cpp).
inline constexpr double kCjMismatchWarning = 0.02;

/// A one-line warning when cjMismatch > tolerance, naming both pairs of values; else "".
std::string cjWarning(const CjState& cj, double userD, double userPressure,
                      double tolerance = kCjMismatchWarning);

}  // namespace undex
