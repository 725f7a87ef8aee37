// Mie–Grüneisen EOS with a linear U_s–u_p Hugoniot as reference curve, for water.
//
// Source: the Hugoniot-referenced Mie–Grüneisen form (Meyers, Dynamic Behavior of
// Materials, 1994, ch. 5; LS-DYNA *EOS_GRUNEISEN with S2 = S3 = a = 0), as the
// paper's Eq. 2; water constants from the paper's ref. 8 (DESIGN §2). With η = 1 − ρ0/ρ:
//
//   principal Hugoniot (from rest at p = 0, e = 0) of U_s = c0 + s u_p:
//     p_H(η) = ρ0 c0² η / (1 − sη)²,   e_H(η) = ½ p_H (1/ρ0 − 1/ρ) = p_H η / (2ρ0)
//   Mie–Grüneisen about it, with Γρ = Γ0ρ0 (Γ/V constant):
//     p = p_H + Γ ρ0 (e − e_H) = ρ0 c0² η (1 − Γη/2) / (1 − sη)² + Γ ρ0 e     (η ≥ 0)
//   tension (η < 0), DESIGN §2:
//     p = ρ0 c0² η + Γ ρ0 e
//   (LS-DYNA writes the tension branch with μ = ρ/ρ0 − 1 instead of η; both have slope
//   ρ0 c0² at ρ0, so p and c² are continuous there; only ∂²p/∂ρ² jumps.)
//
// Sound speed, DESIGN §2: c² = ∂p/∂ρ|_e + (p/ρ²) ∂p/∂e|_ρ with ∂p/∂e|_ρ = Γρ0 and
// dη/dρ = ρ0/ρ², so c² = (ρ0/ρ²) (f'(η) + Γ p), where f(η) = p(ρ, 0) and
//   f'(η) = ρ0 c0² (1 + (s − Γ)η) / (1 − sη)³   (η ≥ 0),   f'(η) = ρ0 c0²   (η < 0).
// At ρ = ρ0, e = 0 this gives c = c0.
//
// Compression singularity: f and p_H diverge as sη → 1, i.e. ρ/ρ0 → 1/(1 − 1/s) (2.27
// for water; p ≈ 265 GPa already at ρ/ρ0 = 2.13), far beyond any state of our problems
// (the TNT C-J pressure is 21 GPa). So that the solver never sees inf or a pressure that
// falls with density, f is continued beyond η_max = 0.95/s along its tangent at η_max:
// f(η) = f(η_max) + f'(η_max)(η − η_max). That keeps p finite (η < 1), C¹ and stiff; a
// plain clamp of η would give ∂p/∂ρ = 0 there, a material that yields without limit
// exactly where it should be stiffest. For s ≤ 0.95, η_max ≥ 1 is never reached.
#pragma once

#include <cmath>
#include <limits>
#include <string_view>

namespace undex {

/// Exact shock state of a piston driven at u_p into the material at rest (p = 0, e = 0).
struct ShockState {
  double us;   ///< shock speed U_s [m/s]
  double p;    ///< pressure behind the shock [Pa]
  double rho;  ///< density behind the shock [kg/m³]
  double e;    ///< specific internal energy behind the shock [J/kg]
};

/// Mie–Grüneisen EOS (header comment: formulas and source). Defaults: the paper's water.
struct MieGruneisen {
  static constexpr std::string_view kName = "mie-gruneisen";
  /// The compressive curve follows its tangent beyond η = kEtaLimit / s.
  static constexpr double kEtaLimit = 0.95;

  double rho0 = 1000.0;  ///< reference density [kg/m³]
  double c0 = 1490.0;    ///< bulk sound speed, intercept of U_s(u_p) [m/s]
  double s = 1.79;       ///< slope of U_s = c0 + s u_p [–]
  double gamma = 1.65;   ///< Grüneisen coefficient Γ0 [–]

  /// p = f(η) + Γ ρ0 e (header comment).
  double pressure(double rho, double e) const {
    return zeroEnergyPressure(1.0 - rho0 / rho) + gamma * rho0 * e;
  }
  /// c² = (ρ0/ρ²)(f'(η) + Γ p) (header comment).
  double soundSpeed2(double rho, double e) const {
    const double eta = 1.0 - rho0 / rho;
    const double p = zeroEnergyPressure(eta) + gamma * rho0 * e;
    return rho0 / (rho * rho) * (zeroEnergyPressureSlope(eta) + gamma * p);
  }
  /// Inverse in e at fixed ρ (exact, p is linear in e): e = (p − f(η)) / (Γ ρ0). Needs Γ > 0.
  double energy(double rho, double p) const {
    return (p - zeroEnergyPressure(1.0 - rho0 / rho)) / (gamma * rho0);
  }

  /// The reference curve: p_H = ρ0 c0² η / (1 − sη)² for η ≥ 0 (the principal Hugoniot;
  /// no tangent continuation, it diverges at sη = 1), ρ0 c0² η in tension.
  /// Not p(ρ, 0): that is p_H (1 − Γη/2).
  double hugoniotPressure(double rho) const {
    const double eta = 1.0 - rho0 / rho;
    const double k = rho0 * c0 * c0;
    if (eta < 0.0) return k * eta;
    const double d = 1.0 - s * eta;
    return k * eta / (d * d);
  }
  /// Energy on the reference curve: e_H = p_H η / (2ρ0) for η ≥ 0 (Rankine–Hugoniot
  /// energy jump from rest), 0 in tension; p = p_H + Γρ0 (e − e_H) below η_max.
  double hugoniotEnergy(double rho) const {
    const double eta = 1.0 - rho0 / rho;
    return eta < 0.0 ? 0.0 : hugoniotPressure(rho) * eta / (2.0 * rho0);
  }

  /// Rankine–Hugoniot jump for a piston at u_p ≥ 0 into the material at rest:
  /// U_s = c0 + s u_p, p = ρ0 U_s u_p, ρ = ρ0 U_s/(U_s − u_p), e = u_p²/2 (Meyers ch. 4).
  /// pressure(ρ, e) equals p there (algebraically exactly, below η_max): η = u_p/U_s.
  ShockState pistonShock(double up) const {
    const double us = c0 + s * up;
    return {us, rho0 * us * up, rho0 * us / (us - up), 0.5 * up * up};
  }

  /// η beyond which the compressive curve is continued along its tangent.
  double etaMax() const {
    return s > 0.0 ? kEtaLimit / s : std::numeric_limits<double>::infinity();
  }

 private:
  /// f(η) = p(ρ, 0) (header comment), with the tangent continuation beyond η_max.
  double zeroEnergyPressure(double eta) const {
    const double k = rho0 * c0 * c0;
    if (eta < 0.0) return k * eta;
    const double limit = etaMax();
    if (eta > limit) return compressive(limit) + compressiveSlope(limit) * (eta - limit);
    return compressive(eta);
  }
  /// f'(η) = df/dη, matching zeroEnergyPressure branch by branch.
  double zeroEnergyPressureSlope(double eta) const {
    if (eta < 0.0) return rho0 * c0 * c0;
    return compressiveSlope(std::fmin(eta, etaMax()));
  }
  /// ρ0 c0² η (1 − Γη/2) / (1 − sη)².
  double compressive(double eta) const {
    const double d = 1.0 - s * eta;
    return rho0 * c0 * c0 * eta * (1.0 - 0.5 * gamma * eta) / (d * d);
  }
  /// d/dη of compressive(): ρ0 c0² (1 + (s − Γ)η) / (1 − sη)³.
  double compressiveSlope(double eta) const {
    const double d = 1.0 - s * eta;
    return rho0 * c0 * c0 * (1.0 + (s - gamma) * eta) / (d * d * d);
  }
};

}  // namespace undex
