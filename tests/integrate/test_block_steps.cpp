// BlockSteps, the hierarchy of individual time steps: rungs and their alignment, and the
// kick-drift-kick of one particle against the global leap-frog and against its own exact
// solution.
#include <gtest/gtest.h>

#include <cstring>

#include "integrate/block_steps.hpp"
#include "integrate/leapfrog.hpp"

namespace undex {
namespace {

constexpr std::int64_t kT = BlockSteps<1>::kTicks;

TEST(BlockSteps, LengthIsTheLongestPowerOfTwoFractionWithinTheOwnStep) {
  BlockSteps<1> b;
  b.startBigStep(1, 1.0);
  EXPECT_EQ(b.lengthFor(1.0, 0), kT);
  EXPECT_EQ(b.lengthFor(5.0, 0), kT) << "never longer than the big step";
  EXPECT_EQ(b.lengthFor(0.3, 0), kT / 4);
  EXPECT_EQ(b.lengthFor(0.25, 0), kT / 4) << "a step of exactly 2^-r is kept";
  EXPECT_EQ(b.lengthFor(0.2499, 0), kT / 8);
  EXPECT_EQ(b.lengthFor(1e-13, 0), 0) << "below a tick (2^-40 of the big step)";
}

TEST(BlockSteps, AStepStartsOnlyAtAMultipleOfItsLength) {
  BlockSteps<1> b;
  b.startBigStep(1, 1.0);
  EXPECT_EQ(b.lengthFor(0.6, kT / 2), kT / 2);
  EXPECT_EQ(b.lengthFor(0.6, kT / 4), kT / 4) << "kT/4 is no multiple of kT/2";
  EXPECT_EQ(b.lengthFor(0.6, 3 * kT / 8), kT / 8);
  EXPECT_EQ(BlockSteps<1>::alignedLength(kT, 3), 1);
}

/// Two particles with the derivatives of a fixed field; the same on every call.
Particles<2> twoParticles() {
  Particles<2> P;
  P.resizeState(2);
  P.nReal = 2;
  P.resizeDerivatives();
  for (std::size_t i = 0; i < 2; ++i) {
    const double s = 1.0 + static_cast<double>(i);
    P.x[0][i] = 0.1 * s;
    P.x[1][i] = -0.3 * s;
    P.v[0][i] = 1.7 * s;
    P.v[1][i] = -0.4;
    P.a[0][i] = 3.1 / s;
    P.a[1][i] = 0.9 * s;
    P.rho[i] = 1000.0 * s;
    P.drho[i] = -20.0 * s;
    P.e[i] = 5.0e5;
    P.de[i] = 1.3e4 * s;
    P.h[i] = 0.01;
    P.dh[i] = 1e-3 / s;
    P.workRate[i] = P.v[0][i] * P.a[0][i] + P.v[1][i] * P.a[1][i];  // as evaluate() sets it
  }
  return P;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(BlockSteps, OneRungIsTheGlobalLeapFrogBitForBit) {
  const double dt = 3.7e-7;
  Particles<2> P = twoParticles(), Q = twoParticles();
  LeapFrog<2> lf;
  lf.kickDrift(P, dt);
  BlockSteps<2> b;
  b.startBigStep(2, dt);
  for (std::size_t i = 0; i < 2; ++i) b.open(Q, i, kT);
  b.driftTo(Q, kT);
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(sameBits(P.x[k], Q.x[k])) << "drift, axis " << k;
    EXPECT_TRUE(sameBits(P.v[k], Q.v[k])) << "predicted v, axis " << k;
  }
  EXPECT_TRUE(sameBits(P.rho, Q.rho));
  EXPECT_TRUE(sameBits(P.e, Q.e));
  EXPECT_TRUE(sameBits(P.h, Q.h));
  // New derivatives at the end of the step, then the second half kick.
  for (Particles<2>* R : {&P, &Q})
    for (std::size_t i = 0; i < 2; ++i) {
      R->a[0][i] *= -0.5;
      R->drho[i] += 7.0;
      R->de[i] *= 1.1;
      R->dh[i] *= 0.3;
    }
  lf.finalKick(P, dt);
  for (std::size_t i = 0; i < 2; ++i) b.close(Q, i);
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(sameBits(P.v[k], Q.v[k])) << "closed v, axis " << k;
  EXPECT_TRUE(sameBits(P.rho, Q.rho));
  EXPECT_TRUE(sameBits(P.e, Q.e));
  EXPECT_TRUE(sameBits(P.h, Q.h));
}

TEST(BlockSteps, UnderConstantDerivativesEveryRungIsExact) {
  // With a, ρ̇, ė, ḣ constant, KDK integrates exactly: x = x0 + v0 t + ½ a t².
  const Particles<2> P0 = twoParticles();
  Particles<2> P = P0;
  BlockSteps<2> b;
  const double big = 1e-3;
  b.startBigStep(2, big);
  b.open(P, 0, kT);      // rung 0
  b.open(P, 1, kT / 4);  // rung 2
  for (std::int64_t t = kT / 4; t <= kT; t += kT / 4) {
    b.driftTo(P, t);
    b.close(P, 1);
    if (t < kT) b.open(P, 1, kT / 4);
  }
  b.close(P, 0);
  for (std::size_t i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) {
      const double x = P0.x[k][i] + P0.v[k][i] * big + 0.5 * P0.a[k][i] * big * big;
      EXPECT_NEAR(P.x[k][i], x, 1e-15) << "particle " << i << " axis " << k;
      EXPECT_NEAR(P.v[k][i], P0.v[k][i] + P0.a[k][i] * big, 1e-15 * std::fabs(P0.v[k][i]) + 1e-18);
    }
  EXPECT_NEAR(P.rho[1], P0.rho[1] + P0.drho[1] * big, 1e-12 * P0.rho[1]);
}

TEST(BlockSteps, CompatibleHeatMakesEachStepConserveItsTotalEnergy) {
  // A step whose acceleration jumps from a0 to a1 (a shock arriving): the kicks give the
  // particle ½|v1|² − ½|v0|² of kinetic energy, and its heat takes ½τ(ė0 + ė1) plus the
  // compatible heat, so that e + ½|v|² changes by ½τ[(ė + ṽ·a)0 + (ė + ṽ·a)1] exactly.
  // For a constant ė that heat is −τ²/8 |a1 − a0|² (docs/theory.md, Compatible energy).
  const double tau = 2.5e-7;
  for (const bool blocks : {false, true}) {
    Particles<2> P = twoParticles();
    const Particles<2> P0 = P;
    LeapFrog<2> lf;
    BlockSteps<2> b;
    if (blocks) {
      b.startBigStep(2, tau);
      for (std::size_t i = 0; i < 2; ++i) b.open(P, i, kT);
      b.driftTo(P, kT);
    } else {
      lf.kickDrift(P, tau);
    }
    const double a1[2][2] = {{-4.0e5, 2.2e5}, {1.5e5, -7.0e4}};  // [particle][axis]
    for (std::size_t i = 0; i < 2; ++i) {
      P.a[0][i] = a1[i][0];
      P.a[1][i] = a1[i][1];
      P.workRate[i] = P.v[0][i] * P.a[0][i] + P.v[1][i] * P.a[1][i];  // ṽ1·a1, ṽ1 predicted
    }
    const std::vector<double> q1 = P.workRate;
    if (blocks) {
      for (std::size_t i = 0; i < 2; ++i) b.close(P, i);
    } else {
      lf.finalKick(P, tau);
    }
    for (std::size_t i = 0; i < 2; ++i) {
      auto ke = [](const Particles<2>& Q, std::size_t j) {
        return 0.5 * (Q.v[0][j] * Q.v[0][j] + Q.v[1][j] * Q.v[1][j]);
      };
      const double total = (P.e[i] + ke(P, i)) - (P0.e[i] + ke(P0, i));
      const double work = 0.5 * tau * ((P0.de[i] + P0.workRate[i]) + (P.de[i] + q1[i]));
      // Bound: e ≈ 5e5 J/kg carries the sum, so its rounding, ~1e-10 J/kg, is the error.
      EXPECT_NEAR(total, work, 1e-9) << (blocks ? "blocks" : "leap-frog") << ", particle " << i;
      const double da0 = a1[i][0] - P0.a[0][i], da1 = a1[i][1] - P0.a[1][i];
      const double plain = P0.e[i] + 0.5 * tau * (P0.de[i] + P.de[i]);
      EXPECT_NEAR(P.e[i] - plain, -tau * tau / 8.0 * (da0 * da0 + da1 * da1), 1e-9)
          << (blocks ? "blocks" : "leap-frog") << ", particle " << i;
    }
  }
}

TEST(BlockSteps, AShortenedStepIsTheShortStepFromTheOutset) {
  // Opened for the whole big step, woken at a quarter and cut to end at a half: the same
  // state at the half as a particle that took the half step from the start.
  Particles<2> P = twoParticles(), Q = twoParticles();
  BlockSteps<2> b, c;
  b.startBigStep(2, 2e-4);
  c.startBigStep(2, 2e-4);
  for (std::size_t i = 0; i < 2; ++i) {
    b.open(P, i, kT);
    c.open(Q, i, kT / 2);
  }
  b.driftTo(P, kT / 4);
  c.driftTo(Q, kT / 4);
  for (std::size_t i = 0; i < 2; ++i) b.shorten(P, i, kT / 2);
  EXPECT_EQ(b.end(0), kT / 2);
  b.driftTo(P, kT / 2);
  c.driftTo(Q, kT / 2);
  for (std::size_t i = 0; i < 2; ++i) {
    b.close(P, i);
    c.close(Q, i);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(P.x[k][i], Q.x[k][i], 1e-15);
      EXPECT_NEAR(P.v[k][i], Q.v[k][i], 1e-14);
    }
    EXPECT_NEAR(P.rho[i], Q.rho[i], 1e-12);
    EXPECT_NEAR(P.e[i], Q.e[i], 1e-9);
  }
}

TEST(BlockSteps, NextEndIsTheEarliestOpenStep) {
  Particles<2> P = twoParticles();
  BlockSteps<2> b;
  b.startBigStep(2, 1.0);
  b.open(P, 0, kT);
  b.open(P, 1, kT / 8);
  EXPECT_EQ(b.nextEnd(), kT / 8);
  b.driftTo(P, kT / 8);
  EXPECT_TRUE(b.due(1));
  EXPECT_FALSE(b.due(0));
}

}  // namespace
}  // namespace undex
