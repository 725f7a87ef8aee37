// The paper's piston problem (its Figs. 1-2): a cylinder in water expanding at a constant
// 200 m/s, run as 1D cylindrical and as 2D Cartesian (a quarter plane with mirror walls on
// both axes and a radial piston), same dx and parameters: the density profiles along a
// radius must agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "support/run_case.hpp"

namespace undex {
namespace {

using testing::loadCase;
using testing::runToEnd;

TEST(PistonValidation, CylindricalAndCartesianGiveTheSameProfile) {
  // dx = 0.5 mm, a coarse version of the validation run (0.25 mm).
  const double dx = 5e-4;
  const std::vector<std::string> set{fmt::format("particles.dx={}", dx)};
  Simulation<1> line(loadCase("piston_cylindrical.toml", set));
  Simulation<2> plane(loadCase("piston_cartesian.toml", set));
  const auto s1 = line.conservation();
  const auto s2 = plane.conservation();
  runToEnd(line);
  runToEnd(plane);

  const auto& L = line.particles();
  std::vector<std::pair<double, double>> prof;
  for (std::size_t i = 0; i < L.nReal; ++i) prof.emplace_back(L.x[0][i], L.rho[i]);
  std::sort(prof.begin(), prof.end());
  double rhoMax = 0.0;
  for (const auto& pr : prof) rhoMax = std::max(rhoMax, pr.second);
  auto rho1d = [&](double r) {
    auto it = std::lower_bound(prof.begin(), prof.end(), std::pair{r, -1e300});
    if (it == prof.begin()) return it->second;
    if (it == prof.end()) return prof.back().second;
    const auto& [ra, a] = *(it - 1);
    const auto& [rb, b] = *it;
    return a + (b - a) * (r - ra) / (rb - ra);
  };
  // 2D particles binned by radius (bins of dx) over the span of the 1D particles.
  const auto& S = plane.particles();
  const double rLo = prof.front().first, rHi = prof.back().first;
  const auto nBins = static_cast<std::size_t>((rHi - rLo) / dx);
  std::vector<double> sum(nBins, 0.0);
  std::vector<int> count(nBins, 0);
  for (std::size_t i = 0; i < S.nReal; ++i) {
    const double r = std::hypot(S.x[0][i], S.x[1][i]);
    if (r < rLo || r >= rLo + static_cast<double>(nBins) * dx) continue;
    const auto b = static_cast<std::size_t>((r - rLo) / dx);
    sum[b] += S.rho[i];
    ++count[b];
  }
  double diff = 0.0;
  int used = 0;
  for (std::size_t b = 0; b < nBins; ++b) {
    if (count[b] < 3) continue;
    diff += std::fabs(sum[b] / count[b] - rho1d(rLo + (static_cast<double>(b) + 0.5) * dx));
    ++used;
  }
  const double rel = diff / used / (rhoMax - 1000.0);
  // Boundary work per unit length: the 1D run is the whole cylinder, the 2D run a quarter.
  const double w1 = line.boundaryWork(), w2 = 4.0 * plane.boundaryWork();
  std::cout << fmt::format("[piston] L1(2D − 1D) / (ρ_max − ρ0) = {:.4f} at t = {:g} s, ρ_max = {:.1f}; "
                           "piston work 1D {:.4e} J/m, 2D {:.4e} J/m; energy balance 1D {:.2e}, 2D {:.2e}\n",
                           rel, line.time(), rhoMax, w1, w2,
                           (line.conservation().energy() - s1.energy() - line.boundaryWork()) / line.boundaryWork(),
                           (plane.conservation().energy() - s2.energy() - plane.boundaryWork()) / plane.boundaryWork());
  // Bound: 5 % of the density rise. The two runs differ in their lattices (shells vs
  // rings, the same spacing) and the 2D front carries the ring-binning noise of about one
  // spacing; measured 2.6 % here (dx = 0.5 mm), 1.5 % at dx = 0.25 mm.
  EXPECT_LT(rel, 0.05);
  // The piston does nearly the same work on both: the difference comes from the first
  // shell at the piston, and halves with dx (measured 4.6 % at 0.5 mm, 2.1 % at 0.25 mm);
  // bound 8 % at this resolution.
  EXPECT_NEAR(w2 / w1, 1.0, 0.08);
}

}  // namespace
}  // namespace undex
