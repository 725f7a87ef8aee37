// Snapshots as CSV, one file per output time, listed in snapshots/index.csv.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "core/particles.hpp"
#include "io/atomic_file.hpp"

namespace undex {

/// Writes DIR/snapshots/NNNN.csv with columns <axes>, v<axes>, then the particle fields
/// flagged kInCsv in registry order (rho, p, e, h, mat and, when the case has an
/// explosive, burn), one row per real particle in id order, and keeps
/// DIR/snapshots/index.csv (index,time,file) up to date after every snapshot.
class SnapshotWriter {
 public:
  SnapshotWriter(std::filesystem::path dir, std::vector<std::string> axes, bool withBurn = false)
      : dir_(std::move(dir) / "snapshots"), axes_(std::move(axes)), withBurn_(withBurn) {
    std::filesystem::create_directories(dir_);
  }

  /// The file of snapshot `index` in DIR/snapshots/: 0000.csv, 0001.csv, …
  static std::string fileName(std::size_t index) { return fmt::format("{:04d}.csv", index); }

  template <int D>
  void write(const Particles<D>& P, double time) {
    const std::string name = fileName(entries_.size());
    {
      AtomicFile f(dir_ / name);
      auto& out = f.stream();
      // Positions and velocities, then the registry's CSV fields in its order.
      std::string header;
      for (const auto& a : axes_) header += a + ",";
      for (const auto& a : axes_) header += "v" + a + ",";
      std::vector<std::function<void(fmt::memory_buffer&, std::size_t)>> columns;
      P.forEachField([&](const FieldInfo& field, const auto& vec) {
        if (!inSnapshot(field, kInCsv, withBurn_)) return;
        if (!columns.empty()) header += ',';
        header += field.key();
        columns.emplace_back([&vec, digits = field.digits](fmt::memory_buffer& buf, std::size_t i) {
          if constexpr (std::is_floating_point_v<std::decay_t<decltype(vec[i])>>)
            fmt::format_to(std::back_inserter(buf), "{:.{}g}", vec[i], digits);
          else
            fmt::format_to(std::back_inserter(buf), "{}", vec[i]);
        });
      });
      out << header << '\n';
      // Real particles in id order, whatever the current sort.
      fmt::memory_buffer buf;
      for (const std::size_t i : orderById(P)) {
        buf.clear();
        for (int k = 0; k < D; ++k) fmt::format_to(std::back_inserter(buf), "{:.10g},", P.x[k][i]);
        for (int k = 0; k < D; ++k) fmt::format_to(std::back_inserter(buf), "{:.10g},", P.v[k][i]);
        for (std::size_t col = 0; col < columns.size(); ++col) {
          if (col > 0) buf.push_back(',');
          columns[col](buf, i);
        }
        buf.push_back('\n');
        out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      }
      f.commit();
    }
    entries_.push_back({time, name});
    writeIndex();
  }

  /// A restarted run: continue after the snapshots written at `times`, index.csv listing
  /// just those (later ones, of a run killed after its checkpoint, get written again).
  void resume(const std::vector<double>& times) {
    entries_.clear();
    for (const double t : times) entries_.push_back({t, fileName(entries_.size())});
    writeIndex();
  }

  std::size_t count() const { return entries_.size(); }

 private:
  void writeIndex() const {
    AtomicFile idx(dir_ / "index.csv");
    idx.stream() << "index,time,file\n";
    for (std::size_t k = 0; k < entries_.size(); ++k)
      idx.stream() << fmt::format("{},{:.12g},{}\n", k, entries_[k].time, entries_[k].file);
    idx.commit();
  }

  struct Entry {
    double time;
    std::string file;
  };
  std::filesystem::path dir_;
  std::vector<std::string> axes_;
  bool withBurn_ = false;
  std::vector<Entry> entries_;
};

}  // namespace undex
