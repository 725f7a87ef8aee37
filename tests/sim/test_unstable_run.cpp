// A run that goes unstable stops with status `unstable`, the bad particle's state and a
// post-mortem snapshot, never a crash: the guard checks every particle after each drift,
// before the neighbour search reads h and x (Simulation::checkState).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "support/undex_process.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;
using testing::runUndex;
using testing::slurp;
using testing::summaryOf;
using testing::TempDir;

class UnstableRun : public ::testing::TestWithParam<const char*> {};

// The water shock driven at 8 km/s with no artificial viscosity: the first drift turns the
// wall particle's h negative (dh/dt = -(h/ρ) dρ/dt of a density tripled in one step). The
// neighbour search then got an inverted cell range and the run died with SIGSEGV (exit 139).
TEST_P(UnstableRun, ANegativeSmoothingLengthStopsTheRunWithItsState) {
  const TempDir dir(std::string("unstable_") + GetParam());
  const fs::path run = dir.path / "run";
  const int status = runUndex({"run", std::string(UNDEX_SOURCE_DIR) + "/cases/water_shock.toml", "--set",
                               "boundaries.xmin.velocity=8000", "--set", "materials.water.viscosity.alpha=0", "--set",
                               "materials.water.viscosity.beta=0", "--set",
                               std::string("solver.time_stepping=\"") + GetParam() + "\"", "--threads", "1", "-q",
                               "-o", run.string()},
                              dir.path / "run.log");
  const std::string out = slurp(dir.path / "run.log");
  ASSERT_EQ(status, 3) << out;
  const auto summary = summaryOf(run);
  EXPECT_EQ(summary["status"], "unstable");
  const std::string message = summary["message"];
  EXPECT_NE(message.find("unstable after the drift at t = "), std::string::npos) << message;
  EXPECT_NE(message.find("particle 0 (material 'water')"), std::string::npos) << message;
  EXPECT_NE(message.find("h = -"), std::string::npos) << message;
  EXPECT_NE(out.find("undex: run unstable: " + message), std::string::npos) << out;
  EXPECT_NE(slurp(run / "undex.log").find("UNSTABLE: " + message), std::string::npos);
  // The post-mortem snapshot holds the state that went bad, at the time the drift reached.
  const std::string index = slurp(run / "snapshots" / "index.csv");
  EXPECT_NE(index.find("\n1,"), std::string::npos) << index;
  EXPECT_EQ(index.find("\n1,0,"), std::string::npos) << index;
  EXPECT_TRUE(fs::exists(run / "snapshots" / "0001.csv"));
  EXPECT_FALSE(fs::exists(run / "checkpoint.h5"));  // an unstable state is no checkpoint
}

INSTANTIATE_TEST_SUITE_P(BothModes, UnstableRun, ::testing::Values("global", "individual"));

// Each value finite, the region's state is not (p / ρ = 1e608): an error of the case file
// naming the region, exit 2 and no run directory -- not "unstable in the initial state", exit 1.
TEST(UnstableStart, ARegionStateBeyondDoublesIsACaseError) {
  const TempDir dir("unstable_start");
  const fs::path run = dir.path / "run";
  const int status = runUndex({"run", std::string(UNDEX_SOURCE_DIR) + "/cases/sod.toml", "--set",
                               "regions.0.pressure=1e308", "--set", "regions.0.density=1e-300", "-q", "-o",
                               run.string()},
                              dir.path / "run.log");
  const std::string out = slurp(dir.path / "run.log");
  ASSERT_EQ(status, 2) << out;
  EXPECT_NE(out.find("cases/sod.toml: key 'regions[0]': density 1e-300 kg/m³ and pressure 1e+308"), std::string::npos)
      << out;
  EXPECT_NE(out.find("not a state the run can start from"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(run));
}

// A state every value of which is finite, but whose signal speed is not (|v| of a region moving
// at 1e200 m/s overflows): no time step. An error of the case file naming the particle that sets
// the step and the limiter, exit 2 and no run directory -- not a bare "no time step", exit 1.
TEST(UnstableStart, AStateThatAllowsNoTimeStepIsACaseErrorNamingTheLimiter) {
  const TempDir dir("unstable_no_step");
  const fs::path run = dir.path / "run";
  const int status = runUndex({"run", std::string(UNDEX_SOURCE_DIR) + "/cases/sod.toml", "--set",
                               "regions.0.velocity=[1e200]", "-q", "-o", run.string()},
                              dir.path / "run.log");
  const std::string out = slurp(dir.path / "run.log");
  ASSERT_EQ(status, 2) << out;
  EXPECT_NE(out.find("cases/sod.toml: the initial state allows no time step"), std::string::npos) << out;
  EXPECT_NE(out.find("it is set by particle 0 (material 'gas')"), std::string::npos) << out;
  EXPECT_NE(out.find("by the signal speed"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(run));
}

}  // namespace
}  // namespace undex
