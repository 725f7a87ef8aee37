// A Simulation owns everything a run needs and advances it one leap-frog step at a time.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "boundary/mirror_walls.hpp"
#include "boundary/radial_piston.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "diagnostics/conservation.hpp"
#include "eos/eos.hpp"
#include "integrate/leapfrog.hpp"
#include "integrate/timestep.hpp"
#include "io/case.hpp"
#include "kernel/cubic_spline.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/rhs_conservative.hpp"
#include "physics/rhs_mls.hpp"
#include "sim/explosives.hpp"
#include "sim/initial_conditions.hpp"

namespace undex {

/// Cumulative counters of a run, for the summary.
struct RunCounters {
  long steps = 0;
  std::size_t pairs = 0;          ///< neighbour pairs evaluated, all steps
  std::size_t fallbacks = 0;      ///< particle-steps that used the kernel-gradient fallback
  std::size_t wallCrossings = 0;  ///< real particles put back across a wall
};

/// One time step, as data (DESIGN §3): real particles → mirror particles → neighbour
/// lists → one gather pass → ρ̇, v̇, ė, ḣ → kick/drift → boundaries → checks.
template <int D>
class Simulation {
 public:
  explicit Simulation(const CaseSpec& c) : case_(c), t_(c.time.start) {
    if (dimension(c.geometry.type) != D)
      throw std::logic_error("Simulation<D> built for a case of another dimension");
    alpha_ = radialIndex(c.geometry.type);
    for (const auto& m : c.materials) {
      eos_.push_back(m.eos);
      opt_.viscosity.alpha.push_back(m.viscosity.alpha);
      opt_.viscosity.beta.push_back(m.viscosity.beta);
      opt_.viscosity.eta.push_back(m.viscosity.eta);
    }
    opt_.alpha = alpha_;
    explosives_ = resolveExplosives(c);
    burnOf_.assign(c.materials.size(), -1);
    burnSpeed_.assign(c.materials.size(), 0.0);
    for (std::size_t k = 0; k < explosives_.size(); ++k) {
      burnOf_[static_cast<std::size_t>(explosives_[k].material)] = static_cast<int>(k);
      burnSpeed_[static_cast<std::size_t>(explosives_[k].material)] = explosives_[k].burn.velocity;
    }
    opt_.conditionLimit = c.solver.mlsConditionLimit;
    limits_ = TimeStepLimits{c.time.cfl, c.time.accelFactor};

    std::vector<MirrorPlane> planes;
    for (int k = 0; k < D; ++k)
      for (int side = 0; side < 2; ++side) {
        const BoundarySpec& b = c.boundaries[k][side];
        if (b.kind == BoundaryKind::Open) continue;
        MirrorPlane w;
        w.axis = k;
        w.side = side;
        w.position = w.position0 = side == 0 ? c.geometry.min[k] : c.geometry.max[k];
        w.time0 = c.time.start;
        if (b.kind == BoundaryKind::Piston) {
          w.program = b.velocity;
          w.velocity = b.velocity.at(c.time.start);
        }
        planes.push_back(w);
      }
    walls_ = MirrorWalls<D>(std::move(planes));
    const double reach0 = CubicSpline<D>::kSupport * c.particles.hFactor * c.particles.dx;
    if (c.radialPiston) {
      const auto& rp = *c.radialPiston;
      if (rp.radius < reach0)
        throw CaseError(c.source, 0, "boundaries.radial_piston.radius",
                        fmt::format("must be at least the kernel support 2 h0 = {:g} m, got {:g} m (mirrors "
                                    "would fold through the centre)",
                                    reach0, rp.radius));
      Vec<D> centre;
      for (int k = 0; k < D; ++k) centre[k] = rp.center[k];
      piston_.emplace(centre, rp.radius, c.time.start, rp.velocity);
    }

    P_ = makeParticles<D>(c, eos_, [this](const Vec<D>& x) { return !piston_ || !piston_->inside(x); });
    lightExplosives();
    sortByCell();
    updateEos();
    evaluate();
    dtFirst_ = stableTimeStep(P_, opt_.viscosity, limits_, burnSpeed_);
    checkState("initial state");
  }

  double time() const { return t_; }
  const Particles<D>& particles() const { return P_; }
  const RunCounters& counters() const { return counters_; }
  double firstTimeStep() const { return dtFirst_; }
  double lastTimeStep() const { return dtLast_; }
  ConservationSums<D> conservation() const { return conservationSums(P_); }
  /// Work done on the fluid by the boundaries since the start [J] (per unit area in 1D
  /// planar, per unit length in 2D Cartesian); E(t) − E(0) − boundaryWork() measures the
  /// formulation's energy error.
  double boundaryWork() const { return boundaryWork_; }
  const CaseSpec& spec() const { return case_; }
  const std::vector<ExplosiveInfo>& explosives() const { return explosives_; }
  /// Chemical energy released so far, Σ m F e0 over the explosives [J] (per unit area in
  /// 1D planar, per unit length in 2D Cartesian).
  double chemicalEnergyReleased() const {
    double s = 0.0;
    for (std::size_t i = 0; i < P_.nReal; ++i) {
      const int b = burnOf_[static_cast<std::size_t>(P_.mat[i])];
      if (b >= 0) s += P_.m[i] * P_.burn[i] * std::get<Jwl>(eos_[static_cast<std::size_t>(P_.mat[i])]).e0;
    }
    return s;
  }

  /// Advance one step toward tTarget (never past it); returns the step taken.
  /// Throws InstabilityError when the state goes bad or the step collapses.
  double step(double tTarget) {
    double dt = stableTimeStep(P_, opt_.viscosity, limits_, burnSpeed_);
    if (case_.time.dtMax > 0.0) dt = std::min(dt, case_.time.dtMax);
    if (!(dt >= case_.time.dtCollapse * dtFirst_))
      throw InstabilityError(fmt::format("time step collapsed to {:.3e} s at t = {:.6e} s, step {} "
                                         "(first step {:.3e} s, limit time.dt_collapse = {:g})",
                                         dt, t_, counters_.steps, dtFirst_, case_.time.dtCollapse));
    bool reaches = false;
    if (t_ + dt >= tTarget) {
      dt = tTarget - t_;
      reaches = true;
    }
    if ((counters_.steps + 1) % kSortInterval == 0) sortByCell();
    integrator_.kickDrift(P_, dt);
    const double tNew = reaches ? tTarget : t_ + dt;
    walls_.setTime(tNew);
    if (piston_) {
      piston_->setTime(tNew);
      counters_.wallCrossings += piston_->reflectCrossings(P_);
    }
    counters_.wallCrossings += walls_.reflectCrossings(P_);
    updateBurn(tNew);
    updateEos();
    const double powerBefore = boundaryPower_;
    evaluate();
    boundaryWork_ += 0.5 * dt * (powerBefore + boundaryPower_);
    integrator_.finalKick(P_, dt);
    updateEos();
    t_ = tNew;
    ++counters_.steps;
    dtLast_ = dt;
    checkState("after the step");
    return dt;
  }

 private:
  static constexpr long kSortInterval = 16;  ///< steps between re-sorts by cell

  /// p and c of the real particles from their EOS; a burning explosive has p = F p_JWL
  /// (and the products' sound speed, an upper bound that keeps dt safe).
  void updateEos() {
    const auto n = static_cast<long>(P_.nReal);
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
    for (long li = 0; li < n; ++li) {
      const auto i = static_cast<std::size_t>(li);
      const Eos& eos = eos_[static_cast<std::size_t>(P_.mat[i])];
      P_.p[i] = P_.burn[i] * pressure(eos, P_.rho[i], P_.e[i]);
      P_.c[i] = soundSpeed(eos, P_.rho[i], P_.e[i]);
    }
  }

  /// Lighting times and initial burn fractions: 0 for explosives, 1 for inert matter.
  void lightExplosives() {
    for (std::size_t i = 0; i < P_.nReal; ++i) {
      const int b = burnOf_[static_cast<std::size_t>(P_.mat[i])];
      if (b < 0) {
        P_.burn[i] = 1.0;
        P_.tLight[i] = 0.0;
        continue;
      }
      const auto& mat = case_.materials[static_cast<std::size_t>(P_.mat[i])];
      double x[D];
      for (int k = 0; k < D; ++k) x[k] = P_.x[k][i];
      P_.tLight[i] = lightingTime(*mat.detonation, explosives_[static_cast<std::size_t>(b)].burn.velocity, x, D);
      P_.burn[i] = burnFraction(explosives_[static_cast<std::size_t>(b)].burn, t_, P_.tLight[i], P_.h[i], P_.rho[i], 0.0);
    }
  }

  /// Advance the burn fractions to time t (DESIGN §2: F never decreases).
  void updateBurn(double t) {
    if (explosives_.empty()) return;
    const auto n = static_cast<long>(P_.nReal);
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
    for (long li = 0; li < n; ++li) {
      const auto i = static_cast<std::size_t>(li);
      if (P_.burn[i] >= 1.0) continue;
      const int b = burnOf_[static_cast<std::size_t>(P_.mat[i])];
      P_.burn[i] = burnFraction(explosives_[static_cast<std::size_t>(b)].burn, t, P_.tLight[i], P_.h[i], P_.rho[i],
                                P_.burn[i]);
    }
  }

  double maxSmoothingLength() const {
    double hMax = 0.0;
    for (std::size_t i = 0; i < P_.nReal; ++i) hMax = std::max(hMax, P_.h[i]);
    return hMax;
  }

  /// Mirror particles, neighbour structure and right-hand side at the current state.
  void evaluate() {
    const double reach = CubicSpline<D>::kSupport * maxSmoothingLength();
    P_.resizeState(P_.nReal);
    if (piston_) piston_->build(P_, reach);
    walls_.build(P_, reach);
    cells_.build(P_.x, P_.size(), reach);
    const RhsStats st = case_.solver.formulation == Formulation::Mls ? computeRhsMls(P_, cells_, opt_)
                                                                     : computeRhsConservative(P_, cells_, opt_);
    counters_.pairs += st.pairs;
    counters_.fallbacks += st.fallbacks;
    boundaryPower_ = 0.0;
    for (std::size_t i = 0; i < P_.nReal; ++i) boundaryPower_ += P_.boundaryPower[i];
  }

  /// Re-order the real particles by cell so that neighbours sit close in memory.
  void sortByCell() {
    const std::size_t n = P_.nReal;
    P_.resizeState(n);
    cells_.build(P_.x, n, CubicSpline<D>::kSupport * maxSmoothingLength());
    const auto order = cells_.order();
    auto permute = [&](auto& vec) {
      using T = typename std::decay_t<decltype(vec)>::value_type;
      std::vector<T> tmp(n);
      for (std::size_t s = 0; s < n; ++s) tmp[s] = vec[order[s]];
      std::copy(tmp.begin(), tmp.end(), vec.begin());
    };
    for (int k = 0; k < D; ++k) {
      permute(P_.x[k]);
      permute(P_.v[k]);
      permute(P_.a[k]);
    }
    permute(P_.m);
    permute(P_.rho);
    permute(P_.e);
    permute(P_.h);
    permute(P_.p);
    permute(P_.c);
    permute(P_.mat);
    permute(P_.id);
    permute(P_.burn);
    permute(P_.tLight);
    permute(P_.drho);
    permute(P_.de);
    permute(P_.dh);
    permute(P_.maxMu);
    permute(P_.boundaryPower);
    permute(P_.fallback);
  }

  /// Stop with a diagnostic on NaN, non-positive density or smoothing length.
  void checkState(const char* when) const {
    for (std::size_t i = 0; i < P_.nReal; ++i) {
      bool ok = std::isfinite(P_.rho[i]) && P_.rho[i] > 0.0 && std::isfinite(P_.e[i]) &&
                std::isfinite(P_.h[i]) && P_.h[i] > 0.0 && std::isfinite(P_.p[i]);
      for (int k = 0; k < D; ++k) ok = ok && std::isfinite(P_.x[k][i]) && std::isfinite(P_.v[k][i]);
      if (ok) continue;
      std::string pos;
      for (int k = 0; k < D; ++k) pos += fmt::format("{}{:.6g}", k ? ", " : "", P_.x[k][i]);
      throw InstabilityError(fmt::format(
          "unstable {} at t = {:.6e} s, step {}: particle {} (material '{}') at ({}) has rho = {:.4g}, "
          "e = {:.4g}, p = {:.4g}, h = {:.4g}",
          when, t_, counters_.steps, P_.id[i], case_.materials[P_.mat[i]].name, pos, P_.rho[i], P_.e[i],
          P_.p[i], P_.h[i]));
    }
  }

  CaseSpec case_;
  double t_ = 0.0;
  int alpha_ = 0;
  std::vector<Eos> eos_;
  std::vector<ExplosiveInfo> explosives_;
  std::vector<int> burnOf_;         ///< per material: index into explosives_, or −1
  std::vector<double> burnSpeed_;   ///< per material: D for explosives, 0 otherwise
  RhsOptions opt_;
  TimeStepLimits limits_;
  MirrorWalls<D> walls_;
  std::optional<RadialPiston<D>> piston_;
  double boundaryPower_ = 0.0, boundaryWork_ = 0.0;
  Particles<D> P_;
  CellList<D> cells_;
  LeapFrog<D> integrator_;
  RunCounters counters_;
  double dtFirst_ = 0.0, dtLast_ = 0.0;
};

}  // namespace undex
