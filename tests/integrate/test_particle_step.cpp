// The time-step rule (src/integrate/timestep.hpp, particleStep): each term sets the step
// where it is the shortest, and particleStep says which; hand-checkable particles.
#include <gtest/gtest.h>

#include <cmath>

#include "core/particles.hpp"
#include "integrate/timestep.hpp"

namespace undex {
namespace {

/// One particle at rest with h = 1 and c = 1000 (material 0, inert): the signal-speed step
/// is C h / c = 3e-4 s for C = 0.3.
Particles<1> oneParticle() {
  Particles<1> P;
  P.resizeState(1);
  P.nReal = 1;
  P.resizeDerivatives();
  P.h[0] = 1.0;
  P.c[0] = 1000.0;
  P.mat[0] = 0;
  P.burn[0] = 1.0;
  return P;
}

const ViscosityTable kNoViscosity{{0.0}, {0.0}, {0.0}};
const TimeStepLimits kLimits{0.3, 0.25};

TEST(ParticleStep, TheSignalSpeedSetsTheStepOfAQuietParticle) {
  auto P = oneParticle();
  P.v[0][0] = 500.0;  // the signal speed is c + |v| = 1500
  const ParticleStep s = particleStep(P, kNoViscosity, kLimits, {}, 0);
  EXPECT_EQ(s.limit, StepLimit::signal);
  EXPECT_DOUBLE_EQ(s.dt, 0.3 / 1500.0);
  EXPECT_EQ(particleTimeStep(P, kNoViscosity, kLimits, {}, 0), s.dt);
}

TEST(ParticleStep, TheViscousSignalEntersTheSignalSpeed) {
  auto P = oneParticle();
  P.maxMu[0] = 100.0;
  const ViscosityTable visc{{1.0}, {2.0}, {0.01}};  // c + 1.2 (α c + β max|μ|) = 1000 + 1.2 · 1200
  const ParticleStep s = particleStep(P, visc, kLimits, {}, 0);
  EXPECT_EQ(s.limit, StepLimit::signal);
  EXPECT_DOUBLE_EQ(s.dt, 0.3 / 2440.0);
}

TEST(ParticleStep, AStrongAccelerationSetsTheStep) {
  auto P = oneParticle();
  P.a[0][0] = -1e8;  // 0.25 √(1/1e8) = 2.5e-5 < 3e-4
  const ParticleStep s = particleStep(P, kNoViscosity, kLimits, {}, 0);
  EXPECT_EQ(s.limit, StepLimit::acceleration);
  EXPECT_DOUBLE_EQ(s.dt, 2.5e-5);
  P.a[0][0] = -1e5;  // 0.25 √(1e-5) = 7.9e-4 > 3e-4: the signal speed again
  EXPECT_EQ(particleStep(P, kNoViscosity, kLimits, {}, 0).limit, StepLimit::signal);
}

TEST(ParticleStep, TheBurnLimitsAParticleOnlyWhileItBurns) {
  auto P = oneParticle();
  const std::vector<double> burnSpeed{8000.0};  // h / D = 1.25e-4 < 3e-4
  P.burn[0] = 0.5;
  const ParticleStep s = particleStep(P, kNoViscosity, kLimits, burnSpeed, 0);
  EXPECT_EQ(s.limit, StepLimit::burn);
  EXPECT_DOUBLE_EQ(s.dt, 1.0 / 8000.0);
  P.burn[0] = 1.0;  // burnt out
  EXPECT_EQ(particleStep(P, kNoViscosity, kLimits, burnSpeed, 0).limit, StepLimit::signal);
  P.burn[0] = 0.5;  // an inert material (D = 0) never limits
  EXPECT_EQ(particleStep(P, kNoViscosity, kLimits, {0.0}, 0).limit, StepLimit::signal);
}

TEST(ParticleStep, TheShortestTermWinsWhenSeveralApply) {
  auto P = oneParticle();
  P.a[0][0] = 1e8;                   // 2.5e-5
  P.burn[0] = 0.0;
  const std::vector<double> fast{1e5};  // h / D = 1e-5, the shortest
  EXPECT_EQ(particleStep(P, kNoViscosity, kLimits, fast, 0).limit, StepLimit::burn);
  const std::vector<double> slow{1e4};  // 1e-4: the acceleration is shorter
  const ParticleStep s = particleStep(P, kNoViscosity, kLimits, slow, 0);
  EXPECT_EQ(s.limit, StepLimit::acceleration);
  EXPECT_DOUBLE_EQ(s.dt, 2.5e-5);
}

}  // namespace
}  // namespace undex
