// The paper's SEP charge in water (its Figs. 5-6), coarse (dx = 1 mm) and short (to 16 µs):
// the detonation runs at D, the interface particles keep water out of the gas, the water
// shock at the charge surface stays below the planar impedance-matching bound, and the
// cut-out boundary is never reached by the shock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "../../validation/exact/impedance_match.hpp"
#include "diagnostics/explosion_diagnostics.hpp"
#include "support/run_case.hpp"

namespace undex {
namespace {

using testing::loadCase;

TEST(SepCylinder, DetonationInterfaceSurfacePressureAndCutout) {
  const double tEnd = 16e-6;
  const CaseSpec c = loadCase("sep_cylinder.toml", {fmt::format("time.end={}", tEnd)});
  Simulation<2> sim(c);
  MaterialClasses cls;
  int water = -1, sep = -1;
  for (std::size_t k = 0; k < c.materials.size(); ++k) {
    cls.explosive.push_back(c.materials[k].detonation.has_value());
    (c.materials[k].detonation ? sep : water) = static_cast<int>(k);
  }
  const auto& P = sim.particles();
  const double r0 = c.regions[1].boxMax[0], dx = c.particles.dx;
  // Initial positions by id, and which water particles form the outer half of the
  // cut-out's margin (reached by a signal at the cut-out speed only after the end time plus
  // half the margin). The smeared front (a few h) may eat into the margin's inner half;
  // nothing may reach its outer half.
  std::vector<std::array<double, 2>> x0(P.nReal);
  std::vector<bool> band(P.nReal, false);
  for (std::size_t i = 0; i < P.nReal; ++i) {
    x0[static_cast<std::size_t>(P.id[i])] = {P.x[0][i], P.x[1][i]};
    if (P.mat[i] != water) continue;
    double tReach = INFINITY;
    for (std::size_t j = 0; j < P.nReal; ++j)
      if (P.mat[j] == sep)
        tReach = std::min(tReach,
                          P.tLight[j] + std::hypot(P.x[0][i] - P.x[0][j], P.x[1][i] - P.x[1][j]) / c.cutout.speed);
    band[static_cast<std::size_t>(P.id[i])] = tReach > tEnd + 0.5 * c.cutout.margin / c.cutout.speed;
  }
  std::vector<std::pair<double, double>> fronts;
  for (double t = 4e-6; t <= tEnd + 1e-12; t += 4e-6) {
    while (sim.time() < t) sim.step(t);
    fronts.emplace_back(sim.time(), detonationFront(P, cls));
  }
  const double speed = testing::leastSquaresSlope(fronts);
  const double d = sim.explosives()[0].burn.velocity;

  const MixingCounts mix = mixing(P, sim.cells(), cls, sim.interfaceLayer(), true);
  std::size_t gas = 0;
  for (std::size_t i = 0; i < P.nReal; ++i) gas += P.mat[i] == sep ? 1 : 0;

  // The water's peak pressure at the charge surface, away from the lit end.
  const auto& env = sim.envelope();
  double surface = 0.0, bandPeak = 0.0;
  const auto byId = orderById(P);
  for (std::size_t id = 0; id < env.size(); ++id) {
    if (P.mat[byId[id]] != water) continue;
    const auto& [r, z] = x0[id];
    if (r > r0 && r < r0 + 2 * dx && z > 0.03 && z < 0.09) surface = std::max(surface, env[id].p);
    if (band[id]) bandPeak = std::max(bandPeak, env[id].p);
  }
  const auto im = exact::impedanceMatch(std::get<Jwl>(c.materials[static_cast<std::size_t>(sep)].eos),
                                        std::get<MieGruneisen>(c.materials[static_cast<std::size_t>(water)].eos));
  std::cout << fmt::format(
      "[sep] {} particles ({} cut out), {} interface markers; detonation front {:.1f} m/s (D = {:.1f}); "
      "mixed water {}, mixed gas {} of {}, gaps {}; surface peak {:.3f} GPa, impedance-match bound {:.3f} GPa; "
      "cut-out band peak {:.3g} Pa; energy change {:.3e} J, boundary work {:.3e} J, released {:.3e} J\n",
      P.nReal, sim.cutCount(), sim.interfaceLayer().size(), speed, d, mix.mixedWater, mix.mixedGas, gas, mix.gaps,
      surface * 1e-9, im.p * 1e-9, bandPeak, sim.conservation().energy() - 0.0, sim.boundaryWork(),
      sim.chemicalEnergyReleased());
  // The burn front follows the lighting times (programmed at D) unless the volume burn
  // runs ahead of it: bound 2 % (measured within 0.1 %).
  EXPECT_NEAR(speed / d, 1.0, 0.02);
  // With the interface particles no water particle is inside the gas region; a few gas
  // particles sit on the boundary itself, just outside the polygon through the markers,
  // where the expanding end cap stretches the markers apart (measured 9 of 1250 at 36 µs,
  // against 20 gas and 2 water without the markers); bound: 2 % of the gas.
  EXPECT_EQ(mix.mixedWater, 0u);
  EXPECT_LT(static_cast<double>(mix.mixedGas), 0.02 * static_cast<double>(gas));
  // The oblique, grazing detonation drives a weaker shock than a head-on planar one:
  // below the impedance-matching bound (11.7 GPa), and still a strong shock: above a tenth
  // of it (measured 0.27 of it at dx = 1 mm, where the peak is smeared over 2 h).
  EXPECT_LT(surface, im.p);
  EXPECT_GT(surface, im.p / 10.0);
  // Nothing strong reaches the edge of the kept water, so nothing strong can reflect from
  // it: the outer half of the margin sees less than 1 % of the surface peak (it sees the
  // smeared foot of the front, measured 0.09 %, 2.8 MPa).
  EXPECT_LT(bandPeak, 0.01 * surface);
}

}  // namespace
}  // namespace undex
