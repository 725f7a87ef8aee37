// Rigid mirror walls: dummy particles rebuilt every step from the real ones near a wall.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <omp.h>

#include "boundary/ghost_source.hpp"
#include "boundary/velocity_program.hpp"
#include "core/parallel.hpp"
#include "core/parallel_errors.hpp"
#include "core/particles.hpp"
#include "core/scratch_vectors.hpp"

namespace undex {

/// An axis-aligned plane x_axis = position. side 0: the fluid lies above (a "min" face);
/// side 1: the fluid lies below (a "max" face).
struct MirrorPlane {
  int axis = 0;
  double position = 0.0;
  int side = 0;
  double velocity = 0.0;  ///< velocity of the wall along its axis [m/s] (0: fixed)
  /// A piston's prescribed velocity; position(t) = position0 + ∫u dt. Empty: fixed wall.
  std::optional<VelocityProgram> program;
  double position0 = 0.0;
  double time0 = 0.0;
};

/// Mirror particles for a set of planes (DESIGN §2, Boundaries): position reflected,
/// normal velocity v_n' = 2 v_wall − v_n, ρ, p, e, h, m copied. Planes are processed in
/// order and each mirrors the real particles and the mirrors of the planes before it,
/// so corners of orthogonal walls are filled.
template <int D>
class MirrorWalls : public GhostSource<D> {
 public:
  MirrorWalls() = default;
  explicit MirrorWalls(std::vector<MirrorPlane> planes) : planes_(std::move(planes)) {}

  const std::vector<MirrorPlane>& planes() const { return planes_; }

  /// Move the pistons to where their programs put them at time t.
  void setTime(double t) override {
    for (auto& w : planes_) {
      if (!w.program) continue;
      w.position = w.position0 + w.program->displacement(w.time0, t);
      w.velocity = w.program->at(t);
    }
  }
  bool empty() const { return planes_.empty(); }

  /// Append mirror particles (after the real ones and any mirrors already there, which
  /// are mirrored too); `reach` is the largest distance from a wall at which a particle
  /// can be a neighbour of a particle across it.
  void append(Particles<D>& P, double reach) const override {
    for (const auto& w : planes_) {
      const std::size_t n = P.size();
      auto near = [&](std::size_t j) {
        const double d = w.side == 0 ? P.x[w.axis][j] - w.position : w.position - P.x[w.axis][j];
        return d >= 0.0 && d < reach;
      };
      // Counted first, so that the arrays grow once per plane and not once per mirror. On
      // T threads each counts a contiguous range, and its mirrors follow the earlier
      // ranges': the same mirrors in the same order as on one thread.
      const int threads = static_cast<long>(n) > kParallelThreshold ? omp_get_max_threads() : 1;
      resizeGrowing(rangeStart_, static_cast<std::size_t>(threads) + 1);
      ParallelErrors errors;  // the arrays grow (allocate) inside the region
      bool grown = false;
#pragma omp parallel num_threads(threads) if (threads > 1)
      {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const auto nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t first = n * t / nt, last = n * (t + 1) / nt;
        std::size_t count = 0;
        for (std::size_t j = first; j < last; ++j) count += near(j) ? 1 : 0;
        rangeStart_[t + 1] = count;
#pragma omp barrier
#pragma omp single
        {
          rangeStart_[0] = n;
          for (std::size_t u = 0; u < nt; ++u) rangeStart_[u + 1] += rangeStart_[u];
          errors.run([&] {
            P.resizeState(rangeStart_[nt]);
            grown = true;
          });
        }  // the single's barrier: every thread sees `grown`
        std::size_t g = rangeStart_[t];
        for (std::size_t j = first; grown && j < last; ++j) {
          if (!near(j)) continue;
          P.copyState(j, g);
          P.x[w.axis][g] = 2.0 * w.position - P.x[w.axis][j];
          P.v[w.axis][g] = 2.0 * w.velocity - P.v[w.axis][j];
          ++g;
        }
      }
      errors.rethrow();
    }
  }

  /// A real particle that has crossed a wall is put back: position reflected, normal
  /// velocity reversed. Returns how many were put back (a sign of too large a step).
  std::size_t enforce(Particles<D>& P) const override {
    std::size_t crossed = 0;
    for (const auto& w : planes_) {
      for (std::size_t i = 0; i < P.nReal; ++i) {
        double& xi = P.x[w.axis][i];
        const bool out = w.side == 0 ? xi < w.position : xi > w.position;
        if (!out) continue;
        xi = 2.0 * w.position - xi;
        P.v[w.axis][i] = 2.0 * w.velocity - P.v[w.axis][i];
        ++crossed;
      }
    }
    return crossed;
  }

 private:
  std::vector<MirrorPlane> planes_;
  /// Scratch of append: where each thread's mirrors start (no allocation once grown).
  mutable std::vector<std::size_t> rangeStart_;
};

}  // namespace undex
