// Running a case end to end: set-up, time loop, snapshots, log and summary.
#pragma once

#include <filesystem>
#include <string>

#include "io/case.hpp"

namespace undex {

struct RunOptions {
  std::filesystem::path outDir;  ///< where case.toml, snapshots/, summary.json and undex.log go
  int threads = 0;               ///< OpenMP threads; 0 = all cores
  bool quiet = false;            ///< no progress line
};

struct RunOutcome {
  int exitCode = 0;       ///< 0 completed, 3 unstable
  std::string status;     ///< "completed" or "unstable"
  std::string message;    ///< the diagnostic when unstable
};

/// Runs the case. The Simulation is built (and the case checked against its particles)
/// before anything is written, so a case that cannot start leaves no output.
RunOutcome runCase(const CaseSpec& c, const RunOptions& o);

/// What `undex info` prints: particle counts per material, memory estimate, first dt.
std::string caseInfo(const CaseSpec& c);

/// The snapshot times of a case: output.times, multiples of output.interval, the start
/// (if output.initial) and the end (if output.final), sorted and unique.
std::vector<double> snapshotTimes(const CaseSpec& c);

}  // namespace undex
