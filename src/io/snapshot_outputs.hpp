// The snapshot files of a run, in the formats of output.formats: CSV (snapshot_writer.hpp)
// and VTK XML for ParaView (vtu_writer.hpp), numbered alike.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/case.hpp"
#include "io/snapshot_writer.hpp"
#include "io/vtu_writer.hpp"

namespace undex {

/// The files of snapshot `index` in DIR/snapshots/, in the formats of output.formats.
inline std::vector<std::string> snapshotFiles(const CaseSpec& c, std::size_t index) {
  std::vector<std::string> files;
  if (c.output.csv) files.push_back(SnapshotWriter::fileName(index));
  if (c.output.vtu) files.push_back(VtuWriter::fileName(index));
  if (c.output.vtu && c.output.revolveSegments > 0) files.push_back(VtuWriter::revolvedFileName(index));
  return files;
}

class SnapshotOutputs {
 public:
  SnapshotOutputs(const std::filesystem::path& dir, const CaseSpec& c, bool withBurn) {
    if (c.output.csv) csv_.emplace(dir, axisNames(c.geometry.type), withBurn);
    if (c.output.vtu) vtu_.emplace(dir, withBurn, c.output.revolveSegments);
  }

  template <int D>
  void write(const Particles<D>& P, double time) {
    if (csv_) csv_->write(P, time);
    if (vtu_) vtu_->write(P, time);
    ++count_;
  }

  /// A restarted run: continue the numbering after the snapshots written at `times`.
  void resume(const std::vector<double>& times) {
    if (csv_) csv_->resume(times);
    if (vtu_) vtu_->resume(times);
    count_ = times.size();
  }

  /// Snapshots written (in each format).
  std::size_t count() const { return count_; }

 private:
  std::optional<SnapshotWriter> csv_;
  std::optional<VtuWriter> vtu_;
  std::size_t count_ = 0;
};

}  // namespace undex
