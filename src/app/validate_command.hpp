// `undex validate`: run validation/validate.py of the source tree this binary was built from.
#pragma once

#include <string>
#include <vector>

namespace undex::app {

struct ValidateOptions {
  bool quick = false;               ///< the coarse, fast variants; report in runs/validation/
  std::vector<std::string> only;    ///< case names (validation/<case>/); empty: all
  int threads = 0;                  ///< OpenMP threads per run; 0: the script's default (all cores)
  bool reuseRuns = false;           ///< keep completed run directories of an earlier validation
};

/// Runs `/usr/bin/python3 <source dir>/validation/validate.py --undex <this binary> ...` and
/// returns its exit status (0: every bounded check passed; 1: one failed; 2: usage error),
/// or 2 with a message when the script or the interpreter is missing.
int runValidate(const ValidateOptions& o, const char* argv0);

}  // namespace undex::app
