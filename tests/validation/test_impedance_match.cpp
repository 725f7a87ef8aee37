// The planar impedance match of a C-J state onto a material at rest
// (validation/exact/impedance_match.hpp): both wave curves through the returned point,
// checked with oracles independent of the header; the equal-impedance point; the acoustic
// limit; the closed-form γ-law rarefaction and reflected-shock curves (A = B = 0); the
// rigid-wall limit; and SEP into the paper's water, the bound for the 2D SEP run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "../../validation/exact/impedance_match.hpp"
#include "../../validation/exact/reflected_shock.hpp"
#include "eos/chapman_jouguet.hpp"
#include "eos/jwl.hpp"
#include "eos/mie_gruneisen.hpp"

namespace {

using undex::Jwl;
using undex::MieGruneisen;
using undex::exact::impedanceMatch;
using undex::exact::InterfaceState;

/// Relative distance |a − b| / |b|.
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

/// JWL with A = B = 0: the γ-law gas p = ωρe, γ = 1 + ω (jwl.hpp); R1, R2 are irrelevant.
/// e0 = D²/(2(γ² − 1)) gives it the detonation speed D (gammaCj()), a real explosive's by
/// default, so that water is softer than these products as it is than SEP's.
Jwl gammaLaw(double omega, double detonationSpeed = 7000.0, double rho0 = 1310.0) {
  const double g = 1.0 + omega;
  return {
      rho0, 0.0, 0.0, 1.0, 1.0, omega, detonationSpeed * detonationSpeed / (2.0 * (g * g - 1.0))};
}

/// A target whose Hugoniot is the straight line p = Z u (s = 0): acoustic impedance Z.
MieGruneisen acousticTarget(double impedance, double rho0 = 1000.0) {
  return {rho0, impedance / rho0, 0.0, 1.0};
}

/// The closed-form C-J state of γ-law products from rest at p = 0 with energy e0
/// (Fickett & Davis §2A): D² = 2(γ² − 1) e0, p = ρ0D²/(γ+1), ρ = ρ0(γ+1)/γ,
/// u = D/(γ+1), c = γD/(γ+1).
struct GammaCj {
  double gamma, D, p, rho, u, c;
};
GammaCj gammaCj(const Jwl& eos) {
  const double g = 1.0 + eos.omega;
  const double d = std::sqrt(2.0 * (g * g - 1.0) * eos.e0);
  return {g,
          d,
          eos.rho0 * d * d / (g + 1.0),
          eos.rho0 * (g + 1.0) / g,
          d / (g + 1.0),
          g * d / (g + 1.0)};
}

/// Independent oracle for the rarefaction branch: from the library's C-J state, RK4 along
/// the isentrope de/dρ = p/ρ² with du/dρ = −c/ρ (the C+ invariant), using the EOS object
/// only, down to ρ. Returns {p, u} there. 4000 steps over |Δρ| ≤ 0.3 ρ_CJ: error ~1e-14.
struct PU {
  double p, u;
};
PU isentropeOracle(const Jwl& eos, double rho) {
  const undex::CjState cj = undex::chapmanJouguet(eos);
  constexpr int kSteps = 4000;
  const double h = (rho - cj.rho) / kSteps;
  double r = cj.rho, e = cj.e, u = cj.u;
  auto de = [&](double rr, double ee) { return eos.pressure(rr, ee) / (rr * rr); };
  auto du = [&](double rr, double ee) { return -std::sqrt(eos.soundSpeed2(rr, ee)) / rr; };
  for (int k = 0; k < kSteps; ++k) {
    const double e1 = de(r, e), u1 = du(r, e);
    const double e2 = de(r + 0.5 * h, e + 0.5 * h * e1), u2 = du(r + 0.5 * h, e + 0.5 * h * e1);
    const double e3 = de(r + 0.5 * h, e + 0.5 * h * e2), u3 = du(r + 0.5 * h, e + 0.5 * h * e2);
    const double e4 = de(r + h, e + h * e3), u4 = du(r + h, e + h * e3);
    e += h / 6.0 * (e1 + 2.0 * e2 + 2.0 * e3 + e4);
    u += h / 6.0 * (u1 + 2.0 * u2 + 2.0 * u3 + u4);
    r += h;
  }
  return {eos.pressure(rho, e), u};
}

/// The target's side, from MieGruneisen::pistonShock (Rankine–Hugoniot of U_s = c0 + s u).
void expectOnTargetHugoniot(const MieGruneisen& target, const InterfaceState& s) {
  const undex::ShockState w = target.pistonShock(s.u);
  EXPECT_LT(rel(w.p, s.p), 1e-9);
  EXPECT_LT(rel(w.rho, s.waterDensity), 1e-12);
  EXPECT_LT(rel(w.us, s.waterShockSpeed), 1e-12);
  // Mass across the target's shock, written out: ρ0 U_s = ρ (U_s − u).
  EXPECT_LT(rel(target.rho0 * s.waterShockSpeed, s.waterDensity * (s.waterShockSpeed - s.u)),
            1e-12);
}

/// The products' side of a shock branch: Rankine–Hugoniot from the library's C-J state,
/// with the EOS object (mass–momentum, energy, and p = p_JWL(ρ, e)).
void expectOnProductsShockHugoniot(const Jwl& eos, const InterfaceState& s) {
  const undex::CjState cj = undex::chapmanJouguet(eos);
  const double v1 = 1.0 / cj.rho, v2 = 1.0 / s.productsDensity;
  const double e2 = cj.e + 0.5 * (cj.p + s.p) * (v1 - v2);
  EXPECT_LT(rel(eos.pressure(s.productsDensity, e2), s.p), 1e-9);
  EXPECT_LT(rel((cj.u - s.u) * (cj.u - s.u), (s.p - cj.p) * (v1 - v2)), 1e-9);
  EXPECT_GT(s.productsDensity, cj.rho);
}

TEST(ImpedanceMatch, SepIntoWaterIsOnBothCurves) {
  // SEP's C-J state onto the paper's water: water is softer (its Hugoniot at u_CJ is
  // ~7.8 GPa < P_CJ), so the products expand; the point lies between p_water(u_CJ) and P_CJ.
  const Jwl sep = Jwl::sep();
  const MieGruneisen water;
  const InterfaceState s = impedanceMatch(sep, water);
  const undex::CjState cj = undex::chapmanJouguet(sep);
  EXPECT_FALSE(s.productsShocked);
  expectOnTargetHugoniot(water, s);
  const PU oracle = isentropeOracle(sep, s.productsDensity);
  EXPECT_LT(rel(oracle.p, s.p), 1e-9);
  EXPECT_LT(rel(oracle.u, s.u), 1e-9);
  EXPECT_LT(water.pistonShock(cj.u).p, s.p);
  EXPECT_LT(s.p, cj.p);
  EXPECT_GT(s.u, cj.u);
  EXPECT_LT(s.productsDensity, cj.rho);
  std::printf(
      "[ SEP -> water ] p = %.6f GPa (P_CJ = %.4f GPa, p/P_CJ = %.4f), u = %.4f m/s "
      "(u_CJ = %.4f), rho_w = %.4f kg/m3, U_s = %.4f m/s, rho_products = %.4f kg/m3\n",
      s.p * 1e-9, cj.p * 1e-9, s.p / cj.p, s.u, cj.u, s.waterDensity, s.waterShockSpeed,
      s.productsDensity);
  // Pinned as a regression: 11.6640 GPa, 2170.19 m/s, also found by an independent numpy
  // script (C-J by a fine scan of D² on the Hugoniot, RK4 along the isentrope with a
  // finite-difference sound speed, linear interpolation of the crossing: ~1e-5 relative).
  EXPECT_LT(rel(s.p, 11.6640e9), 2e-5);
  EXPECT_LT(rel(s.u, 2170.195), 2e-5);
}

TEST(ImpedanceMatch, EqualImpedanceGivesTheCjPointOnBothBranches) {
  // Behind a C-J front ρ_CJ c_CJ = ρ0 D and P_CJ = ρ0 D u_CJ, so the line p = Z u with
  // Z = P_CJ/u_CJ passes through the C-J point: the match is the C-J point itself. A
  // relative change ±1e-6 in Z picks either branch and moves p by ~½·1e-6 P_CJ.
  for (const Jwl& eos : {Jwl::sep(), Jwl::tnt(), gammaLaw(0.28)}) {
    const undex::CjState cj = undex::chapmanJouguet(eos);
    const double z = cj.p / cj.u;
    const InterfaceState at = impedanceMatch(eos, acousticTarget(z));
    EXPECT_LT(rel(at.p, cj.p), 1e-9);
    EXPECT_LT(rel(at.u, cj.u), 1e-9);
    const InterfaceState stiffer = impedanceMatch(eos, acousticTarget(z * (1.0 + 1e-6)));
    const InterfaceState softer = impedanceMatch(eos, acousticTarget(z * (1.0 - 1e-6)));
    EXPECT_TRUE(stiffer.productsShocked);
    EXPECT_FALSE(softer.productsShocked);
    EXPECT_GT(stiffer.p, cj.p);
    EXPECT_LT(softer.p, cj.p);
    EXPECT_LT(rel(stiffer.p, cj.p), 1e-6);
    EXPECT_LT(rel(softer.p, cj.p), 1e-6);
  }
}

TEST(ImpedanceMatch, AcousticLimitIsSecondOrderInTheMismatch) {
  // Linearising the products' curve about the C-J point (slope −ρ_CJ c_CJ = −Z_p) and a
  // target p = Z_t u: p = Z_t (Z_p u_CJ + P_CJ)/(Z_p + Z_t) = 2 P_CJ Z_t/(Z_t + Z_p), since
  // Z_p u_CJ = P_CJ. The error is second order in δ = Z_t/Z_p − 1: halving δ divides it by
  // ~4 (the band [3.5, 4.5] leaves room for the third-order term at δ = 0.1), on the
  // rarefaction (δ < 0) and on the shock (δ > 0) side alike.
  for (const Jwl& eos : {gammaLaw(0.28), gammaLaw(2.0), Jwl::sep()}) {
    const undex::CjState cj = undex::chapmanJouguet(eos);
    const double zp = cj.rho * cj.c;
    ASSERT_LT(rel(zp * cj.u, cj.p), 1e-9);
    for (const double sign : {-1.0, 1.0}) {
      auto error = [&](double delta) {
        const double zt = zp * (1.0 + sign * delta);
        const double acoustic = 2.0 * cj.p * zt / (zt + zp);
        return std::fabs(impedanceMatch(eos, acousticTarget(zt)).p - acoustic) / cj.p;
      };
      const double e1 = error(0.1), e2 = error(0.05);
      SCOPED_TRACE("omega = " + std::to_string(eos.omega) + ", sign " + std::to_string(sign));
      EXPECT_GT(e1 / e2, 3.5);
      EXPECT_LT(e1 / e2, 4.5);
      EXPECT_LT(e1, 0.02);  // δ = 0.1: first-order change 5 % of P_CJ, its error well below
    }
  }
}

TEST(ImpedanceMatch, GammaLawRarefactionClosedForm) {
  // γ-law products (A = B = 0), softer targets. Along the isentrope p ∝ ρ^γ, c ∝ p^k with
  // k = (γ−1)/(2γ), so ∫_p^{P_CJ} dp'/(ρc) = (2/(γ−1))(c_CJ − c), i.e.
  //   u = u_CJ + (2 c_CJ/(γ−1)) (1 − (p/P_CJ)^k)          (Toro §4.2, rarefaction f_K),
  //   ρ = ρ_CJ (p/P_CJ)^(1/γ),
  // with the closed-form C-J state of gammaCj(). Tolerance 1e-9: the header's quadrature
  // and root are at round-off; 1e-9 leaves the conditioning of the closed forms.
  for (const double omega : {0.28, 0.4, 2.0}) {
    const Jwl eos = gammaLaw(omega);
    const GammaCj cj = gammaCj(eos);
    const double zp = cj.rho * cj.c;
    const double k = (cj.gamma - 1.0) / (2.0 * cj.gamma);
    for (const MieGruneisen& target : {MieGruneisen{}, acousticTarget(0.5 * zp),
                                       acousticTarget(0.1 * zp), acousticTarget(0.01 * zp)}) {
      SCOPED_TRACE("omega = " + std::to_string(omega) + ", target c0 = " +
                   std::to_string(target.c0) + ", s = " + std::to_string(target.s));
      const InterfaceState s = impedanceMatch(eos, target);
      ASSERT_FALSE(s.productsShocked);
      expectOnTargetHugoniot(target, s);
      const double ratio = s.p / cj.p;
      const double u = cj.u + 2.0 * cj.c / (cj.gamma - 1.0) * (1.0 - std::pow(ratio, k));
      EXPECT_LT(rel(s.u, u), 1e-9);
      EXPECT_LT(rel(s.productsDensity, cj.rho * std::pow(ratio, 1.0 / cj.gamma)), 1e-9);
    }
  }
}

TEST(ImpedanceMatch, GammaThreeOntoAcousticTargetIsCardano) {
  // γ = 3 (ω = 2): u_CJ = D/4, c_CJ = 3D/4, k = 1/3, so with x = (p/P_CJ)^(1/3) the
  // rarefaction is u = D (1 − 3x/4); with p = Z u and P_CJ = ρ0 D²/4, ζ = Z/(ρ0 D):
  //   x³ + 3ζ x − 4ζ = 0,   x = ∛(2ζ + √(4ζ² + ζ³)) + ∛(2ζ − √(4ζ² + ζ³))   (Cardano),
  // one real root (x = 1 at ζ = 1, the equal-impedance point). The whole match in closed form.
  const Jwl eos = gammaLaw(2.0);
  const GammaCj cj = gammaCj(eos);
  for (const double zeta : {0.02, 0.3, 0.8}) {
    SCOPED_TRACE("zeta = " + std::to_string(zeta));
    const double root = std::sqrt(4.0 * zeta * zeta + zeta * zeta * zeta);
    const double x = std::cbrt(2.0 * zeta + root) + std::cbrt(2.0 * zeta - root);
    const InterfaceState s = impedanceMatch(eos, acousticTarget(zeta * eos.rho0 * cj.D));
    EXPECT_LT(rel(s.p, cj.p * x * x * x), 1e-9);
    EXPECT_LT(rel(s.u, cj.D * (1.0 - 0.75 * x)), 1e-9);
  }
}

TEST(ImpedanceMatch, GammaLawReflectedShockClosedForm) {
  // γ-law products, stiffer targets: a shock back into the products. Rankine–Hugoniot for a
  // γ-law gas from the C-J state (Toro §4.2, shock f_K):
  //   u = u_CJ − (p − P_CJ) √(2 v_CJ / ((γ+1) p + (γ−1) P_CJ)),
  //   ρ = ρ_CJ ((γ+1) p + (γ−1) P_CJ) / ((γ−1) p + (γ+1) P_CJ).
  for (const double omega : {0.28, 2.0}) {
    const Jwl eos = gammaLaw(omega);
    const GammaCj cj = gammaCj(eos);
    const double g = cj.gamma;
    const double zp = cj.rho * cj.c;
    for (const MieGruneisen& target : {acousticTarget(2.0 * zp), acousticTarget(10.0 * zp),
                                       MieGruneisen{7850.0, 4570.0, 1.49, 2.0}}) {
      SCOPED_TRACE("omega = " + std::to_string(omega) +
                   ", target rho0 c0 = " + std::to_string(target.rho0 * target.c0));
      const InterfaceState s = impedanceMatch(eos, target);
      ASSERT_TRUE(s.productsShocked);
      expectOnTargetHugoniot(target, s);
      const double u =
          cj.u - (s.p - cj.p) * std::sqrt(2.0 / cj.rho / ((g + 1.0) * s.p + (g - 1.0) * cj.p));
      EXPECT_LT(rel(s.u, u), 1e-9);
      const double rho =
          cj.rho * ((g + 1.0) * s.p + (g - 1.0) * cj.p) / ((g - 1.0) * s.p + (g + 1.0) * cj.p);
      EXPECT_LT(rel(s.productsDensity, rho), 1e-9);
    }
  }
}

TEST(ImpedanceMatch, RigidTargetLimitIsTheReflectedShock) {
  // Z_t → ∞ brings the products to rest: the head-on reflection of the C-J state off a wall.
  // γ-law, with u = 0 above: 2γ π² − (5γ+1) π + (γ+1) = 0 for π = p/P_CJ, so
  //   p/P_CJ = (5γ + 1 + √(17γ² + 2γ + 1)) / (4γ).
  // With Z_t = 1e6 Z_p the interface still moves at u ≈ p/Z_t ~ 3e-6 u_CJ, which changes p by
  // about Z_p u/P_CJ ~ 3e-6 relative: tolerance 2e-5. For real JWL (SEP, TNT) the limit is
  // reflected_shock.hpp's state, found there by an independent bisection.
  for (const double omega : {0.28, 2.0}) {
    const Jwl eos = gammaLaw(omega);
    const GammaCj cj = gammaCj(eos);
    const double g = cj.gamma;
    const double ratio = (5.0 * g + 1.0 + std::sqrt(17.0 * g * g + 2.0 * g + 1.0)) / (4.0 * g);
    const InterfaceState s = impedanceMatch(eos, acousticTarget(1e6 * cj.rho * cj.c));
    EXPECT_LT(rel(s.p, ratio * cj.p), 2e-5);
    EXPECT_LT(std::fabs(s.u), 1e-5 * cj.u);
  }
  for (const Jwl& eos : {Jwl::sep(), Jwl::tnt()}) {
    const undex::CjState cj = undex::chapmanJouguet(eos);
    const auto wall = undex::exact::reflectedShock(eos, cj);
    const InterfaceState s = impedanceMatch(eos, acousticTarget(1e6 * cj.rho * cj.c));
    EXPECT_TRUE(s.productsShocked);
    EXPECT_LT(rel(s.p, wall.p), 2e-5);
    EXPECT_LT(rel(s.productsDensity, wall.rho), 2e-5);
  }
}

TEST(ImpedanceMatch, SepOntoSteelShocksTheProducts) {
  // A steel-like target (round numbers; only its stiffness matters): Rankine–Hugoniot on
  // both sides, with the EOS objects.
  const Jwl sep = Jwl::sep();
  const MieGruneisen steel{7850.0, 4570.0, 1.49, 2.0};
  const InterfaceState s = impedanceMatch(sep, steel);
  ASSERT_TRUE(s.productsShocked);
  expectOnTargetHugoniot(steel, s);
  expectOnProductsShockHugoniot(sep, s);
  const undex::CjState cj = undex::chapmanJouguet(sep);
  EXPECT_GT(s.p, cj.p);
  EXPECT_LT(s.u, cj.u);
  EXPECT_LT(s.p, undex::exact::reflectedShock(sep, cj).p);  // a yielding wall gives less
}

TEST(ImpedanceMatch, RejectsAnInvalidTarget) {
  EXPECT_THROW(impedanceMatch(Jwl::sep(), MieGruneisen{0.0, 1490.0, 1.79, 1.65}),
               std::invalid_argument);
  EXPECT_THROW(impedanceMatch(Jwl::sep(), MieGruneisen{1000.0, -1.0, 1.79, 1.65}),
               std::invalid_argument);
  EXPECT_THROW(impedanceMatch(Jwl::sep(), MieGruneisen{1000.0, 1490.0, -0.1, 1.65}),
               std::invalid_argument);
}

}  // namespace
