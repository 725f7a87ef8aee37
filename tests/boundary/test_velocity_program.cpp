// A piston's prescribed velocity u(t): piecewise linear through its points, held constant
// outside them, and its exact integral (the distance the piston has moved).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "boundary/velocity_program.hpp"

namespace undex {
namespace {

VelocityProgram program(std::vector<double> times, std::vector<double> velocities) {
  VelocityProgram p;
  p.times = std::move(times);
  p.velocities = std::move(velocities);
  return p;
}

/// ∫_{t0}^{t1} u dt by the midpoint rule on n steps: an independent oracle that is exact
/// to O(step²) on each piece and only off in the few steps that contain a breakpoint.
double midpointIntegral(const VelocityProgram& u, double t0, double t1, int n) {
  const double dt = (t1 - t0) / n;
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += u.at(t0 + (k + 0.5) * dt) * dt;
  return s;
}

// The table used below, u in m/s against t in s:
//   t ≤ 1: 10 | 1 → 2: 10 → 30 | 2 → 4: 30 → −10 | 4 → 5: −10 | t ≥ 5: −10.
// Areas: [1, 2] 20, [2, 4] 20 (a trapezoid through 0 at t = 3.5), [4, 5] −10.
VelocityProgram table() { return program({1.0, 2.0, 4.0, 5.0}, {10.0, 30.0, -10.0, -10.0}); }

TEST(VelocityProgram, DefaultIsAtRest) {
  const VelocityProgram p;
  EXPECT_TRUE(p.isZero());
  EXPECT_EQ(p.at(-1.0), 0.0);
  EXPECT_EQ(p.at(0.0), 0.0);
  EXPECT_EQ(p.at(3.0), 0.0);
  EXPECT_EQ(p.displacement(-2.0, 5.0), 0.0);
}

TEST(VelocityProgram, ConstantIsOnePointHeldForever) {
  const VelocityProgram p = program({0.0}, {200.0});
  EXPECT_FALSE(p.isZero());
  for (const double t : {-1.0, 0.0, 1e-6, 12e-6, 1e3}) EXPECT_EQ(p.at(t), 200.0) << "t = " << t;
  EXPECT_NEAR(p.displacement(0.0, 12e-6), 2.4e-3, 1e-18);  // 200 m/s × 12 µs
  // Held before its point too: the single point may lie anywhere.
  EXPECT_NEAR(p.displacement(-1.0, 1.0), 400.0, 1e-12);
  const VelocityProgram late = program({3.0}, {7.0});
  EXPECT_EQ(late.at(0.0), 7.0);
  EXPECT_NEAR(late.displacement(0.0, 10.0), 70.0, 1e-12);
}

TEST(VelocityProgram, RampInterpolatesLinearlyAndIsHeldAtItsEnds) {
  const VelocityProgram p = program({0.0, 2.0}, {0.0, 4.0});  // u = 2t on [0, 2]
  EXPECT_TRUE(program({0.0, 2.0}, {0.0, 0.0}).isZero());
  EXPECT_FALSE(p.isZero());
  EXPECT_EQ(p.at(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.at(0.5), 1.0);
  EXPECT_DOUBLE_EQ(p.at(1.0), 2.0);
  EXPECT_DOUBLE_EQ(p.at(1.75), 3.5);
  EXPECT_EQ(p.at(2.0), 4.0);
  EXPECT_EQ(p.at(-3.0), 0.0);  // before the first point: the first velocity
  EXPECT_EQ(p.at(9.0), 4.0);   // after the last point: the last velocity

  // ∫ 2t dt = t².
  EXPECT_NEAR(p.displacement(0.0, 2.0), 4.0, 1e-14);
  EXPECT_NEAR(p.displacement(0.5, 1.5), 1.5 * 1.5 - 0.5 * 0.5, 1e-14);
  // Straddling the last point: t² from 1 to 2, then 4 m/s for 1 s.
  EXPECT_NEAR(p.displacement(1.0, 3.0), 3.0 + 4.0, 1e-14);
  // Straddling the first point: at rest before t = 0.
  EXPECT_NEAR(p.displacement(-1.0, 1.0), 1.0, 1e-14);
}

TEST(VelocityProgram, MultiSegmentTableAtItsPointsBetweenAndOutside) {
  const VelocityProgram p = table();
  // At the points exactly.
  EXPECT_EQ(p.at(1.0), 10.0);
  EXPECT_EQ(p.at(2.0), 30.0);
  EXPECT_EQ(p.at(4.0), -10.0);
  EXPECT_EQ(p.at(5.0), -10.0);
  // Between them.
  EXPECT_DOUBLE_EQ(p.at(1.5), 20.0);
  EXPECT_DOUBLE_EQ(p.at(2.5), 20.0);
  EXPECT_DOUBLE_EQ(p.at(3.0), 10.0);
  EXPECT_NEAR(p.at(3.5), 0.0, 1e-14);
  EXPECT_DOUBLE_EQ(p.at(4.5), -10.0);
  // Outside: held at the first and the last velocity.
  EXPECT_EQ(p.at(0.0), 10.0);
  EXPECT_EQ(p.at(-100.0), 10.0);
  EXPECT_EQ(p.at(5.5), -10.0);
  EXPECT_EQ(p.at(1e9), -10.0);
}

TEST(VelocityProgram, DisplacementIsTheAreaUnderThePiecewiseLinearVelocity) {
  const VelocityProgram p = table();
  const double tol = 1e-12;
  // Whole pieces.
  EXPECT_NEAR(p.displacement(1.0, 2.0), 20.0, tol);
  EXPECT_NEAR(p.displacement(2.0, 4.0), 20.0, tol);
  EXPECT_NEAR(p.displacement(4.0, 5.0), -10.0, tol);
  // Inside one piece: u(2.5) = 20, u(2.75) = 15 → 17.5 × 0.25.
  EXPECT_NEAR(p.displacement(2.5, 2.75), 4.375, tol);
  // Straddling one breakpoint (t = 2): (20 + 30)/2 × 0.5 + (30 + 10)/2 × 1.
  EXPECT_NEAR(p.displacement(1.5, 3.0), 12.5 + 20.0, tol);
  // Straddling t = 4: (10 − 10)/2 × 1 + (−10) × 0.5.
  EXPECT_NEAR(p.displacement(3.0, 4.5), -5.0, tol);
  // Straddling the first point: 10 × 0.5 held, then (10 + 20)/2 × 0.5.
  EXPECT_NEAR(p.displacement(0.5, 1.5), 5.0 + 7.5, tol);
  // Straddling every point: 10 × 1 + 20 + 20 − 10 − 10 × 1.
  EXPECT_NEAR(p.displacement(0.0, 6.0), 30.0, tol);
  // Entirely outside: constant.
  EXPECT_NEAR(p.displacement(-3.0, -1.0), 20.0, tol);
  EXPECT_NEAR(p.displacement(7.0, 9.0), -20.0, tol);
  // An empty interval.
  EXPECT_EQ(p.displacement(2.0, 2.0), 0.0);
  EXPECT_EQ(p.displacement(3.3, 3.3), 0.0);
}

TEST(VelocityProgram, DisplacementAgreesWithAFineMidpointRule) {
  const VelocityProgram p = table();
  const std::vector<std::pair<double, double>> intervals = {{0.3, 1.7}, {1.1, 4.9}, {-0.5, 5.5},
                                                            {2.2, 3.9}, {3.7, 6.1}, {0.9, 2.05}};
  for (const auto& [t0, t1] : intervals) {
    // Midpoint is exact on linear pieces; the error is only in the steps holding a
    // breakpoint, at most |Δu'| step² each: Σ|Δu'| = 20 + 40 + 20, step ≤ 6.6e-5 → 4e-7.
    EXPECT_NEAR(p.displacement(t0, t1), midpointIntegral(p, t0, t1, 100000), 1e-6)
        << "[" << t0 << ", " << t1 << "]";
  }
}

TEST(VelocityProgram, DisplacementIsAdditiveAndOddInItsLimits) {
  const VelocityProgram p = table();
  const std::vector<double> ts = {-1.0, 0.7, 1.0, 1.6, 2.0, 3.25, 4.0, 4.4, 5.0, 8.0};
  for (std::size_t a = 0; a < ts.size(); ++a)
    for (std::size_t b = 0; b < ts.size(); ++b) {
      const double t0 = ts[a], t1 = ts[b];
      // displacement(t1, t0) = −displacement(t0, t1), to the last bit.
      EXPECT_EQ(p.displacement(t1, t0), -p.displacement(t0, t1)) << t0 << " " << t1;
      for (std::size_t c = 0; c < ts.size(); ++c) {
        const double t2 = ts[c];
        EXPECT_NEAR(p.displacement(t0, t1) + p.displacement(t1, t2), p.displacement(t0, t2), 1e-12)
            << t0 << " " << t1 << " " << t2;
      }
    }
  // By hand: back from 3 to 1.5 is −32.5.
  EXPECT_NEAR(p.displacement(3.0, 1.5), -32.5, 1e-12);
}

}  // namespace
}  // namespace undex
