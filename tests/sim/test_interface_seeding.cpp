// The interface markers sit on the lattice's faces, never on a particle.
#include <gtest/gtest.h>

#include <cmath>

#include "support/run_case.hpp"

namespace undex {
namespace {

// At dx = 2 mm the charge radius (5 mm) falls on a lattice site: markers laid on the case's
// box face sat on particles and gave them an unbounded kick (first dt 0, the run stuck at
// t = 0). On the lattice's face half a spacing beyond the charge's particles, no particle
// starts within the force's range, so the first step is what it is without the markers.
TEST(InterfaceSeeding, MarkersExertNoForceAtTheStartWhereTheBoxFaceIsOnASite) {
  for (const char* dx : {"particles.dx=2e-3", "particles.dx=1e-3"}) {
    SCOPED_TRACE(dx);
    Simulation<2> with(testing::loadCase("sep_cylinder.toml", {dx}));
    Simulation<2> without(testing::loadCase("sep_cylinder.toml", {dx, "interface.enabled=false"}));
    ASSERT_GT(with.interfaceLayer().size(), 0u);
    EXPECT_GT(with.firstTimeStep(), 0.0);
    // Same particles, same step: equal to round-off (the markers add exactly nothing).
    EXPECT_DOUBLE_EQ(with.firstTimeStep(), without.firstTimeStep());
  }
}

}  // namespace
}  // namespace undex
