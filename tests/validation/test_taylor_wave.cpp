// The exact Taylor wave behind a planar C-J detonation lit at a rigid wall: its C-J point
// against the library's solver, the isentrope against the JWL EOS, the fan's
// characteristics and invariant, continuity, the plateau, the Euler equations, and the
// closed-form γ-law case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "../../validation/exact/taylor_wave.hpp"
#include "eos/chapman_jouguet.hpp"
#include "eos/jwl.hpp"

namespace {

using undex::Jwl;
using undex::exact::TaylorState;
using undex::exact::TaylorWave;

struct Named {
  std::string name;
  Jwl eos;
};
const std::vector<Named>& explosives() {
  static const std::vector<Named> list{{"TNT", Jwl::tnt()}, {"SEP", Jwl::sep()}};
  return list;
}

/// Relative distance |a − b| / |b|.
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

TEST(TaylorWave, FrontIsTheChapmanJouguetState) {
  // The header finds the C-J point by bisection on Rayleigh-vs-isentrope slopes; the
  // library by minimising D² and Newton on D = u + c with the EOS object. Two routes to
  // the same point: they must agree to round-off amplified by the conditioning (~1e-12).
  for (const auto& [name, eos] : explosives()) {
    SCOPED_TRACE(name);
    const TaylorWave wave(eos);
    const undex::CjState cj = undex::chapmanJouguet(eos);
    const TaylorState front = wave.cjState();
    EXPECT_LT(rel(wave.detonationSpeed(), cj.D), 1e-12);
    EXPECT_LT(rel(front.p, cj.p), 1e-11);
    EXPECT_LT(rel(front.rho, cj.rho), 1e-11);
    EXPECT_LT(rel(front.u, cj.u), 1e-11);
    EXPECT_LT(rel(front.c, cj.c), 1e-11);
    // Exactly at x = D t, state() returns it.
    const double t = 5e-6;
    const TaylorState at = wave.state(wave.detonationSpeed() * t, t);
    EXPECT_EQ(at.p, front.p);
    EXPECT_EQ(at.u, front.u);
  }
}

TEST(TaylorWave, IsentropeIsTheJwlIsentropeThroughCj) {
  // p(ρ, e_s(ρ)) = p_s(ρ) and c² from the EOS equals −v² dp_s/dv on the isentrope; and it
  // is an isentrope: de_s/dv = −p_s (central difference, relative step 1e-5: error ~1e-10).
  for (const auto& [name, eos] : explosives()) {
    SCOPED_TRACE(name);
    const TaylorWave wave(eos);
    const double rhoCj = wave.cjState().rho;
    EXPECT_LT(rel(eos.energy(rhoCj, wave.cjState().p), wave.isentropeEnergy(rhoCj)), 1e-12);
    for (const double ratio : {1.0, 0.9, 0.7, 0.5, 0.3, 0.1}) {
      const double rho = ratio * rhoCj;
      SCOPED_TRACE("rho = " + std::to_string(rho));
      const double es = wave.isentropeEnergy(rho);
      const double ps = wave.isentropePressure(rho);
      EXPECT_LT(rel(eos.pressure(rho, es), ps), 1e-12);
      const double cs = wave.isentropeSoundSpeed(rho);
      EXPECT_LT(rel(eos.soundSpeed2(rho, es), cs * cs), 1e-11);
      const double h = 1e-5 * rho;
      const double dedv = (wave.isentropeEnergy(rho + h) - wave.isentropeEnergy(rho - h)) /
                          (1.0 / (rho + h) - 1.0 / (rho - h));
      EXPECT_LT(rel(dedv, -ps), 1e-8);
    }
  }
}

TEST(TaylorWave, FanCharacteristicsAndInvariant) {
  // Inside the fan u + c = x/t (to the root-finder's 1e-15), and the C− invariant
  // u − ∫_{ρ_CJ}^{ρ} (c/ρ) dρ = u_CJ, the integral taken here independently with
  // composite Simpson over ln ρ (4000 intervals: error ~1e-14 relative).
  for (const auto& [name, eos] : explosives()) {
    SCOPED_TRACE(name);
    const TaylorWave wave(eos);
    const double t = 1e-5;
    const double d = wave.detonationSpeed();
    const double cPl = wave.plateauSoundSpeed();
    const TaylorState cj = wave.cjState();
    for (int k = 1; k < 20; ++k) {
      const double xi = cPl + (d - cPl) * k / 20.0;
      const TaylorState s = wave.state(xi * t, t);
      SCOPED_TRACE("x/t = " + std::to_string(xi));
      EXPECT_NEAR(s.u + s.c, xi, 1e-12 * d);
      EXPECT_LT(s.rho, cj.rho);
      EXPECT_GT(s.u, 0.0);
      EXPECT_NEAR(s.p, wave.isentropePressure(s.rho), 1e-12 * cj.p);
      const int n = 4000;
      const double a = std::log(cj.rho);
      const double b = std::log(s.rho);
      const double hs = (b - a) / n;
      double sum = 0.0;
      for (int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * wave.isentropeSoundSpeed(std::exp(a + i * hs));  // (c/ρ) dρ = c d(ln ρ)
      }
      const double integral = sum * hs / 3.0;
      EXPECT_NEAR(s.u - integral, cj.u, 1e-11 * cj.u);
    }
  }
}

TEST(TaylorWave, ContinuousAtFrontAndPlateauEdge) {
  for (const auto& [name, eos] : explosives()) {
    SCOPED_TRACE(name);
    const TaylorWave wave(eos);
    const double t = 2e-6;
    const double d = wave.detonationSpeed();
    const double cPl = wave.plateauSoundSpeed();
    const TaylorState cj = wave.cjState();
    // Just behind the front, the fan tends to the C-J state: the fan's slope in ξ is finite,
    // so a relative step of 1e-9 in x moves the state by ~1e-9 relative.
    const TaylorState behind = wave.state(d * t * (1.0 - 1e-9), t);
    EXPECT_LT(rel(behind.p, cj.p), 1e-7);
    EXPECT_LT(rel(behind.rho, cj.rho), 1e-7);
    EXPECT_LT(rel(behind.u, cj.u), 1e-7);
    EXPECT_LT(rel(behind.c, cj.c), 1e-7);
    // Ahead of the front: unreacted explosive at rest.
    const TaylorState ahead = wave.state(d * t * (1.0 + 1e-9), t);
    EXPECT_EQ(ahead.p, 0.0);
    EXPECT_EQ(ahead.rho, eos.rho0);
    EXPECT_EQ(ahead.u, 0.0);
    // Both sides of the plateau edge x = c_pl t.
    const TaylorState inside = wave.state(cPl * t * (1.0 - 1e-9), t);
    const TaylorState fan = wave.state(cPl * t * (1.0 + 1e-9), t);
    EXPECT_EQ(inside.u, 0.0);
    EXPECT_LT(rel(fan.p, inside.p), 1e-7);
    EXPECT_LT(rel(fan.rho, inside.rho), 1e-7);
    EXPECT_LT(rel(fan.c, inside.c), 1e-7);
    EXPECT_LT(std::fabs(fan.u), 1e-7 * cj.u);
  }
}

TEST(TaylorWave, PlateauAtRestBelowCjPressure) {
  for (const auto& [name, eos] : explosives()) {
    SCOPED_TRACE(name);
    const TaylorWave wave(eos);
    const TaylorState cj = wave.cjState();
    const double t = 3e-6;
    for (const double x : {0.0, 0.5 * wave.plateauSoundSpeed() * t}) {
      const TaylorState s = wave.state(x, t);
      EXPECT_EQ(s.u, 0.0);
      EXPECT_EQ(s.p, wave.plateauPressure());
      EXPECT_EQ(s.c, wave.plateauSoundSpeed());
      EXPECT_EQ(s.rho, wave.plateauDensity());
    }
    EXPECT_LT(wave.plateauPressure(), cj.p);
    EXPECT_GT(wave.plateauPressure(), 0.0);
    EXPECT_LT(wave.plateauSoundSpeed(), cj.c);
    std::printf("[ Taylor %s ] p_pl = %.6f GPa (P_CJ/p_pl = %.4f), c_pl = %.6f m/s "
                "(c_pl/D = %.5f), rho_pl = %.6f kg/m3\n",
                name.c_str(), wave.plateauPressure() * 1e-9, cj.p / wave.plateauPressure(),
                wave.plateauSoundSpeed(), wave.plateauSoundSpeed() / wave.detonationSpeed(),
                wave.plateauDensity());
  }
  // TNT (this code): p_pl = 5.63954 GPa = P_CJ/3.724, c_pl = 3616.913 m/s = 0.5220 D,
  // ρ_pl = 1460.437 kg/m³; confirmed independently by RK4 integration of de = −p dv and
  // du = (c/ρ) dρ with the JWL EOS from the C-J state (5.63954 GPa, 3616.91 m/s). For
  // comparison, γ-law products with the C-J exponent γ = ρc²/p = 2.727 would give
  // ((γ+1)/2γ)^(2γ/(γ−1)) = P_CJ/3.33: the JWL isentrope softens (γ → 1 + ω) as it expands.
  // SEP: 4.04229 GPa = P_CJ/3.843, c_pl = 3679.223 m/s. Pinned as regression checks.
  const TaylorWave tnt(Jwl::tnt());
  EXPECT_NEAR(tnt.plateauPressure(), 5.63954e9, 1e5);
  EXPECT_NEAR(tnt.plateauSoundSpeed(), 3616.913, 1e-3);
  EXPECT_NEAR(tnt.plateauDensity(), 1460.437, 1e-3);
  const TaylorWave sep(Jwl::sep());
  EXPECT_NEAR(sep.plateauPressure(), 4.04229e9, 1e5);
  EXPECT_NEAR(sep.plateauSoundSpeed(), 3679.223, 1e-3);
}

TEST(TaylorWave, SatisfiesEulerEquationsInTheFan) {
  // Central differences in x and t of the exact state: ρ_t + (ρu)_x = 0 and
  // u_t + u u_x + p_x/ρ = 0, each relative to the size of its largest term. Steps of
  // 1e-6 of x and t: truncation ~1e-12, round-off ~1e-16/1e-6 = 1e-10 of the terms.
  const TaylorWave wave(Jwl::tnt());
  const double t = 1e-5;
  const double d = wave.detonationSpeed();
  const double cPl = wave.plateauSoundSpeed();
  for (const double frac : {0.1, 0.4, 0.7, 0.95}) {
    const double x = (cPl + (d - cPl) * frac) * t;
    const double hx = 1e-6 * x;
    const double ht = 1e-6 * t;
    const TaylorState s = wave.state(x, t);
    const TaylorState xp = wave.state(x + hx, t);
    const TaylorState xm = wave.state(x - hx, t);
    const TaylorState tp = wave.state(x, t + ht);
    const TaylorState tm = wave.state(x, t - ht);
    const double rhoT = (tp.rho - tm.rho) / (2 * ht);
    const double fluxX = (xp.rho * xp.u - xm.rho * xm.u) / (2 * hx);
    EXPECT_LT(std::fabs(rhoT + fluxX), 1e-7 * std::fabs(rhoT)) << "x/t = " << x / t;
    const double uT = (tp.u - tm.u) / (2 * ht);
    const double uX = (xp.u - xm.u) / (2 * hx);
    const double pX = (xp.p - xm.p) / (2 * hx);
    EXPECT_LT(std::fabs(uT + s.u * uX + pX / s.rho), 1e-7 * std::fabs(pX / s.rho))
        << "x/t = " << x / t;
  }
}

TEST(TaylorWave, GammaLawClosedForm) {
  // A = B = 0: products p = (γ − 1)ρe, γ = 1 + ω. Then c ∝ ρ^((γ−1)/2), the invariant is
  // u − 2c/(γ − 1), so in the fan c = (γ − 1)(ξ − J)/(γ + 1) with
  // J = u_CJ − 2c_CJ/(γ − 1); at the wall c_pl = D/2 for every γ, and
  // p_pl/p_CJ = (c_pl/c_CJ)^(2γ/(γ−1)) = ((γ + 1)/(2γ))^(2γ/(γ−1)): 8/27 for γ = 3.
  for (const double omega : {2.0, 0.3}) {
    SCOPED_TRACE("omega = " + std::to_string(omega));
    const double g = 1.0 + omega;
    const TaylorWave wave(Jwl{1000.0, 0.0, 0.0, 4.0, 1.0, omega, 4.0e6});
    const double d = std::sqrt(2.0 * (g * g - 1.0) * 4.0e6);
    const TaylorState cj = wave.cjState();
    EXPECT_LT(rel(wave.detonationSpeed(), d), 1e-12);
    EXPECT_LT(rel(wave.plateauSoundSpeed(), 0.5 * d), 1e-12);
    EXPECT_LT(rel(wave.plateauPressure() / cj.p, std::pow((g + 1.0) / (2.0 * g), 2.0 * g / omega)),
              1e-12);
    const double j = cj.u - 2.0 * cj.c / omega;
    for (int k = 1; k < 10; ++k) {
      const double xi = 0.5 * d + 0.5 * d * k / 10.0;
      const TaylorState s = wave.state(xi, 1.0);
      const double c = omega * (xi - j) / (g + 1.0);
      EXPECT_LT(rel(s.c, c), 1e-12) << "x/t = " << xi;
      EXPECT_LT(rel(s.u, xi - c), 1e-12) << "x/t = " << xi;
      EXPECT_LT(rel(s.p, cj.p * std::pow(c / cj.c, 2.0 * g / omega)), 1e-11) << "x/t = " << xi;
    }
  }
  // γ = 3 by name: p_pl = 8/27 p_CJ.
  const TaylorWave three(Jwl{1000.0, 0.0, 0.0, 4.0, 1.0, 2.0, 4.0e6});
  EXPECT_LT(rel(three.plateauPressure(), 8.0 / 27.0 * three.cjState().p), 1e-12);
}

TEST(TaylorWave, RejectsBadArguments) {
  const TaylorWave wave(Jwl::tnt());
  EXPECT_THROW(wave.state(0.01, 0.0), std::invalid_argument);
  EXPECT_THROW(wave.state(-0.01, 1e-6), std::invalid_argument);
  EXPECT_THROW(wave.state(std::nan(""), 1e-6), std::invalid_argument);
  Jwl bad = Jwl::tnt();
  bad.omega = 0.0;
  EXPECT_THROW(TaylorWave{bad}, std::invalid_argument);
}

}  // namespace
