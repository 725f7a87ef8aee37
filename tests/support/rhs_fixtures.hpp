// Options shared by the right-hand-side tests.
#pragma once

#include "physics/rhs_options.hpp"

namespace undex::testing {

/// Two materials whose viscosities differ (α 3 and 0.5), so that the pair means act, in the
/// geometry of radial index alpha.
inline RhsOptions twoMaterials(int alpha) {
  RhsOptions opt;
  opt.alpha = alpha;
  opt.setViscosity({.alpha = {3.0, 0.5}, .beta = {2.0, 2.0}, .eta = {0.01, 0.01}});
  return opt;
}

}  // namespace undex::testing
