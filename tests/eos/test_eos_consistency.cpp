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

      // e(ρ, p(ρ, e)) = e: an inversion of a closed form, a few ulps (exact at e = 0, so a
      // model whose inverse is not exact there should leave 0 out of its energy list).
      const double eBack = energyFromPressure(eos, rho, p);
      ASSERT_TRUE(std::isfinite(eBack));
      EXPECT_NEAR(eBack, e, 1e-12 * std::fabs(e));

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
