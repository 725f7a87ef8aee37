// The thermal-energy term that makes a kick-drift-kick step conserve total energy.
#pragma once

namespace undex {

/// The heat a particle's kick-drift-kick step [t0, t0 + τ] adds to its specific internal
/// energy besides ½τ(ė0 + ė1), so that its total energy changes by exactly the work of
/// its forces integrated as its kicks integrate them:
///   Δ(e + ½|v|²) = ½τ [(ė0 + ṽ0·a0) + (ė1 + ṽ1·a1)],
/// with ṽ0, ṽ1 the velocities the right-hand sides were evaluated with (the predicted ones,
/// not the kicked ones). Between a pair, ė + ṽ·a is antisymmetric at one evaluation (the
/// pair's work goes to the heat of its two particles), so the sum over the particles is
/// the boundaries' work alone, with no truncation error of the step in it:
///   δe = ½τ (ṽ0·a0 + ṽ1·a1) − (½|v1|² − ½|v0|²).
/// The plain leap-frog gains τ²/8 Σ m (|a0 − a_prev|² + |a1 − a0|²) a step where the
/// accelerations change, at shocks. This is the compatible differencing of Owen (2014,
/// Int. J. Numer. Meth. Fluids 75:749; arXiv:0906.3029) in its simplest split: each
/// pair's correction goes wholly to the particle whose velocity it involves.
/// half = ½τ; q0, q1 = ṽ·a at the two ends [W/kg]; ke0, ke1 = ½|v|² at the two ends [J/kg].
inline double compatibleHeat(double half, double q0, double q1, double ke0, double ke1) {
  return half * (q0 + q1) - (ke1 - ke0);
}

}  // namespace undex
