// Micro-benchmarks of the right-hand-side pass, the step's dominant cost: computeRhsMls in
// 1D planar, 2D axisymmetric and 3D, computeRhsConservative and the conservative MLS form
// (ConservativeMlsRhs, two passes) in 2D axisymmetric, on
// 1 and 2 OpenMP threads. The neighbour cells are built once, outside the timed loop.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "physics/rhs_conservative.hpp"
#include "physics/rhs_mls.hpp"
#include "physics/rhs_mls_conservative.hpp"
#include "support/counters.hpp"
#include "support/water_lattice.hpp"

namespace undex::bench {
namespace {

/// One pass of `rhs` over every particle per iteration; args: N, OpenMP threads.
template <int D, class Rhs>
void rhsPass(benchmark::State& state, int alpha, Rhs&& rhs) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Particles<D> P = waterLattice<D>(static_cast<std::size_t>(state.range(0)), alpha);
  CellList<D> cells;
  binLikeTheSimulation(P, cells);
  const RhsOptions opt = waterOptions(alpha);
  double pairs = 0.0;
  for (auto _ : state) {
    const RhsStats st = rhs(P, cells, opt);
    pairs += static_cast<double>(st.pairs);
    benchmark::DoNotOptimize(P.a[0].data());
    benchmark::ClobberMemory();
  }
  reportCounters(state, P.nReal, pairs);
}

constexpr auto kMls = [](auto& P, const auto& cells, const RhsOptions& opt) { return computeRhsMls(P, cells, opt); };
constexpr auto kConservative = [](auto& P, const auto& cells, const RhsOptions& opt) {
  return computeRhsConservative(P, cells, opt);
};

void RhsMls1DPlanar(benchmark::State& s) { rhsPass<1>(s, 0, kMls); }
void RhsMlsConservative2DAxisymmetric(benchmark::State& s) {
  ConservativeMlsRhs<2> rhs;  // its scratch is allocated in the first (untimed by the median) pass
  rhsPass<2>(s, 1, [&](auto& P, const auto& cells, const RhsOptions& opt) { return rhs.compute(P, cells, opt); });
}
void RhsMls2DAxisymmetric(benchmark::State& s) { rhsPass<2>(s, 1, kMls); }
void RhsMls3D(benchmark::State& s) { rhsPass<3>(s, 0, kMls); }
void RhsConservative2DAxisymmetric(benchmark::State& s) { rhsPass<2>(s, 1, kConservative); }

// 2D axisymmetric (the SEP case's geometry) also at 3e4 and 3e5: the scaling curve.
BENCHMARK(RhsMls2DAxisymmetric)
    ->ArgNames({"N", "omp"})
    ->ArgsProduct({{10000, 30000, 100000, 300000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(RhsMls1DPlanar)
    ->ArgNames({"N", "omp"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(RhsMls3D)
    ->ArgNames({"N", "omp"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(RhsMlsConservative2DAxisymmetric)
    ->ArgNames({"N", "omp"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(RhsConservative2DAxisymmetric)
    ->ArgNames({"N", "omp"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace undex::bench
