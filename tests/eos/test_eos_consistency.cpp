// The shared EOS consistency test: every model in the `Eos` variant, over a grid of states.
// Adding a model (Mie–Grüneisen, JWL, …) means adding entries to kEosCases below, with the
// state ranges where the model is meant to be used and, if known, a published reference point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "eos/eos.hpp"

namespace undex {
namespace {

/// A state whose pressure and sound speed are known independently (by hand or published).
struct ReferenceState {
  double rho, e, p, c;
};

struct EosCase {
  std::string label;  ///< test-name suffix: letters, digits and '_' only
  Eos eos;
  std::vector<double> rho;  ///< densities to test [kg/m³]
  std::vector<double> e;    ///< specific internal energies to test [J/kg]
  double eScale;            ///< typical |e| of the model: sets the FD step where e ≈ 0
  bool nonNegativePressure;  ///< p ≥ 0 whenever e ≥ 0 (true for the ideal gas)
  std::optional<ReferenceState> reference;
};

void PrintTo(const EosCase& c, std::ostream* os) { *os << c.label; }

/// n values spaced geometrically from lo to hi.
std::vector<double> geometric(double lo, double hi, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo * std::pow(hi / lo, k / (n - 1.0)));
  return v;
}
std::vector<double> withZero(std::vector<double> v) {
  v.insert(v.begin(), 0.0);
  return v;
}

/// Specific energies for the Mie–Grüneisen cases [J/kg]: a negative one, 0, then up to 2e6.
std::vector<double> mieGruneisenEnergies() {
  std::vector<double> e = withZero(geometric(1e2, 2e6, 8));
  e.insert(e.begin(), -1e4);
  return e;
}

const std::vector<EosCase>& eosCases() {
  static const std::vector<EosCase> cases{
      // γ = 1.4, ρ = 1, e = 2.5: p = 0.4 · 2.5 = 1, c² = γ p/ρ = 1.4.
      {"IdealGas_gamma1_4", IdealGas{1.4}, geometric(1e-3, 1e4, 8),
       withZero(geometric(1e-2, 1e8, 11)), 1e5, true,
       ReferenceState{1.0, 2.5, 1.0, std::sqrt(1.4)}},
      // γ = 5/3, ρ = 2, e = 3: p = (2/3) · 2 · 3 = 4, c² = (5/3) · 4/2 = 10/3.
      {"IdealGas_gamma5_3", IdealGas{5.0 / 3.0}, geometric(1e-3, 1e4, 8),
       withZero(geometric(1e-2, 1e8, 11)), 1e5, true,
       ReferenceState{2.0, 3.0, 4.0, std::sqrt(10.0 / 3.0)}},
      // The paper's water. ρ = 1250, e = 1e5: η = 0.2, 1 − sη = 0.642, (1 − sη)² = 0.412164,
      // 1 − Γη/2 = 0.835; f = 2.2201e9 · 0.2 · 0.835 / 0.412164 = 8.99536834852146e8,
      // p = f + Γρ0e = f + 1.65e8 = 1.06453683485215e9 Pa;
      // f' = 2.2201e9 · (1 + 0.14 · 0.2) / 0.642³ = 2.2201e9 · 1.028 / 0.264609288
      //    = 8.62502906549524e9; c² = (1000/1250²)(f' + Γp) = 6.4e-4 · 1.03815148536362e10
      //    = 6.64416949952082e6, c = 2577.62865818970 m/s.
      // ρ from 0.8 ρ0 (tension, −5.6e8 Pa at e = 0) to 1.6 ρ0 (5.3 GPa); e up to 2e6 J/kg
      // (u_p = 2 km/s behind a shock), and a slightly negative e. ρ0 itself is left out:
      // ∂²p/∂ρ² jumps there, so a central difference straddling it is only O(δρ) accurate
      // (the seam has its own test in test_mie_gruneisen.cpp).
      {"MieGruneisen_water", MieGruneisen{}, geometric(800.0, 1600.0, 9),
       mieGruneisenEnergies(), 1e5, false,
       ReferenceState{1250.0, 1e5, 1.0645368348521462e9, std::sqrt(6.644169499520818e6)}},
      // s = 0 (U_s = c0 for every u_p). ρ = 1250, e = 0: η = 0.2,
      // p = 2.2201e9 · 0.2 · (1 − 0.165) = 2.2201e9 · 0.167 = 3.707567e8 Pa;
      // f' = 2.2201e9 · (1 − 1.65 · 0.2) = 1.487467e9;
      // c² = 6.4e-4 · (1.487467e9 + 1.65 · 3.707567e8) = 6.4e-4 · 2.099215555e9 = 1343497.9552.
      {"MieGruneisen_s0", MieGruneisen{1000.0, 1490.0, 0.0, 1.65}, geometric(800.0, 1600.0, 9),
       mieGruneisenEnergies(), 1e5, false,
       ReferenceState{1250.0, 0.0, 3.707567e8, std::sqrt(1343497.9552)}},
      // JWL detonation products, from the C-J state (V ≈ 0.73) out to V = 20 (ρ/ρ0 from 0.05
      // to 1.6), e from 0.1 e0 to 2 e0. p ≥ 0 for e ≥ 0 on this grid: the cold curve f(V)
      // is negative only for V < ω/R1 ≈ 0.07. Reference states (hand arithmetic in
      // test_jwl.cpp, HandComputedStates): TNT at ρ0, e0 = 7e9/1630:
      //   p = A(1 − ω/R1)e^(−R1) + B(1 − ω/R2)e^(−R2) + ωρ0e0
      //     = 5.4287332257434e9 + 8.549622741137e8 + 2.1e9 = 8.383695499857087e9 Pa,
      //   c² = (1/ρ0)[A e^(−R1)(R1 − ω(1+ω)/R1) + B e^(−R2)(R2 − ω(1+ω)/R2)] + ω(1+ω)e0
      //      = 16649662.301287088;
      // SEP at ρ0, e0 = 2.16e6: p = 4.630034102000564e9 + 6.118570865563429e8 + 7.92288e8
      //   = 6.034179188556907e9 Pa, c² = 17131624.074772702.
      {"Jwl_TNT", Jwl::tnt(), geometric(0.05 * 1630.0, 1.6 * 1630.0, 9),
       geometric(0.1 * Jwl::tnt().e0, 2.0 * Jwl::tnt().e0, 6), Jwl::tnt().e0, true,
       ReferenceState{1630.0, 7.0e9 / 1630.0, 8.383695499857087e9, std::sqrt(16649662.301287088)}},
      {"Jwl_SEP", Jwl::sep(), geometric(0.05 * 1310.0, 1.6 * 1310.0, 9),
       geometric(0.1 * 2.16e6, 2.0 * 2.16e6, 6), 2.16e6, true,
       ReferenceState{1310.0, 2.16e6, 6.034179188556907e9, std::sqrt(17131624.074772702)}},
  };
  return cases;
}

class EosConsistency : public ::testing::TestWithParam<EosCase> {};

TEST_P(EosConsistency, OverStateGrid) {
  const EosCase& tc = GetParam();
  const Eos& eos = tc.eos;
  EXPECT_FALSE(eosName(eos).empty());

  if (tc.reference) {
    const auto& r = *tc.reference;
    // Hand-computed values of a closed form: only a few ulps of round-off.
    EXPECT_NEAR(pressure(eos, r.rho, r.e), r.p, 1e-14 * r.p);
    EXPECT_NEAR(soundSpeed(eos, r.rho, r.e), r.c, 1e-14 * r.c);
  }

  for (const double rho : tc.rho) {
    for (const double e : tc.e) {
      SCOPED_TRACE("rho = " + std::to_string(rho) + ", e = " + std::to_string(e));
      const double p = pressure(eos, rho, e);
      const double c = soundSpeed(eos, rho, e);
      ASSERT_TRUE(std::isfinite(p));
      ASSERT_TRUE(std::isfinite(c));
      EXPECT_GT(c, 0.0);  // the floor keeps it positive

      // c² = ∂p/∂ρ|_e + (p/ρ²) ∂p/∂e|_ρ by central differences. Relative steps of 1e-6
      // give truncation ~1e-12 and round-off ~ε/1e-6 ≈ 1e-10; tolerance 1e-6 relative to
      // the size of the two terms (the brief's figure) is well above both.
      const double dRho = 1e-6 * rho;
      const double dE = 1e-6 * std::max(std::fabs(e), tc.eScale);
      const double dpdrho = (pressure(eos, rho + dRho, e) - pressure(eos, rho - dRho, e)) / (2 * dRho);
      const double dpde = (pressure(eos, rho, e + dE) - pressure(eos, rho, e - dE)) / (2 * dE);
      const double c2fd = dpdrho + p / (rho * rho) * dpde;
      const double scale = std::max(std::fabs(dpdrho) + std::fabs(p / (rho * rho) * dpde), kSoundSpeed2Floor);
      EXPECT_NEAR(c * c, std::max(c2fd, kSoundSpeed2Floor), 1e-6 * scale);

      // e(ρ, p(ρ, e)) = e: an inversion of a closed form, a few ulps (exact at e = 0 for a
      // model with p ∝ e, so a model whose inverse is not exact there should leave 0 out of
      // its energy list). Inverting cannot beat the rounding of p itself, ε|p|, carried
      // back through ∂p/∂e: |p|/|∂p/∂e| = e for the ideal gas, but for Mie–Grüneisen it is
      // f(ρ)/(Γρ0) ≫ e when Γρ0e ≪ f(ρ) (e = 400 J/kg at 1.6 ρ0 loses 6e-13 relative).
      const double eBack = energyFromPressure(eos, rho, p);
      ASSERT_TRUE(std::isfinite(eBack));
      EXPECT_NEAR(eBack, e, 1e-12 * (std::fabs(e) + std::fabs(p) / std::fabs(dpde)));

      if (tc.nonNegativePressure && e >= 0.0) {
        EXPECT_GE(p, 0.0);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Eos, EosConsistency, ::testing::ValuesIn(eosCases()),
                         [](const ::testing::TestParamInfo<EosCase>& param) { return param.param.label; });

}  // namespace
}  // namespace undex
