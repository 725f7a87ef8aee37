// Exact solution of the Riemann problem for the 1D Euler equations of an ideal
// (gamma-law) gas, p = (gamma - 1) rho e.
//
// Reference: E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", 3rd ed., Springer 2009, chapter 4:
//   §4.2  wave structure; the star-region solution
//   §4.3  the pressure function f(p) = f_L(p) + f_R(p) + (u_R - u_L) = 0
//         (eqs. 4.5-4.9), its derivative (4.37), the pressure-positivity
//         (no-vacuum) condition (4.40) and the Newton iteration (4.44) with
//         the relative-change stopping test (4.45);
//   §4.4  the star densities behind a shock (4.50, 4.57) and a rarefaction
//         (4.53, 4.60), the wave speeds (4.52, 4.55, 4.59, 4.62);
//   §4.5  sampling the self-similar solution W(x/t), including the fans
//         (4.56, 4.63).
// The initial guess for p* is Toro's adaptive choice among the PVRS,
// two-rarefaction and two-shock approximations (§4.3.2, §9.5.1); it only
// changes the number of Newton steps, never the converged value.
// Equation numbers below are those of the 3rd edition.
//
// Header-only and independent of the undex library: it is a reference the
// validation cases and tests compare against, so it must not share code with
// what it checks.
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace undex::exact {

struct PrimitiveState {
  double rho;  // density
  double u;    // velocity
  double p;    // pressure
};

class RiemannSolution {
 public:
  // Solves for the star state of the Riemann problem with `left` for x < x0 and
  // `right` for x > x0 at t = 0. Throws std::invalid_argument for non-finite
  // or non-positive density/pressure, gamma <= 1, or data that generate vacuum
  // (Toro eq. 4.40); std::runtime_error if Newton fails to converge.
  RiemannSolution(PrimitiveState left, PrimitiveState right, double gamma)
      : left_(left), right_(right), gamma_(gamma) {
    validate(left, "left");
    validate(right, "right");
    if (!std::isfinite(gamma) || gamma <= 1.0) {
      throw std::invalid_argument("RiemannSolution: gamma must be finite and > 1, got " +
                                  std::to_string(gamma));
    }
    cLeft_ = std::sqrt(gamma_ * left_.p / left_.rho);
    cRight_ = std::sqrt(gamma_ * right_.p / right_.rho);

    // Pressure positivity condition, Toro eq. (4.40): (du)_crit > u_R - u_L.
    const double duCrit = 2.0 * (cLeft_ + cRight_) / (gamma_ - 1.0);
    if (!(duCrit > right_.u - left_.u)) {
      std::ostringstream msg;
      msg << "RiemannSolution: initial data generate vacuum (u_R - u_L = " << right_.u - left_.u
          << " >= 2(c_L + c_R)/(gamma - 1) = " << duCrit << ")";
      throw std::invalid_argument(msg.str());
    }

    solveStarPressure();
    // Toro eq. (4.9): u* = (u_L + u_R)/2 + (f_R(p*) - f_L(p*))/2.
    uStar_ = 0.5 * (left_.u + right_.u) +
             0.5 * (waveFunction(pStar_, right_, cRight_).f - waveFunction(pStar_, left_, cLeft_).f);
    rhoStarLeft_ = starDensity(left_);
    rhoStarRight_ = starDensity(right_);
  }

  double pStar() const { return pStar_; }
  double uStar() const { return uStar_; }
  double rhoStarLeft() const { return rhoStarLeft_; }
  double rhoStarRight() const { return rhoStarRight_; }
  double gamma() const { return gamma_; }
  int newtonIterations() const { return iterations_; }

  // The self-similar solution W(xi), xi = (x - x0)/t; Toro §4.5, fig. 4.14.
  PrimitiveState sample(double xi) const {
    const double g = gamma_;
    const double gm = g - 1.0;
    const double gp = g + 1.0;
    if (xi <= uStar_) {
      const PrimitiveState& w = left_;
      const double c = cLeft_;
      const double pr = pStar_ / w.p;
      if (pStar_ > w.p) {
        // Left shock, speed S_L from Toro eq. (4.52).
        const double sL = w.u - c * std::sqrt(gp / (2.0 * g) * pr + gm / (2.0 * g));
        return xi <= sL ? w : PrimitiveState{rhoStarLeft_, uStar_, pStar_};
      }
      // Left rarefaction: head S_HL = u_L - c_L, tail S_TL = u* - c*L, eq. (4.55).
      const double sHead = w.u - c;
      if (xi <= sHead) return w;
      const double cStar = c * std::pow(pr, gm / (2.0 * g));
      const double sTail = uStar_ - cStar;
      if (xi >= sTail) return {rhoStarLeft_, uStar_, pStar_};
      // Inside the left fan, Toro eq. (4.56).
      const double base = 2.0 / gp + gm / (gp * c) * (w.u - xi);
      return {w.rho * std::pow(base, 2.0 / gm), 2.0 / gp * (c + 0.5 * gm * w.u + xi),
              w.p * std::pow(base, 2.0 * g / gm)};
    }
    const PrimitiveState& w = right_;
    const double c = cRight_;
    const double pr = pStar_ / w.p;
    if (pStar_ > w.p) {
      // Right shock, speed S_R from Toro eq. (4.59).
      const double sR = w.u + c * std::sqrt(gp / (2.0 * g) * pr + gm / (2.0 * g));
      return xi >= sR ? w : PrimitiveState{rhoStarRight_, uStar_, pStar_};
    }
    // Right rarefaction: head S_HR = u_R + c_R, tail S_TR = u* + c*R, eq. (4.62).
    const double sHead = w.u + c;
    if (xi >= sHead) return w;
    const double cStar = c * std::pow(pr, gm / (2.0 * g));
    const double sTail = uStar_ + cStar;
    if (xi <= sTail) return {rhoStarRight_, uStar_, pStar_};
    // Inside the right fan, Toro eq. (4.63).
    const double base = 2.0 / gp - gm / (gp * c) * (w.u - xi);
    return {w.rho * std::pow(base, 2.0 / gm), 2.0 / gp * (-c + 0.5 * gm * w.u + xi),
            w.p * std::pow(base, 2.0 * g / gm)};
  }

  // The solution at position x and time t > 0 for a diaphragm at x0.
  PrimitiveState at(double x, double x0, double t) const {
    if (!(t > 0.0)) {
      throw std::invalid_argument("RiemannSolution::at: t must be > 0, got " + std::to_string(t));
    }
    return sample((x - x0) / t);
  }

  // Specific internal energy of the ideal gas, e = p / ((gamma - 1) rho).
  double energy(const PrimitiveState& s) const { return s.p / ((gamma_ - 1.0) * s.rho); }

 private:
  struct FunctionValue {
    double f;     // f_K(p)
    double dfdp;  // f_K'(p)
  };

  static void validate(const PrimitiveState& s, const char* side) {
    if (!std::isfinite(s.rho) || !std::isfinite(s.u) || !std::isfinite(s.p) || !(s.rho > 0.0) ||
        !(s.p > 0.0)) {
      std::ostringstream msg;
      msg << "RiemannSolution: " << side << " state must have finite u and rho > 0, p > 0; got rho="
          << s.rho << " u=" << s.u << " p=" << s.p;
      throw std::invalid_argument(msg.str());
    }
  }

  // Toro eqs. (4.6)-(4.7) and derivative (4.37):
  //   shock (p > p_K):  f_K = (p - p_K) sqrt(A_K / (p + B_K)),
  //                     A_K = 2/((gamma+1) rho_K), B_K = (gamma-1)/(gamma+1) p_K;
  //   rarefaction:      f_K = 2 c_K/(gamma-1) [(p/p_K)^((gamma-1)/(2 gamma)) - 1].
  FunctionValue waveFunction(double p, const PrimitiveState& w, double c) const {
    const double g = gamma_;
    if (p > w.p) {
      const double a = 2.0 / ((g + 1.0) * w.rho);
      const double b = (g - 1.0) / (g + 1.0) * w.p;
      const double q = std::sqrt(a / (p + b));
      return {(p - w.p) * q, q * (1.0 - 0.5 * (p - w.p) / (b + p))};
    }
    const double pr = p / w.p;
    return {2.0 * c / (g - 1.0) * (std::pow(pr, (g - 1.0) / (2.0 * g)) - 1.0),
            1.0 / (w.rho * c) * std::pow(pr, -(g + 1.0) / (2.0 * g))};
  }

  // Toro §4.3.2/§9.5.1: the PVRS guess if it lies in [p_min, p_max] and
  // p_max/p_min < 2; else the two-rarefaction guess if PVRS is below p_min;
  // else the two-shock guess with g_K evaluated at the PVRS pressure.
  double initialGuess() const {
    const double g = gamma_;
    const double pMin = std::min(left_.p, right_.p);
    const double pMax = std::max(left_.p, right_.p);
    const double pPv = std::max(0.0, 0.5 * (left_.p + right_.p) -
                                         0.125 * (right_.u - left_.u) * (left_.rho + right_.rho) *
                                             (cLeft_ + cRight_));
    if (pMax / pMin < 2.0 && pPv >= pMin && pPv <= pMax) return pPv;
    if (pPv < pMin) {
      const double z = (g - 1.0) / (2.0 * g);
      const double num = cLeft_ + cRight_ - 0.5 * (g - 1.0) * (right_.u - left_.u);
      const double den = cLeft_ / std::pow(left_.p, z) + cRight_ / std::pow(right_.p, z);
      return std::pow(num / den, 1.0 / z);
    }
    const double gL = std::sqrt(2.0 / ((g + 1.0) * left_.rho) /
                                (pPv + (g - 1.0) / (g + 1.0) * left_.p));
    const double gR = std::sqrt(2.0 / ((g + 1.0) * right_.rho) /
                                (pPv + (g - 1.0) / (g + 1.0) * right_.p));
    return (gL * left_.p + gR * right_.p - (right_.u - left_.u)) / (gL + gR);
  }

  // Newton iteration on f(p) = f_L + f_R + u_R - u_L = 0, Toro eq. (4.44),
  // stopped when 2|p_k - p_{k-1}|/(p_k + p_{k-1}) < 1e-12 (eq. 4.45).
  // f is monotone increasing and concave (Toro §4.3.1), so once p < p* the
  // iterates rise monotonically; a step to p <= 0 is replaced by a small
  // positive floor, as in Toro's routine STARPU.
  void solveStarPressure() {
    constexpr double kTolerance = 1e-12;
    constexpr int kMaxIterations = 200;
    const double du = right_.u - left_.u;
    const double pFloor = 1e-14 * std::min(left_.p, right_.p);
    double pOld = std::max(initialGuess(), pFloor);
    for (int k = 1; k <= kMaxIterations; ++k) {
      const FunctionValue fl = waveFunction(pOld, left_, cLeft_);
      const FunctionValue fr = waveFunction(pOld, right_, cRight_);
      double p = pOld - (fl.f + fr.f + du) / (fl.dfdp + fr.dfdp);
      if (!(p > pFloor)) p = pFloor;
      const double change = 2.0 * std::abs(p - pOld) / (p + pOld);
      pOld = p;
      if (change < kTolerance) {
        pStar_ = p;
        iterations_ = k;
        return;
      }
    }
    throw std::runtime_error("RiemannSolution: Newton iteration for p* did not converge");
  }

  // Star density behind the K wave: shock, Toro eqs. (4.50)/(4.57);
  // rarefaction (isentropic), eqs. (4.53)/(4.60).
  double starDensity(const PrimitiveState& w) const {
    const double pr = pStar_ / w.p;
    if (pStar_ > w.p) {
      const double g6 = (gamma_ - 1.0) / (gamma_ + 1.0);
      return w.rho * (pr + g6) / (g6 * pr + 1.0);
    }
    return w.rho * std::pow(pr, 1.0 / gamma_);
  }

  PrimitiveState left_;
  PrimitiveState right_;
  double gamma_;
  double cLeft_ = 0.0;
  double cRight_ = 0.0;
  double pStar_ = 0.0;
  double uStar_ = 0.0;
  double rhoStarLeft_ = 0.0;
  double rhoStarRight_ = 0.0;
  int iterations_ = 0;
};

}  // namespace undex::exact
