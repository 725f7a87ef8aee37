// The equation-of-state variant: one alternative per model, picked per material at run time.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>
#include <variant>

#include "eos/ideal_gas.hpp"
#include "eos/jwl.hpp"
#include "eos/mie_gruneisen.hpp"

namespace undex {

/// Every EOS model. Adding one: its header, this list, its name in the case reader,
/// and its entry in the shared EOS consistency test.
using Eos = std::variant<IdealGas, MieGruneisen, Jwl>;

/// Smallest sound speed squared the solver accepts [m²/s²]; keeps dt finite in voids.
inline constexpr double kSoundSpeed2Floor = 1e-12;

inline double pressure(const Eos& eos, double rho, double e) {
  return std::visit([&](const auto& m) { return m.pressure(rho, e); }, eos);
}
/// c = sqrt(max(c², floor)), c² = ∂p/∂ρ|_e + (p/ρ²) ∂p/∂e|_ρ (DESIGN §2).
inline double soundSpeed(const Eos& eos, double rho, double e) {
  const double c2 = std::visit([&](const auto& m) { return m.soundSpeed2(rho, e); }, eos);
  return std::sqrt(std::max(c2, kSoundSpeed2Floor));
}
/// Specific internal energy that gives pressure p at density rho.
inline double energyFromPressure(const Eos& eos, double rho, double p) {
  return std::visit([&](const auto& m) { return m.energy(rho, p); }, eos);
}
inline std::string_view eosName(const Eos& eos) {
  return std::visit([](const auto& m) { return m.kName; }, eos);
}

}  // namespace undex
