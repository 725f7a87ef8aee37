// Results do not depend on the thread count: each particle owns its sums (no atomics, no
// shared accumulators), so the coarse SEP charge run on 1 and on 2 OpenMP threads must end
// bit for bit in the same state — burn, interface markers, mirrors of the axis, a re-sort.
#include <gtest/gtest.h>
#include <omp.h>

#include "core/parallel.hpp"
#include "support/run_case.hpp"
#include "support/same_state.hpp"

namespace undex {
namespace {

/// The state after `steps` steps on `threads` OpenMP threads.
Simulation<2>::State runOnThreads(const CaseSpec& c, int threads, int steps) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  Simulation<2> sim(c);
  for (int k = 0; k < steps; ++k) sim.step(c.time.end);
  omp_set_num_threads(before);
  return sim.state();
}

TEST(ThreadIndependence, SepCylinderIsBitwiseTheSameOnOneAndTwoThreads) {
  // dx = 2 mm: 7703 real particles, above the parallel threshold, so the loops do split.
  // The case's own end time keeps them (the cut-out drops the water the shock cannot reach
  // by time.end); 60 steps take it to ~3 µs, the detonation well under way.
  const CaseSpec c = testing::loadCase("sep_cylinder.toml", {"particles.dx=2e-3"});
  const auto one = runOnThreads(c, 1, 60);
  const auto two = runOnThreads(c, 2, 60);
  ASSERT_GT(static_cast<long>(one.particles.nReal), kParallelThreshold) << "the loops would run serially";
  EXPECT_GT(one.counters.steps, 16) << "at least one re-sort by cell";
  EXPECT_GT(one.t, 2e-6) << "the detonation should be under way";
  EXPECT_GT(one.markerX[0].size(), 0u) << "the interface markers should be covered";
  testing::expectSameState<2>(one, two);
}

}  // namespace
}  // namespace undex
