// The counters every micro-benchmark reports, under the same names (Google Benchmark's CSV
// writer takes its columns from the first benchmark it reports).
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>

namespace undex::bench {

/// particles, pairs per particle, and the rates over the wall time of the timed loop:
/// particle-steps (particles × iterations) and neighbour pairs per second, ns per
/// particle-step and per pair. Without pairs (a neighbour build) the pair counters are 0.
inline void reportCounters(benchmark::State& state, std::size_t particles, double pairs) {
  using benchmark::Counter;
  const double particleSteps = static_cast<double>(particles) * static_cast<double>(state.iterations());
  state.counters["particles"] = static_cast<double>(particles);
  state.counters["pairs_per_particle"] = particleSteps > 0 ? pairs / particleSteps : 0.0;
  state.counters["particle_steps_per_s"] = Counter(particleSteps, Counter::kIsRate);
  state.counters["ns_per_particle_step"] = Counter(particleSteps * 1e-9, Counter::kIsRate | Counter::kInvert);
  if (pairs > 0) {
    state.counters["pairs_per_s"] = Counter(pairs, Counter::kIsRate);
    state.counters["ns_per_pair"] = Counter(pairs * 1e-9, Counter::kIsRate | Counter::kInvert);
  } else {
    state.counters["pairs_per_s"] = 0.0;
    state.counters["ns_per_pair"] = 0.0;
  }
}

}  // namespace undex::bench
