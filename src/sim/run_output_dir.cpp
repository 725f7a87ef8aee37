#include "sim/run_output_dir.hpp"

#include <algorithm>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/checkpoint.hpp"
#include "io/snapshot_outputs.hpp"

namespace undex {

namespace fs = std::filesystem;

namespace {

/// The directory of the checkpoint a run restarts from.
fs::path checkpointDir(const RunOptions& o) {
  return o.restart.has_parent_path() ? o.restart.parent_path() : fs::path(".");
}

/// A restart that writes into the directory of its checkpoint, continuing the run there.
bool restartsInPlace(const RunOptions& o) {
  std::error_code ec;
  return !o.restart.empty() && fs::equivalent(checkpointDir(o), o.outDir, ec);
}

}  // namespace

OutputDirPlan planOutputDir(const CaseSpec& c, const RunOptions& o) {
  OutputDirPlan plan;
  if (restartsInPlace(o)) return plan;
  plan.replaced = claimOutputDir(o.outDir, c.name, o.overwrite);
  if (!o.restart.empty()) plan.copyFrom = checkpointDir(o);
  return plan;
}

OutputDirNotes prepareOutputDir(const OutputDirPlan& plan, const CaseSpec& c, const RunOptions& o,
                                const OutputProgress& resumed) {
  OutputDirNotes out;
  if (!plan.replaced.empty()) {
    removeRunFiles(plan.replaced);
    out.notes.push_back(fmt::format("deleted the files of the earlier run in {}: {}", plan.replaced.dir.string(),
                                    describe(plan.replaced)));
  }
  if (!plan.copyFrom.empty()) {
    std::vector<fs::path> whole{"undex.log"};
    for (std::size_t k = 0; k < resumed.snapshotTimes.size(); ++k)
      for (const std::string& f : snapshotFiles(c, k)) whole.push_back(fs::path("snapshots") / f);
    const std::vector<fs::path> missing = copyRunFiles(plan.copyFrom, o.outDir, whole, resumed.appendedFiles);
    out.notes.push_back(fmt::format("copied from {} the run up to its checkpoint: undex.log, {} snapshots, {} "
                                    "diagnostics files",
                                    plan.copyFrom.string(), resumed.snapshotTimes.size(), resumed.appendedFiles.size()));
    if (!missing.empty()) {
      std::vector<std::string> names;
      for (std::size_t k = 0; k < std::min<std::size_t>(missing.size(), 4); ++k) names.push_back(missing[k].string());
      out.warnings.push_back(fmt::format("{} lacks {} file{} of the run up to its checkpoint ({}{}), so {} does too",
                                         plan.copyFrom.string(), missing.size(), missing.size() == 1 ? "" : "s",
                                         fmt::join(names, ", "), missing.size() > names.size() ? ", …" : "",
                                         o.outDir.string()));
    }
  }
  if (const std::vector<fs::path> stray = removeStrayTemporaries(o.outDir); !stray.empty()) {
    std::vector<std::string> names;
    for (const fs::path& f : stray) names.push_back(f.generic_string());
    out.notes.push_back(fmt::format("deleted the temporary files a killed run left: {}", fmt::join(names, ", ")));
  }
  return out;
}

}  // namespace undex
