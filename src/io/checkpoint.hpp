// Checkpoints: everything a run needs to continue bit for bit, in one HDF5 file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sim/simulation.hpp"

namespace undex {

/// The layout of the file (docs/outputs.md § checkpoint.h5); bumped when it changes.
/// 2: the peak-pressure envelope moved into particles/ (peak_p, peak_t, peak_x0…, in
/// memory order), ids stable (with gaps after a cut-out). 3: the step counters of
/// individual time steps (sync_steps, particle_steps, wake_ups). 4: the SHA-256 of every
/// dataset (attribute sha256) and of every object's attributes (attributes_sha256), in
/// place of the Fletcher-32 filter (datasets contiguous, not chunked). 5: no gauge
/// histories (gauge_times, gauge_pressure_<k>): the summary reads diagnostics/gauges.csv
/// back, and the accumulators hold the time of the last gauge row (gauge_last_row). 6: the
/// file in HDF5's 1.8 format, whose superblock and object headers carry checksums (Hdf5File).
/// 7: the rung census of the last full big step (rung_census/) and the summary's censuses
/// of the snapshots so far (output/rungs_at_snapshots), so that a restarted run with
/// individual time steps reports what the uninterrupted one does. 8: the particles'
/// work_rate (v·a at the last evaluation), which the next step's compatible heat starts from.
inline constexpr std::int64_t kCheckpointFormat = 8;

/// Where the outputs of a run stand: what run.cpp keeps besides the Simulation, so that a
/// restarted run writes what the uninterrupted one would have.
struct OutputProgress {
  std::size_t nextSnapshot = 0;       ///< index into snapshotTimes(case) of the next snapshot
  std::vector<double> snapshotTimes;  ///< times of the snapshots written (snapshots/index.csv)
  double wallSeconds = 0.0;           ///< wall-clock time of the run so far, all sessions [s]
  long restarts = 0;                  ///< restarts before this checkpoint's session
  /// Files the run appends to (diagnostics/*.csv, relative to the output directory) and
  /// their sizes [bytes]: a restart cuts them back to these, dropping any rows a killed
  /// run wrote after the checkpoint.
  std::vector<std::pair<std::string, std::uint64_t>> appendedFiles;
  /// Running sums and extrema of the diagnostics writer, by name (its saveState()).
  std::map<std::string, std::vector<double>> accumulators;
  /// summary.json's time_stepping.rungs_at_snapshots so far, as JSON text (an array).
  std::string rungsAtSnapshots = "[]";
};

/// A checkpoint. What is saved, member by member of Simulation<D> (the rest is rebuilt
/// from the case, deterministically, by the Simulation constructor that restore() follows):
///
///   case_            rebuilt: the case is saved as resolvedCaseToml text, read back
///                    (readCaseText) to the same values
///   t_               saved
///   alpha_, eos_, explosives_, burnOf_, burnSpeed_, opt_, limits_, pressureFloor_
///                    rebuilt from the case (pure functions of it; the C-J solve too)
///   walls_           rebuilt: planes from the case; the pistons' position and velocity
///                    depend only on t (position0 + ∫u dt from time0), set by setTime(t)
///   piston_          rebuilt likewise: radius and velocity depend only on t
///   layer_           saved: marker positions and velocities; its parameters come from
///                    the case; its marker cell list is scratch, rebuilt by addForce()
///   cutCount_        rebuilt by the cut-out (a function of the case); saved and checked
///   boundaryPower_   saved: the next step's trapezoid for boundaryWork_ starts from it
///   boundaryWork_    saved
///   P_               saved whole, in memory order (the order of every neighbour sum):
///                    every field of the registry (Particles::zipFields): the state of
///                    the real particles and of the mirror particles the last evaluate()
///                    made, the derivatives of that evaluate() (a, ρ̇, ė, ḣ start the next
///                    kick-drift; max|μ|, c and a set the next dt; work_rate, v·a,
///                    starts the next step's compatible heat; boundaryPower and
///                    fallback are outputs of it) and the peak-pressure envelope (peak_p,
///                    peak_t, peak_x of each real particle); nReal
///   cells_           rebuilt from the saved P_ with the saved cell size and query
///                    radius (the h it was built with is gone after the final kick)
///   integrator_      not saved: its half-step values are written by kickDrift() and
///                    read by finalKick() within one step
///   counters_        saved: steps (the sortByCell cadence, every kSortInterval steps,
///                    counts them), pairs, fallbacks, wallCrossings
///   dtFirst_         saved (the collapse check compares with it); dtLast_ saved
///   census_          saved: the rung census of the last big step the output time did not
///                    cut short, which the next snapshot reports (individual steps; empty
///                    with global steps)
///   blocks_, ownStep_, length_, limited_, wakes_, active_ and the other step buffers
///                    not saved: a checkpoint is taken between big steps, where every
///                    particle is synchronised and none of them holds anything
///
/// And from run.cpp: OutputProgress above; the conservation sums at the start and the
/// initial positions (envelope.csv) are rebuilt, from the Simulation as constructed before
/// restore().
template <int D>
struct Checkpoint {
  std::string undexVersion;  ///< the program that wrote it; a restart needs the same
  std::string caseToml;      ///< resolvedCaseToml of the case
  std::string caseSource;    ///< the case file's path as first given (summary.json case_file)
  typename Simulation<D>::State state;
  OutputProgress output;
};

/// What writeCheckpoint writes: a Checkpoint whose parts are read in place (the run's
/// own Simulation::stateView()), so that writing one copies no particle array.
template <int D>
struct CheckpointView {
  const std::string& undexVersion;
  const std::string& caseToml;
  const std::string& caseSource;
  typename Simulation<D>::StateView state;
  const OutputProgress& output;
};

template <int D>
CheckpointView<D> viewOf(const Checkpoint<D>& c) {
  return {c.undexVersion, c.caseToml, c.caseSource, Simulation<D>::viewOf(c.state), c.output};
}

/// What can be read without knowing the dimension.
struct CheckpointInfo {
  std::string undexVersion;
  std::string caseToml;
  std::string caseSource;
  int dimension = 0;
  double time = 0.0;
  long steps = 0;
};

/// Reads the header and checks it: the file exists, is a checkpoint of this format and
/// was written by this version of undex. Throws CheckpointError naming the file.
CheckpointInfo readCheckpointInfo(const std::filesystem::path& file);

/// The same from the bytes of a checkpoint file, without a file (the fuzz targets read
/// so); `name` stands for the file in the messages.
CheckpointInfo readCheckpointInfo(std::span<const char> image, const std::string& name);

/// The bytes of the checkpoint file of `c`, built in memory (see Hdf5File on why): what
/// writeCheckpoint writes. `fileName` stands for the file in HDF5's messages.
template <int D>
std::vector<char> checkpointImage(const std::string& fileName, const CheckpointView<D>& c);
template <int D>
std::vector<char> checkpointImage(const std::string& fileName, const Checkpoint<D>& c) {
  return checkpointImage(fileName, viewOf(c));
}

/// Writes to `file`.tmp and renames it into place, so a killed run leaves the previous
/// checkpoint whole. Throws CheckpointError when it cannot be written (a full disk): the
/// .tmp is removed then, and the previous checkpoint left as it was.
template <int D>
void writeCheckpoint(const std::filesystem::path& file, const CheckpointView<D>& c);
template <int D>
void writeCheckpoint(const std::filesystem::path& file, const Checkpoint<D>& c) {
  writeCheckpoint(file, viewOf(c));
}

/// Reads and checks a whole checkpoint (header as readCheckpointInfo, dimension D, the
/// arrays' lengths consistent, ids unique and not negative). Throws CheckpointError naming the file.
template <int D>
Checkpoint<D> readCheckpoint(const std::filesystem::path& file);
/// The same from the bytes of a checkpoint file; `name` stands for the file in the messages.
template <int D>
Checkpoint<D> readCheckpoint(std::span<const char> image, const std::string& name);

}  // namespace undex
