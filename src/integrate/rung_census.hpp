// Which rungs the particles of one big step of individual time steps are on, and why the
// deepest one is needed.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "integrate/timestep.hpp"

namespace undex {

/// The rungs of one big step of individual time steps (src/integrate/block_steps.hpp), as
/// chosen at its start: rung r steps 2^−r Δ. `own` counts the rung each particle's own
/// stable step gives (particleStep), `limited` the rung it steps on after the limiter;
/// `deepest` is the shortest own rung and `setters` says which particles put it there:
/// their number per material and per term of the step rule (StepLimit).
struct RungCensus {
  static constexpr std::size_t kLimits = 3;  ///< the StepLimit terms
  double start = 0.0;                        ///< the big step's start time [s]
  double dtBig = 0.0;                        ///< Δ [s]
  std::vector<std::size_t> own, limited;     ///< particles per rung
  int deepest = 0;
  std::vector<std::size_t> setters;  ///< [material · kLimits + StepLimit]: particles on `deepest` by own step

  std::size_t settersOf(int material, StepLimit limit) const {
    const auto k = static_cast<std::size_t>(material) * kLimits + static_cast<std::size_t>(limit);
    return k < setters.size() ? setters[k] : 0;
  }
};

/// The rung of a step of `length` ticks in a big step of `ticks`: log2(ticks / length).
inline int rungOf(std::int64_t length, std::int64_t ticks) {
  int r = 0;
  while (r < 62 && (ticks >> r) > length) ++r;
  return r;
}

/// Count into c the rungs of the first n lengths `own` (before the limiter) and `limited`
/// (after it), in ticks of a big step of `ticks`, and who sets the deepest own rung:
/// limitOf(i) is the StepLimit of particle i's own step, mat[i] its material. Serial, O(n):
/// once per big step; c's arrays keep their capacity.
template <class LimitOf>
void takeRungCensus(RungCensus& c, double start, double dtBig, std::int64_t ticks, const std::vector<std::int64_t>& own,
                    const std::vector<std::int64_t>& limited, const std::vector<std::int32_t>& mat, std::size_t n,
                    std::size_t materials, const LimitOf& limitOf) {
  c.start = start;
  c.dtBig = dtBig;
  c.own.clear();
  c.limited.clear();
  // Room for every rung rungOf gives: no growth later, when a deeper rung appears.
  c.own.reserve(63);
  c.limited.reserve(63);
  c.deepest = 0;
  auto count = [&](std::vector<std::size_t>& hist, int r) {
    if (hist.size() <= static_cast<std::size_t>(r)) hist.resize(static_cast<std::size_t>(r) + 1, 0);
    ++hist[static_cast<std::size_t>(r)];
  };
  for (std::size_t i = 0; i < n; ++i) {
    const int r = rungOf(own[i], ticks);
    count(c.own, r);
    count(c.limited, rungOf(limited[i], ticks));
    c.deepest = std::max(c.deepest, r);
  }
  c.setters.assign(materials * RungCensus::kLimits, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (rungOf(own[i], ticks) != c.deepest) continue;
    const auto k = static_cast<std::size_t>(mat[i]) * RungCensus::kLimits + static_cast<std::size_t>(limitOf(i));
    ++c.setters[k];
  }
}

}  // namespace undex
