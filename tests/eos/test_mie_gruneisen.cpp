// Mie–Grüneisen EOS: reference state, the η = 0 seam, hand-computed states, the exact
// piston Hugoniot and the tangent continuation beyond η_max. The thermodynamic
// identities over a grid of states are in test_eos_consistency.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "eos/eos.hpp"

namespace undex {
namespace {

const MieGruneisen kWater{};  // the paper's water: ρ0 = 1000, c0 = 1490, s = 1.79, Γ = 1.65
constexpr double kK = 1000.0 * 1490.0 * 1490.0;  // ρ0 c0² = 2.2201e9 Pa

TEST(MieGruneisen, DefaultsAreThePapersWater) {
  EXPECT_EQ(kWater.rho0, 1000.0);
  EXPECT_EQ(kWater.c0, 1490.0);
  EXPECT_EQ(kWater.s, 1.79);
  EXPECT_EQ(kWater.gamma, 1.65);
  EXPECT_EQ(eosName(Eos{kWater}), "mie-gruneisen");
}

TEST(MieGruneisen, ReferenceStateHasZeroPressureAndSoundSpeedC0) {
  // η = 1 − ρ0/ρ0 = 0 exactly, so both branches give 0 exactly.
  EXPECT_EQ(kWater.pressure(kWater.rho0, 0.0), 0.0);
  EXPECT_EQ(kWater.energy(kWater.rho0, 0.0), 0.0);
  // c² = (ρ0/ρ0²) f'(0) = c0²: a few roundings.
  EXPECT_NEAR(soundSpeed(Eos{kWater}, kWater.rho0, 0.0), kWater.c0, 1e-13 * kWater.c0);
}

TEST(MieGruneisen, PressureAndSoundSpeedAreContinuousAcrossEtaZero) {
  // Left and right limits at ρ0(1 ∓ 1e-9), η ≈ ∓1e-9. Both branches have slope ρ0c0² in η,
  // so p changes by about ρ0c0² · 2e-9 ≈ 4.4 Pa across the pair; a jump in the reference
  // curve would show as more than 3 ρ0c0² · 1e-9. c² varies smoothly on each side, as
  // c0²(1 + (4s − 2)η) above and c0²(1 + (Γ − 2)η) below (Taylor expansion of the
  // formulas in the header), a difference of ~5e-9 c0²; a slope mismatch would be O(c0²).
  const double delta = 1e-9;
  for (const double e : {0.0, 1e5, -1e4}) {
    SCOPED_TRACE("e = " + std::to_string(e));
    const double rhoMinus = kWater.rho0 * (1.0 - delta);
    const double rhoPlus = kWater.rho0 * (1.0 + delta);
    EXPECT_NEAR(kWater.pressure(rhoPlus, e), kWater.pressure(rhoMinus, e), 3.0 * kK * delta);
    const double c2 = kWater.c0 * kWater.c0;
    EXPECT_NEAR(kWater.soundSpeed2(rhoPlus, e), kWater.soundSpeed2(rhoMinus, e), 1e-7 * c2);
  }
}

TEST(MieGruneisen, HandComputedStates) {
  // Tension, ρ = 800, e = 2e5: η = 1 − 1000/800 = −0.25.
  //   p  = ρ0c0² η + Γρ0 e = 2.2201e9 · (−0.25) + 1.65 · 1000 · 2e5
  //      = −5.55025e8 + 3.3e8 = −2.25025e8 Pa
  //   c² = (ρ0/ρ²)(ρ0c0² + Γ p) = (1000/640000)(2.2201e9 − 1.65 · 2.25025e8)
  //      = 1.5625e-3 · (2.2201e9 − 3.7129125e8) = 1.5625e-3 · 1.84880875e9 = 2888763.671875
  EXPECT_NEAR(kWater.pressure(800.0, 2e5), -2.25025e8, 1e-14 * 2.25025e8);
  EXPECT_NEAR(kWater.soundSpeed2(800.0, 2e5), 2888763.671875, 1e-14 * 2888763.671875);

  // Compression, ρ = 2000, e = 0: η = 0.5, below η_max = 0.95/1.79 = 0.5307.
  //   1 − sη = 0.105, (1 − sη)² = 0.011025, (1 − sη)³ = 0.001157625, 1 − Γη/2 = 0.5875
  //   p  = 2.2201e9 · 0.5 · 0.5875 / 0.011025 = 6.52154375e8 / 0.011025
  //      = 5.91523242630385e10 Pa
  //   f' = 2.2201e9 · (1 + (1.79 − 1.65) · 0.5) / 0.001157625 = 2.2201e9 · 1.07 / 0.001157625
  //      = 2.05205226217471e12 Pa
  //   c² = (1000/4e6)(f' + Γ p) = 2.5e-4 · (2.05205226217471e12 + 9.76013350340136e10)
  //      = 5.37413399302181e8 m²/s²
  EXPECT_NEAR(kWater.pressure(2000.0, 0.0), 5.91523242630385e10, 1e-13 * 5.9152e10);
  EXPECT_NEAR(kWater.soundSpeed2(2000.0, 0.0), 5.37413399302181e8, 1e-13 * 5.3741e8);
}

TEST(MieGruneisen, IsTheHugoniotReferencedForm) {
  // p = p_H + Γρ0 (e − e_H) below η_max, in compression and tension: the closed form in
  // pressure() is this, multiplied out. Different rounding paths: 1e-13 relative.
  for (const double rho : {700.0, 950.0, 1100.0, 1500.0, 2100.0}) {
    for (const double e : {-5e4, 0.0, 3e5, 2e6}) {
      SCOPED_TRACE("rho = " + std::to_string(rho) + ", e = " + std::to_string(e));
      const double pH = kWater.hugoniotPressure(rho);
      const double referenced = pH + kWater.gamma * kWater.rho0 * (e - kWater.hugoniotEnergy(rho));
      const double scale = std::fabs(pH) + kWater.gamma * kWater.rho0 * std::fabs(e);
      EXPECT_NEAR(kWater.pressure(rho, e), referenced, 1e-13 * scale);
    }
  }
}

TEST(MieGruneisen, PistonShockLiesExactlyOnTheEos) {
  // Algebra: η_H = 1 − ρ0/ρ_H = u_p/U_s, so u_p = c0 η/(1 − sη), U_s = c0/(1 − sη) and
  // ρ0 U_s u_p = ρ0c0² η/(1 − sη)² = p_H. The EOS at e_H = u_p²/2 = c0²η²/(2(1 − sη)²):
  //   ρ0c0² η (1 − Γη/2)/(1 − sη)² + Γρ0 c0²η²/(2(1 − sη)²) = ρ0c0² η/(1 − sη)² = p_H,
  // the −Γη/2 of the reference curve cancels Γρ0 e_H exactly. In floating point the only
  // loss is forming η = 1 − ρ0/ρ_H from ρ_H (η ≥ 0.108 here: under one digit), then
  // p ∝ η/(1 − sη)² amplifies a relative error in η by 1 + 2sη/(1 − sη) ≤ 5.8 at
  // u_p = 2000 (η = 0.394). Measured: 0, 0, −2.9e-16, 3.8e-16 relative for
  // u_p = 200, 500, 1000, 2000; tolerance 1e-14.
  const Eos eos{kWater};
  for (const double up : {200.0, 500.0, 1000.0, 2000.0}) {
    SCOPED_TRACE("u_p = " + std::to_string(up));
    const ShockState st = kWater.pistonShock(up);
    EXPECT_DOUBLE_EQ(st.us, 1490.0 + 1.79 * up);
    EXPECT_DOUBLE_EQ(st.p, 1000.0 * st.us * up);
    EXPECT_DOUBLE_EQ(st.e, 0.5 * up * up);
    // Rankine–Hugoniot mass and energy jumps from rest.
    EXPECT_NEAR(st.rho * (st.us - up), kWater.rho0 * st.us, 1e-14 * kWater.rho0 * st.us);
    EXPECT_NEAR(st.e, 0.5 * st.p * (1.0 / kWater.rho0 - 1.0 / st.rho), 1e-14 * st.e);

    const double p = pressure(eos, st.rho, st.e);
    EXPECT_NEAR(p, st.p, 1e-14 * st.p);
    EXPECT_NEAR(kWater.hugoniotPressure(st.rho), st.p, 1e-14 * st.p);
    EXPECT_NEAR(kWater.hugoniotEnergy(st.rho), st.e, 1e-14 * st.e);
  }
}

TEST(MieGruneisen, PistonShockWithoutSlopeTravelsAtC0) {
  const MieGruneisen linear{1000.0, 1490.0, 0.0, 1.65};
  const ShockState st = linear.pistonShock(500.0);
  EXPECT_EQ(st.us, 1490.0);
  EXPECT_NEAR(linear.pressure(st.rho, st.e), 1000.0 * 1490.0 * 500.0, 1e-14 * st.p);
  EXPECT_TRUE(std::isinf(linear.etaMax()));
}

TEST(MieGruneisen, StaysFiniteAndStiffBeyondTheSingularity) {
  // η_max = 0.95/s: ρ/ρ0 = 1/(1 − 0.95/1.79) = 2.131. The singularity sη = 1 is at
  // ρ = ρ0 s/(s − 1) = 2265.8. Beyond η_max, f follows its tangent: p and c² finite,
  // p increasing with ρ, continuous at η_max.
  const double rhoLimit = kWater.rho0 / (1.0 - kWater.etaMax());
  const double rhoSingular = kWater.rho0 * kWater.s / (kWater.s - 1.0);
  EXPECT_NEAR(kWater.pressure(rhoLimit * (1.0 + 1e-12), 0.0),
              kWater.pressure(rhoLimit * (1.0 - 1e-12), 0.0), 1e-9 * kWater.pressure(rhoLimit, 0.0));
  EXPECT_NEAR(kWater.soundSpeed2(rhoLimit * (1.0 + 1e-12), 0.0),
              kWater.soundSpeed2(rhoLimit * (1.0 - 1e-12), 0.0),
              1e-9 * kWater.soundSpeed2(rhoLimit, 0.0));
  double previous = kWater.pressure(rhoLimit, 0.0);
  for (const double rho : {rhoLimit * 1.01, rhoSingular, rhoSingular * 1.5, 1e5, 1e9}) {
    SCOPED_TRACE("rho = " + std::to_string(rho));
    const double p = kWater.pressure(rho, 1e6);
    const double c2 = kWater.soundSpeed2(rho, 1e6);
    EXPECT_TRUE(std::isfinite(p));
    EXPECT_TRUE(std::isfinite(c2));
    EXPECT_GT(c2, 0.0);
    EXPECT_GT(p, previous);
    previous = p;
    // c² still matches ∂p/∂ρ|_e + (p/ρ²) ∂p/∂e|_ρ on the continuation (central
    // differences, steps 1e-6 relative, as in the consistency test). Not at ρ ≥ 1e5,
    // where p is nearly flat in ρ and the difference is mostly the round-off of p.
    if (rho > 1e4) continue;
    const double dRho = 1e-6 * rho;
    const double dpdrho = (kWater.pressure(rho + dRho, 1e6) - kWater.pressure(rho - dRho, 1e6)) / (2 * dRho);
    const double c2fd = dpdrho + p / (rho * rho) * kWater.gamma * kWater.rho0;
    EXPECT_NEAR(c2, c2fd, 1e-6 * c2);
  }
  // Bounded as ρ → ∞ (η → 1): f(η_max) + f'(η_max)(1 − η_max) ≈ 9.0e12 Pa.
  EXPECT_LT(kWater.pressure(1e300, 0.0), 1e13);
}

TEST(MieGruneisen, EnergyInvertsPressureInTensionAndCompression) {
  for (const double rho : {600.0, 900.0, 1000.0, 1300.0, 2200.0, 3000.0}) {
    for (const double p : {-1e8, -1e5, 0.0, 1e5, 1e9}) {
      SCOPED_TRACE("rho = " + std::to_string(rho) + ", p = " + std::to_string(p));
      const double e = kWater.energy(rho, p);
      // p is linear in e: the inverse is exact up to the rounding of p + f, which is
      // relative to the larger of |p| and |f(ρ)|.
      const double f = kWater.pressure(rho, 0.0);
      EXPECT_NEAR(kWater.pressure(rho, e), p, 1e-15 * (std::fabs(p) + std::fabs(f)));
    }
  }
}

}  // namespace
}  // namespace undex
