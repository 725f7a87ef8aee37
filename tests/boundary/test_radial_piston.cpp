// A circular piston in 2D: which particles it mirrors, where the mirrors go and with what
// velocity, how its radius follows its program, and how it puts crossed particles back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "support/particle_fixtures.hpp"
#include "boundary/radial_piston.hpp"
#include "boundary/velocity_program.hpp"
#include "core/particles.hpp"

namespace undex {
namespace {

// Centre and radius are binary fractions, so distances along the axes are exact.
const Vec<2> kCentre{{0.25, -0.5}};
constexpr double kR0 = 0.5, kT0 = 1.0;

/// u = 0.2 m/s at t = 1 rising linearly to 0.6 m/s at t = 3, held after.
VelocityProgram ramp() {
  VelocityProgram p;
  p.times = {1.0, 3.0};
  p.velocities = {0.2, 0.6};
  return p;
}

/// Appends a real particle at distance rho from the centre at angle theta, with radial
/// and tangential velocity components vr, vt, and scalars that identify it by its index.
void addPolar(Particles<2>& P, double rho, double theta, double vr, double vt) {
  const std::size_t i = P.size();
  P.resizeState(i + 1);
  P.nReal = i + 1;
  const double cs = std::cos(theta), sn = std::sin(theta);
  P.x[0][i] = kCentre[0] + rho * cs;
  P.x[1][i] = kCentre[1] + rho * sn;
  P.v[0][i] = vr * cs - vt * sn;
  P.v[1][i] = vr * sn + vt * cs;
  testing::setIdentifyingScalars(P, i);
}

double distance(const Particles<2>& P, std::size_t i) { return norm(P.position(i) - kCentre); }

/// Unit vector from the centre through particle i.
Vec<2> radialUnit(const Particles<2>& P, std::size_t i) {
  const Vec<2> d = P.position(i) - kCentre;
  return (1.0 / norm(d)) * d;
}

/// Radial and tangential velocity of particle i about the centre (tangent = n̂ turned +90°).
std::pair<double, double> polarVelocity(const Particles<2>& P, std::size_t i) {
  const Vec<2> n = radialUnit(P, i);
  const Vec<2> t{{-n[1], n[0]}};
  return {dot(P.velocity(i), n), dot(P.velocity(i), t)};
}

/// Real particle whose mirror is slot g, found by its mass (masses are 1 + index).
std::size_t sourceOf(const Particles<2>& P, std::size_t g) {
  return static_cast<std::size_t>(std::lround(P.m[g] - 1.0));
}

TEST(RadialPiston, StartsAtItsRadiusAndVelocity) {
  const RadialPiston<2> piston(kCentre, kR0, kT0, ramp());
  EXPECT_EQ(piston.radius(), kR0);
  EXPECT_EQ(piston.velocity(), 0.2);
}

TEST(RadialPiston, MirrorsExactlyTheParticlesWithinReachOutsideTheCircle) {
  const double reach = 0.25;
  Particles<2> P;
  // Along the axes from the centre, so the distances are exact.
  addPolar(P, 0.5, 0.0, 0.1, 0.0);                    // 0: on the surface → mirrored onto itself
  addPolar(P, 0.75, std::numbers::pi / 2, 0.0, 0.0);  // 1: exactly reach outside → not mirrored
  addPolar(P, 0.4, std::numbers::pi, -0.3, 0.05);     // 2: inside the piston → not mirrored
  addPolar(P, 0.0, 0.0, 0.0, 0.0);                    // 3: at the centre → not mirrored
  // At other angles.
  addPolar(P, 0.6, 0.5, 0.3, -0.2);     // 4: 0.1 outside → mirrored
  addPolar(P, 0.7499, 2.0, -0.1, 0.4);  // 5: just within reach → mirrored
  addPolar(P, 0.7501, 4.0, 0.2, 0.2);   // 6: just beyond reach → not
  addPolar(P, 0.55, 5.5, 0.0, 1.0);     // 7: mirrored
  addPolar(P, 2.0, 1.0, 0.0, 0.0);      // 8: far away → not
  // A ring of 16 particles at 0.625, all within reach.
  for (int j = 0; j < 16; ++j)
    addPolar(P, 0.625, 2.0 * std::numbers::pi * (j + 0.3) / 16.0, 0.05 * j, -0.02 * j);
  const std::size_t nReal = P.nReal;
  const Particles<2> before = P;

  RadialPiston<2> piston(kCentre, kR0, kT0, ramp());
  piston.append(P, reach);
  ASSERT_EQ(P.nReal, nReal);
  std::vector<std::size_t> expected = {0, 4, 5, 7};
  for (std::size_t j = 9; j < nReal; ++j) expected.push_back(j);
  ASSERT_EQ(P.size(), nReal + expected.size());

  // Real particles untouched.
  for (std::size_t i = 0; i < nReal; ++i) {
    EXPECT_EQ(P.x[0][i], before.x[0][i]);
    EXPECT_EQ(P.x[1][i], before.x[1][i]);
    EXPECT_EQ(P.v[0][i], before.v[0][i]);
    EXPECT_EQ(P.v[1][i], before.v[1][i]);
  }

  const double u = piston.velocity();
  for (std::size_t g = nReal; g < P.size(); ++g) {
    const std::size_t j = sourceOf(P, g);
    SCOPED_TRACE("mirror of real particle " + std::to_string(j));
    // Each expected particle once, in order.
    EXPECT_EQ(j, expected[g - nReal]);
    // At 2R − ρ along the same ray.
    const double rho = distance(P, j);
    EXPECT_NEAR(distance(P, g), 2.0 * kR0 - rho, 1e-14);
    const Vec<2> nj = radialUnit(P, j), ng = radialUnit(P, g);
    EXPECT_NEAR(dot(nj, ng), 1.0, 1e-14);
    EXPECT_NEAR(nj[0] * ng[1] - nj[1] * ng[0], 0.0, 1e-14);
    // v_r' = 2u − v_r, tangential velocity kept.
    const auto [vr, vt] = polarVelocity(P, j);
    const auto [vrMirror, vtMirror] = polarVelocity(P, g);
    EXPECT_NEAR(vrMirror, 2.0 * u - vr, 1e-14);
    EXPECT_NEAR(vtMirror, vt, 1e-14);
    // Scalars copied, id marks a mirror.
    EXPECT_EQ(P.rho[g], P.rho[j]);
    EXPECT_EQ(P.e[g], P.e[j]);
    EXPECT_EQ(P.h[g], P.h[j]);
    EXPECT_EQ(P.p[g], P.p[j]);
    EXPECT_EQ(P.c[g], P.c[j]);
    EXPECT_EQ(P.mat[g], P.mat[j]);
    EXPECT_EQ(P.id[g], -1);
  }

  // By hand, particle 0 on the surface at (0.75, −0.5) moving out at 0.1 m/s: its mirror
  // is itself in position, with v_r' = 2 · 0.2 − 0.1 = 0.3.
  EXPECT_NEAR(P.x[0][nReal], 0.75, 1e-15);
  EXPECT_NEAR(P.x[1][nReal], -0.5, 1e-15);
  EXPECT_NEAR(P.v[0][nReal], 0.3, 1e-15);
  EXPECT_NEAR(P.v[1][nReal], 0.0, 1e-15);
}

TEST(RadialPiston, SetTimeMovesTheRadiusByTheIntegralOfTheProgram) {
  RadialPiston<2> piston(kCentre, kR0, kT0, ramp());
  // t = 2: R = 0.5 + ∫₁² (0.2 + 0.2 (t − 1)) dt = 0.5 + 0.3, u = 0.4.
  piston.setTime(2.0);
  EXPECT_NEAR(piston.radius(), 0.8, 1e-14);
  EXPECT_NEAR(piston.velocity(), 0.4, 1e-14);
  // t = 4: the ramp's area 0.8, then 0.6 m/s for 1 s: R = 0.5 + 0.8 + 0.6.
  piston.setTime(4.0);
  EXPECT_NEAR(piston.radius(), 1.9, 1e-14);
  EXPECT_EQ(piston.velocity(), 0.6);
  // Back to the start, and before it (held at 0.2 m/s): always from R0, never accumulated.
  piston.setTime(kT0);
  EXPECT_EQ(piston.radius(), kR0);
  EXPECT_EQ(piston.velocity(), 0.2);
  piston.setTime(0.5);
  EXPECT_NEAR(piston.radius(), 0.4, 1e-14);

  // The mirrors follow: at t = 2 a particle at 0.9 moving in at 0.1 m/s is mirrored to
  // 2 · 0.8 − 0.9 = 0.7 with v_r' = 2 · 0.4 + 0.1.
  piston.setTime(2.0);
  Particles<2> P;
  addPolar(P, 0.9, 0.0, -0.1, 0.0);
  addPolar(P, 0.6, 1.0, 0.0, 0.0);  // inside the grown piston: not mirrored
  piston.append(P, 0.25);
  ASSERT_EQ(P.size(), 3u);
  EXPECT_NEAR(P.x[0][2], kCentre[0] + 0.7, 1e-14);
  EXPECT_NEAR(P.x[1][2], kCentre[1], 1e-14);
  EXPECT_NEAR(P.v[0][2], 0.9, 1e-14);
  EXPECT_NEAR(P.v[1][2], 0.0, 1e-14);
}

TEST(RadialPiston, ReflectCrossingsPutsInsideParticlesBackOutside) {
  RadialPiston<2> piston(kCentre, kR0, kT0, ramp());
  piston.setTime(2.0);  // R = 0.8, u = 0.4
  Particles<2> P;
  addPolar(P, 0.7, 0.3, -0.5, 0.2);         // 0: crossed, 0.1 inside → 0.9
  addPolar(P, 0.79, 2.5, 0.1, -0.3);        // 1: crossed → 0.81
  addPolar(P, 0.8 + 1e-9, 4.0, -0.2, 0.0);  // 2: just outside, untouched
  addPolar(P, 1.2, 1.0, -1.0, 0.5);         // 3: outside, untouched
  const Particles<2> before = P;
  // A mirror particle inside the piston is not the reflection's business.
  P.resizeState(5);
  P.copyState(0, 4);
  P.x[0][4] = kCentre[0] + 0.1;
  P.x[1][4] = kCentre[1];

  EXPECT_EQ(piston.enforce(P), 2u);
  const double R = piston.radius(), u = piston.velocity();
  for (const std::size_t i : {std::size_t{0}, std::size_t{1}}) {
    SCOPED_TRACE("particle " + std::to_string(i));
    const double rho = distance(before, i);
    EXPECT_NEAR(distance(P, i), 2.0 * R - rho, 1e-14);
    EXPECT_FALSE(piston.inside(P.position(i)));
    const Vec<2> n0 = radialUnit(before, i), n1 = radialUnit(P, i);
    EXPECT_NEAR(dot(n0, n1), 1.0, 1e-14);  // same ray
    const auto [vr, vt] = polarVelocity(before, i);
    const auto [vr1, vt1] = polarVelocity(P, i);
    EXPECT_NEAR(vr1, 2.0 * u - vr, 1e-14);
    EXPECT_NEAR(vt1, vt, 1e-14);
    EXPECT_EQ(P.rho[i], before.rho[i]);
  }
  // By hand, particle 0: v_r' = 2 · 0.4 + 0.5 = 1.3.
  EXPECT_NEAR(polarVelocity(P, 0).first, 1.3, 1e-14);
  for (const std::size_t i : {std::size_t{2}, std::size_t{3}}) {
    EXPECT_EQ(P.x[0][i], before.x[0][i]);
    EXPECT_EQ(P.x[1][i], before.x[1][i]);
    EXPECT_EQ(P.v[0][i], before.v[0][i]);
    EXPECT_EQ(P.v[1][i], before.v[1][i]);
  }
  EXPECT_EQ(P.x[0][4], kCentre[0] + 0.1);
  // Nothing is left inside: a second pass finds nothing.
  EXPECT_EQ(piston.enforce(P), 0u);

  // At the initial radius (exactly 0.5) a particle exactly on the surface stays put.
  const RadialPiston<2> fresh(kCentre, kR0, kT0, ramp());
  Particles<2> S;
  addPolar(S, 0.5, 0.0, -0.3, 0.0);
  EXPECT_EQ(fresh.enforce(S), 0u);
  EXPECT_EQ(S.x[0][0], 0.75);
  EXPECT_EQ(S.v[0][0], -0.3);
}

TEST(RadialPiston, InsideIsStrictlyWithinTheCurrentRadius) {
  RadialPiston<2> piston(kCentre, kR0, kT0, ramp());
  EXPECT_TRUE(piston.inside(kCentre));
  EXPECT_TRUE(piston.inside(Vec<2>{{0.25 + 0.4999, -0.5}}));
  EXPECT_FALSE(piston.inside(Vec<2>{{0.75, -0.5}}));                // on the surface: outside
  EXPECT_FALSE(piston.inside(Vec<2>{{0.25, 0.0}}));                 // on the surface, along y
  EXPECT_FALSE(piston.inside(Vec<2>{{0.25 + 0.36, -0.5 + 0.36}}));  // ρ = 0.509
  EXPECT_TRUE(piston.inside(Vec<2>{{0.25 + 0.35, -0.5 - 0.35}}));   // ρ = 0.495
  piston.setTime(2.0);                                              // R = 0.8
  EXPECT_TRUE(piston.inside(Vec<2>{{0.75, -0.5}}));
  EXPECT_TRUE(piston.inside(Vec<2>{{0.25 - 0.79, -0.5}}));
  EXPECT_FALSE(piston.inside(Vec<2>{{0.25, -0.5 - 0.81}}));
}

}  // namespace
}  // namespace undex
