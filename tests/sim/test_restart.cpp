// A run restarted from a mid-run checkpoint ends bit for bit where the uninterrupted run
// ends: 1D Sod (coarse), and the 2D axisymmetric SEP charge (burn, interface markers,
// envelope, mirror particles of the axis). The checkpoint is taken off the re-sort cadence
// (every 16 steps), so the sorts after the restart must line up with the saved step count.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/version.hpp"
#include "io/checkpoint.hpp"
#include "sim/run.hpp"
#include "support/run_case.hpp"
#include "support/same_state.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;

template <int D>
void expectRestartIsBitwise(const CaseSpec& c, long stepsBeforeCheckpoint, const std::string& name) {
  const fs::path file = fs::temp_directory_path() / fmt::format("undex_restart_{}_{}.h5", name, getpid());
  Simulation<D> straight(c);
  testing::runToEnd(straight);
  if constexpr (D == 2) {
    EXPECT_GT(straight.interfaceLayer().size(), 0u) << "the markers should be covered";
  }

  {
    Simulation<D> first(c);
    for (long k = 0; k < stepsBeforeCheckpoint; ++k) first.step(c.time.end);
    ASSERT_LT(first.time(), c.time.end);
    writeCheckpoint(file, Checkpoint<D>{kVersion, resolvedCaseToml(c), c.source, first.state(), {}});
  }  // the first run is gone: all that is left of it is the file
  Simulation<D> resumed(checkpointCase(file));
  resumed.restore(readCheckpoint<D>(file).state);
  EXPECT_EQ(resumed.counters().steps, stepsBeforeCheckpoint);
  testing::runToEnd(resumed);
  fs::remove(file);

  EXPECT_GT(straight.counters().steps, stepsBeforeCheckpoint + 16) << "at least one re-sort after the restart";
  testing::expectSameState<D>(straight.state(), resumed.state());
  const auto a = straight.conservation(), b = resumed.conservation();
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.kinetic, b.kinetic);
  EXPECT_EQ(a.internal, b.internal);
  EXPECT_EQ(straight.chemicalEnergyReleased(), resumed.chemicalEnergyReleased());
}

TEST(Restart, SodCoarseEndsBitwiseAsTheUninterruptedRun) {
  const CaseSpec c = testing::loadCase("sod.toml", {"particles.dx=0.01", "time.end=0.1"});
  expectRestartIsBitwise<1>(c, 77, "sod");
}

TEST(Restart, SepCylinderEndsBitwiseAsTheUninterruptedRun) {
  // Global steps: 37 steps and a re-sort after the restart are counted in global steps
  // (IndividualSteps.RestartAtASynchronisationContinuesBitForBit restarts individual ones).
  const CaseSpec c = testing::loadCase("sep_cylinder.toml",
                                       {"particles.dx=1e-3", "time.end=2e-6", "solver.time_stepping=\"global\""});
  expectRestartIsBitwise<2>(c, 37, "sep");
}

}  // namespace
}  // namespace undex
