// Micro-benchmark of the neighbour structure: CellList<D>::build on a jittered lattice,
// cells of 1.4 mean h as the simulation bins them every step, on 1 and 2 OpenMP threads.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "neighbors/cell_list.hpp"
#include "support/counters.hpp"
#include "support/water_lattice.hpp"

namespace undex::bench {
namespace {

/// Args: N, OpenMP threads (the binning loops are parallel above the threshold of
/// src/core/parallel.hpp).
template <int D>
void cellListBuild(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const auto P = waterLattice<D>(static_cast<std::size_t>(state.range(0)), 0);
  CellList<D> cells;
  for (auto _ : state) {
    binLikeTheSimulation(P, cells);
    benchmark::DoNotOptimize(cells.order().data());
    benchmark::ClobberMemory();
  }
  reportCounters(state, P.size(), 0.0);
}

void CellListBuild1D(benchmark::State& s) { cellListBuild<1>(s); }
void CellListBuild2D(benchmark::State& s) { cellListBuild<2>(s); }
void CellListBuild3D(benchmark::State& s) { cellListBuild<3>(s); }

// 1e6 only for D ≥ 2 (keeps the suite short; 1D runs are at most a few thousand particles).
BENCHMARK(CellListBuild1D)
    ->ArgNames({"N", "omp"})
    ->ArgsProduct({{10000, 100000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(CellListBuild2D)
    ->ArgNames({"N", "omp"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(CellListBuild3D)
    ->ArgNames({"N", "omp"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace undex::bench
