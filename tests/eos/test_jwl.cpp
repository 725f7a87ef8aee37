// JWL EOS: parameter sets, hand-computed states, the γ-law limit A = B = 0, the guards at
// V → 0 and V → ∞. The thermodynamic identities over a grid of states are in
// test_eos_consistency.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "eos/jwl.hpp"

namespace undex {
namespace {

const Jwl kTnt = Jwl::tnt();
const Jwl kSep = Jwl::sep();

TEST(Jwl, ParameterSets) {
  EXPECT_EQ(Jwl::kName, "jwl");
  EXPECT_EQ(kTnt.rho0, 1630.0);
  EXPECT_EQ(kTnt.A, 371.2e9);
  EXPECT_EQ(kTnt.B, 3.231e9);
  EXPECT_EQ(kTnt.R1, 4.15);
  EXPECT_EQ(kTnt.R2, 0.95);
  EXPECT_EQ(kTnt.omega, 0.30);
  EXPECT_DOUBLE_EQ(kTnt.e0 * kTnt.rho0, 7.0e9);  // E0 = 7.0 GJ/m³
  EXPECT_EQ(kSep.rho0, 1310.0);
  EXPECT_EQ(kSep.A, 365e9);
  EXPECT_EQ(kSep.B, 2.31e9);
  EXPECT_EQ(kSep.R1, 4.30);
  EXPECT_EQ(kSep.R2, 1.00);
  EXPECT_EQ(kSep.omega, 0.28);
  EXPECT_EQ(kSep.e0, 2.16e6);
  EXPECT_EQ(Jwl::kTntPublished.D, 6930.0);
  EXPECT_EQ(Jwl::kTntPublished.p, 21.0e9);
  EXPECT_EQ(Jwl::kSepPublished.D, 6970.0);
  EXPECT_EQ(Jwl::kSepPublished.p, 15.9e9);
  // The defaults are TNT.
  const Jwl defaults{};
  EXPECT_EQ(defaults.A, kTnt.A);
  EXPECT_EQ(defaults.e0, kTnt.e0);
}

TEST(Jwl, HandComputedStates) {
  // Values to 16+ digits from 40-digit decimal arithmetic of the same formulas.
  // TNT at ρ = ρ0 (V = 1), e = e0 = 7e9/1630 J/kg (ρe = 7e9):
  //   e^(−4.15) = 0.015764416484854491,  e^(−0.95) = 0.38674102345450121
  //   A(1 − 0.3/4.15)e^(−4.15) = 371.2e9 · 0.92771084337 · 0.0157644164849 = 5.4287332257434e9
  //   B(1 − 0.3/0.95)e^(−0.95) = 3.231e9 · 0.68421052632 · 0.3867410234545 = 8.549622741137e8
  //   ωρe = 0.3 · 7e9 = 2.1e9
  //   p = 8.383695499857087e9 Pa
  //   c² = (1/1630)[A e^(−4.15)(4.15 − 0.39/4.15) + B e^(−0.95)(0.95 − 0.39/0.95)]
  //        + 0.39 · 7e9/1630 = 16649662.301287088, c = 4080.3997722388781 m/s
  const double rho = kTnt.rho0;
  const double e = 7.0e9 / 1630.0;
  EXPECT_NEAR(kTnt.pressure(rho, e), 8.383695499857087e9, 1e-14 * 8.4e9);
  EXPECT_NEAR(kTnt.soundSpeed2(rho, e), 16649662.301287088, 1e-13 * 1.66e7);

  // TNT at ρ = 815 (V = 2), e = 2e6:
  //   e^(−8.3) = 2.4851682710795202e-4, e^(−1.9) = 0.14956861922263505
  //   A(1 − 0.3/8.3)e^(−8.3) = 8.891512888912944e7, B(1 − 0.3/1.9)e^(−1.9) = 4.069525968070180e8
  //   ωρe = 0.3 · 815 · 2e6 = 4.89e8;  p = 9.848677256961474e8 Pa
  //   c² = (2/1630)[A e^(−8.3)(8.3 − 0.39/8.3) + B e^(−1.9)(1.9 − 0.39/1.9)] + 0.39 · 2e6
  //      = 2719052.6284506681
  EXPECT_NEAR(kTnt.pressure(815.0, 2e6), 9.848677256961474e8, 1e-14 * 9.85e8);
  EXPECT_NEAR(kTnt.soundSpeed2(815.0, 2e6), 2719052.6284506681, 1e-13 * 2.72e6);

  // SEP at ρ = ρ0, e = e0 = 2.16e6: e^(−4.3) = 0.013568559012200932, e^(−1) = 0.36787944117144232
  //   A(1 − 0.28/4.3)e^(−4.3) = 4.630034102000564e9, B(1 − 0.28)e^(−1) = 6.118570865563429e8
  //   ωρe = 0.28 · 1310 · 2.16e6 = 7.92288e8; p = 6.034179188556907e9 Pa
  //   c² = 17131624.074772702
  EXPECT_NEAR(kSep.pressure(1310.0, 2.16e6), 6.034179188556907e9, 1e-14 * 6.03e9);
  EXPECT_NEAR(kSep.soundSpeed2(1310.0, 2.16e6), 17131624.074772702, 1e-13 * 1.71e7);
}

TEST(Jwl, GammaLawLimit) {
  // A = B = 0: p = ωρe, c² = ω(1 + ω)e, the γ-law gas with γ = 1 + ω = 1.3.
  Jwl gas = kTnt;
  gas.A = 0.0;
  gas.B = 0.0;
  EXPECT_DOUBLE_EQ(gas.pressure(2.0, 5.0), 0.3 * 2.0 * 5.0);
  EXPECT_DOUBLE_EQ(gas.soundSpeed2(2.0, 5.0), 0.3 * 1.3 * 5.0);
  EXPECT_DOUBLE_EQ(gas.energy(2.0, 3.0), 3.0 / (0.3 * 2.0));
}

TEST(Jwl, EnergyInvertsPressure) {
  for (const Jwl& eos : {kTnt, kSep}) {
    for (const double ratio : {0.01, 0.3, 1.0, 1.7}) {
      for (const double e : {-1e6, 0.0, 1e6, 1e7}) {
        const double rho = ratio * eos.rho0;
        const double p = eos.pressure(rho, e);
        // Round-off of p carried back through ∂p/∂e = ωρ.
        const double scale = std::fabs(e) + std::fabs(p) / (eos.omega * rho);
        EXPECT_NEAR(eos.energy(rho, p), e, 1e-13 * scale);
      }
    }
  }
}

TEST(Jwl, NoNanAtExtremeVolumes) {
  const double e = kTnt.e0;
  // ρ = 0 (V = ∞): the γ-law limit p = 0, c² = ω(1 + ω)e.
  EXPECT_EQ(kTnt.pressure(0.0, e), 0.0);
  EXPECT_DOUBLE_EQ(kTnt.soundSpeed2(0.0, e), 0.39 * e);
  // Very large V: the exponential terms are dropped past R V = 700, so p = ωρe exactly.
  for (const double rho : {1e-300, 1e-100, 1e-3, 1.0}) {
    SCOPED_TRACE("rho = " + std::to_string(rho));
    EXPECT_TRUE(std::isfinite(kTnt.pressure(rho, e)));
    EXPECT_TRUE(std::isfinite(kTnt.soundSpeed2(rho, e)));
    EXPECT_TRUE(std::isfinite(kTnt.energy(rho, kTnt.pressure(rho, e))));
  }
  EXPECT_EQ(kTnt.pressure(1e-3, e), 0.3 * 1e-3 * e);
  // V → 0: the tangent continuation keeps f finite.
  for (const double ratio : {50.0, 1e3, 1e6, 1e100}) {
    SCOPED_TRACE("rho/rho0 = " + std::to_string(ratio));
    const double rho = ratio * kTnt.rho0;
    EXPECT_TRUE(std::isfinite(kTnt.pressure(rho, e)));
    EXPECT_TRUE(std::isfinite(kTnt.soundSpeed2(rho, e)));
    EXPECT_TRUE(std::isfinite(kTnt.energy(rho, kTnt.pressure(rho, e))));
  }
}

TEST(Jwl, TangentContinuationIsContinuous) {
  // At V_min the cold curve and its slope join: f(V_min ∓ δ) differ by ≈ 2δ f'(V_min),
  // c² changes by O(δ) on both sides (its formula is the same with f, f' continuous).
  const double vMin = Jwl::kVMin;
  const double delta = 1e-9 * vMin;
  const double fMinus = kTnt.coldPressure(vMin - delta);
  const double fPlus = kTnt.coldPressure(vMin + delta);
  const double slope = kTnt.coldPressureSlope(vMin);
  EXPECT_NEAR(fPlus - fMinus, 2.0 * delta * slope, 1e-6 * std::fabs(2.0 * delta * slope));
  EXPECT_NEAR(kTnt.coldPressureSlope(vMin - delta), kTnt.coldPressureSlope(vMin + delta),
              1e-6 * std::fabs(slope));
  const double rhoMinus = kTnt.rho0 / (vMin + delta);
  const double rhoPlus = kTnt.rho0 / (vMin - delta);
  const double c2 = kTnt.soundSpeed2(rhoMinus, kTnt.e0);
  EXPECT_NEAR(kTnt.soundSpeed2(rhoPlus, kTnt.e0), c2, 1e-6 * std::fabs(c2));
}

TEST(Jwl, ColdSlopeMatchesFiniteDifference) {
  for (const double v : {0.05, 0.3, 1.0, 2.5, 10.0}) {
    const double dv = 1e-6 * v;
    const double fd = (kTnt.coldPressure(v + dv) - kTnt.coldPressure(v - dv)) / (2.0 * dv);
    EXPECT_NEAR(kTnt.coldPressureSlope(v), fd, 1e-7 * std::fabs(fd)) << "V = " << v;
  }
}

}  // namespace
}  // namespace undex
