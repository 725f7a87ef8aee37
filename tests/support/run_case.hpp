// Helpers for tests that run a case from cases/ in-process.
#pragma once

#include <string>
#include <vector>

#include "io/case.hpp"
#include "sim/simulation.hpp"

namespace undex::testing {

/// A case from the repository's cases/ folder with overrides, snapshots switched off.
inline CaseSpec loadCase(const std::string& name, std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), "output.times=[]");
  return readCaseFile(std::string(UNDEX_SOURCE_DIR) + "/cases/" + name, overrides);
}

/// Advance a simulation to the case's end time.
template <int D>
void runToEnd(Simulation<D>& sim) {
  const double end = sim.spec().time.end;
  while (sim.time() < end) sim.step(end);
}

/// Least-squares slope of y against x.
inline double leastSquaresSlope(const std::vector<std::pair<double, double>>& xy) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [x, y] : xy) {
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double n = static_cast<double>(xy.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace undex::testing
