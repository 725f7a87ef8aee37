// A Simulation owns everything a run needs and advances it one leap-frog step at a time.
// The member functions are in sim/simulation_impl.hpp, compiled once for D = 1, 2, 3 by
// sim/simulation.cpp; the including translation units only declare them.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "boundary/ghost_source.hpp"
#include "boundary/interface_layer.hpp"
#include "core/error.hpp"
#include "core/particles.hpp"
#include "diagnostics/conservation.hpp"
#include "eos/eos.hpp"
#include "integrate/block_steps.hpp"
#include "integrate/rung_census.hpp"
#include "integrate/leapfrog.hpp"
#include "integrate/timestep.hpp"
#include "io/case.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/rhs_mls_conservative.hpp"
#include "physics/rhs_options.hpp"
#include "sim/explosives.hpp"
#include "sim/region_laying.hpp"

namespace undex {

/// Cumulative counters of a run, for the summary.
struct RunCounters {
  long steps = 0;                 ///< time levels at which some particle was evaluated
  long syncSteps = 0;             ///< big steps (synchronisations); = steps with global steps
  std::size_t particleSteps = 0;  ///< particle updates, Σ over the steps of the particles evaluated
  std::size_t pairs = 0;          ///< neighbour pairs evaluated, all steps
  std::size_t fallbacks = 0;      ///< particle-steps that used the kernel-gradient fallback
  std::size_t wallCrossings = 0;  ///< real particles put back across a wall
  std::size_t wakeUps = 0;        ///< steps cut short by the time-step limiter
};

/// One time step, as data (DESIGN §3): real particles → mirror particles → neighbour
/// lists → one gather pass → ρ̇, v̇, ė, ḣ → kick/drift → boundaries → checks.
template <int D>
class Simulation {
 public:
  /// Case c (of dimension D) at its start: the particles, ghost sources, burn, EOS and first
  /// right-hand side. Throws CaseError (naming the case file) when the radial piston is
  /// smaller than the kernel support, or the initial state is bad or allows no time step.
  explicit Simulation(const CaseSpec& c);

  double time() const { return t_; }
  const Particles<D>& particles() const { return P_; }
  const RunCounters& counters() const { return counters_; }
  double firstTimeStep() const { return dtFirst_; }
  /// The particles' own stable steps against the global one, at the current state.
  StepClasses stepClasses() const { return undex::stepClasses(P_, opt_.viscosity, limits_, burnSpeed_); }
  /// The rungs of the last big step of individual time steps that was not cut short by the
  /// output time, as chosen at its start (empty before the first one and with global steps).
  const RungCensus& rungCensus() const { return census_; }
  double lastTimeStep() const { return dtLast_; }
  ConservationSums<D> conservation() const { return conservationSums(P_); }
  /// Work done on the fluid by the boundaries since the start [J] (per unit area in 1D
  /// planar, per unit length in 2D Cartesian); E(t) − E(0) − boundaryWork() measures the
  /// formulation's energy error.
  double boundaryWork() const { return boundaryWork_; }
  const CaseSpec& spec() const { return case_; }
  const std::vector<ExplosiveInfo>& explosives() const { return explosives_; }
  const InterfaceLayer<D>& interfaceLayer() const { return layer_; }
  const CellList<D>& cells() const { return cells_; }
  std::size_t cutCount() const { return cutCount_; }
  /// How each region was laid: sites, volumes, the mass scale of a curved shape.
  const std::vector<RegionLaying>& regionLaying() const { return laying_; }
  /// Chemical energy released so far, Σ m F e0 over the explosives [J] (per unit area in
  /// 1D planar, per unit length in 2D Cartesian).
  double chemicalEnergyReleased() const;

  /// What a checkpoint saves (src/io/checkpoint.hpp: every member, saved or rebuilt, and why).
  struct State {
    Particles<D> particles;  ///< real and mirror particles, derivatives of the last evaluate()
    std::array<std::vector<double>, D> markerX, markerV;  ///< interface markers
    RunCounters counters;
    double t = 0.0, dtFirst = 0.0, dtLast = 0.0;
    double boundaryPower = 0.0, boundaryWork = 0.0;
    double cellSize = 0.0, cellRadius = 0.0;  ///< of the neighbour cells of the last evaluate()
    std::size_t cutCount = 0;
    RungCensus census;  ///< rungCensus(): the next snapshot reports it if no full big step comes first
  };
  /// The same read in place, for writing a checkpoint without a copy of the particles
  /// (the largest part of a run's memory). Valid while the Simulation is not stepped.
  struct StateView {
    const Particles<D>& particles;
    const std::array<std::vector<double>, D>& markerX;
    const std::array<std::vector<double>, D>& markerV;
    const RunCounters& counters;
    double t, dtFirst, dtLast, boundaryPower, boundaryWork, cellSize, cellRadius;
    std::size_t cutCount;
    const RungCensus& census;
  };
  State state() const {
    return State{P_,           layer_.positions(), layer_.velocities(), counters_, t_, dtFirst_, dtLast_, boundaryPower_,
                 boundaryWork_, cells_.cellSize(), cells_.defaultRadius(), cutCount_, census_};
  }
  StateView stateView() const {
    return StateView{P_,           layer_.positions(), layer_.velocities(), counters_, t_, dtFirst_, dtLast_, boundaryPower_,
                     boundaryWork_, cells_.cellSize(), cells_.defaultRadius(), cutCount_, census_};
  }
  static StateView viewOf(const State& s) {
    return StateView{s.particles,    s.markerX,   s.markerV,  s.counters, s.t,        s.dtFirst,  s.dtLast,
                     s.boundaryPower, s.boundaryWork, s.cellSize, s.cellRadius, s.cutCount, s.census};
  }
  /// Continue from a saved state. *this must be freshly built from the same case: what the
  /// case determines stays, the rest is replaced. Throws std::invalid_argument when the
  /// state does not fit the case (particle, marker or cut-out counts, ids, masses, materials).
  void restore(State s);

  /// Advance one step toward tTarget (never past it); returns the step taken: with
  /// individual time steps, a big step from one synchronisation to the next.
  /// Throws InstabilityError when the state goes bad or the step collapses.
  double step(double tTarget) {
    return case_.solver.timeStepping == TimeStepping::Individual ? stepIndividual(tTarget) : stepGlobal(tTarget);
  }

 private:
  /// One leap-frog step of every particle with the smallest stable step.
  double stepGlobal(double tTarget);

  /// One big step of individual time steps (BlockSteps), from this synchronisation to the next.
  double stepIndividual(double tTarget);

  /// A particle in compression, max_j|μ_ij| > kShockMu c_i (a shock or a strong compression
  /// wave), steps no longer than any neighbour; any other at most solver.limiter_ratio
  /// times longer. Why: the pair terms of two particles on different rungs are integrated
  /// with different kicks, and the difference is largest where the force changes fast.
  /// Measured (docs/theory.md): on the hot slab this rule takes the energy error from
  /// 2.3e-4 to 2.3e-5 and on the cylindrical Noh problem from 3.2e-4 to 5.3e-5, for 3-10 %
  /// more particle updates. μ is about the pair's approach speed: in water 0.01 c = 15 m/s,
  /// a pressure jump ρ c Δu ≈ 22 MPa, far below the GPa shocks of a charge. The threshold was
  /// not tuned: the hot slab's energy error is 2.5e-5 at 0, 2.3e-5 at 0.01, 4.4e-5 at 0.1.
  static constexpr double kShockMu = 0.01;
  std::int64_t limiterRatioOf(std::size_t i, std::int64_t ratio) const {
    return P_.maxMu[i] > kShockMu * P_.c[i] ? 1 : ratio;
  }

  /// The Saitoh & Makino limiter on the step lengths just chosen for `active` (all due now).
  void limitSteps(ActiveSpan active);
  /// limitSteps' limited lengths and wake-ups applied.
  void applyLimits(ActiveSpan active, long na);

  /// The drifted particles at time t: the walls and pistons moved there, the particles
  /// that crossed them put back, the burn advanced, the EOS evaluated.
  void advanceTo(double t);

  /// Stop when the step has collapsed (time.dt_collapse of the first step, or 0).
  void checkCollapse(double dt) const;

  static constexpr long kSortInterval = 16;  ///< steps between re-sorts by cell
  static constexpr double kCellPerH = 1.4;   ///< cell side / mean h

  /// "it is set by particle N (material 'M') at (x), whose own step dt_i = … s is set by
  /// <term of particleStep>: h, c, |v|, |a|, max|μ|, rho, p", for the diagnostics.
  std::string describeStepLimiter() const;

  /// p and c of the real particles from their EOS; a burning explosive has p = F p_JWL
  /// (and the products' sound speed, an upper bound that keeps dt safe).
  void updateEos(ActiveSpan active = ActiveSpan::everyone());

  /// Lighting times and initial burn fractions: 0 for explosives, 1 for inert matter.
  void lightExplosives();

  /// Advance the burn fractions to time t (DESIGN §2: F never decreases).
  void updateBurn(double t);

  /// The largest and the mean smoothing length of the real particles.
  std::pair<double, double> smoothingLengthRange() const;

  /// Bin the first n particles in the cell list, cells of side kCellPerH · mean h.
  void binParticles(std::size_t n, std::pair<double, double> hRange);

  /// Mirror particles, neighbour structure and the right-hand side of the particles in
  /// `active` (all by default) at the current state.
  void evaluate(ActiveSpan active = ActiveSpan::everyone());

  /// Largest pressure each real particle has seen, when and where (its peak fields).
  void updateEnvelope();

  /// Re-order the real particles by cell so that neighbours sit close in memory.
  void sortByCell();

  /// Stop with a diagnostic (InstabilityError naming the first bad particle, its state and
  /// `t` and `step`, the time and the step the state is at) on a non-finite x, v, ρ, e, p or h, or ρ ≤ 0 or h ≤ 0.
  /// Called after every drift, before the neighbour search reads h and x, and after every
  /// step.
  void checkState(const char* when, double t, long step) const;

  CaseSpec case_;
  double t_ = 0.0;
  int alpha_ = 0;
  std::vector<Eos> eos_;
  std::vector<ExplosiveInfo> explosives_;
  std::vector<int> burnOf_;         ///< per material: index into explosives_, or −1
  std::vector<double> burnSpeed_;   ///< per material: D for explosives, 0 otherwise
  RhsOptions opt_;
  TimeStepLimits limits_;
  std::vector<std::unique_ptr<GhostSource<D>>> ghosts_;  ///< mirrors of walls, axis, pistons
  InterfaceLayer<D> layer_;
  std::vector<double> pressureFloor_;  ///< per material, −∞ where none
  std::size_t cutCount_ = 0;
  std::vector<RegionLaying> laying_;
  double boundaryPower_ = 0.0, boundaryWork_ = 0.0;
  Particles<D> P_;
  CellList<D> cells_;
  ConservativeMlsRhs<D> conservativeMls_;  ///< its scratch (gradient rows per particle)
  bool listsFresh_ = false;  ///< its kept neighbour lists are of the current particles and positions
  std::vector<double> sortScratch_;  ///< sortByCell's buffers (derived, not state)
  std::vector<std::uint32_t> sortOrder_;
  std::vector<std::uint64_t> sortKeys_;
  LeapFrog<D> integrator_;
  // Individual time steps (stepIndividual): the hierarchy and its scratch, all derived
  // within a big step and dead at a synchronisation (so a checkpoint holds none of it).
  BlockSteps<D> blocks_;
  std::vector<double> ownStep_;                 ///< each particle's own stable step [s]
  std::vector<std::int64_t> ownLength_;         ///< the step lengths before the limiter, at a big step's start
  RungCensus census_;                           ///< the last big step's rungs
  std::vector<std::int64_t> length_, limited_;  ///< the step lengths chosen [ticks]
  std::vector<std::uint32_t> active_;           ///< the particles due now
  struct Wake {
    std::uint32_t j;
    std::int64_t end;
  };
  std::vector<std::vector<Wake>> wakes_;  ///< per thread
  std::vector<std::int64_t> wakeAt_;
  std::vector<double> hNear_, cellMax_, nearMax_;  ///< limitSteps' reach (CellList::maxNearby)
  RunCounters counters_;
  double dtFirst_ = 0.0, dtLast_ = 0.0;
};

extern template class Simulation<1>;
extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace undex
