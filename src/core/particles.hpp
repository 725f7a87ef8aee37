// The particle store: structure-of-arrays fields in one registry, owned particles first,
// ghosts (mirror particles) after.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/index_range.hpp"
#include "core/vec.hpp"

namespace undex {

/// What a field of the store is for; it sets how the store sizes, copies and keeps it.
enum class FieldRole : std::uint8_t {
  State,       ///< owned and ghosts: copied into ghosts, sized by resizeState
  Derivative,  ///< owned only: zeroed by resizeDerivatives, rewritten by every evaluation
  Diagnostic,  ///< owned only: kept across steps (the peak-pressure envelope)
};

/// Where the snapshots show a field besides the checkpoint, which saves every field.
/// Positions and velocities are the snapshots' geometry and are written by the writers
/// themselves; these flags pick the scalar columns after them, in registry order.
enum SnapshotFlag : unsigned {
  kInCsv = 1,         ///< a column of NNNN.csv
  kInVtu = 2,         ///< a point-data array of NNNN.vtu
  kIfExplosive = 4,   ///< only when the case has a detonating material
};

/// The values a field of a state may hold; a checkpoint is checked against them before a
/// run continues from it (src/io/checkpoint.cpp). Integer fields are checked there too
/// (ids unique, ids and materials those of the case), not by range.
enum class FieldRange : std::uint8_t {
  Finite,       ///< any finite number
  Positive,     ///< finite and > 0
  NonNegative,  ///< finite and >= 0
  Fraction,     ///< in [0, 1]
  NotNaN,       ///< any number but NaN: ±∞ mean "never" or "none yet" (t_light, peak_p)
};

inline bool inRange(FieldRange r, double v) {
  switch (r) {
    case FieldRange::Finite: return std::isfinite(v);
    case FieldRange::Positive: return std::isfinite(v) && v > 0.0;
    case FieldRange::NonNegative: return std::isfinite(v) && v >= 0.0;
    case FieldRange::Fraction: return v >= 0.0 && v <= 1.0;
    case FieldRange::NotNaN: return !std::isnan(v);
  }
  return false;
}

/// "be finite and > 0": what a value of the range must do, for messages.
inline const char* rangeRule(FieldRange r) {
  switch (r) {
    case FieldRange::Finite: return "be finite";
    case FieldRange::Positive: return "be finite and > 0";
    case FieldRange::NonNegative: return "be finite and >= 0";
    case FieldRange::Fraction: return "be in [0, 1]";
    case FieldRange::NotNaN: return "not be NaN";
  }
  return "";
}

/// A field's entry in the registry.
struct FieldInfo {
  std::string_view name;  ///< dataset (checkpoint) and snapshot name; a vector's components add their index
  int component = -1;     ///< 0 … D−1 for a vector's components, −1 for a scalar
  FieldRole role = FieldRole::State;
  double fill = 0.0;      ///< the value of new entries
  unsigned snapshot = 0;  ///< SnapshotFlag bits
  int digits = 10;        ///< significant digits in NNNN.csv (integers are written whole)
  FieldRange range = FieldRange::Finite;  ///< the values it may hold (floating-point fields)

  /// "x0" for component 0 of x, "rho" for rho.
  std::string key() const {
    std::string k(name);
    if (component >= 0) k += static_cast<char>('0' + component);
    return k;
  }
};

/// Whether snapshots of `format` (kInCsv or kInVtu) show the field, in a case with or
/// without a detonating material.
inline bool inSnapshot(const FieldInfo& f, SnapshotFlag format, bool hasExplosive) {
  return (f.snapshot & format) != 0 && (hasExplosive || (f.snapshot & kIfExplosive) == 0);
}

/// The particle store: structure-of-arrays, one std::vector per field (a vector
/// quantity one per component), listed once in zipFields, which every loop over the
/// fields (resize, ghost copy, select, sort, checkpoint, snapshots, the tests' state
/// comparison) goes through. Adding a field: its member here and its line in zipFields.
///
/// Two ranges: owned particles [0, nReal), the ones this run advances, then ghosts
/// [nReal, size()), copies that the boundaries (mirror walls, the axis, the radial
/// piston) rebuild every step and, with MPI, the halos of the neighbouring domains.
/// Derivative and diagnostic fields exist for the owned particles only.
///
/// Ids are stable: the lattice index a particle got when the initial conditions made it,
/// never renumbered (the cut-out leaves gaps); ghosts have id −1.
template <int D>
struct Particles {
  std::size_t nReal = 0;  ///< owned particles: [0, nReal)

  // State (owned and ghosts).
  std::array<std::vector<double>, D> x, v;
  std::vector<double> m;    ///< mass [kg] (per unit area/length in 1D/2D Cartesian)
  std::vector<double> rho;  ///< density [kg/m³]
  std::vector<double> e;    ///< specific internal energy [J/kg]
  std::vector<double> h;    ///< smoothing length [m]
  std::vector<double> p;    ///< pressure [Pa], from the EOS
  std::vector<double> c;    ///< sound speed [m/s], from the EOS
  std::vector<std::int32_t> mat;  ///< material index
  std::vector<std::int64_t> id;   ///< stable id (−1 for ghosts)
  std::vector<double> burn;       ///< burn fraction F ∈ [0, 1] (1 for inert materials)
  std::vector<double> tLight;     ///< lighting time [s] (∞ for inert materials)

  // Time derivatives (owned only).
  std::array<std::vector<double>, D> a;
  std::vector<double> drho, de, dh;
  std::vector<double> maxMu;  ///< largest |μ_ij| of the particle's pairs, for dt
  /// Rate of work done on the particle by mirror particles (walls, axis, pistons) and by
  /// the interface repulsion [W]: the part of d/dt[m(e + v²/2)] that they cause.
  std::vector<double> boundaryPower;
  /// v·a at the evaluation [W/kg]: the specific rate of work of every force on the
  /// particle, with the velocity the right-hand side saw (CompatibleEnergy).
  std::vector<double> workRate;
  std::vector<std::uint8_t> fallback;  ///< 1 when the MLS matrix was ill-conditioned

  // Diagnostics (owned only): the largest pressure the particle has seen after a step,
  // when, and where it was then (−∞, 0 and 0 before the first step).
  std::vector<double> peakP;                ///< [Pa]
  std::vector<double> peakT;                ///< [s]
  std::array<std::vector<double>, D> peakX;  ///< [m]

  /// Calls f(info, field of ps...) for every field of the sets `ps` (the same field of
  /// each), in registry order. The one list of the fields.
  template <class F, class... Ps>
  static void zipFields(F&& f, Ps&... ps) {
    using R = FieldRole;
    constexpr unsigned kSnap = kInCsv | kInVtu;
    for (int k = 0; k < D; ++k) f(FieldInfo{.name = "x", .component = k}, ps.x[k]...);
    for (int k = 0; k < D; ++k) f(FieldInfo{.name = "v", .component = k}, ps.v[k]...);
    f(FieldInfo{.name = "rho", .snapshot = kSnap, .range = FieldRange::Positive}, ps.rho...);
    f(FieldInfo{.name = "p", .snapshot = kSnap}, ps.p...);
    f(FieldInfo{.name = "e", .snapshot = kSnap}, ps.e...);
    f(FieldInfo{.name = "h", .snapshot = kSnap, .range = FieldRange::Positive}, ps.h...);
    f(FieldInfo{.name = "mat", .snapshot = kSnap}, ps.mat...);
    f(FieldInfo{.name = "id", .snapshot = kInVtu}, ps.id...);
    f(FieldInfo{.name = "burn", .fill = 1.0, .snapshot = kSnap | kIfExplosive, .digits = 6,
                .range = FieldRange::Fraction},
      ps.burn...);
    f(FieldInfo{.name = "m", .range = FieldRange::Positive}, ps.m...);
    f(FieldInfo{.name = "c", .range = FieldRange::NonNegative}, ps.c...);
    f(FieldInfo{.name = "t_light", .range = FieldRange::NotNaN}, ps.tLight...);
    for (int k = 0; k < D; ++k) f(FieldInfo{.name = "a", .component = k, .role = R::Derivative}, ps.a[k]...);
    f(FieldInfo{.name = "drho", .role = R::Derivative}, ps.drho...);
    f(FieldInfo{.name = "de", .role = R::Derivative}, ps.de...);
    f(FieldInfo{.name = "dh", .role = R::Derivative}, ps.dh...);
    f(FieldInfo{.name = "max_mu", .role = R::Derivative, .range = FieldRange::NonNegative}, ps.maxMu...);
    f(FieldInfo{.name = "boundary_power", .role = R::Derivative}, ps.boundaryPower...);
    f(FieldInfo{.name = "work_rate", .role = R::Derivative}, ps.workRate...);
    f(FieldInfo{.name = "fallback", .role = R::Derivative}, ps.fallback...);
    f(FieldInfo{.name = "peak_p", .role = R::Diagnostic, .fill = -std::numeric_limits<double>::infinity(),
                .range = FieldRange::NotNaN},
      ps.peakP...);
    f(FieldInfo{.name = "peak_t", .role = R::Diagnostic}, ps.peakT...);
    for (int k = 0; k < D; ++k) f(FieldInfo{.name = "peak_x", .component = k, .role = R::Diagnostic}, ps.peakX[k]...);
  }
  /// f(info, field) for every field: a std::vector of double, int32_t, int64_t or uint8_t.
  template <class F>
  void forEachField(F&& f) {
    zipFields(f, *this);
  }
  template <class F>
  void forEachField(F&& f) const {
    zipFields(f, *this);
  }

  std::size_t size() const { return rho.size(); }
  /// The owned particles' slots, [0, nReal), and the ghosts', [nReal, size()).
  IndexRange owned() const { return {0, nReal}; }
  IndexRange ghosts() const { return {nReal, size()}; }

  Vec<D> position(std::size_t i) const {
    Vec<D> r;
    for (int k = 0; k < D; ++k) r[k] = x[k][i];
    return r;
  }
  Vec<D> velocity(std::size_t i) const {
    Vec<D> r;
    for (int k = 0; k < D; ++k) r[k] = v[k][i];
    return r;
  }

  /// Resize the state fields to n entries (owned + ghosts), keeping the first ones.
  void resizeState(std::size_t n) {
    forEachField([n](const FieldInfo& f, auto& vec) {
      using T = typename std::decay_t<decltype(vec)>::value_type;
      if (f.role == FieldRole::State) vec.resize(n, static_cast<T>(f.fill));
    });
  }
  /// Size the owned-only fields to nReal: derivatives zeroed, diagnostics kept (new
  /// entries get their fill value).
  void resizeDerivatives() {
    forEachField([this](const FieldInfo& f, auto& vec) {
      using T = typename std::decay_t<decltype(vec)>::value_type;
      if (f.role == FieldRole::Derivative) vec.assign(nReal, static_cast<T>(f.fill));
      if (f.role == FieldRole::Diagnostic) vec.resize(nReal, static_cast<T>(f.fill));
    });
  }
  /// Copy the state of particle `from` to slot `to`, a ghost (id −1).
  void copyState(std::size_t from, std::size_t to) {
    forEachField([from, to](const FieldInfo& f, auto& vec) {
      if (f.role == FieldRole::State) vec[to] = vec[from];
    });
    id[to] = -1;
  }

  /// A new set holding the particles listed in `slots`, in that order, all owned (ids
  /// copied), with their state and diagnostics and zeroed derivatives.
  template <class Slots>
  Particles select(const Slots& slots) const {
    Particles q;
    q.resizeState(slots.size());
    q.nReal = slots.size();
    q.resizeDerivatives();
    zipFields(
        [&slots](const FieldInfo& f, auto& to, const auto& from) {
          if (f.role == FieldRole::Derivative) return;
          for (std::size_t s = 0; s < slots.size(); ++s) {
            const auto i = static_cast<std::size_t>(slots[s]);
            if (i < from.size()) to[s] = from[i];  // a ghost has no diagnostics: it keeps the fill
          }
        },
        q, *this);
    return q;
  }
};

/// Slots of the owned particles in increasing id order (ids are unique, not necessarily
/// 0 … n−1: the cut-out leaves gaps), whatever the memory order.
template <int D>
std::vector<std::size_t> orderById(const Particles<D>& P) {
  const std::size_t n = P.nReal;
  std::vector<std::size_t> slots(n);
  if (n == 0) return slots;
  std::int64_t lo = P.id[0], hi = P.id[0];
  for (const std::size_t i : P.owned()) lo = std::min(lo, P.id[i]), hi = std::max(hi, P.id[i]);
  const auto span = static_cast<std::size_t>(hi - lo) + 1;
  if (span > 4 * n) {  // sparse: sort
    std::iota(slots.begin(), slots.end(), std::size_t{0});
    std::sort(slots.begin(), slots.end(), [&P](std::size_t i, std::size_t j) { return P.id[i] < P.id[j]; });
    return slots;
  }
  // Dense (always without a cut-out, where span = n): bucket by id, then compact.
  constexpr std::size_t kNone = ~std::size_t{0};
  std::vector<std::size_t> bucket(span, kNone);
  for (const std::size_t i : P.owned()) bucket[static_cast<std::size_t>(P.id[i] - lo)] = i;
  std::size_t s = 0;
  for (const std::size_t i : bucket)
    if (i != kNone) slots[s++] = i;
  return slots;
}

}  // namespace undex
