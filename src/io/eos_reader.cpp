#include "io/eos_reader.hpp"

#include <limits>
#include <optional>

namespace undex {

namespace {

/// One scalar parameter of model M: its key, the member it fills, its allowed range
/// and, when optional, its default.
template <class M>
struct Param {
  std::string_view key;
  double M::*member;
  Range range;
  std::optional<double> fallback = std::nullopt;
};

/// An EosReader for a model whose parameters are all scalar doubles.
template <class M>
EosReader fromParams(std::vector<Param<M>> params, double minPressure, double minEnergy) {
  EosReader r;
  r.name = M::kName;
  for (const auto& p : params) r.keys.emplace_back(p.key);
  r.read = [params](const TableReader& t) {
    M model{};
    for (const auto& p : params) {
      model.*p.member =
          p.fallback ? t.number(p.key, *p.fallback, p.range) : t.requireNumber(p.key, p.range);
    }
    return Eos{model};
  };
  r.write = [params](const Eos& eos, toml::table& out) {
    const M& model = std::get<M>(eos);
    for (const auto& p : params) out.insert_or_assign(p.key, model.*p.member);
  };
  r.minPressure = minPressure;
  r.minEnergy = minEnergy;
  return r;
}

}  // namespace

const std::vector<EosReader>& eosReaders() {
  // Immutable after first use; built once so the std::function entries are shared.
  static const std::vector<EosReader> readers = {
      // p = (γ − 1) ρ e: a state needs p ≥ 0 and e ≥ 0.
      fromParams<IdealGas>({{"gamma", &IdealGas::gamma, Range::above(1.0)}}, 0.0, 0.0),
      // Defaults: the paper's water. Γ > 0 because a region given by pressure is set up
      // through e = (p − f(ρ))/(Γρ0). Tension and any energy are valid states.
      fromParams<MieGruneisen>(
          {{"rho0", &MieGruneisen::rho0, Range::above(0.0), MieGruneisen{}.rho0},
           {"c0", &MieGruneisen::c0, Range::above(0.0), MieGruneisen{}.c0},
           {"s", &MieGruneisen::s, Range::atLeast(0.0), MieGruneisen{}.s},
           {"gamma", &MieGruneisen::gamma, Range::above(0.0), MieGruneisen{}.gamma}},
          -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()),
      // Detonation products: every constant is required (no explosive is a sensible default).
      // ρ0, R1, R2 > 0 (V = ρ0/ρ and ω/(R V) divide by them); ω > 0 because a region given
      // by pressure is set up through e = (p − f(V))/(ωρ); A, B ≥ 0 (zero drops a term,
      // A = B = 0 is the γ-law gas γ = 1 + ω); e0 ≥ 0 (an inert products gas has none).
      // A region of products may start at any p ≥ 0; its energy has no bound, since the
      // JWL energy reference is arbitrary (p = 0 at ρ0 needs e = −f(1)/(ωρ0) < 0).
      fromParams<Jwl>({{"rho0", &Jwl::rho0, Range::above(0.0)},
                       {"A", &Jwl::A, Range::atLeast(0.0)},
                       {"B", &Jwl::B, Range::atLeast(0.0)},
                       {"R1", &Jwl::R1, Range::above(0.0)},
                       {"R2", &Jwl::R2, Range::above(0.0)},
                       {"omega", &Jwl::omega, Range::above(0.0)},
                       {"e0", &Jwl::e0, Range::atLeast(0.0)}},
                      0.0, -std::numeric_limits<double>::infinity()),
  };
  return readers;
}

const EosReader* findEosReader(std::string_view name) {
  for (const auto& r : eosReaders()) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::vector<std::string> eosNames() {
  std::vector<std::string> names;
  for (const auto& r : eosReaders()) names.emplace_back(r.name);
  return names;
}

}  // namespace undex
