// The member functions of Simulation<D> (sim/simulation.hpp). Included by
// sim/simulation.cpp only, which instantiates them for D = 1, 2, 3: every other translation
// unit sees the declarations and links against those.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <omp.h>

#include "boundary/interface_layer.hpp"
#include "boundary/mirror_walls.hpp"
#include "boundary/radial_piston.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/parallel_errors.hpp"
#include "core/particles.hpp"
#include "diagnostics/conservation.hpp"
#include "eos/eos.hpp"
#include "integrate/block_steps.hpp"
#include "integrate/rung_census.hpp"
#include "integrate/leapfrog.hpp"
#include "integrate/timestep.hpp"
#include "io/case.hpp"
#include "kernel/cubic_spline.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/rhs_conservative.hpp"
#include "physics/rhs_mls.hpp"
#include "physics/rhs_mls_conservative.hpp"
#include "sim/cutout.hpp"
#include "sim/explosives.hpp"
#include "sim/interface_seeding.hpp"
#include "sim/initial_conditions.hpp"
#include "sim/simulation.hpp"

namespace undex {

template <int D>
Simulation<D>::Simulation(const CaseSpec& c) : case_(c), t_(c.time.start) {
  if (dimension(c.geometry.type) != D)
    throw std::logic_error("Simulation<D> built for a case of another dimension");
  alpha_ = radialIndex(c.geometry.type);
  ViscosityTable viscosity;
  for (const auto& m : c.materials) {
    eos_.push_back(m.eos);
    viscosity.alpha.push_back(m.viscosity.alpha);
    viscosity.beta.push_back(m.viscosity.beta);
    viscosity.eta.push_back(m.viscosity.eta);
  }
  opt_.setViscosity(std::move(viscosity));
  opt_.alpha = alpha_;
  explosives_ = resolveExplosives(c);
  burnOf_.assign(c.materials.size(), -1);
  burnSpeed_.assign(c.materials.size(), 0.0);
  for (std::size_t k = 0; k < explosives_.size(); ++k) {
    burnOf_[static_cast<std::size_t>(explosives_[k].material)] = static_cast<int>(k);
    burnSpeed_[static_cast<std::size_t>(explosives_[k].material)] = explosives_[k].burn.velocity;
  }
  opt_.conditionLimit = c.solver.mlsConditionLimit;
  opt_.hSamplingFloor = c.solver.hSamplingFloor;
  limits_ = TimeStepLimits{c.time.cfl, c.time.accelFactor};
  integrator_.setCompatibleEnergy(c.solver.compatibleEnergy);
  blocks_.setCompatibleEnergy(c.solver.compatibleEnergy);

  // The ghost sources, in the order they append: the radial piston (it mirrors owned
  // particles only), the symmetry axis, then the walls and pistons, each of which mirrors
  // the ghosts before it too (so the corners of orthogonal walls fill).
  std::vector<MirrorPlane> axis, planes;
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
      (b.kind == BoundaryKind::Axis ? axis : planes).push_back(w);
    }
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
    auto piston = std::make_unique<RadialPiston<D>>(centre, rp.radius, c.time.start, rp.velocity);
    P_ = makeParticles<D>(c, eos_, [&](const Vec<D>& x) { return !piston->inside(x); }, &laying_);
    ghosts_.push_back(std::move(piston));
  } else {
    P_ = makeParticles<D>(c, eos_, [](const Vec<D>&) { return true; }, &laying_);
  }
  if (!axis.empty()) ghosts_.push_back(std::make_unique<MirrorWalls<D>>(std::move(axis)));
  if (!planes.empty()) ghosts_.push_back(std::make_unique<MirrorWalls<D>>(std::move(planes)));
  lightExplosives();
  cutCount_ = applyCutout(P_, c, burnOf_);
  for (const auto& m : c.materials)
    pressureFloor_.push_back(m.pressureFloor ? *m.pressureFloor : -std::numeric_limits<double>::infinity());
  layer_ = seedInterface(P_, c, burnOf_);
  sortByCell();
  updateEos();
  evaluate();
  if (!layer_.empty()) layer_.initialise(P_, cells_);
  dtFirst_ = stableTimeStep(P_, opt_.viscosity, limits_, burnSpeed_);
  // A bad start is the case's doing, not the run's: a case error naming the file.
  try {
    checkState("in the initial state", t_, 0);
  } catch (const InstabilityError& e) {
    throw CaseError(c.source, 0, "", std::string(e.what()) + "; check the regions' states and the materials' constants");
  }
  if (!(dtFirst_ > 0.0) || !std::isfinite(dtFirst_))
    throw CaseError(c.source, 0, "", fmt::format("the initial state allows no time step (dt = {:.3e} s); {}", dtFirst_,
                                                describeStepLimiter()));
}

template <int D>
double Simulation<D>::chemicalEnergyReleased() const {
  double s = 0.0;
  for (std::size_t i = 0; i < P_.nReal; ++i) {
    const int b = burnOf_[static_cast<std::size_t>(P_.mat[i])];
    if (b >= 0) s += P_.m[i] * P_.burn[i] * std::get<Jwl>(eos_[static_cast<std::size_t>(P_.mat[i])]).e0;
  }
  return s;
}

template <int D>
void Simulation<D>::restore(State s) {
  listsFresh_ = false;
  const Particles<D>& Q = s.particles;
  auto mismatch = [](const std::string& what) { throw std::invalid_argument("it does not fit its case: " + what); };
  if (Q.nReal != P_.nReal) mismatch(fmt::format("{} real particles, the case makes {}", Q.nReal, P_.nReal));
  if (s.markerX[0].size() != layer_.size())
    mismatch(fmt::format("{} interface markers, the case lays {}", s.markerX[0].size(), layer_.size()));
  if (s.cutCount != cutCount_) mismatch(fmt::format("{} particles cut out, the case cuts {}", s.cutCount, cutCount_));
  const std::size_t setters = case_.materials.size() * RungCensus::kLimits;
  if (!s.census.setters.empty() && s.census.setters.size() != setters)
    mismatch(fmt::format("a rung census of {} step-rule setters, the case has {}", s.census.setters.size(), setters));
  // The same ids, each with the same mass and material: both sets walked in id order.
  const std::vector<std::size_t> mine = orderById(P_), theirs = orderById(Q);
  for (std::size_t r = 0; r < mine.size(); ++r) {
    const std::size_t i = theirs[r], j = mine[r];
    if (Q.id[i] != P_.id[j])
      mismatch(fmt::format("particle id {} where the case has id {}", Q.id[i], P_.id[j]));
    if (Q.m[i] != P_.m[j] || Q.mat[i] != P_.mat[j])
      mismatch(fmt::format("particle {} has mass {:g} and material {}, the case gives {:g} and {}", Q.id[i], Q.m[i],
                           Q.mat[i], P_.m[j], P_.mat[j]));
  }
  P_ = std::move(s.particles);
  layer_.restore(std::move(s.markerX), std::move(s.markerV));
  counters_ = s.counters;
  t_ = s.t;
  dtFirst_ = s.dtFirst;
  dtLast_ = s.dtLast;
  boundaryPower_ = s.boundaryPower;
  boundaryWork_ = s.boundaryWork;
  census_ = std::move(s.census);
  for (const auto& g : ghosts_) g->setTime(t_);
  cells_.build(P_.x, P_.size(), s.cellSize, s.cellRadius);
}

template <int D>
double Simulation<D>::stepGlobal(double tTarget) {
  double dt = stableTimeStep(P_, opt_.viscosity, limits_, burnSpeed_);
  if (case_.time.dtMax > 0.0) dt = std::min(dt, case_.time.dtMax);
  checkCollapse(dt);
  bool reaches = false;
  if (t_ + dt >= tTarget) {
    dt = tTarget - t_;
    reaches = true;
  }
  if ((counters_.steps + 1) % kSortInterval == 0) sortByCell();
  integrator_.kickDrift(P_, dt);
  const double tNew = reaches ? tTarget : t_ + dt;
  checkState("after the drift", tNew, counters_.steps + 1);  // before the neighbour search reads h and x
  advanceTo(tNew);
  const double powerBefore = boundaryPower_;
  evaluate();
  boundaryWork_ += 0.5 * dt * (powerBefore + boundaryPower_);
  integrator_.finalKick(P_, dt);
  updateEos();
  if (!layer_.empty()) layer_.advect(P_, cells_, dt);
  t_ = tNew;
  updateEnvelope();
  ++counters_.steps;
  ++counters_.syncSteps;
  counters_.particleSteps += P_.nReal;
  dtLast_ = dt;
  checkState("after the step", t_, counters_.steps);
  return dt;
}

/// One big step of individual time steps (BlockSteps), from this synchronisation to the
/// next: Δ = 2^R dt_min with R ≤ solver.max_rung and Δ ≤ the largest particle step (and
/// time.dt_max); then each particle on the longest power-of-two fraction of Δ within
/// its own stable step, limited against its neighbours (limitSteps), evaluated only
/// when its step ends, every other particle drifted to that time.
template <int D>
double Simulation<D>::stepIndividual(double tTarget) {
  if ((counters_.syncSteps + 1) % kSortInterval == 0) sortByCell();
  conservativeMls_.recordNeighbours(case_.solver.limiterRatio != 0);  // the limiter's neighbours
  const std::size_t n = P_.nReal;
  ownStep_.resize(n);
  length_.resize(n);
  double dtMin = std::numeric_limits<double>::infinity(), dtLongest = 0.0;
  const auto ln = static_cast<long>(n);
#pragma omp parallel for schedule(static) reduction(min : dtMin) reduction(max : dtLongest) if (ln > kParallelThreshold)
  for (long li = 0; li < ln; ++li) {
    const auto i = static_cast<std::size_t>(li);
    ownStep_[i] = particleTimeStep(P_, opt_.viscosity, limits_, burnSpeed_, i);
    dtMin = std::min(dtMin, ownStep_[i]);
    dtLongest = std::max(dtLongest, ownStep_[i]);
  }
  if (case_.time.dtMax > 0.0) dtMin = std::min(dtMin, case_.time.dtMax);
  checkCollapse(dtMin);
  int rungs = 0;
  while (rungs < case_.solver.maxRung && std::ldexp(dtMin, rungs + 1) <= dtLongest) ++rungs;
  double dtBig = std::ldexp(dtMin, rungs);
  if (case_.time.dtMax > 0.0) dtBig = std::min(dtBig, case_.time.dtMax);
  bool reaches = false;
  if (t_ + dtBig >= tTarget) {
    dtBig = tTarget - t_;
    reaches = true;
  }
  const double t0 = t_;
  blocks_.startBigStep(n, dtBig);
  for (std::size_t i = 0; i < n; ++i) length_[i] = blocks_.lengthFor(ownStep_[i], 0);
  // A big step cut short by the output time has fewer rungs: not representative, no census.
  if (!reaches) ownLength_.assign(length_.begin(), length_.begin() + static_cast<long>(n));
  limitSteps(ActiveSpan::everyone());
  if (!reaches)
    takeRungCensus(census_, t0, dtBig, BlockSteps<D>::kTicks, ownLength_, length_, P_.mat, n, opt_.viscosity.alpha.size(),
                   [&](std::size_t i) { return particleStep(P_, opt_.viscosity, limits_, burnSpeed_, i).limit; });
  for (std::size_t i = 0; i < n; ++i) blocks_.open(P_, i, length_[i]);
  for (;;) {
    const std::int64_t tick = blocks_.nextEnd();
    const double dtSub = blocks_.seconds(tick - blocks_.now());
    const bool last = tick == BlockSteps<D>::kTicks;
    const double tNew = last ? (reaches ? tTarget : t0 + dtBig) : t0 + blocks_.seconds(tick);
    blocks_.driftTo(P_, tick);
    checkState("after the drift", tNew, counters_.steps + 1);  // before the neighbour search reads h and x
    advanceTo(tNew);
    active_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (blocks_.due(i)) active_.push_back(static_cast<std::uint32_t>(i));
    const ActiveSpan active = active_.size() == n ? ActiveSpan::everyone() : ActiveSpan::of(active_);
    evaluate(active);
    double work = 0.0;  // each particle's boundary work over its step, trapezoidal in its own step
    for (std::size_t a = 0; a < active_.size(); ++a) {
      const std::size_t i = active_[a];
      work += blocks_.seconds(blocks_.end(i) - blocks_.begin(i)) * (blocks_.powerAtBegin(i) + P_.boundaryPower[i]);
    }
    boundaryWork_ += 0.5 * work;
    const auto na = static_cast<long>(active_.size());
#pragma omp parallel for schedule(static) if (na > kParallelThreshold)
    for (long a = 0; a < na; ++a) blocks_.close(P_, active_[static_cast<std::size_t>(a)]);
    updateEos(active);
    if (!layer_.empty()) layer_.advect(P_, cells_, dtSub);
    t_ = tNew;
    updateEnvelope();
    ++counters_.steps;
    counters_.particleSteps += active_.size();
    checkState("after the step", t_, counters_.steps);
    if (last) break;
    // The closed particles' next steps, from tick on.
    double dtLeast = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min : dtLeast) if (na > kParallelThreshold)
    for (long a = 0; a < na; ++a) {
      const std::size_t i = active_[static_cast<std::size_t>(a)];
      ownStep_[i] = particleTimeStep(P_, opt_.viscosity, limits_, burnSpeed_, i);
      length_[i] = blocks_.lengthFor(ownStep_[i], tick);
      dtLeast = std::min(dtLeast, length_[i] == 0 ? 0.0 : ownStep_[i]);
    }
    checkCollapse(dtLeast);
    limitSteps(active);
    for (std::size_t a = 0; a < active_.size(); ++a) blocks_.open(P_, active_[a], length_[active_[a]]);
  }
  ++counters_.syncSteps;
  dtLast_ = dtBig;
  return dtBig;
}

/// Saitoh & Makino (2009, ApJ 697:L99) limiter on the step lengths just chosen for the
/// particles in `active` (length_, in ticks), all of them due now: an active particle
/// steps at most limiterRatioOf(i) times longer than any real neighbour (active or not),
/// and an inactive neighbour whose open step is more than its own limiterRatioOf times
/// the active one's is woken, its step cut to end when the active one's does
/// (BlockSteps::shorten; SWIFT's time-step limiter). Neighbours are the pairs of the
/// right-hand side, |x_ij| < 2 max(h_i, h_j): a compressed particle behind a shock has
/// the uncompressed one ahead in the latter's support only. In `mls_conservative` they are
/// the pairs its second pass has just found for these particles (h before the closing
/// kick; ConservativeMlsRhs::recordNeighbours), unless the particles were re-sorted since
/// (the first limiting of a big step after a sort): then a sweep of the cells.
/// Gathers only: each active particle writes its own length, and the wake-ups are
/// collected per thread and applied, the earliest per particle, in memory order.
template <int D>
void Simulation<D>::limitSteps(ActiveSpan active) {
  const std::int64_t ratio = case_.solver.limiterRatio;
  if (ratio == 0) return;
  const std::size_t nReal = P_.nReal;
  if (active.all && std::adjacent_find(length_.begin(), length_.begin() + static_cast<long>(nReal),
                                       std::not_equal_to<>()) == length_.begin() + static_cast<long>(nReal))
    return;  // every particle due and on one rung: nothing to limit, no one to wake
  const std::int64_t now = blocks_.now();
  limited_.resize(nReal);
  wakes_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  for (auto& w : wakes_) w.clear();
  const auto na = static_cast<long>(active.size(nReal));
  // What one neighbour j of active i (length len) asks: i steps at most ratioI times
  // longer than j, and j, if not due, is woken when its step is more than its own ratio
  // times len.
  auto meet = [&](std::uint32_t j, std::int64_t len, std::int64_t& shortest, std::vector<Wake>& wakes) {
    const bool due = blocks_.due(j);
    const std::int64_t lenJ = due ? length_[j] : blocks_.end(j) - blocks_.begin(j);
    shortest = std::min(shortest, lenJ);
    if (!due && lenJ > limiterRatioOf(j, ratio) * len && blocks_.end(j) > now + len) wakes.push_back({j, now + len});
  };
  auto limitOne = [&](long a, std::int64_t shortest) {
    const std::size_t i = active(static_cast<std::size_t>(a));
    const std::int64_t len = length_[i];
    limited_[i] = shortest == std::numeric_limits<std::int64_t>::max()
                      ? len
                      : BlockSteps<D>::alignedLength(std::min(len, limiterRatioOf(i, ratio) * shortest), now);
  };
  ParallelErrors errors;  // the wake-up lists grow (allocate) in the loops
  if (listsFresh_ && conservativeMls_.recordedCount() == static_cast<std::size_t>(na)) {
    // The pairs the conservative MLS pass has just found for these particles.
#pragma omp parallel for schedule(dynamic, 256) if (na > kParallelThreshold)
    for (long a = 0; a < na; ++a) {
      errors.run([&] {
        const std::size_t i = active(static_cast<std::size_t>(a));
        std::int64_t shortest = std::numeric_limits<std::int64_t>::max();
        auto& wakes = wakes_[static_cast<std::size_t>(omp_get_thread_num())];
        for (const std::uint32_t j : conservativeMls_.neighbours(static_cast<std::size_t>(a)))
          meet(j, length_[i], shortest, wakes);
        limitOne(a, shortest);
      });
    }
    errors.rethrow();
    applyLimits(active, na);
    return;
  }
  // Otherwise sweep the cells. The largest h each particle can meet: its pairs reach no
  // further than 2 max(h_i, that).
  cells_.maxNearby(P_.h, cells_.defaultRadius(), hNear_, cellMax_, nearMax_);
#pragma omp parallel for schedule(dynamic, 256) if (na > kParallelThreshold)
  for (long a = 0; a < na; ++a) {
    errors.run([&] {
      const std::size_t i = active(static_cast<std::size_t>(a));
      const Vec<D> xi = P_.position(i);
      const double hi = P_.h[i];
      const double sweep = CubicSpline<D>::kSupport * std::max(hi, hNear_[i]);
      std::int64_t shortest = std::numeric_limits<std::int64_t>::max();
      auto& wakes = wakes_[static_cast<std::size_t>(omp_get_thread_num())];
      const std::uint32_t* order = cells_.order().data();
      cells_.forEachCandidateRun(xi, sweep, [&](const std::uint32_t* first, const std::uint32_t* last) {
        for (auto c = first - order; c != last - order; ++c) {
          // Positions from the cell-ordered copy: contiguous along the run.
          double r2 = 0.0;
          for (int k = 0; k < D; ++k) {
            const double d = cells_.sortedPosition(k)[c] - xi[k];
            r2 += d * d;
          }
          if (r2 >= sweep * sweep) continue;
          const std::uint32_t j = order[c];
          if (j >= nReal || j == i) continue;
          const double reach = CubicSpline<D>::kSupport * std::max(hi, P_.h[j]);
          if (r2 >= reach * reach) continue;
          meet(j, length_[i], shortest, wakes);
        }
      });
      limitOne(a, shortest);
    });
  }
  errors.rethrow();
  applyLimits(active, na);
}

/// The limited lengths of `active` (the first na) and the wake-ups limitSteps collected:
/// the earliest wake-up of each particle, then each applied once, so the same bits
/// whatever the thread count.
template <int D>
void Simulation<D>::applyLimits(ActiveSpan active, long na) {
  for (long a = 0; a < na; ++a) {
    const std::size_t i = active(static_cast<std::size_t>(a));
    length_[i] = limited_[i];
  }
  wakeAt_.resize(P_.nReal, std::numeric_limits<std::int64_t>::max());
  for (const auto& list : wakes_)
    for (const Wake& w : list) wakeAt_[w.j] = std::min(wakeAt_[w.j], w.end);
  for (const auto& list : wakes_)
    for (const Wake& w : list) {
      if (wakeAt_[w.j] == std::numeric_limits<std::int64_t>::max()) continue;
      if (wakeAt_[w.j] < blocks_.end(w.j)) {
        blocks_.shorten(P_, w.j, wakeAt_[w.j]);
        ++counters_.wakeUps;
      }
      wakeAt_[w.j] = std::numeric_limits<std::int64_t>::max();
    }
}

template <int D>
void Simulation<D>::advanceTo(double t) {
  for (const auto& g : ghosts_) {
    g->setTime(t);
    counters_.wallCrossings += g->enforce(P_);
  }
  updateBurn(t);
  updateEos();
}

template <int D>
void Simulation<D>::checkCollapse(double dt) const {
  if (!(dt > 0.0) || !(dt >= case_.time.dtCollapse * dtFirst_)) {
    throw InstabilityError(fmt::format(
        "time step collapsed to {:.3e} s at t = {:.6e} s, step {} (first step {:.3e} s, limit "
        "time.dt_collapse = {:g}); {}",
        dt, t_, counters_.steps, dtFirst_, case_.time.dtCollapse, describeStepLimiter()));
  }
}

template <int D>
std::string Simulation<D>::describeStepLimiter() const {
  std::size_t worst = 0;
  ParticleStep worstStep{INFINITY, StepLimit::signal};
  for (std::size_t i = 0; i < P_.nReal; ++i) {
    const ParticleStep s = particleStep(P_, opt_.viscosity, limits_, burnSpeed_, i);
    if (!(s.dt >= worstStep.dt)) worstStep = s, worst = i;  // a NaN step is the worst
  }
  std::string pos;
  for (int k = 0; k < D; ++k) pos += fmt::format("{}{:.6g}", k ? ", " : "", P_.x[k][worst]);
  double v2 = 0.0, a2 = 0.0;
  for (int k = 0; k < D; ++k) {
    v2 += P_.v[k][worst] * P_.v[k][worst];
    a2 += P_.a[k][worst] * P_.a[k][worst];
  }
  return fmt::format("it is set by particle {} (material '{}') at ({}), whose own step {:.3e} s is set by {}: "
                     "h = {:.3g} m, c = {:.4g} m/s, |v| = {:.4g} m/s, |a| = {:.3g} m/s², max|mu| = {:.3g} m/s, "
                     "rho = {:.4g}, p = {:.4g}",
                     P_.id[worst], case_.materials[static_cast<std::size_t>(P_.mat[worst])].name, pos, worstStep.dt,
                     describe(worstStep.limit), P_.h[worst], P_.c[worst], std::sqrt(v2), std::sqrt(a2),
                     P_.maxMu[worst], P_.rho[worst], P_.p[worst]);
}

template <int D>
void Simulation<D>::updateEos(ActiveSpan active) {
  const auto n = static_cast<long>(active.size(P_.nReal));
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (long li = 0; li < n; ++li) {
    const std::size_t i = active(static_cast<std::size_t>(li));
    const Eos& eos = eos_[static_cast<std::size_t>(P_.mat[i])];
    P_.p[i] = std::max(P_.burn[i] * pressure(eos, P_.rho[i], P_.e[i]), pressureFloor_[static_cast<std::size_t>(P_.mat[i])]);
    P_.c[i] = soundSpeed(eos, P_.rho[i], P_.e[i]);
  }
}

template <int D>
void Simulation<D>::lightExplosives() {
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

template <int D>
void Simulation<D>::updateBurn(double t) {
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

template <int D>
std::pair<double, double> Simulation<D>::smoothingLengthRange() const {
  double hMax = 0.0, hSum = 0.0;
  for (std::size_t i = 0; i < P_.nReal; ++i) {
    hMax = std::max(hMax, P_.h[i]);
    hSum += P_.h[i];
  }
  return {hMax, P_.nReal > 0 ? hSum / static_cast<double>(P_.nReal) : hMax};
}

/// Bin the first n particles: cells of side kCellPerH · mean h, so that a particle of
/// typical h looks at the cells within two of its own and one with a large h (the
/// expanding products) at more of them, rather than every particle at cells sized for
/// the largest h; queries without a radius use 2 h_max.
template <int D>
void Simulation<D>::binParticles(std::size_t n, std::pair<double, double> hRange) {
  const auto [hMax, hMean] = hRange;
  cells_.build(P_.x, n, kCellPerH * hMean, CubicSpline<D>::kSupport * hMax);
}

template <int D>
void Simulation<D>::evaluate(ActiveSpan active) {
  const auto hRange = smoothingLengthRange();
  // The conservative MLS form needs the moment matrices of the mirrors within 2 h_max of
  // a wall, so their own supports (another 2 h_max) must be filled too.
  const bool mirrorsNeedSupport = case_.solver.formulation == Formulation::MlsConservative;
  const double reach = (mirrorsNeedSupport ? 2.0 : 1.0) * CubicSpline<D>::kSupport * hRange.first;
  P_.resizeState(P_.nReal);
  for (const auto& g : ghosts_) g->append(P_, reach);
  binParticles(P_.size(), hRange);
  RhsStats st;
  switch (case_.solver.formulation) {
    case Formulation::Mls: st = computeRhsMls(P_, cells_, opt_, active); break;
    case Formulation::Conservative: st = computeRhsConservative(P_, cells_, opt_, active); break;
    case Formulation::MlsConservative: st = conservativeMls_.compute(P_, cells_, opt_, active); break;
  }
  listsFresh_ = case_.solver.formulation == Formulation::MlsConservative && conservativeMls_.neighboursRecorded();
  counters_.pairs += st.pairs;
  counters_.fallbacks += st.fallbacks;
  if (!layer_.empty()) layer_.addForce(P_, active);
  const auto na = static_cast<long>(active.size(P_.nReal));
#pragma omp parallel for schedule(static) if (na > kParallelThreshold)
  for (long a = 0; a < na; ++a) {
    const std::size_t i = active(static_cast<std::size_t>(a));
    double q = 0.0;
    for (int k = 0; k < D; ++k) q += P_.v[k][i] * P_.a[k][i];
    P_.workRate[i] = q;
  }
  boundaryPower_ = 0.0;  // mirrors and interface force, in memory order
  for (std::size_t i = 0; i < P_.nReal; ++i) boundaryPower_ += P_.boundaryPower[i];
}

template <int D>
void Simulation<D>::updateEnvelope() {
  const auto n = static_cast<long>(P_.nReal);
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (long li = 0; li < n; ++li) {
    const auto i = static_cast<std::size_t>(li);
    if (P_.p[i] <= P_.peakP[i]) continue;
    P_.peakP[i] = P_.p[i];
    P_.peakT[i] = t_;
    for (int k = 0; k < D; ++k) P_.peakX[k][i] = P_.x[k][i];
  }
}

template <int D>
void Simulation<D>::sortByCell() {
  listsFresh_ = false;  // the kept neighbour lists hold the old indices
  const std::size_t n = P_.nReal;
  P_.resizeState(n);
  binParticles(n, smoothingLengthRange());
  cells_.curveOrder(sortOrder_, sortKeys_);
  const auto& order = sortOrder_;
  // Through one scratch buffer kept across sorts: no allocation once it has grown.
  auto permute = [&](auto& vec) {
    using T = typename std::decay_t<decltype(vec)>::value_type;
    sortScratch_.resize(std::max(sortScratch_.size(), (n * sizeof(T) + sizeof(double) - 1) / sizeof(double)));
    T* tmp = reinterpret_cast<T*>(sortScratch_.data());
    for (std::size_t s = 0; s < n; ++s) tmp[s] = vec[order[s]];
    std::copy(tmp, tmp + n, vec.begin());
  };
  P_.forEachField([&](const FieldInfo&, auto& vec) { permute(vec); });  // every field has n entries now
}

template <int D>
void Simulation<D>::checkState(const char* when, double t, long step) const {
  // Look in parallel, report serially (the first bad particle in memory order).
  // A state the next neighbour search and EOS call can use: finite, with h, ρ > 0.
  const auto healthy = [this](std::size_t i) {
    bool ok = std::isfinite(P_.rho[i]) && P_.rho[i] > 0.0 && std::isfinite(P_.e[i]) && std::isfinite(P_.h[i]) &&
              P_.h[i] > 0.0 && std::isfinite(P_.p[i]);
    for (int k = 0; k < D; ++k) ok = ok && std::isfinite(P_.x[k][i]) && std::isfinite(P_.v[k][i]);
    return ok;
  };
  const auto n = static_cast<long>(P_.nReal);
  long bad = 0;
#pragma omp parallel for schedule(static) reduction(+ : bad) if (n > kParallelThreshold)
  for (long li = 0; li < n; ++li) bad += healthy(static_cast<std::size_t>(li)) ? 0 : 1;
  if (bad == 0) return;
  for (std::size_t i = 0; i < P_.nReal; ++i) {
    if (healthy(i)) continue;
    std::string pos, vel;
    for (int k = 0; k < D; ++k) {
      pos += fmt::format("{}{:.6g}", k ? ", " : "", P_.x[k][i]);
      vel += fmt::format("{}{:.6g}", k ? ", " : "", P_.v[k][i]);
    }
    throw InstabilityError(fmt::format(
        "unstable {} at t = {:.6e} s, step {}: particle {} (material '{}') at ({}) has rho = {:.4g}, "
        "e = {:.4g}, p = {:.4g}, h = {:.4g}, v = ({})",
        when, t, step, P_.id[i], case_.materials[P_.mat[i]].name, pos, P_.rho[i], P_.e[i],
        P_.p[i], P_.h[i], vel), t);
  }
}

}  // namespace undex
