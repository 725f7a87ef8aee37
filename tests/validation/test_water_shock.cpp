// A planar piston driven into Mie–Grüneisen water: exact U_s = c0 + s u_p, p = ρ0 U_s u_p,
// ρ = ρ0 U_s/(U_s − u_p) (the EOS's reference Hugoniot), and the piston's work closes
// the energy balance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "support/run_case.hpp"

namespace undex {
namespace {

using testing::loadCase;
using testing::runToEnd;

struct ShockMeasure {
  double pressure, density, velocity;  ///< plateau means between piston and front
  double front;                         ///< where p falls through half the plateau
};

ShockMeasure measureShock(const Simulation<1>& sim, double pistonX) {
  const auto& P = sim.particles();
  std::vector<std::size_t> idx(P.nReal);
  for (std::size_t i = 0; i < P.nReal; ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return P.x[0][a] < P.x[0][b]; });
  double pMax = 0.0;
  for (const auto i : idx) pMax = std::max(pMax, P.p[i]);
  ShockMeasure m{0, 0, 0, 0};
  for (auto it = idx.rbegin(); it != idx.rend(); ++it)
    if (P.p[*it] > 0.5 * pMax) {
      m.front = P.x[0][*it];
      break;
    }
  // Plateau: the middle 60 % between the piston and the front, clear of both.
  const double a = pistonX + 0.2 * (m.front - pistonX), b = pistonX + 0.8 * (m.front - pistonX);
  std::size_t n = 0;
  for (const auto i : idx)
    if (P.x[0][i] > a && P.x[0][i] < b) {
      m.pressure += P.p[i];
      m.density += P.rho[i];
      m.velocity += P.v[0][i];
      ++n;
    }
  m.pressure /= static_cast<double>(n);
  m.density /= static_cast<double>(n);
  m.velocity /= static_cast<double>(n);
  return m;
}

struct WaterShockCase {
  double up;
  const char* formulation;
};

void PrintTo(const WaterShockCase& c, std::ostream* os) { *os << "u_p = " << c.up << " m/s, " << c.formulation; }

class WaterShock : public ::testing::TestWithParam<WaterShockCase> {};

TEST_P(WaterShock, PlateauFrontAndEnergyBalance) {
  const auto [up, formulation] = GetParam();
  // dx = 0.2 mm: 250 particles, a coarse version of the validation run (0.1 mm).
  const CaseSpec c = loadCase("water_shock.toml", {fmt::format("boundaries.xmin.velocity={}", up),
                                                   "particles.dx=2e-4",
                                                   fmt::format("solver.formulation=\"{}\"", formulation)});
  const MieGruneisen water = std::get<MieGruneisen>(c.materials[0].eos);
  Simulation<1> sim(c);
  const auto start = sim.conservation();
  runToEnd(sim);
  const double t = sim.time();
  const double us = water.c0 + water.s * up;
  const double pExact = water.rho0 * us * up, rhoExact = water.rho0 * us / (us - up);
  const double frontExact = us * t;
  const ShockMeasure m = measureShock(sim, up * t);
  const auto end = sim.conservation();
  const double work = sim.boundaryWork();
  const double workExact = water.rho0 * us * up * up * t;  // p u_p t per unit area
  const double balance = (end.energy() - start.energy() - work) / work;
  std::cout << fmt::format(
      "[water shock {} u_p={}] p = {:.4e} (exact {:.4e}, {:+.2f} %), rho = {:.2f} (exact {:.2f}), "
      "v = {:.1f}, front = {:.3f} mm (exact {:.3f}), piston work = {:.4e} (exact {:.4e}), "
      "energy balance error = {:.2e}\n",
      formulation, up, m.pressure, pExact, 100 * (m.pressure / pExact - 1), m.density, rhoExact, m.velocity,
      1e3 * m.front, 1e3 * frontExact, work, workExact, balance);
  const bool conservative = std::string(formulation) == "conservative";
  // The conservative form satisfies the jump conditions: its plateau must reach the exact
  // state (bound 1 % in p, 0.2 % in ρ; measured within 0.25 % and 0.06 %). The MLS form is
  // not conservative: it loses energy in the shock, the more the stronger the shock
  // (measured balance errors 0.7 %, 3.5 %, 8.8 % at 200, 500, 1000 m/s) and its plateau
  // pressure is low by about half that (measured −0.5 %, −1.7 %, −4.0 %); its bounds are
  // set from those figures (p 5 %, ρ 1 %, balance 10 %) to guard against regressions.
  const double pTol = conservative ? 0.01 : 0.05, rhoTol = conservative ? 0.002 : 0.01;
  EXPECT_NEAR(m.pressure / pExact, 1.0, pTol);
  EXPECT_NEAR(m.density / rhoExact, 1.0, rhoTol);
  EXPECT_NEAR(m.velocity / up, 1.0, 0.01);
  // Front within 4 spacings (the smeared shock is 3–4 h wide and starts a few spacings
  // late off the impulsively started piston; measured −3 to +1 spacing).
  EXPECT_NEAR(m.front, frontExact, 4 * 2e-4);
  // The piston's work (the mirror particles' rate of work, integrated) against p u_p t:
  // within 3 % conservative (the front lags by up to 3 spacings of 160, measured −1.7 %),
  // 10 % MLS (measured −8.7 % at 1000 m/s); and the balance E − E0 − W closes to the time
  // error in the conservative form (bound 1e-3, measured 5e-5) and to the formulation
  // error in the MLS form (bound 10 %).
  EXPECT_NEAR(work / workExact, 1.0, conservative ? 0.03 : 0.10);
  EXPECT_LT(std::fabs(balance), conservative ? 1e-3 : 0.10);
}

INSTANTIATE_TEST_SUITE_P(Piston, WaterShock,
                         ::testing::Values(WaterShockCase{200, "mls"}, WaterShockCase{500, "mls"},
                                           WaterShockCase{1000, "mls"}, WaterShockCase{200, "conservative"},
                                           WaterShockCase{500, "conservative"}, WaterShockCase{1000, "conservative"}),
                         [](const auto& param) {
                           return fmt::format("up{}_{}", static_cast<int>(param.param.up), param.param.formulation);
                         });

}  // namespace
}  // namespace undex
