// What a run does to its output directory (src/sim/run.cpp; docs/outputs.md § The output
// directory): checked before the set-up, which may fail; prepared after it, before the
// first file is written: the earlier run there replaced, the run of a restart's checkpoint
// copied into another directory, a killed run's temporary files deleted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/case.hpp"
#include "io/output_dir.hpp"
#include "sim/run.hpp"

namespace undex {

struct OutputProgress;  // io/checkpoint.hpp

struct OutputDirPlan {
  RunFiles replaced;               ///< the files of the earlier run there that this run deletes
  std::filesystem::path copyFrom;  ///< a restart into another directory: the checkpoint's, whose run it copies
};

/// Checks that the run may write into o.outDir: claimOutputDir (it replaces a run of the
/// same case, or of any with o.overwrite; throws OutputDirError otherwise), except for a
/// restart in its checkpoint's directory, which continues the run there.
OutputDirPlan planOutputDir(const CaseSpec& c, const RunOptions& o);

/// Lines for the log; the warnings also go to stderr.
struct OutputDirNotes {
  std::vector<std::string> notes, warnings;
};

/// Carries out `plan`. A restart into another directory copies there the run of the
/// checkpoint's directory up to the checkpoint (`resumed`): undex.log, the snapshots
/// written before it, and the diagnostics it appends to, cut at their checkpointed sizes.
/// The rest (index.csv, the .pvd files, case.toml, the end-of-run files) the run writes
/// anew, so the other directory holds the whole run and the first is left as it was.
/// Last, the temporary files a killed run left (checkpoint.h5.tmp, …) are deleted.
OutputDirNotes prepareOutputDir(const OutputDirPlan& plan, const CaseSpec& c, const RunOptions& o,
                                const OutputProgress& resumed);

}  // namespace undex
