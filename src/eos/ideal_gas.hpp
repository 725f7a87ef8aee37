// Ideal (gamma-law) gas, for the analytic tests.
#pragma once

#include <cmath>
#include <string_view>

namespace undex {

/// p = (γ − 1) ρ e;  c² = γ p / ρ  (e.g. Toro, Riemann Solvers, §1.2).
struct IdealGas {
  static constexpr std::string_view kName = "ideal-gas";
  double gamma = 1.4;

  double pressure(double rho, double e) const { return (gamma - 1.0) * rho * e; }
  /// ∂p/∂ρ|_e = (γ−1)e, ∂p/∂e|_ρ = (γ−1)ρ → c² = (γ−1)e + p(γ−1)/ρ = γ(γ−1)e.
  double soundSpeed2(double rho, double e) const { return gamma * pressure(rho, e) / rho; }
  /// Inverse in e at fixed ρ: e = p / ((γ − 1) ρ).
  double energy(double rho, double p) const { return p / ((gamma - 1.0) * rho); }
};

}  // namespace undex
