// Detonation: lighting times from point, plane and line initiators, and the burn fraction
// of each model (programmed, volume, max), against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "physics/burn.hpp"

namespace undex {
namespace {

InitiatorSpec point(std::vector<double> x, double time = 0.0) {
  InitiatorSpec in;
  in.kind = InitiatorSpec::Kind::Point;
  in.point = std::move(x);
  in.time = time;
  return in;
}

/// `direction` must be a unit vector: the reader normalises it, these tests do not.
InitiatorSpec directed(InitiatorSpec::Kind kind, std::vector<double> x, std::vector<double> direction,
                       double time = 0.0) {
  InitiatorSpec in = point(std::move(x), time);
  in.kind = kind;
  in.direction = std::move(direction);
  return in;
}

DetonationSpec lit(std::vector<InitiatorSpec> initiators) {
  DetonationSpec d;
  d.initiators = std::move(initiators);
  return d;
}

constexpr double kD = 5000.0;  // m/s

TEST(BurnLightingTime, PointIsTheDistanceOverD) {
  const DetonationSpec d = lit({point({0.0, 0.0})});
  const double x[] = {3e-3, 4e-3};  // 5 mm away: 1 µs
  EXPECT_NEAR(lightingTime(d, kD, x, 2), 1e-6, 1e-18);
  const double at[] = {0.0, 0.0};
  EXPECT_EQ(lightingTime(d, kD, at, 2), 0.0);
  // In 3D: (2, 3, 6) cm from (1, 1, 1) cm is √(1 + 4 + 25) cm.
  const DetonationSpec d3 = lit({point({0.01, 0.01, 0.01})});
  const double x3[] = {0.02, 0.03, 0.06};
  EXPECT_NEAR(lightingTime(d3, kD, x3, 3), std::sqrt(30.0) * 0.01 / kD, 1e-18);
}

TEST(BurnLightingTime, PlaneIsTheDistanceAlongItsNormalOnEitherSide) {
  const DetonationSpec d = lit({directed(InitiatorSpec::Kind::Plane, {0.01, 0.0}, {1.0, 0.0})});
  const double ahead[] = {0.013, 0.5};   // 3 mm in front, far along the plane
  const double behind[] = {0.006, -0.2};  // 4 mm behind
  EXPECT_NEAR(lightingTime(d, kD, ahead, 2), 3e-3 / kD, 1e-18);
  EXPECT_NEAR(lightingTime(d, kD, behind, 2), 4e-3 / kD, 1e-18);
  // An oblique normal (3, 4)/5 through the origin: (0.3, 0.4) is 0.5 from the plane.
  const DetonationSpec o = lit({directed(InitiatorSpec::Kind::Plane, {0.0, 0.0}, {0.6, 0.8})});
  const double x[] = {0.3, 0.4};
  EXPECT_NEAR(lightingTime(o, kD, x, 2), 0.5 / kD, 1e-15);
  // 1D: the slab of cases/tnt_slab.toml lit at x = 0.
  const DetonationSpec slab = lit({directed(InitiatorSpec::Kind::Plane, {0.0}, {1.0})});
  const double mid[] = {0.05};
  EXPECT_NEAR(lightingTime(slab, 6930.0, mid, 1), 0.05 / 6930.0, 1e-18);
}

TEST(BurnLightingTime, LineIsTheDistanceAcrossIt) {
  // The z axis in 3D: (3, 4, 12) is 5 from it (not 13, the distance to the point).
  const DetonationSpec d =
      lit({directed(InitiatorSpec::Kind::Line, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0})});
  const double x[] = {3.0, 4.0, 12.0};
  EXPECT_NEAR(lightingTime(d, kD, x, 3), 5.0 / kD, 1e-15);
  // A line along y through (0.01, 0) in 2D: |x − 0.01|.
  const DetonationSpec d2 = lit({directed(InitiatorSpec::Kind::Line, {0.01, 0.0}, {0.0, 1.0})});
  const double x2[] = {0.004, 0.7};
  EXPECT_NEAR(lightingTime(d2, kD, x2, 2), 6e-3 / kD, 1e-18);
  // On the line: zero (never a negative square root).
  const double on[] = {0.0, 0.0, -7.0};
  EXPECT_EQ(lightingTime(d, kD, on, 3), 0.0);
}

TEST(BurnLightingTime, TheEarliestOfSeveralInitiatorsWithTheirFireTimes) {
  // Points at x = 0 (fires at 0) and x = 10 m (fires at 1 ms), D = 1000 m/s.
  const DetonationSpec d = lit({point({0.0}), point({10.0}, 1e-3)});
  const double near0[] = {2.0};   // 2 ms from the first, 1 + 8 ms from the second
  const double near10[] = {6.0};  // 6 ms from the first, 1 + 4 ms from the second
  const double mid[] = {5.5};     // 5.5 ms both ways
  EXPECT_NEAR(lightingTime(d, 1000.0, near0, 1), 2e-3, 1e-15);
  EXPECT_NEAR(lightingTime(d, 1000.0, near10, 1), 5e-3, 1e-15);
  EXPECT_NEAR(lightingTime(d, 1000.0, mid, 1), 5.5e-3, 1e-15);
  // A plane that fires late loses to a point that fires early, and the reverse.
  const DetonationSpec mixed = lit({directed(InitiatorSpec::Kind::Plane, {0.0, 0.0}, {0.0, 1.0}, 2e-6),
                                    point({0.0, 0.02}, 0.0)});
  const double low[] = {0.0, 0.001};   // plane: 2 + 0.2 µs; point: 3.8 µs
  const double high[] = {0.0, 0.019};  // plane: 2 + 3.8 µs; point: 0.2 µs
  EXPECT_NEAR(lightingTime(mixed, kD, low, 2), 2.2e-6, 1e-18);
  EXPECT_NEAR(lightingTime(mixed, kD, high, 2), 0.2e-6, 1e-18);
}

TEST(BurnLightingTime, NoInitiatorNeverLights) {
  const double x[] = {0.0};
  EXPECT_EQ(lightingTime(DetonationSpec{}, kD, x, 1), std::numeric_limits<double>::infinity());
}

BurnParams params(BurnModel model) {
  BurnParams b;
  b.model = model;
  b.velocity = 6000.0;  // D [m/s]
  b.width = 2.0;        // k
  b.rho0 = 1000.0;
  b.vCj = 0.75;         // V_CJ
  return b;
}

constexpr double kH = 1e-3;      // h [m]: the programmed burn takes k h / D = 1/3 µs
constexpr double kTl = 1e-6;     // lighting time [s]
constexpr double kRho0 = 1000.0;

TEST(BurnFraction, ZeroBeforeLightingUncompressedForEveryModel) {
  for (const BurnModel m : {BurnModel::Programmed, BurnModel::Volume, BurnModel::Max}) {
    const BurnParams b = params(m);
    EXPECT_EQ(burnFraction(b, 0.0, kTl, kH, kRho0, 0.0), 0.0);
    EXPECT_EQ(burnFraction(b, kTl, kTl, kH, kRho0, 0.0), 0.0);  // at t = t_l exactly
    EXPECT_EQ(burnFraction(b, 0.5e-6, std::numeric_limits<double>::infinity(), kH, kRho0, 0.0), 0.0);
  }
}

TEST(BurnFraction, ProgrammedRampsAsTimeSinceLightingTimesDOverKh) {
  const BurnParams b = params(BurnModel::Programmed);
  // F1 = (t − t_l) D / (k h) = 1e-7 · 6000 / 2e-3 = 0.3.
  EXPECT_NEAR(burnFraction(b, kTl + 1e-7, kTl, kH, kRho0, 0.0), 0.3, 1e-12);
  EXPECT_NEAR(burnFraction(b, kTl + 2e-7, kTl, kH, kRho0, 0.0), 0.6, 1e-12);
  // Twice h, half the rate.
  EXPECT_NEAR(burnFraction(b, kTl + 2e-7, kTl, 2.0 * kH, kRho0, 0.0), 0.3, 1e-12);
  // Complete at k h / D after lighting, and clamped to 1 after that.
  EXPECT_EQ(burnFraction(b, kTl + 1e-6, kTl, kH, kRho0, 0.0), 1.0);
  // Compression does not burn it: only time does.
  EXPECT_EQ(burnFraction(b, 0.0, kTl, kH, 1.2 * kRho0, 0.0), 0.0);
  EXPECT_NEAR(burnFraction(b, kTl + 1e-7, kTl, kH, 1.2 * kRho0, 0.0), 0.3, 1e-12);
}

TEST(BurnFraction, VolumeBurnIsOneMinusVOverOneMinusVcj) {
  const BurnParams b = params(BurnModel::Volume);
  // V = ρ0/ρ = 0.9: F2 = 0.1 / 0.25 = 0.4, whatever the time.
  const double rho = kRho0 / 0.9;
  EXPECT_NEAR(burnFraction(b, kTl + 1e-7, kTl, kH, rho, 0.0), 0.4, 1e-12);
  EXPECT_NEAR(burnFraction(b, 0.0, kTl, kH, rho, 0.0), 0.4, 1e-12);  // not gated by t_l
  // Lit long ago but uncompressed: nothing.
  EXPECT_EQ(burnFraction(b, 1.0, kTl, kH, kRho0, 0.0), 0.0);
  // At the C-J volume 1, beyond it clamped to 1; expanded (V > 1) clamped to 0.
  EXPECT_NEAR(burnFraction(b, 0.0, kTl, kH, kRho0 / 0.75, 0.0), 1.0, 1e-12);
  EXPECT_EQ(burnFraction(b, 0.0, kTl, kH, kRho0 / 0.5, 0.0), 1.0);
  EXPECT_EQ(burnFraction(b, 0.0, kTl, kH, 0.8 * kRho0, 0.0), 0.0);
}

TEST(BurnFraction, MaxTakesWhicheverIsAhead) {
  const BurnParams b = params(BurnModel::Max);
  const double rho = kRho0 / 0.9;  // F2 = 0.4
  EXPECT_NEAR(burnFraction(b, kTl + 1e-7, kTl, kH, rho, 0.0), 0.4, 1e-12);  // F1 = 0.3
  EXPECT_NEAR(burnFraction(b, kTl + 2e-7, kTl, kH, rho, 0.0), 0.6, 1e-12);  // F1 = 0.6
  EXPECT_NEAR(burnFraction(b, kTl + 1e-7, kTl, kH, kRho0, 0.0), 0.3, 1e-12);  // F2 = 0
  EXPECT_NEAR(burnFraction(b, 0.0, kTl, kH, rho, 0.0), 0.4, 1e-12);  // F1 = 0 before t_l
  // Expanded (F2 < 0) before lighting: clamped to 0, not negative.
  EXPECT_EQ(burnFraction(b, 0.0, kTl, kH, 0.5 * kRho0, 0.0), 0.0);
  EXPECT_EQ(burnFraction(b, kTl + 1e-6, kTl, kH, kRho0 / 0.5, 0.0), 1.0);
}

TEST(BurnFraction, NeverBelowTheOldValue) {
  for (const BurnModel m : {BurnModel::Programmed, BurnModel::Volume, BurnModel::Max}) {
    const BurnParams b = params(m);
    // Expanded and before lighting the model gives 0 (or less): F stays where it was.
    EXPECT_EQ(burnFraction(b, 0.0, kTl, kH, 0.5 * kRho0, 0.7), 0.7);
    EXPECT_EQ(burnFraction(b, 0.0, kTl, kH, 0.5 * kRho0, 1.0), 1.0);
  }
  // Programmed: 0.3 from the ramp, 0.5 before: 0.5; 0.6 from the ramp: 0.6.
  const BurnParams p = params(BurnModel::Programmed);
  EXPECT_EQ(burnFraction(p, kTl + 1e-7, kTl, kH, kRho0, 0.5), 0.5);
  EXPECT_NEAR(burnFraction(p, kTl + 2e-7, kTl, kH, kRho0, 0.5), 0.6, 1e-12);
  // Volume: a particle that was compressed to F = 0.4 and re-expands keeps 0.4.
  const BurnParams v = params(BurnModel::Volume);
  const double f = burnFraction(v, 0.0, kTl, kH, kRho0 / 0.9, 0.0);
  EXPECT_EQ(burnFraction(v, 1e-7, kTl, kH, kRho0, f), f);
  // Marching a programmed burn through time never goes down and ends at 1.
  double burn = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const double next = burnFraction(p, 0.5e-6 + 1e-8 * static_cast<double>(k), kTl, kH, kRho0, burn);
    EXPECT_GE(next, burn);
    burn = next;
  }
  EXPECT_EQ(burn, 1.0);
}

}  // namespace
}  // namespace undex
