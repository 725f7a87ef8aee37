// A run's output directory: which of its files a run writes, whether a new run may write
// there, and the copy a restart into another directory starts from (docs/outputs.md § The
// output directory). Files that undex does not write (a user's plots, notes) are never
// touched.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace undex {

/// Whether `relative`, a path inside an output directory, names a file a run writes there:
/// case.toml, undex.log, summary.json, checkpoint.h5; snapshots/NNNN.csv, NNNN.vtu,
/// NNNN_3d.vtu (four digits or more), index.csv, snapshots.pvd, snapshots_3d.pvd;
/// diagnostics/front.csv, detonation.csv, interface.csv, mixing.csv, envelope.csv,
/// gauges.csv, gauge_<name>.csv, probe_<name>.csv; each of these also with `.tmp` appended
/// (being written, or left by a killed run).
bool isRunFile(const std::filesystem::path& relative);

/// What an output directory holds of a run.
struct RunFiles {
  std::filesystem::path dir;
  std::vector<std::filesystem::path> files;  ///< the run's files (isRunFile), relative to dir, sorted
  std::string caseName;                      ///< `name` in its case.toml; empty without a readable one
  std::string status;                        ///< `status` in its summary.json; empty without one
  bool empty() const { return files.empty(); }
};

/// The run's files in `dir` (none when it does not exist).
RunFiles runFilesIn(const std::filesystem::path& dir);

/// What `r` holds, for a message: "a run of case 'sod' (completed; case.toml, summary.json,
/// undex.log, checkpoint.h5, 10 files in snapshots/)".
std::string describe(const RunFiles& r);

/// Checks, before anything is written, that a run of case `caseName` may write into `dir`,
/// and returns the files of the earlier run there that it replaces: none when `dir` does
/// not exist or holds no run's files; all of them when they are of the same case, with
/// `overwrite`, or when they are only temporary files (left by a killed run). Throws OutputDirError, naming `dir`, what it holds and --overwrite, when
/// they are of another case (or of one no case.toml names), and when `dir` is not a folder.
RunFiles claimOutputDir(const std::filesystem::path& dir, const std::string& caseName, bool overwrite);

/// Deletes the files of `r`, then snapshots/ and diagnostics/ if that leaves them empty.
void removeRunFiles(const RunFiles& r);

/// Deletes the temporary files (a run's files with `.tmp`) that a killed run left in `dir`.
/// Returns them, relative to `dir`.
std::vector<std::filesystem::path> removeStrayTemporaries(const std::filesystem::path& dir);

/// Copies run files from `from` into `to` (paths relative to both): `whole` as they are,
/// `cut` up to their first `bytes` (a file shorter is copied whole). Creates the folders.
/// Returns the files missing from `from`, which are skipped.
std::vector<std::filesystem::path> copyRunFiles(const std::filesystem::path& from, const std::filesystem::path& to,
                                                const std::vector<std::filesystem::path>& whole,
                                                const std::vector<std::pair<std::string, std::uint64_t>>& cut);

}  // namespace undex
