// Individual (block) time steps in the Simulation: every particle on one rung is the global
// leap-frog bit for bit; the results do not depend on the thread count; a restart at a
// synchronisation continues bit for bit; and the limiter is what keeps the energy of a
// strong blast.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <filesystem>

#include "core/parallel.hpp"
#include "core/version.hpp"
#include "io/checkpoint.hpp"
#include "sim/run.hpp"
#include "support/run_case.hpp"
#include "support/same_state.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;

/// Particle state, counters and time of two runs bit for bit; the boundary work to
/// round-off only: the individual stepper sums it particle by particle over each one's own
/// step, the global one as one sum per step (the same terms, added in another order).
template <int D>
void expectSameRun(typename Simulation<D>::State a, typename Simulation<D>::State b) {
  EXPECT_NEAR(a.boundaryWork, b.boundaryWork, 1e-12 * std::max(1.0, std::fabs(a.boundaryWork)));
  a.boundaryWork = b.boundaryWork;
  a.boundaryPower = b.boundaryPower;  // the global stepper's running sum; unused by the other
  a.census = b.census;                // the individual stepper's rungs; the global one has none
  testing::expectSameState<D>(a, b);
}

template <int D>
typename Simulation<D>::State runSteps(const CaseSpec& c, long steps) {
  Simulation<D> sim(c);
  for (long k = 0; k < steps && sim.time() < c.time.end; ++k) sim.step(c.time.end);
  return sim.state();
}

TEST(IndividualSteps, OneRungIsTheGlobalStepBitForBitInTheSepCharge) {
  // max_rung = 0: the big step is the smallest particle step, so every particle is on
  // rung 0 and the individual stepper must do exactly what the global one does (burn,
  // interface markers, the axis' mirrors, a re-sort after 16 steps).
  const CaseSpec global =
      testing::loadCase("sep_cylinder.toml", {"particles.dx=2e-3", "solver.time_stepping=\"global\""});
  const CaseSpec oneRung = testing::loadCase(
      "sep_cylinder.toml", {"particles.dx=2e-3", "solver.time_stepping=\"individual\"", "solver.max_rung=0"});
  const auto a = runSteps<2>(global, 40), b = runSteps<2>(oneRung, 40);
  EXPECT_GT(a.t, 1e-6) << "the detonation should be under way";
  EXPECT_EQ(b.counters.particleSteps, 40 * b.particles.nReal) << "every particle at every step";
  expectSameRun<2>(a, b);
}

TEST(IndividualSteps, OneRungIsTheGlobalStepBitForBitInSod) {
  const CaseSpec global = testing::loadCase("sod.toml", {"particles.dx=0.01", "time.end=0.1"});
  const CaseSpec oneRung = testing::loadCase(
      "sod.toml", {"particles.dx=0.01", "time.end=0.1", "solver.time_stepping=\"individual\"", "solver.max_rung=0"});
  Simulation<1> a(global), b(oneRung);
  testing::runToEnd(a);
  testing::runToEnd(b);
  expectSameRun<1>(a.state(), b.state());
}

TEST(IndividualSteps, ManyRungsAreUsedAndSaveWorkInTheSepCharge) {
  const CaseSpec c =
      testing::loadCase("sep_cylinder.toml", {"particles.dx=2e-3", "solver.time_stepping=\"individual\""});
  Simulation<2> sim(c);
  for (int k = 0; k < 3; ++k) sim.step(c.time.end);
  const RunCounters& n = sim.counters();
  EXPECT_EQ(n.syncSteps, 3);
  EXPECT_GT(n.steps, 3 * 4) << "the big steps should span several rungs";
  // The ambient water is on slower rungs than the burning charge: the particles updated
  // are well below every particle at every time level.
  EXPECT_LT(static_cast<double>(n.particleSteps), 0.6 * static_cast<double>(n.steps * sim.particles().nReal));
}

TEST(IndividualSteps, SepChargeIsBitwiseTheSameOnOneAndTwoThreads) {
  const CaseSpec c =
      testing::loadCase("sep_cylinder.toml", {"particles.dx=2e-3", "solver.time_stepping=\"individual\""});
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = runSteps<2>(c, 6);
  omp_set_num_threads(2);
  const auto two = runSteps<2>(c, 6);
  omp_set_num_threads(before);
  ASSERT_GT(static_cast<long>(one.particles.nReal), kParallelThreshold) << "the loops would run serially";
  EXPECT_GT(one.counters.wakeUps, 0u) << "the limiter's wake-ups should be covered";
  testing::expectSameState<2>(one, two);
}

TEST(IndividualSteps, RestartAtASynchronisationContinuesBitForBit) {
  // Checkpoints are written between big steps, where every particle has closed its step:
  // the hierarchy is rebuilt from the state, and nothing of it needs saving.
  const CaseSpec c = testing::loadCase(
      "sep_cylinder.toml", {"particles.dx=2e-3", "time.end=1.2e-5", "solver.time_stepping=\"individual\""});
  const fs::path file = fs::temp_directory_path() / fmt::format("undex_restart_individual_{}.h5", getpid());
  Simulation<2> straight(c);
  testing::runToEnd(straight);
  {
    Simulation<2> first(c);
    for (int k = 0; k < 17; ++k) first.step(c.time.end);  // past a re-sort (every 16 big steps)
    ASSERT_LT(first.time(), c.time.end);
    writeCheckpoint(file, Checkpoint<2>{kVersion, resolvedCaseToml(c), c.source, first.state(), {}});
  }
  Simulation<2> resumed(checkpointCase(file));
  resumed.restore(readCheckpoint<2>(file).state);
  testing::runToEnd(resumed);
  fs::remove(file);
  EXPECT_EQ(straight.counters().syncSteps, resumed.counters().syncSteps);
  testing::expectSameState<2>(straight.state(), resumed.state());
}

/// A hot slab (e = 100 J/kg) in cold gas (1e-6 J/kg) between two walls: the blast runs
/// into gas whose own steps are ~10^4 times longer than the slab's.
CaseSpec hotSlab(const std::vector<std::string>& overrides) {
  const std::string text = R"(
name = "hot_slab"
[geometry]
type = "planar"
min = [-1.0]
max = [1.0]
[time]
end = 0.2
[output]
times = []
[particles]
dx = 0.005
[solver]
formulation = "mls_conservative"
time_stepping = "individual"
[materials.gas]
eos = "ideal-gas"
gamma = 1.6666666666666667
[[regions]]
material = "gas"
min = [-1.0]
max = [1.0]
density = 1.0
energy = 1e-6
[[regions]]
material = "gas"
min = [-0.05]
max = [0.05]
density = 1.0
energy = 100.0
edge_smoothing = 0.005
[boundaries]
xmin = "wall"
xmax = "wall"
)";
  return readCaseText(text, "hot_slab.toml", overrides);
}

/// (E(t) − E(0) − boundary work) / E(0) at the end of the hot slab's run.
double energyError(const CaseSpec& c) {
  Simulation<1> sim(c);
  const double e0 = sim.conservation().energy();
  testing::runToEnd(sim);
  return (sim.conservation().energy() - e0 - sim.boundaryWork()) / e0;
}

TEST(IndividualSteps, TheLimiterKeepsTheEnergyOfAStrongBlast) {
  // The paper's plain leap-frog (solver.compatible_energy = false) shows the truncation
  // error of the steps in its energy. Measured: global steps 3.1e-5; individual with the
  // limiter (ratio 2, and 1 in compression) 2.3e-5; with ratio 2 alone 2.3e-4, 4 alone
  // 2.6e-3; without a limiter the gas ends with 2.95 times the energy it started with, the
  // blast front running into gas on steps ~2^6 times too long.
  const char* plain = "solver.compatible_energy=false";
  const double global = std::fabs(energyError(hotSlab({"solver.time_stepping=\"global\"", plain})));
  const double limited = std::fabs(energyError(hotSlab({plain})));
  const double unlimited = std::fabs(energyError(hotSlab({"solver.limiter_ratio=0", plain})));
  std::printf("energy error of the hot slab, plain leap-frog: global %.3g, limited %.3g, no limiter %.3g\n", global,
              limited, unlimited);
  // Bounds: 1e-4 is the energy balance the explosive cases are held to (docs/validation.md),
  // 3-4 times what either stepping measures here; the unlimited error must be at least 100
  // times the limited one for the limiter to be shown to matter.
  EXPECT_LT(global, 1e-4);
  EXPECT_LT(limited, 1e-4);
  EXPECT_GT(unlimited, 100.0 * limited);
}

TEST(IndividualSteps, CompatibleEnergyLeavesOnlyTheCouplingOfTheRungs) {
  // With compatible energy (the default) each step conserves its particle's total energy
  // to round-off: global steps keep the whole balance to round-off, and what individual
  // steps leave is the coupling of the pairs across rungs (docs/theory.md).
  const double global = std::fabs(energyError(hotSlab({"solver.time_stepping=\"global\""})));
  const double limited = std::fabs(energyError(hotSlab({})));
  std::printf("energy error of the hot slab, compatible energy: global %.3g, limited %.3g\n", global, limited);
  // Bounds: global steps measure 8.5e-15, round-off of the heat and kinetic energy
  // exchanged over the run's steps; 1e-11 is far below the plain leap-frog's 3.1e-5 and
  // leaves room for another compiler's rounding. The limited run is held to the explosive
  // cases' 1e-4 (it measures 1.5e-5).
  EXPECT_LT(global, 1e-11);
  EXPECT_LT(limited, 1e-4);
  // Without a limiter the blast runs into gas on steps ~2^6 times too long. The kinetic
  // energy those kicks create beyond the work counted is taken from the gas's heat, which
  // goes negative: the run stops on its collapsed step instead of ending with its energy
  // tripled.
  EXPECT_THROW(energyError(hotSlab({"solver.limiter_ratio=0"})), std::exception);
}

}  // namespace
}  // namespace undex
