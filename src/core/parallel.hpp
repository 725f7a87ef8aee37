// Threading constants.
#pragma once

namespace undex {

/// Loops over fewer particles than this run on one thread: below it the cost of waking
/// the team exceeds the work (measured: a 400-particle Sod run is 40× slower on 2
/// threads than on 1 when the other core is busy).
inline constexpr long kParallelThreshold = 2048;

}  // namespace undex
