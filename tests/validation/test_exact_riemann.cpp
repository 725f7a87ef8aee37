// Tests of the exact ideal-gas Riemann solver used as the Sod reference.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../../validation/exact/riemann.hpp"

namespace {

using undex::exact::PrimitiveState;
using undex::exact::RiemannSolution;

constexpr double kGamma = 1.4;

// Star-region values printed to 6 significant figures (5 for the densities of
// tests 1-2) by Toro; `tol` is half a unit in the table's last printed digit,
// i.e. the computed value must round to the printed one.
struct ToroCase {
  std::string name;
  PrimitiveState left;
  PrimitiveState right;
  double pStar, pTol;
  double uStar, uTol;
  double rhoStarLeft, rhoLTol;
  double rhoStarRight, rhoRTol;
};

// Initial data: E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", 3rd ed., Springer 2009, Table 4.1 (gamma = 1.4).
// Star values: same book, Table 4.2 as cited in the brief (the table of "exact
// solution for pressure, velocity and densities in the star region" in §4.3.3;
// some printings number it 4.3).
//
// Test 5 is the collision of the shocks of tests 3 and 4: its Table 4.1 data
// are the star states of tests 3 (right) and 4 (left) rounded to 6 digits,
// but Toro's Table 4.2 values follow from the unrounded states. From the
// printed data p* = 1691.647 and u* = 8.689774, which do not round to the
// table; from the unrounded states p* = 1691.6417 and u* = 8.689755, which do.
// So test 5 starts from the solver's own test 3 and test 4 star states (which
// are themselves checked against the table in tests 3 and 4).
std::vector<ToroCase> toroCases() {
  const RiemannSolution test3({1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, kGamma);
  const RiemannSolution test4({1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, kGamma);
  const PrimitiveState test5Left{test3.rhoStarRight(), test3.uStar(), test3.pStar()};
  const PrimitiveState test5Right{test4.rhoStarLeft(), test4.uStar(), test4.pStar()};
  return {
      {"Test1_Sod", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1},  //
       0.30313, 0.5e-5, 0.92745, 0.5e-5, 0.42632, 0.5e-5, 0.26557, 0.5e-5},
      {"Test2_123", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4},  //
       0.00189, 0.5e-5, 0.00000, 0.5e-5, 0.02185, 0.5e-5, 0.02185, 0.5e-5},
      {"Test3_LeftBlast", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01},  //
       460.894, 0.5e-3, 19.5975, 0.5e-4, 0.57506, 0.5e-5, 5.99924, 0.5e-5},
      {"Test4_RightBlast", {1.0, 0.0, 0.01}, {1.0, 0.0, 100.0},  //
       46.0950, 0.5e-4, -6.19633, 0.5e-5, 5.99242, 0.5e-5, 0.57511, 0.5e-5},
      {"Test5_TwoShocks", test5Left, test5Right,  //
       1691.64, 0.5e-2, 8.68975, 0.5e-5, 14.2823, 0.5e-4, 31.0426, 0.5e-4},
  };
}

// Names the case in failure messages instead of dumping its bytes.
void PrintTo(const ToroCase& c, std::ostream* os) { *os << c.name; }

class ToroTable : public ::testing::TestWithParam<ToroCase> {};

TEST_P(ToroTable, StarStateMatchesPublishedDigits) {
  const ToroCase& c = GetParam();
  const RiemannSolution s(c.left, c.right, kGamma);
  EXPECT_NEAR(s.pStar(), c.pStar, c.pTol);
  EXPECT_NEAR(s.uStar(), c.uStar, c.uTol);
  EXPECT_NEAR(s.rhoStarLeft(), c.rhoStarLeft, c.rhoLTol);
  EXPECT_NEAR(s.rhoStarRight(), c.rhoStarRight, c.rhoRTol);
}

TEST_P(ToroTable, FarFieldReturnsInitialStates) {
  const ToroCase& c = GetParam();
  const RiemannSolution s(c.left, c.right, kGamma);
  for (double xi : {-1e3, -1e6}) {
    const PrimitiveState w = s.sample(xi);
    EXPECT_EQ(w.rho, c.left.rho);
    EXPECT_EQ(w.u, c.left.u);
    EXPECT_EQ(w.p, c.left.p);
  }
  for (double xi : {1e3, 1e6}) {
    const PrimitiveState w = s.sample(xi);
    EXPECT_EQ(w.rho, c.right.rho);
    EXPECT_EQ(w.u, c.right.u);
    EXPECT_EQ(w.p, c.right.p);
  }
}

// Pressure and velocity are continuous across the contact (xi = u*); density
// jumps from rho*L to rho*R.
TEST_P(ToroTable, PressureAndVelocityContinuousAcrossContact) {
  const ToroCase& c = GetParam();
  const RiemannSolution s(c.left, c.right, kGamma);
  const double eps = 1e-9 * (1.0 + std::abs(s.uStar()));
  const PrimitiveState l = s.sample(s.uStar() - eps);
  const PrimitiveState r = s.sample(s.uStar() + eps);
  EXPECT_DOUBLE_EQ(l.p, r.p);
  EXPECT_DOUBLE_EQ(l.u, r.u);
  EXPECT_DOUBLE_EQ(l.p, s.pStar());
  EXPECT_DOUBLE_EQ(l.u, s.uStar());
  EXPECT_DOUBLE_EQ(l.rho, s.rhoStarLeft());
  EXPECT_DOUBLE_EQ(r.rho, s.rhoStarRight());
}

INSTANTIATE_TEST_SUITE_P(Toro, ToroTable, ::testing::ValuesIn(toroCases()),
                         [](const ::testing::TestParamInfo<ToroCase>& param) {
                           return param.param.name;
                         });

const PrimitiveState kSodLeft{1.0, 0.0, 1.0};
const PrimitiveState kSodRight{0.125, 0.0, 0.1};

// Locates the right shock of Sod by bisection on the sampled density alone,
// without using the solver's shock-speed formula.
double locateRightShock(const RiemannSolution& s) {
  double lo = s.uStar() + 1e-9;  // star-right state
  double hi = 10.0;              // undisturbed right state
  for (int k = 0; k < 200 && hi - lo > 0.0; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (s.sample(mid).rho == s.rhoStarRight()) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Rankine-Hugoniot across a shock moving at speed S: S [U] = [F(U)] for mass,
// momentum and energy (Toro §3.1.3). u* is the mean of the two waves'
// velocity relations (Toro eq. 4.9), so these balance only if Newton has
// converged f(p*) = 0: an unconverged p* leaves half its residual in u*.
TEST(ExactRiemannSod, RankineHugoniotAcrossRightShock) {
  const RiemannSolution s(kSodLeft, kSodRight, kGamma);
  const double shockSpeed = locateRightShock(s);
  ASSERT_GT(shockSpeed, s.uStar());

  const PrimitiveState behind = s.sample(shockSpeed - 1e-6);
  const PrimitiveState ahead = s.sample(shockSpeed + 1e-6);
  ASSERT_DOUBLE_EQ(behind.rho, s.rhoStarRight());
  ASSERT_EQ(ahead.rho, kSodRight.rho);

  const auto totalEnergy = [&](const PrimitiveState& w) {
    return w.rho * (0.5 * w.u * w.u + s.energy(w));
  };
  // Mass: S (rho_b - rho_a) = rho_b u_b - rho_a u_a.
  const double massFlux = behind.rho * behind.u - ahead.rho * ahead.u;
  const double massJump = shockSpeed * (behind.rho - ahead.rho);
  EXPECT_NEAR(massJump, massFlux, 1e-10 * std::abs(massFlux));
  // Momentum: S (rho_b u_b - rho_a u_a) = (rho u^2 + p)_b - (rho u^2 + p)_a.
  const double momentumFlux = (behind.rho * behind.u * behind.u + behind.p) -
                              (ahead.rho * ahead.u * ahead.u + ahead.p);
  const double momentumJump = shockSpeed * massFlux;
  EXPECT_NEAR(momentumJump, momentumFlux, 1e-10 * std::abs(momentumFlux));
  // Energy: S (E_b - E_a) = (u (E + p))_b - (u (E + p))_a.
  const double energyFlux = behind.u * (totalEnergy(behind) + behind.p) -
                            ahead.u * (totalEnergy(ahead) + ahead.p);
  const double energyJump = shockSpeed * (totalEnergy(behind) - totalEnergy(ahead));
  EXPECT_NEAR(energyJump, energyFlux, 1e-10 * std::abs(energyFlux));
}

// Across the left rarefaction of Sod everything is continuous: on a fine xi
// grid the only jumps in p and u are at the right shock; the fan is
// isentropic, p / rho^gamma = p_L / rho_L^gamma.
TEST(ExactRiemannSod, RarefactionIsContinuousAndIsentropic) {
  const RiemannSolution s(kSodLeft, kSodRight, kGamma);
  const double shockSpeed = locateRightShock(s);
  const double dxi = 1e-4;
  const double entropyLeft = kSodLeft.p / std::pow(kSodLeft.rho, kGamma);
  PrimitiveState prev = s.sample(-2.0);
  for (double xi = -2.0 + dxi; xi < 2.0; xi += dxi) {
    const PrimitiveState w = s.sample(xi);
    if (xi < s.uStar()) {
      EXPECT_NEAR(w.p / std::pow(w.rho, kGamma), entropyLeft, 1e-12) << "xi=" << xi;
    }
    if (std::abs(xi - shockSpeed) > dxi) {
      // |dp/dxi| and |du/dxi| in the fan are O(1): allow 10 dxi per step.
      EXPECT_LT(std::abs(w.p - prev.p), 10.0 * dxi) << "xi=" << xi;
      EXPECT_LT(std::abs(w.u - prev.u), 10.0 * dxi) << "xi=" << xi;
    }
    prev = w;
  }
}

TEST(ExactRiemannSod, AtMatchesSampleAndEnergyIsIdealGas) {
  const RiemannSolution s(kSodLeft, kSodRight, kGamma);
  const double t = 0.2;
  const double x0 = 0.5;
  for (double x : {0.0, 0.3, 0.5, 0.68, 0.8, 0.9, 1.0}) {
    const PrimitiveState a = s.at(x, x0, t);
    const PrimitiveState b = s.sample((x - x0) / t);
    EXPECT_EQ(a.rho, b.rho);
    EXPECT_EQ(a.u, b.u);
    EXPECT_EQ(a.p, b.p);
  }
  EXPECT_DOUBLE_EQ(s.energy(kSodLeft), 2.5);    // 1 / (0.4 * 1)
  EXPECT_DOUBLE_EQ(s.energy(kSodRight), 2.0);   // 0.1 / (0.4 * 0.125)
  EXPECT_THROW((void)s.at(0.5, 0.5, 0.0), std::invalid_argument);
}

TEST(ExactRiemann, IdenticalStatesGiveNoWaves) {
  const PrimitiveState w{1.3, 0.7, 2.1};
  const RiemannSolution s(w, w, kGamma);
  EXPECT_NEAR(s.pStar(), w.p, 1e-12 * w.p);
  EXPECT_NEAR(s.uStar(), w.u, 1e-12);
  EXPECT_NEAR(s.rhoStarLeft(), w.rho, 1e-12);
  EXPECT_NEAR(s.rhoStarRight(), w.rho, 1e-12);
}

TEST(ExactRiemann, RejectsVacuumAndBadInput) {
  // u_R - u_L = 20 > 2 (c_L + c_R)/(gamma - 1) = 5 (2 sqrt(1.4)) ~ 11.8.
  EXPECT_THROW(RiemannSolution({1.0, -10.0, 1.0}, {1.0, 10.0, 1.0}, kGamma),
               std::invalid_argument);
  EXPECT_THROW(RiemannSolution({0.0, 0.0, 1.0}, kSodRight, kGamma), std::invalid_argument);
  EXPECT_THROW(RiemannSolution(kSodLeft, {0.125, 0.0, -0.1}, kGamma), std::invalid_argument);
  EXPECT_THROW(RiemannSolution(kSodLeft, {NAN, 0.0, 0.1}, kGamma), std::invalid_argument);
  EXPECT_THROW(RiemannSolution(kSodLeft, kSodRight, 1.0), std::invalid_argument);
}

}  // namespace
