// Chapman–Jouguet state of JWL explosives: the published TNT and SEP values, the exact
// γ-law case, the jump conditions and both characterisations of the C-J point.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "eos/chapman_jouguet.hpp"

namespace undex {
namespace {

/// The jump conditions from (ρ0, p0, e0), tangency and minimal D², all to round-off.
void expectCjConditions(const Jwl& eos, const CjState& cj, double p0) {
  const double dv = 1.0 / eos.rho0 - 1.0 / cj.rho;
  // Mass ρ0 D = ρ (D − u), momentum p − p0 = ρ0 D u, energy e − e0 = ½(p + p0)Δv.
  EXPECT_NEAR(eos.rho0 * cj.D, cj.rho * (cj.D - cj.u), 1e-13 * eos.rho0 * cj.D);
  EXPECT_NEAR(cj.p - p0, eos.rho0 * cj.D * cj.u, 1e-13 * cj.p);
  EXPECT_NEAR(cj.e - eos.e0, 0.5 * (cj.p + p0) * dv, 1e-13 * std::fabs(cj.e));
  // The state is on the products' EOS, and c is its sound speed.
  EXPECT_NEAR(eos.pressure(cj.rho, cj.e), cj.p, 1e-13 * cj.p);
  EXPECT_NEAR(cj.c * cj.c, eos.soundSpeed2(cj.rho, cj.e), 1e-13 * cj.c * cj.c);
  // Tangency: sonic flow behind the front, D = u + c (Fickett & Davis §2B). A V off by
  // 1e-12 relative moves u + c − D by ~1e-12 D, so 1e-12 also checks V's convergence.
  EXPECT_NEAR(cj.u + cj.c, cj.D, 1e-12 * cj.D);
  // Minimal D² along the Hugoniot: the Rayleigh slope at neighbouring Hugoniot points.
  for (const double factor : {1.0 - 1e-3, 1.0 + 1e-3}) {
    const double rho = cj.rho * factor;
    const double b = eos.omega * rho;
    const double dvn = 1.0 / eos.rho0 - 1.0 / rho;
    const double pH =
        (eos.pressure(rho, 0.0) + b * (eos.e0 + 0.5 * p0 * dvn)) / (1.0 - 0.5 * b * dvn);
    EXPECT_GT((pH - p0) / (eos.rho0 * eos.rho0 * dvn), cj.D * cj.D);
  }
}

void report(const char* name, const CjState& cj) {
  std::printf("[ C-J %s ] D = %.6f m/s, p = %.6f GPa, rho = %.6f kg/m3, u = %.6f m/s, "
              "e = %.6f MJ/kg, c = %.6f m/s\n",
              name, cj.D, cj.p * 1e-9, cj.rho, cj.u, cj.e * 1e-6, cj.c);
}

TEST(ChapmanJouguet, TntMatchesPublishedValues) {
  // Computed (this code): D = 6929.352 m/s, p = 20.99972 GPa, ρ = 2227.727 kg/m³,
  // u = 1859.231 m/s: 0.009 % and 0.001 % below Dobratz's 6930 m/s and 21.0 GPa.
  const Jwl tnt = Jwl::tnt();
  const CjState cj = chapmanJouguet(tnt);
  report("TNT", cj);
  EXPECT_NEAR(cj.D, Jwl::kTntPublished.D, 0.01 * Jwl::kTntPublished.D);
  EXPECT_NEAR(cj.p, Jwl::kTntPublished.p, 0.01 * Jwl::kTntPublished.p);
  // Pinned to the digits above (a regression check of the solver, not of the data).
  EXPECT_NEAR(cj.D, 6929.352, 1e-3);
  EXPECT_NEAR(cj.p, 20.99972e9, 1e4);
  EXPECT_NEAR(cj.rho, 2227.727, 1e-3);
  EXPECT_NEAR(cj.u, 1859.231, 1e-3);
  expectCjConditions(tnt, cj, 0.0);
  EXPECT_EQ(cjWarning(cj, Jwl::kTntPublished.D, Jwl::kTntPublished.p), "");
}

TEST(ChapmanJouguet, SepFromThePapersConstants) {
  // The paper's SEP constants give D = 6929.03 m/s (0.59 % below its 6970 m/s) and
  // p = 15.5356 GPa (2.29 % below its 15.9 GPa), ρ = 1739.73 kg/m³, u = 1711.53 m/s.
  // D agrees within 1 %; P_CJ does not, and nothing here is widened to hide it: the
  // test asserts the computed values and that the case reader's 2 % check flags them.
  const Jwl sep = Jwl::sep();
  const CjState cj = chapmanJouguet(sep);
  report("SEP", cj);
  EXPECT_NEAR(cj.D, Jwl::kSepPublished.D, 0.01 * Jwl::kSepPublished.D);
  EXPECT_NEAR(cj.D, 6929.03, 1e-2);
  EXPECT_NEAR(cj.p, 15.5356e9, 1e5);
  EXPECT_NEAR(cj.rho, 1739.73, 1e-2);
  EXPECT_NEAR(cj.u, 1711.53, 1e-2);
  const double mismatch = cjMismatch(cj, Jwl::kSepPublished.D, Jwl::kSepPublished.p);
  EXPECT_NEAR(mismatch, (15.9e9 - cj.p) / 15.9e9, 1e-15);  // the pressure is the worse one
  EXPECT_NEAR(mismatch, 0.0229, 1e-4);
  EXPECT_NE(cjWarning(cj, Jwl::kSepPublished.D, Jwl::kSepPublished.p), "");
  expectCjConditions(sep, cj, 0.0);
}

TEST(ChapmanJouguet, GammaLawProductsAreExact) {
  // A = B = 0: products p = (γ − 1)ρe with γ = 1 + ω, p0 = 0. Fickett & Davis §2C:
  // D² = 2(γ² − 1) e0, p = ρ0 D²/(γ + 1), ρ = ρ0 (γ + 1)/γ, u = D/(γ + 1), c = γD/(γ + 1).
  for (const double omega : {0.3, 2.0}) {
    Jwl gas{1000.0, 0.0, 0.0, 4.0, 1.0, omega, 4.0e6};
    const double g = 1.0 + omega;
    const CjState cj = chapmanJouguet(gas);
    const double d = std::sqrt(2.0 * (g * g - 1.0) * gas.e0);
    EXPECT_NEAR(cj.D, d, 1e-12 * d);
    EXPECT_NEAR(cj.p, gas.rho0 * d * d / (g + 1.0), 1e-12 * cj.p);
    EXPECT_NEAR(cj.rho, gas.rho0 * (g + 1.0) / g, 1e-12 * cj.rho);
    EXPECT_NEAR(cj.u, d / (g + 1.0), 1e-12 * cj.u);
    EXPECT_NEAR(cj.c, g * d / (g + 1.0), 1e-12 * cj.c);
    expectCjConditions(gas, cj, 0.0);
  }
}

TEST(ChapmanJouguet, AmbientPressure) {
  // 1 GPa of initial pressure: the jump conditions and tangency hold from (ρ0, p0, e0).
  // (With e0 kept, D falls to 6768 m/s at 1 GPa.) A tiny p0 moves the state by O(p0/P_CJ).
  const Jwl tnt = Jwl::tnt();
  for (const double p0 : {1e9, 1e5}) {
    SCOPED_TRACE("p0 = " + std::to_string(p0));
    expectCjConditions(tnt, chapmanJouguet(tnt, p0), p0);
  }
  const CjState atZero = chapmanJouguet(tnt);
  const CjState small = chapmanJouguet(tnt, 1e5);
  EXPECT_NEAR(small.D, atZero.D, 1e-4 * atZero.D);
  EXPECT_NEAR(small.p, atZero.p, 1e-4 * atZero.p);
}

TEST(ChapmanJouguet, RejectsBadParameters) {
  Jwl bad = Jwl::tnt();
  bad.omega = 0.0;
  EXPECT_THROW(chapmanJouguet(bad), std::invalid_argument);
  bad = Jwl::tnt();
  bad.rho0 = -1.0;
  EXPECT_THROW(chapmanJouguet(bad), std::invalid_argument);
  bad = Jwl::tnt();
  bad.A = std::nan("");
  EXPECT_THROW(chapmanJouguet(bad), std::invalid_argument);
  EXPECT_THROW(chapmanJouguet(Jwl::tnt(), -1.0), std::invalid_argument);
  // No energy and no cold pressure: no detonation.
  EXPECT_THROW(chapmanJouguet(Jwl{1000.0, 0.0, 0.0, 4.0, 1.0, 0.3, 0.0}), std::runtime_error);
}

TEST(ChapmanJouguet, MismatchAndWarning) {
  const CjState cj{7000.0, 20e9, 2000.0, 1800.0, 5e6, 5200.0};
  EXPECT_DOUBLE_EQ(cjMismatch(cj, 7000.0, 20e9), 0.0);
  EXPECT_DOUBLE_EQ(cjMismatch(cj, 7000.0, 25e9), 0.2);       // |20 − 25|/25
  EXPECT_DOUBLE_EQ(cjMismatch(cj, 7100.0, 20e9), 100.0 / 7100.0);
  EXPECT_EQ(cjWarning(cj, 7100.0, 20.2e9), "");  // 1.4 % and 1.0 %: below 2 %
  const std::string w = cjWarning(cj, 7000.0, 25e9);
  EXPECT_NE(w.find("20 GPa"), std::string::npos) << w;
  EXPECT_NE(w.find("25 GPa"), std::string::npos) << w;
  EXPECT_NE(w.find("20.00 %"), std::string::npos) << w;
  EXPECT_THROW(cjMismatch(cj, 0.0, 20e9), std::invalid_argument);
}

}  // namespace
}  // namespace undex
