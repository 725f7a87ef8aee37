// A circular (2D) or spherical (3D) piston: mirror particles about a moving sphere.
#pragma once

#include <cmath>
#include <cstddef>

#include "boundary/ghost_source.hpp"
#include "boundary/velocity_program.hpp"
#include "core/particles.hpp"

namespace undex {

/// The fluid lies outside |x − c| = R(t), R(t) = R0 + ∫u dt. A particle at distance ρ
/// from c with ρ − R < reach gets a mirror at distance 2R − ρ along the same ray, radial
/// velocity v_r' = 2u − v_r, tangential velocity and ρ, p, e, h, m copied (the curved
/// analogue of the plane mirror of DESIGN §2). Needs R ≥ reach so that mirrors do not
/// fold through the centre.
template <int D>
class RadialPiston : public GhostSource<D> {
 public:
  RadialPiston(Vec<D> center, double radius0, double time0, VelocityProgram program)
      : c_(center), r0_(radius0), t0_(time0), program_(std::move(program)), radius_(radius0),
        velocity_(program_.at(time0)) {}

  double radius() const { return radius_; }
  double velocity() const { return velocity_; }

  void setTime(double t) override {
    radius_ = r0_ + program_.displacement(t0_, t);
    velocity_ = program_.at(t);
  }

  bool inside(const Vec<D>& x) const { return norm(x - c_) < radius_; }

  void append(Particles<D>& P, double reach) const override {
    const std::size_t n = P.nReal;
    // A particle at `dist` from the centre is mirrored if it is outside, within reach.
    auto near = [&](double dist) { return !(dist - radius_ >= reach || dist < radius_ || dist == 0.0); };
    // Counted first, so that the arrays grow once and not once per mirror.
    std::size_t count = 0;
    for (std::size_t j = 0; j < n; ++j) count += near(norm(P.position(j) - c_)) ? 1 : 0;
    std::size_t g = P.size();
    P.resizeState(g + count);
    for (std::size_t j = 0; j < n; ++j) {
      const Vec<D> d = P.position(j) - c_;
      const double dist = norm(d);
      if (!near(dist)) continue;
      const Vec<D> nHat = (1.0 / dist) * d;
      P.copyState(j, g);
      const double vr = dot(P.velocity(j), nHat);
      const double vrMirror = 2.0 * velocity_ - vr;
      for (int k = 0; k < D; ++k) {
        P.x[k][g] = c_[k] + (2.0 * radius_ - dist) * nHat[k];
        P.v[k][g] = P.v[k][j] + (vrMirror - vr) * nHat[k];
      }
      ++g;
    }
  }

  /// A real particle inside the piston is put back outside, mirrored, radial velocity
  /// 2u − v_r. Returns how many.
  std::size_t enforce(Particles<D>& P) const override {
    std::size_t crossed = 0;
    for (std::size_t i = 0; i < P.nReal; ++i) {
      const Vec<D> d = P.position(i) - c_;
      const double dist = norm(d);
      if (dist >= radius_ || dist == 0.0) continue;
      const Vec<D> nHat = (1.0 / dist) * d;
      const double vr = dot(P.velocity(i), nHat);
      for (int k = 0; k < D; ++k) {
        P.x[k][i] = c_[k] + (2.0 * radius_ - dist) * nHat[k];
        P.v[k][i] += (2.0 * velocity_ - 2.0 * vr) * nHat[k];
      }
      ++crossed;
    }
    return crossed;
  }

 private:
  Vec<D> c_;
  double r0_, t0_;
  VelocityProgram program_;
  double radius_, velocity_;
};

}  // namespace undex
