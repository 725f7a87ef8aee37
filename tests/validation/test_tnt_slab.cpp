// The paper's 1D TNT slab (its Figs. 3-4): detonation speed, peak pressure against P_CJ
// with resolution, the exact Taylor wave behind the front, the reflected shock at the far
// wall, the burn fraction, and the energy of the detonation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "../../validation/exact/reflected_shock.hpp"
#include "../../validation/exact/taylor_wave.hpp"
#include "support/run_case.hpp"

namespace undex {
namespace {

using testing::loadCase;

struct SlabMeasure {
  int n = 0;
  double speed = 0.0;         ///< front speed fitted over 4-12 µs [m/s]
  double peak12 = 0.0;        ///< peak pressure at 12 µs [Pa]
  double taylorL1 = 0.0;      ///< mean |p − p_Taylor| / P_CJ at 12 µs
  double wallPeak = 0.0;      ///< largest pressure at the right wall, 14-16 µs [Pa]
  double burnMinIncrease = 0.0;  ///< smallest change of any particle's F between snapshots
  bool burnInRange = true;
  bool burntBehindFront = true;
  double energyError = 0.0;   ///< (E_end − E_0 − W) / E_0 (E includes the chemical e0)
  double released = 0.0, gained = 0.0;  ///< Σ m F e0 and E_flow = E − Σ m (1 − F) e0, at the end
};

SlabMeasure runSlab(int n, const char* formulation) {
  const CaseSpec c = loadCase("tnt_slab.toml", {fmt::format("particles.dx={}", 0.1 / n),
                                                fmt::format("solver.formulation=\"{}\"", formulation)});
  Simulation<1> sim(c);
  const Jwl tnt = std::get<Jwl>(c.materials[0].eos);
  const exact::TaylorWave taylor(tnt);
  const double pcj = sim.explosives()[0].cj.p;
  SlabMeasure m;
  m.n = n;
  const double e0 = sim.conservation().energy();
  std::vector<double> lastBurn(sim.particles().nReal, 0.0);  ///< in id order
  m.burnMinIncrease = 1.0;
  std::vector<std::pair<double, double>> fronts;
  auto& P = sim.particles();
  for (int k = 1; k <= 7; ++k) {
    const double t = 2e-6 * k;
    while (sim.time() < t) sim.step(t);
    double front = 0.0, peak = 0.0;
    const auto byId = orderById(P);
    for (std::size_t r = 0; r < byId.size(); ++r) {
      const std::size_t i = byId[r];
      if (P.p[i] > 0.5 * pcj) front = std::max(front, P.x[0][i]);
      peak = std::max(peak, P.p[i]);
      m.burnMinIncrease = std::min(m.burnMinIncrease, P.burn[i] - lastBurn[r]);
      lastBurn[r] = P.burn[i];
      m.burnInRange = m.burnInRange && P.burn[i] >= 0.0 && P.burn[i] <= 1.0;
    }
    if (k >= 2 && k <= 6) fronts.emplace_back(t, front);
    if (k == 6) {
      m.peak12 = peak;
      double l1 = 0.0;
      for (std::size_t i = 0; i < P.nReal; ++i) {
        l1 += std::fabs(P.p[i] - taylor.state(P.x[0][i], t).p);
        if (P.x[0][i] < front - 5 * P.h[i]) m.burntBehindFront = m.burntBehindFront && P.burn[i] == 1.0;
      }
      m.taylorL1 = l1 / static_cast<double>(P.nReal) / pcj;
    }
  }
  m.speed = testing::leastSquaresSlope(fronts);
  // The reflection: the largest pressure the particle at the far wall sees, 14-16 µs.
  while (sim.time() < 16e-6) {
    sim.step(16e-6);
    std::size_t last = 0;
    for (std::size_t i = 0; i < P.nReal; ++i)
      if (P.x[0][i] > P.x[0][last]) last = i;
    if (sim.time() > 14e-6) m.wallPeak = std::max(m.wallPeak, P.p[last]);
  }

  while (sim.time() < c.time.end) sim.step(c.time.end);
  const auto end = sim.conservation();
  m.energyError = (end.energy() - e0 - sim.boundaryWork()) / e0;
  m.released = sim.chemicalEnergyReleased();
  double unburnt = 0.0;
  for (std::size_t i = 0; i < P.nReal; ++i) unburnt += P.m[i] * (1.0 - P.burn[i]) * tnt.e0;
  m.gained = end.energy() - unburnt;
  return m;
}

const std::map<std::string, std::vector<SlabMeasure>>& results() {
  static const auto r = [] {
    std::map<std::string, std::vector<SlabMeasure>> out;
    for (const int n : {100, 200, 500, 1000}) out["mls"].push_back(runSlab(n, "mls"));
    for (const int n : {200, 1000}) out["conservative"].push_back(runSlab(n, "conservative"));
    for (const int n : {200, 500, 1000}) out["mls_conservative"].push_back(runSlab(n, "mls_conservative"));
    const Jwl tnt = Jwl::tnt();
    const CjState cj = chapmanJouguet(tnt);
    const auto refl = exact::reflectedShock(tnt, cj);
    std::cout << fmt::format("[tnt] C-J: D = {:.1f} m/s, P = {:.3f} GPa; exact reflected shock {:.2f} GPa\n", cj.D,
                             cj.p * 1e-9, refl.p * 1e-9);
    for (const auto& [f, v] : out)
      for (const auto& m : v)
        std::cout << fmt::format(
            "[tnt {} N={}] front speed {:.1f} m/s ({:+.2f} %), peak(12 µs) {:.3f} P_CJ, Taylor L1 {:.4f} P_CJ, "
            "wall peak {:.2f} GPa ({:.3f} of exact reflected), energy error {:.2e}, released {:.4e}, gained "
            "{:.4e}\n",
            f, m.n, m.speed, 100 * (m.speed / cj.D - 1), m.peak12 / cj.p, m.taylorL1, m.wallPeak * 1e-9,
            m.wallPeak / refl.p, m.energyError, m.released, m.gained);
    return out;
  }();
  return r;
}

// The hydrodynamic front (where p passes P_CJ/2) must move at D: the programmed burn
// lights particles at D and the volume burn follows the compression the shock brings.
// Conservative form: bound 1 % (measured +0.07 % at N = 200 and 1000). The MLS form gains
// 1.0–1.4 % of the energy across the burn front (it is not conservative), which
// overdrives its detonation: measured +1.5 to +1.8 % at N = 200–1000, not converging with
// N; bound 2.5 %, to catch a regression. The programmed burn alone (which would pin the
// front to D) goes unstable in the MLS form (time-step collapse at 2.2 µs, N = 1000).
// Conservative MLS form: the error falls with N (measured +1.05, +0.55, +0.10 % at N =
// 200, 500, 1000); bound 1 % from N = 500: at N = 200 the peak still rises over the fit
// window (0.75 → 0.86 P_CJ from 4 to 12 µs), which carries the P_CJ/2 point forward.
TEST(TntSlab, FrontMovesAtTheDetonationSpeed) {
  const double d = chapmanJouguet(Jwl::tnt()).D;
  for (const auto& [f, v] : results())
    for (const auto& m : v) {
      if (f == "mls_conservative") {
        if (m.n >= 500) {
          EXPECT_NEAR(m.speed / d, 1.0, 0.01) << f << " N=" << m.n;
        }
      } else if (m.n >= 200) {
        EXPECT_NEAR(m.speed / d, 1.0, f == "conservative" ? 0.01 : 0.025) << f << " N=" << m.n;
      }
    }
  const auto& mc = results().at("mls_conservative");
  for (std::size_t k = 1; k < mc.size(); ++k)
    EXPECT_LT(std::fabs(mc[k].speed / d - 1.0), std::fabs(mc[k - 1].speed / d - 1.0)) << mc[k].n;
}

// The peak approaches P_CJ with resolution (the paper's Fig. 4): in the MLS form it rises
// with N and at N = 1000 lies within 3 % of P_CJ (measured 0.82, 0.92, 1.003, 1.005 P_CJ
// at N = 100, 200, 500, 1000). In the conservative form the artificial viscosity carries
// part of the front's stress, so p itself peaks low (measured 0.80 and 0.81 P_CJ at N =
// 200 and 1000: p + q reaches P_CJ, p does not); bound: within 25 % of P_CJ and rising.
// Conservative MLS form: rising and converging (measured 0.858, 0.918, 0.946 P_CJ at N =
// 200, 500, 1000; 0.965 and 0.977 at 2000 and 4000 in make validate, a gap falling as
// N^−0.6): the gap to P_CJ at N = 1000 at most half that at N = 200, and within 10 %.
TEST(TntSlab, PeakPressureApproachesCjWithResolution) {
  const double pcj = chapmanJouguet(Jwl::tnt()).p;
  const auto& mls = results().at("mls");
  for (std::size_t k = 1; k < mls.size(); ++k) EXPECT_GE(mls[k].peak12, 0.99 * mls[k - 1].peak12) << mls[k].n;
  EXPECT_NEAR(mls.back().peak12 / pcj, 1.0, 0.03);
  const auto& cons = results().at("conservative");
  EXPECT_GE(cons.back().peak12, cons.front().peak12);
  EXPECT_NEAR(cons.back().peak12 / pcj, 1.0, 0.25);
  const auto& mc = results().at("mls_conservative");
  for (std::size_t k = 1; k < mc.size(); ++k) EXPECT_GT(mc[k].peak12, mc[k - 1].peak12) << mc[k].n;
  EXPECT_LT(1.0 - mc.back().peak12 / pcj, 0.5 * (1.0 - mc.front().peak12 / pcj));
  EXPECT_NEAR(mc.back().peak12 / pcj, 1.0, 0.10);
}

// Behind the front, the exact Taylor wave of the JWL C-J isentrope. The L1 error (mean
// |p − p_exact| / P_CJ over the slab at 12 µs) comes from the smeared front, a band of a
// few h where the exact p jumps by P_CJ, and falls with N in the conservative form
// (measured 0.026 → 0.015 from N = 200 to 1000). In the MLS form the overdriven front
// sits ahead of the exact one by a distance that grows with time, not with 1/N (measured
// 0.033, 0.024, 0.019, 0.022 at N = 100, 200, 500, 1000). Bounds: 2 % conservative at
// N = 1000 and falling; MLS 3 % from N = 200 on. Conservative MLS form: the same bound
// as the conservative form, falling (measured 0.021, 0.011, 0.007 at N = 200, 500, 1000).
TEST(TntSlab, ProfileFollowsTheTaylorWave) {
  const auto& mls = results().at("mls");
  for (std::size_t k = 1; k < mls.size(); ++k) EXPECT_LT(mls[k].taylorL1, 0.03) << mls[k].n;
  const auto& cons = results().at("conservative");
  EXPECT_LT(cons.back().taylorL1, cons.front().taylorL1);
  EXPECT_LT(cons.back().taylorL1, 0.02);
  const auto& mc = results().at("mls_conservative");
  for (std::size_t k = 1; k < mc.size(); ++k) EXPECT_LT(mc[k].taylorL1, mc[k - 1].taylorL1) << mc[k].n;
  EXPECT_LT(mc.back().taylorL1, 0.02);
}

// At the far wall the detonation reflects as a shock; at the instant of reflection its
// pressure is the exact value from the C-J state (validation/exact/reflected_shock.hpp),
// and the Taylor wave behind weakens it at once. The particle at the wall samples the
// smeared peak. MLS: within 5 % at N = 1000 (measured 0.75, 0.88, 0.99, 1.005 of the
// exact 47.6 GPa at N = 100, 200, 500, 1000). Conservative: as at the detonation front,
// the viscosity carries part of the stress and p peaks low (measured 0.71 and 0.74);
// bound 35 %, and rising with N. Conservative MLS form: the front arrives 5 % low at
// N = 1000 and the wall particle samples the reflection's smeared peak (measured 0.79,
// 0.87, 0.91 of the exact at N = 200, 500, 1000; 0.96 at 4000): bound 15 % at N = 1000,
// rising with N.
TEST(TntSlab, ReflectedShockAtTheFarWall) {
  const Jwl tnt = Jwl::tnt();
  const double exactP = exact::reflectedShock(tnt, chapmanJouguet(tnt)).p;
  EXPECT_NEAR(results().at("mls").back().wallPeak / exactP, 1.0, 0.05);
  const auto& cons = results().at("conservative");
  EXPECT_NEAR(cons.back().wallPeak / exactP, 1.0, 0.35);
  EXPECT_GE(cons.back().wallPeak, cons.front().wallPeak);
  const auto& mc = results().at("mls_conservative");
  for (std::size_t k = 1; k < mc.size(); ++k) EXPECT_GT(mc[k].wallPeak, mc[k - 1].wallPeak) << mc[k].n;
  EXPECT_NEAR(mc.back().wallPeak / exactP, 1.0, 0.15);
}

TEST(TntSlab, BurnFractionIsMonotoneAndCompleteBehindTheFront) {
  for (const auto& [f, v] : results())
    for (const auto& m : v) {
      EXPECT_TRUE(m.burnInRange) << f << " N=" << m.n;
      EXPECT_GE(m.burnMinIncrease, 0.0) << f << " N=" << m.n;
      EXPECT_TRUE(m.burntBehindFront) << f << " N=" << m.n;
    }
}

// The chemical energy e0 is part of e from the start, so the released energy Σ m F e0
// equals what the flow gained exactly when Σ m (e + v²/2) is conserved. Both conservative
// forms: bound 1e-3 (time integration across the burn front; measured 1e-5); MLS: its
// formulation error at this strong shock, bound 5 %.
TEST(TntSlab, ChemicalEnergyReleasedEqualsEnergyGained) {
  for (const auto& [f, v] : results()) {
    const double tol = f == "mls" ? 0.05 : 1e-3;
    for (const auto& m : v) {
      EXPECT_LT(std::fabs(m.energyError), tol) << f << " N=" << m.n;
      EXPECT_NEAR(m.gained / m.released, 1.0, tol) << f << " N=" << m.n;
    }
  }
}

}  // namespace
}  // namespace undex
