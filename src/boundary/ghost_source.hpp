// The one interface behind which every kind of ghost particle is made.
#pragma once

#include <cstddef>

#include "core/particles.hpp"

namespace undex {

/// Something that lays ghost particles after the owned ones: a mirror wall, the symmetry
/// axis, a moving piston, later the halo of another MPI rank. The Simulation holds a list
/// of them and calls them in order; physics code reads ghosts as neighbours and never asks
/// where one came from (DESIGN §3, "Where the engine grows next").
template <int D>
class GhostSource {
 public:
  virtual ~GhostSource() = default;
  /// Move to where the source is at time t (a piston's position and velocity).
  virtual void setTime(double t) = 0;
  /// Append the ghosts of the particles already in P (owned, and the ghosts of the sources
  /// before this one) that lie within `reach` of the source: the largest distance at which
  /// a particle can be a neighbour of one across it.
  virtual void append(Particles<D>& P, double reach) const = 0;
  /// Put back the owned particles that have crossed the source; returns how many.
  virtual std::size_t enforce(Particles<D>& P) const = 0;
};

}  // namespace undex
