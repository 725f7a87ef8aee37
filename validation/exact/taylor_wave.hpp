// Exact self-similar solution of a planar Chapman–Jouguet detonation lit at a rigid wall
// (x = 0, t = 0) in a JWL explosive at rest at p = 0: the Taylor wave.
//
// References: G. I. Taylor, "The dynamics of the combustion products behind plane and
// spherical detonation fronts in explosives", Proc. R. Soc. Lond. A 200 (1950) 235–247;
// Ya. B. Zel'dovich, Yu. P. Raizer, "Physics of Shock Waves and High-Temperature
// Hydrodynamic Phenomena", ch. I §§17–18 / ch. XII; W. Fickett, W. C. Davis,
// "Detonation" (1979), §2C (the C-J state) and §2D (the simple flow behind it).
//
// Structure, with ξ = x/t:
//   ξ > D            unreacted explosive at rest: p = 0, ρ = ρ0, u = 0 (c reported as 0:
//                    the products' EOS does not describe the unreacted solid, and nothing
//                    runs ahead of the front);
//   ξ = D            the C-J state (ρ_CJ, p_CJ, u_CJ, c_CJ), D = u_CJ + c_CJ (also for ξ a
//                    few ulps above D, so that x = D t returns it);
//   c_pl < ξ < D     a centred simple wave: the C+ characteristics are the straight lines
//                    u + c = ξ, and the C− invariant is uniform,
//                      u − ∫_{ρ_CJ}^{ρ} (c/ρ) dρ = u_CJ;
//   ξ ≤ c_pl         the plateau at rest next to the wall, u = 0, where the invariant gives
//                      ∫_{ρ_pl}^{ρ_CJ} (c/ρ) dρ = u_CJ,   c_pl = c(ρ_pl).
// The whole fan lies on the C-J isentrope of the products. For JWL, with V = ρ0/ρ (the
// isentropes of p = f(V) + ω ρ0 e / V solve d(ρ0 e)/dV = −p; Lee, Hornig & Kury 1968):
//   p_s(V)  = A e^(−R1 V) + B e^(−R2 V) + C V^(−(1+ω)),
//   ρ0 e_s  = (A/R1) e^(−R1 V) + (B/R2) e^(−R2 V) + (C/ω) V^(−ω),
//   C       = (p_CJ − A e^(−R1 V_CJ) − B e^(−R2 V_CJ)) V_CJ^(1+ω),
//   c² = −v² dp_s/dv = (V²/ρ0) S(V),   S = −dp_s/dV = A R1 e^(−R1V) + B R2 e^(−R2V)
//                                                    + (1+ω) C V^(−(2+ω)),
//   ∫_{ρ_CJ}^{ρ} (c/ρ) dρ = −∫_{V_CJ}^{V} (c/V) dV = −∫_{V_CJ}^{V} sqrt(S/ρ0) dV,
// the last by composite 5-point Gauss–Legendre quadrature on panels ≤ 0.005 wide
// (error far below round-off for these smooth integrands). Along the fan
// d(u + c)/dV = V S'(V) / (2 sqrt(ρ0 S)) < 0, so u + c = ξ has one root in [V_CJ, V_pl].
//
// The C-J point is found here independently of src/eos/chapman_jouguet.cpp (which
// minimises D² with the EOS object's sound speed): on the products' Hugoniot from
// (ρ0, p = 0, e0),
//   p_H(V) = (f(V) + ω ρ0 e0 / V) / (1 − ω (1 − V)/(2V)),   V ∈ (ω/(2 + ω), 1),
// the Rayleigh line's slope p_H/(1 − V) (in the p–V plane, ρ0 D² = p_H/(1 − V)) equals the
// slope S of the isentrope through that point (Fickett & Davis §2B: the C-J point is where
// Rayleigh line, Hugoniot and isentrope touch); that root is found by bisection.
//
// Header-only; it reads the JWL parameters from the Jwl struct and nothing else of the
// undex library, so that it stays a reference for what the library computes.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "eos/jwl.hpp"

namespace undex::exact {

struct TaylorState {
  double p;    ///< pressure [Pa]
  double rho;  ///< density [kg/m³]
  double u;    ///< velocity, + away from the wall [m/s]
  double c;    ///< sound speed [m/s]
};

class TaylorWave {
 public:
  /// Throws std::invalid_argument for non-positive ρ0, R1, R2, ω or negative A, B, e0, and
  /// std::runtime_error if the C-J point or the plateau cannot be found.
  explicit TaylorWave(const undex::Jwl& eos)
      : rho0_(eos.rho0), a_(eos.A), b_(eos.B), r1_(eos.R1), r2_(eos.R2), omega_(eos.omega),
        e0_(eos.e0) {
    if (!(rho0_ > 0.0) || !(r1_ > 0.0) || !(r2_ > 0.0) || !(omega_ > 0.0) || !(a_ >= 0.0) ||
        !(b_ >= 0.0) || !(e0_ > 0.0) ||
        !std::isfinite(rho0_ + a_ + b_ + r1_ + r2_ + omega_ + e0_)) {
      throw std::invalid_argument("TaylorWave: need finite rho0, R1, R2, omega, e0 > 0, A, B >= 0");
    }
    solveCj();
    solvePlateau();
  }

  /// The state at x ≥ 0, t > 0 (header comment).
  TaylorState state(double x, double t) const {
    if (!(t > 0.0) || !(x >= 0.0) || !std::isfinite(x) || !std::isfinite(t)) {
      std::ostringstream msg;
      msg << "TaylorWave::state: need x >= 0 and t > 0 (finite), got x = " << x << ", t = " << t;
      throw std::invalid_argument(msg.str());
    }
    const double xi = x / t;
    // x = D t gives the C-J state even when x/t rounds a few ulps above D.
    if (xi > d_ * (1.0 + 4.0 * std::numeric_limits<double>::epsilon())) {
      return {0.0, rho0_, 0.0, 0.0};
    }
    if (xi >= d_) return cjState();
    if (xi <= cPlateau_) return {isentropePressureV(vPlateau_), rho0_ / vPlateau_, 0.0, cPlateau_};
    const double v = fanVolume(xi);
    return {isentropePressureV(v), rho0_ / v, uCj_ - invariantIntegralV(v), soundSpeedV(v)};
  }

  double detonationSpeed() const { return d_; }
  /// The C-J state: the limit of state(x, t) as x → D t from behind.
  TaylorState cjState() const { return {pCj_, rho0_ / vCj_, uCj_, cCj_}; }
  double plateauPressure() const { return isentropePressureV(vPlateau_); }
  double plateauDensity() const { return rho0_ / vPlateau_; }
  /// c_pl: the plateau is 0 ≤ x ≤ c_pl t.
  double plateauSoundSpeed() const { return cPlateau_; }

  /// p_s(ρ) on the C-J isentrope.
  double isentropePressure(double rho) const { return isentropePressureV(rho0_ / rho); }
  /// e_s(ρ) on the C-J isentrope, in the JWL's own energy reference (p = f + ωρe).
  double isentropeEnergy(double rho) const {
    const double v = rho0_ / rho;
    return (a_ / r1_ * std::exp(-r1_ * v) + b_ / r2_ * std::exp(-r2_ * v) +
            c_ / omega_ * std::pow(v, -omega_)) /
           rho0_;
  }
  /// c(ρ) = sqrt(−v² dp_s/dv) on the C-J isentrope.
  double isentropeSoundSpeed(double rho) const { return soundSpeedV(rho0_ / rho); }
  /// ∫_{ρ_CJ}^{ρ} (c/ρ) dρ along the C-J isentrope (negative for ρ < ρ_CJ).
  double isentropeIntegral(double rho) const { return -invariantIntegralV(rho0_ / rho); }
  /// The isentrope's constant C in p_s = A e^(−R1V) + B e^(−R2V) + C V^(−(1+ω)) [Pa].
  double isentropeConstant() const { return c_; }

 private:
  double expA(double v) const { return a_ * std::exp(-r1_ * v); }
  double expB(double v) const { return b_ * std::exp(-r2_ * v); }

  /// f(V) = A(1 − ω/(R1V))e^(−R1V) + B(1 − ω/(R2V))e^(−R2V).
  double coldPressure(double v) const {
    return expA(v) * (1.0 - omega_ / (r1_ * v)) + expB(v) * (1.0 - omega_ / (r2_ * v));
  }
  /// p_H(V) from (ρ0, 0, e0) (header comment).
  double hugoniotPressure(double v) const {
    return (coldPressure(v) + omega_ * rho0_ * e0_ / v) / (1.0 - omega_ * (1.0 - v) / (2.0 * v));
  }
  /// Rayleigh slope minus the slope of the isentrope through (V, p_H(V)).
  double tangency(double v) const {
    const double p = hugoniotPressure(v);
    const double slope = r1_ * expA(v) + r2_ * expB(v) +
                         (1.0 + omega_) * (p - expA(v) - expB(v)) / v;
    return p / (1.0 - v) - slope;
  }

  void solveCj() {
    // The tangency function is −∞ at V_lim = ω/(2+ω) and +∞ at V = 1: scan for the first
    // sign change, then bisect to adjacent doubles.
    const double vLim = omega_ / (2.0 + omega_);
    constexpr int kScan = 1000;
    double lo = 0.0;
    double hi = 0.0;
    bool found = false;
    double prevV = vLim + (1.0 - vLim) * 0.5 / kScan;
    for (int k = 1; k < kScan && !found; ++k) {
      const double v = vLim + (1.0 - vLim) * (k + 0.5) / kScan;
      if (tangency(prevV) < 0.0 && tangency(v) >= 0.0) {
        lo = prevV;
        hi = v;
        found = true;
      }
      prevV = v;
    }
    if (!found) throw std::runtime_error("TaylorWave: no C-J point on the products' Hugoniot");
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (tangency(mid) < 0.0 ? lo : hi) = mid;
    }
    vCj_ = 0.5 * (lo + hi);
    pCj_ = hugoniotPressure(vCj_);
    d_ = std::sqrt(pCj_ / (rho0_ * (1.0 - vCj_)));
    uCj_ = d_ * (1.0 - vCj_);
    c_ = (pCj_ - expA(vCj_) - expB(vCj_)) * std::pow(vCj_, 1.0 + omega_);
    cCj_ = soundSpeedV(vCj_);
  }

  void solvePlateau() {
    // ∫_{V_CJ}^{V} sqrt(S/ρ0) dV rises with V; find V_pl where it reaches u_CJ.
    double lo = vCj_;
    double hi = 2.0 * vCj_;
    while (invariantIntegralV(hi) < uCj_) {
      lo = hi;
      hi *= 2.0;
      if (hi > 1e4) throw std::runtime_error("TaylorWave: the products cannot be brought to rest");
    }
    vPlateau_ = newton(lo, hi, [&](double v) {
      return Residual{invariantIntegralV(v) - uCj_, std::sqrt(isentropeSlope(v) / rho0_)};
    });
    cPlateau_ = soundSpeedV(vPlateau_);
  }

  /// V in the fan where u + c = ξ.
  double fanVolume(double xi) const {
    return newton(vCj_, vPlateau_, [&](double v) {
      const double s = isentropeSlope(v);
      const double ds = -r1_ * r1_ * expA(v) - r2_ * r2_ * expB(v) -
                        (1.0 + omega_) * (2.0 + omega_) * c_ * std::pow(v, -(3.0 + omega_));
      return Residual{uCj_ - invariantIntegralV(v) + soundSpeedV(v) - xi,
                      v * ds / (2.0 * std::sqrt(rho0_ * s))};
    });
  }

  struct Residual {
    double value, slope;
  };
  /// Newton for a root of a monotone function in [lo, hi] (values of opposite sign at the
  /// ends), bisecting whenever a step would leave the shrinking bracket.
  template <class F>
  static double newton(double lo, double hi, F f) {
    const double fLo = f(lo).value;
    if (fLo == 0.0) return lo;
    const bool rising = fLo < 0.0;
    double v = 0.5 * (lo + hi);
    for (int it = 0; it < 200; ++it) {
      const Residual r = f(v);
      if (r.value == 0.0) return v;
      ((r.value < 0.0) == rising ? lo : hi) = v;
      double next = v - r.value / r.slope;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::fabs(next - v) <= 1e-15 * v) return next;
      v = next;
    }
    return v;
  }

  double isentropePressureV(double v) const {
    return expA(v) + expB(v) + c_ * std::pow(v, -(1.0 + omega_));
  }
  /// S(V) = −dp_s/dV.
  double isentropeSlope(double v) const {
    return r1_ * expA(v) + r2_ * expB(v) + (1.0 + omega_) * c_ * std::pow(v, -(2.0 + omega_));
  }
  /// c = V sqrt(S/ρ0).
  double soundSpeedV(double v) const { return v * std::sqrt(isentropeSlope(v) / rho0_); }
  /// ∫_{V_CJ}^{V} sqrt(S/ρ0) dV by composite 5-point Gauss–Legendre.
  double invariantIntegralV(double v) const {
    constexpr double kPanel = 0.005;
    const double x1 = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
    const double x2 = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
    const double w0 = 128.0 / 225.0;
    const double w1 = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
    const double w2 = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
    const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(v - vCj_) / kPanel)));
    const double h = (v - vCj_) / n;
    auto g = [&](double s) { return std::sqrt(isentropeSlope(s) / rho0_); };
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
      const double mid = vCj_ + (k + 0.5) * h;
      const double half = 0.5 * h;
      sum += half * (w0 * g(mid) + w1 * (g(mid - x1 * half) + g(mid + x1 * half)) +
                     w2 * (g(mid - x2 * half) + g(mid + x2 * half)));
    }
    return sum;
  }

  double rho0_, a_, b_, r1_, r2_, omega_, e0_;
  double vCj_ = 0.0, pCj_ = 0.0, d_ = 0.0, uCj_ = 0.0, cCj_ = 0.0;
  double c_ = 0.0;  ///< isentrope constant C
  double vPlateau_ = 0.0, cPlateau_ = 0.0;
};

}  // namespace undex::exact
