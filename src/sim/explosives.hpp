// Explosives resolved at set-up: C-J state from the JWL constants, burn parameters, warnings.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "eos/chapman_jouguet.hpp"
#include "io/case.hpp"
#include "physics/burn.hpp"

namespace undex {

struct ExplosiveInfo {
  int material = -1;
  std::string name;
  CjState cj{};                       ///< computed from the JWL constants
  BurnParams burn;                    ///< D is the typed velocity if given, else cj.D
  std::vector<std::string> warnings;  ///< typed D or P_CJ more than 2 % from the computed ones
};

/// One entry per detonating material of the case.
std::vector<ExplosiveInfo> resolveExplosives(const CaseSpec& c);

}  // namespace undex
