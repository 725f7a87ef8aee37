// The validated case: everything a run needs, in SI units, read from a TOML case file.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "boundary/velocity_program.hpp"
#include "eos/eos.hpp"
#include "geometry/shape.hpp"

namespace undex {

/// Coordinates of the particles' space and the radial index α of DESIGN §2.
enum class GeometryType {
  Planar,        ///< 1D, x, α = 0
  Cylindrical,   ///< 1D, r, α = 1
  Spherical,     ///< 1D, r, α = 2
  Cartesian2D,   ///< 2D, (x, y), α = 0
  Axisymmetric,  ///< 2D, (r, z), α = 1
  Cartesian3D,   ///< 3D, (x, y, z), α = 0
};

int dimension(GeometryType g);
int radialIndex(GeometryType g);
/// Axis names used in case-file keys and snapshot columns: {"x"}, {"r"}, {"r","z"}, ...
std::vector<std::string> axisNames(GeometryType g);
/// The case-file spelling: "planar", "cylindrical", "spherical", "cartesian-2d",
/// "axisymmetric", "cartesian-3d".
std::string geometryName(GeometryType g);

struct GeometrySpec {
  GeometryType type = GeometryType::Planar;
  std::vector<double> min;  ///< domain lower corner, one entry per axis [m]
  std::vector<double> max;  ///< domain upper corner [m]
};

struct TimeSpec {
  double start = 0.0;       ///< [s]
  double end = 0.0;         ///< [s], required, > start
  double cfl = 0.3;         ///< Courant number C of DESIGN §2
  double accelFactor = 0.25;  ///< dt ≤ accelFactor √(h/|a|)
  double dtMax = 0.0;       ///< upper bound on dt [s]; 0 means none
  long maxSteps = 0;        ///< stop after this many steps; 0 means no limit
  /// The run stops as unstable when dt falls below dtCollapse × (first dt).
  double dtCollapse = 1e-6;
};

/// The most snapshot times a run may have: output.times, the multiples of output.interval
/// and the start and end together. The reader refuses more, so that the list of output
/// times, the snapshot files and what a checkpoint and summary.json keep per snapshot stay
/// bounded (an interval below the step would otherwise shorten every step to it and write
/// a snapshot after each).
inline constexpr double kMaxSnapshots = 10000;

/// The number of multiples k·interval, k ≥ 1, within a span: floor(span / interval + 1e-9),
/// as a double (finite for any interval > 0 that the reader accepts).
inline double intervalSnapshotCount(double span, double interval) { return std::floor(span / interval + 1e-9); }

struct OutputSpec {
  std::vector<double> times;  ///< snapshot times [s], ascending, within [start, end]
  double interval = 0.0;      ///< also a snapshot every interval [s]; 0 means none
  bool initial = true;        ///< write a snapshot at the start time
  bool final = true;          ///< write a snapshot at the end time
  double progressSeconds = 2.0;  ///< wall seconds between progress lines
  bool csv = true;               ///< snapshots as CSV (`formats` lists "csv")
  bool vtu = true;               ///< snapshots as VTK XML for ParaView (`formats` lists "vtu")
  /// Axisymmetric runs: also VTU snapshots revolved about the axis, each particle a ring of
  /// this many points; 0 means none.
  int revolveSegments = 0;
  double gaugeInterval = 0.0;    ///< gauge rows at least this far apart [s]; 0 means every step
  /// Simulated time between checkpoints [s]; 0: only at the end and on SIGINT/SIGTERM.
  double checkpointInterval = 0.0;
  double checkpointWallSeconds = 0.0;  ///< also one after this much wall-clock time [s]; 0 means none
};

enum class LatticeKind {
  Cartesian,  ///< a regular grid aligned with the axes, dx/2 from every face
  Polar,      ///< 2D Cartesian only: rings of spacing dx about `center`, dx along each ring
};

struct ParticlesSpec {
  double dx = 0.0;          ///< initial spacing [m], required
  double hFactor = 1.6;     ///< h0 = hFactor · dx (DESIGN §2)
  LatticeKind lattice = LatticeKind::Cartesian;
  std::vector<double> center;  ///< polar lattice centre [m]; rings start at `innerRadius`
  double innerRadius = 0.0;    ///< polar lattice: radius of the first ring's inner edge [m]
};

enum class Formulation {
  Mls,              ///< the paper's MLS form, Eq. 6 with DESIGN's signs
  Conservative,     ///< standard SPH with symmetric pair forces
  MlsConservative,  ///< Eq. 6's pair terms on an antisymmetrised MLS gradient
};

/// The case-file name of a formulation ("mls", "conservative", "mls_conservative").
inline const char* formulationName(Formulation f) {
  switch (f) {
    case Formulation::Mls: return "mls";
    case Formulation::Conservative: return "conservative";
    case Formulation::MlsConservative: return "mls_conservative";
  }
  return "mls";
}

enum class TimeStepping {
  Global,      ///< every particle advances with the smallest stable step
  Individual,  ///< each particle on a power-of-two rung of its own (block time steps)
};

inline const char* timeSteppingName(TimeStepping t) { return t == TimeStepping::Global ? "global" : "individual"; }

struct SolverSpec {
  Formulation formulation = Formulation::Mls;
  TimeStepping timeStepping = TimeStepping::Global;
  /// individual: a particle steps at most this many times longer than any neighbour
  /// (Saitoh & Makino 2009); a power of two, 0 turns the limiter off.
  int limiterRatio = 2;
  /// individual: the deepest rung at a synchronisation, so the big step is at most
  /// 2^maxRung times the smallest particle step.
  int maxRung = 6;
  /// Each kick-drift-kick step conserves total energy (CompatibleEnergy, Owen 2014): the
  /// thermal energy takes up the kinetic energy the kicks add beyond the work the
  /// right-hand sides counted. false: the paper's plain leap-frog.
  bool compatibleEnergy = true;
  /// Above this 1-norm condition estimate of M_i the particle falls back to the kernel gradient.
  double mlsConditionLimit = 1e8;
  /// mls_conservative only: where the neighbours sample the support worse than this in
  /// some direction (κ, MomentMatrix::samplingQuality at h/1.6) a compressing h stops
  /// shrinking; between it and it + 0.1 it shrinks proportionally slower; 0 turns it off.
  double hSamplingFloor = 0.0;
};

/// The default of solver.h_sampling_floor: on for the conservative MLS form, whose
/// antisymmetrised pair force needs a support that spans the rows across a uniaxial
/// compression (docs/theory.md), off for the others.
inline double defaultHSamplingFloor(Formulation f) { return f == Formulation::MlsConservative ? 0.8 : 0.0; }

/// Monaghan-type artificial viscosity coefficients (paper Eq. 7); pairs use the mean.
struct ViscositySpec {
  double alpha = 1.0;
  double beta = 2.0;
  double eta = 0.01;
};

/// Where and when the detonation starts: a point, a plane or a line (DESIGN §2).
struct InitiatorSpec {
  enum class Kind { Point, Plane, Line } kind = Kind::Point;
  std::vector<double> point;      ///< a point of the initiator [m]
  std::vector<double> direction;  ///< plane: its normal; line: its direction (unit after reading)
  double time = 0.0;              ///< when it fires [s]
};

enum class BurnModel {
  Programmed,  ///< F1 = (t − t_l) D / (k h)
  Volume,      ///< F2 = (1 − V)/(1 − V_CJ), V = ρ0/ρ (C-J volume burn)
  Max,         ///< F = max(F1, F2), the default
};

/// A detonating explosive (JWL products): lighting times t_l = t_fire + distance/D from
/// the nearest initiator, burn fraction F ∈ [0, 1] never decreasing, p = F p_JWL.
struct DetonationSpec {
  BurnModel model = BurnModel::Max;
  std::optional<double> velocity;    ///< D [m/s] as typed; otherwise the computed C-J D
  std::optional<double> cjPressure;  ///< P_CJ [Pa] as typed, checked against the computed one
  double width = 1.0;                ///< k: the programmed burn spreads over k·h
  std::vector<InitiatorSpec> initiators;
};

struct MaterialSpec {
  std::string name;
  Eos eos;
  ViscositySpec viscosity;
  std::optional<DetonationSpec> detonation;  ///< JWL materials only
  /// Cavitation model (DESIGN §2): the pressure never falls below this [Pa]; water that
  /// is stretched cannot pull, so it cannot run away in tension beside expanding gas.
  std::optional<double> pressureFloor;
};

/// An axis-aligned box filled with one material in one state. Later regions overwrite
/// earlier ones where they overlap.
struct RegionSpec {
  std::string material;
  Shape shape;                 ///< what the region fills (a box by default)
  double density = 0.0;        ///< [kg/m³]
  std::vector<double> velocity;  ///< [m/s], one per axis (zeros if not given)
  /// Instead of `velocity`: a velocity of this magnitude along x − center (negative:
  /// toward the centre) [m/s]; in radial geometries and 2D axisymmetric the distance is
  /// taken in the particles' own coordinates (r, or (r, z)).
  std::optional<double> radialVelocity;
  /// [m], for radialVelocity: the shape's centre for a sphere or cylinder, else `center`
  /// (the origin if not given)
  std::vector<double> center;
  std::optional<double> pressure;  ///< [Pa]; exactly one of pressure and energy
  std::optional<double> energy;    ///< specific internal energy [J/kg]
  /// Width of the tanh edge of the region, in units of particles.dx; 0 = sharp.
  /// Faces that lie on the domain boundary stay sharp.
  double edgeSmoothing = 0.0;
};

enum class BoundaryKind {
  Open,    ///< nothing: a free surface
  Wall,    ///< rigid mirror wall at the domain face
  Axis,    ///< the symmetry axis r = 0 (a mirror: v_r negated)
  Piston,  ///< a mirror wall that starts at the face and moves with a prescribed velocity
};

struct BoundarySpec {
  BoundaryKind kind = BoundaryKind::Open;
  VelocityProgram velocity;  ///< pistons: velocity along the axis [m/s] (signed)
};

/// A circular (2D Cartesian) or spherical (3D) piston centred at `center`, whose radius
/// grows with the prescribed velocity; particles start only outside it. It mirrors the
/// particles about its surface (v_r' = 2u − v_r).
struct RadialPistonSpec {
  std::vector<double> center;  ///< [m]
  double radius = 0.0;         ///< initial radius [m]
  VelocityProgram velocity;    ///< dR/dt [m/s]
};

/// Fictitious interface particles (DESIGN §2): a layer on the explosives' surfaces, carried
/// by the MLS-interpolated velocity, repelling real particles within `range` with
/// Monaghan's boundary force D[(r0/r)^n1 − (r0/r)^n2] x/r² (Monaghan 1994, J. Comput. Phys.
/// 110:399, Eq. 4.3); they never enter the MLS sums.
struct InterfaceSpec {
  bool enabled = true;     ///< used when the case has an explosive next to another material
  /// D [m²/s²]: the square of the relative speed it can stop, (100 m/s)². Much stronger
  /// layers squeeze the pressureless unburnt explosive enough to start its volume burn
  /// ahead of the detonation (seen at 1e6 where the cut-out leaves markers one-sided).
  double strength = 1e4;
  /// r0 in units of particles.dx: below the particles' initial distance from the surface
  /// (0.5 dx), so the layer is inactive until a particle closes in on it.
  double range = 0.4;
  int n1 = 12, n2 = 4;     ///< exponents of the repulsion (Monaghan's)
};

/// Dropping water the shock cannot reach before the end (the paper's non-rectangular
/// domain): a particle of `material` is kept only if some explosive particle, lit at t_l,
/// could send a signal at `speed` to it by time.end + margin/speed.
struct CutoutSpec {
  std::string material;  ///< empty: no cut-out
  double speed = 0.0;    ///< the fastest signal in it [m/s] (e.g. the water shock at the charge)
  double margin = 0.0;   ///< extra distance kept [m]
};

/// Gauges at fixed points: pressure histories in diagnostics/gauges.csv, p, ρ and v in
/// gauge_<name>.csv, their peak, arrival and impulse in gauge_summary.csv.
struct GaugeSpec {
  std::string name;
  std::vector<double> position;
};

/// The most gauges and line probes a case may have: each keeps its file open for the whole
/// run (gauge_<name>.csv, probe_<name>.csv) and adds a column or rows at every step or
/// snapshot; 500 + 100 files stay well inside the usual limit of 1024 open files per
/// process (ulimit -n), with the other outputs.
inline constexpr std::size_t kMaxGauges = 500;
inline constexpr std::size_t kMaxProbes = 100;

/// A line probe: the state at `points` evenly spaced points from `start` to `end`, at every
/// snapshot time, in diagnostics/probe_<name>.csv.
struct ProbeSpec {
  std::string name;
  std::vector<double> start;  ///< [m]
  std::vector<double> end;    ///< [m]
  int points = 0;             ///< ≥ 2, the ends included
};

struct CaseSpec {
  std::string source;  ///< the case file's path, for messages
  std::string name;    ///< case name (the file stem unless `name` is given)
  GeometrySpec geometry;
  TimeSpec time;
  OutputSpec output;
  ParticlesSpec particles;
  SolverSpec solver;
  std::vector<MaterialSpec> materials;
  std::vector<RegionSpec> regions;
  /// boundaries[axis][side], side 0 = min face, 1 = max face.
  std::array<std::array<BoundarySpec, 2>, 3> boundaries{};
  std::optional<RadialPistonSpec> radialPiston;
  InterfaceSpec interface;
  CutoutSpec cutout;
  std::vector<GaugeSpec> gauges;
  std::vector<ProbeSpec> probes;
};

/// Read, override and validate a case file. `overrides` are "dotted.key=VALUE" strings
/// (VALUE in TOML syntax, e.g. time.end=0.1, output.times=[0.1,0.2], regions.0.density=2).
/// Throws CaseError naming the file (or "--set"), the line, the key and the reason.
CaseSpec readCaseFile(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from text; `sourceName` is what error messages call it.
CaseSpec readCaseText(const std::string& text, const std::string& sourceName,
                      const std::vector<std::string>& overrides = {});

/// The resolved case (every key, defaults filled in) as TOML text that reads back
/// to the same CaseSpec.
std::string resolvedCaseToml(const CaseSpec& c);

}  // namespace undex
