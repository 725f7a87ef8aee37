// Jones–Wilkins–Lee (JWL) EOS of detonation products.
//
// Source: E. L. Lee, H. C. Hornig, J. W. Kury, "Adiabatic expansion of high explosive
// detonation products", UCRL-50422 (LLNL, 1968); the form of the paper's Eq. 3
// (DESIGN §2). With the relative volume V = ρ0/ρ (ρ0 the unreacted explosive's density):
//
//   p = A (1 − ω/(R1 V)) e^(−R1 V) + B (1 − ω/(R2 V)) e^(−R2 V) + ω ρ e
//     = f(V) + ω ρ e,
//
// so ∂p/∂e|_ρ = ωρ (Grüneisen Γ = ω) and p is linear in e. e0 is the chemical energy per
// unit mass of the unreacted explosive (E0/ρ0 when a source gives E0 per unit volume): it
// is carried by the state (burnt explosive starts at e = e0) and never enters p itself.
//
// Sound speed, DESIGN §2: c² = ∂p/∂ρ|_e + (p/ρ²) ∂p/∂e|_ρ with dV/dρ = −V/ρ gives
//   c² = (ω f(V) − V f'(V))/ρ + ω(1 + ω) e
//      = (V/ρ0) Σ_k A_k e^(−R_k V) (R_k V − ω(1 + ω)/(R_k V)) + ω(1 + ω) e,
// (A_1 = A, A_2 = B), since per term V f_k' = A_k e^(−R_k V)(ω/(R_k V) + ω − R_k V).
// For A = B = 0 this is the γ-law gas with γ = 1 + ω: p = (γ − 1)ρe, c² = γ(γ − 1)e.
// The inverse is exact: e = (p − f(V))/(ωρ).
//
// Limits (no NaN for any finite ρ > 0 and finite e; document of what is kept):
// - Large V (ρ → 0): once R_k V > kExpCutoff, e^(−R_k V) < 1e-304 and the term is dropped
//   outright, so that ρ = 0 (V = ∞) gives the γ-law limit p = ωρe = 0, c² = ω(1 + ω)e
//   instead of 0·∞. energy(ρ, p) needs ρ > 0.
// - V → 0 (ρ ≫ ρ0): f ≈ −ω(A/R1 + B/R2)/V diverges. Below V = kVMin (ρ = 100 ρ0, far past
//   the products' Hugoniot limit V = ω/(2 + ω) ≥ 0.1 for every set here) f is continued
//   along its tangent, f(V) = f(V_min) + f'(V_min)(V − V_min): finite and C¹. (ωρe can
//   still overflow to +inf for absurd ρe, never to NaN.)
#pragma once

#include <cmath>
#include <string_view>

namespace undex {

/// A detonation speed and C-J pressure published together with a JWL parameter set.
struct PublishedCj {
  double D;  ///< detonation speed [m/s]
  double p;  ///< Chapman–Jouguet pressure [Pa]
};

/// JWL EOS (header comment: formulas, source, limits). Defaults: TNT, as Jwl::tnt().
struct Jwl {
  static constexpr std::string_view kName = "jwl";
  /// Relative volume below which f(V) follows its tangent (header comment).
  static constexpr double kVMin = 0.01;
  /// R V beyond which a term A e^(−RV) is dropped (e^(−700) ≈ 1e-304).
  static constexpr double kExpCutoff = 700.0;

  double rho0 = 1630.0;   ///< density of the unreacted explosive [kg/m³]
  double A = 371.2e9;     ///< [Pa]
  double B = 3.231e9;     ///< [Pa]
  double R1 = 4.15;       ///< [–]
  double R2 = 0.95;       ///< [–]
  double omega = 0.30;    ///< Grüneisen coefficient ω [–]
  double e0 = 7.0e9 / 1630.0;  ///< chemical energy per unit mass of the explosive [J/kg]

  /// TNT: B. M. Dobratz, P. C. Crawford, "LLNL Explosives Handbook", UCRL-52997 Change 2
  /// (1985), TNT at 1.630 g/cm³ (A = 3.712 Mbar, B = 0.03231 Mbar, R1 = 4.15, R2 = 0.95,
  /// ω = 0.30, E0 = 0.070 Mbar = 7.0 GJ/m³, so e0 = E0/ρ0 = 4.294 MJ/kg), as used by
  /// Y. S. Shin, J. E. Chisum, Shock and Vibration 4 (1997) 1–10 and M. B. Liu et al.,
  /// Comput. Mech. 30 (2003) 106–118 for the TNT slab (the paper's refs. 14, 15).
  static constexpr Jwl tnt() {
    return {1630.0, 371.2e9, 3.231e9, 4.15, 0.95, 0.30, 7.0e9 / 1630.0};
  }
  /// The same sources' D = 0.693 cm/µs and P_CJ = 0.210 Mbar for TNT.
  static constexpr PublishedCj kTntPublished{6930.0, 21.0e9};

  /// SEP (Asahi Kasei), the paper's §2 and its ref. 8: ρ0 = 1310 kg/m³, A = 365 GPa,
  /// B = 2.31 GPa, R1 = 4.30, R2 = 1.00, ω = 0.28, e0 = 2.16 MJ/kg.
  static constexpr Jwl sep() { return {1310.0, 365e9, 2.31e9, 4.30, 1.00, 0.28, 2.16e6}; }
  /// The paper's D = 6970 m/s and P_CJ = 15.9 GPa for SEP. (The constants above give a
  /// C-J state 0.6 % and 2.3 % below these; tests/eos/test_chapman_jouguet.cpp.)
  static constexpr PublishedCj kSepPublished{6970.0, 15.9e9};

  /// p = f(V) + ωρe, V = ρ0/ρ (header comment).
  double pressure(double rho, double e) const { return coldPressure(rho0 / rho) + omega * rho * e; }
  /// c² = (V/ρ0) Σ_k A_k e^(−R_k V)(R_k V − ω(1+ω)/(R_k V)) + ω(1+ω)e (header comment).
  double soundSpeed2(double rho, double e) const {
    const double v = rho0 / rho;
    return coldSoundSpeed2(v) + omega * (1.0 + omega) * e;
  }
  /// Inverse in e at fixed ρ > 0 (exact, p is linear in e): e = (p − f(V))/(ωρ). Needs ω > 0.
  double energy(double rho, double p) const {
    return (p - coldPressure(rho0 / rho)) / (omega * rho);
  }

  /// f(V) = p(ρ, 0), with the limits of the header comment.
  double coldPressure(double v) const {
    if (v < kVMin) return coldPressureAbove(kVMin) + coldPressureSlope(kVMin) * (v - kVMin);
    return coldPressureAbove(v);
  }
  /// f'(V) = df/dV, matching coldPressure branch by branch.
  double coldPressureSlope(double v) const { return coldPressureSlope0(std::fmax(v, kVMin)); }

 private:
  /// A_k (1 − ω/(R_k V)) e^(−R_k V), 0 beyond the cutoff.
  double term(double a, double r, double v) const {
    const double rv = r * v;
    return rv > kExpCutoff ? 0.0 : a * (1.0 - omega / rv) * std::exp(-rv);
  }
  double coldPressureAbove(double v) const { return term(A, R1, v) + term(B, R2, v); }
  /// d/dV of term(): A_k e^(−R_k V)(ω/(R_k V²) + ω/V − R_k).
  double termSlope(double a, double r, double v) const {
    const double rv = r * v;
    return rv > kExpCutoff ? 0.0 : a * std::exp(-rv) * (omega / (rv * v) + omega / v - r);
  }
  double coldPressureSlope0(double v) const { return termSlope(A, R1, v) + termSlope(B, R2, v); }
  /// (V/ρ0) A_k e^(−R_k V)(R_k V − ω(1+ω)/(R_k V)), 0 beyond the cutoff.
  double termSoundSpeed2(double a, double r, double v) const {
    const double rv = r * v;
    return rv > kExpCutoff ? 0.0
                           : v / rho0 * a * std::exp(-rv) * (rv - omega * (1.0 + omega) / rv);
  }
  /// (ω f − V f')/ρ: the e-independent part of c².
  double coldSoundSpeed2(double v) const {
    if (v < kVMin) {
      // Tangent branch: f and f' from the continuation, c² from its general form.
      return v / rho0 * (omega * coldPressure(v) - v * coldPressureSlope0(kVMin));
    }
    return termSoundSpeed2(A, R1, v) + termSoundSpeed2(B, R2, v);
  }
};

}  // namespace undex
