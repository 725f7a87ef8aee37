// Gauges and line probes in DIR/diagnostics/ (docs/outputs.md): gauges.csv and
// gauge_<name>.csv (time histories), gauge_summary.csv (at the end), probe_<name>.csv (at
// every snapshot time).
#pragma once

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "diagnostics/gauge_summary.hpp"
#include "diagnostics/probes.hpp"
#include "io/atomic_file.hpp"
#include "io/case.hpp"
#include "io/row_file.hpp"

namespace undex {

/// A gauge's name, position and the summary of its pressure history.
struct GaugeResult {
  std::string name;
  std::vector<double> position;
  GaugeSummary summary;
};

template <int D>
class GaugeWriter {
 public:
  /// `resume`: a restarted run appends to the files of the run it continues (row_file.hpp).
  GaugeWriter(std::filesystem::path dir, const CaseSpec& c, bool resume = false)
      : dir_(std::move(dir)), axes_(axisNames(c.geometry.type)), gauges_(c.gauges), probes_(c.probes),
        interval_(c.output.gaugeInterval), conditionLimit_(c.solver.mlsConditionLimit) {
    std::filesystem::create_directories(dir_);
    std::string velocities;
    for (const auto& a : axes_) velocities += ",v" + a;
    if (!gauges_.empty()) {
      std::string header = "time";
      for (const auto& g : gauges_) header += "," + g.name;
      openRowFile(all_, dir_ / "gauges.csv", header + "\n", resume);
    }
    for (const auto& g : gauges_)
      openRowFile(single_.emplace_back(), dir_ / ("gauge_" + g.name + ".csv"), "time,p,rho" + velocities + "\n", resume);
    for (const auto& pr : probes_) {
      std::string header = "time,s";
      for (const auto& a : axes_) header += "," + a;
      openRowFile(probe_.emplace_back(), dir_ / ("probe_" + pr.name + ".csv"), header + ",p,rho" + velocities + "\n",
                  resume);
    }
  }

  /// After a step: a row in every gauge file, unless the last row is less than
  /// output.gauge_interval ago. Nothing of it stays in memory but its time: gauges.csv
  /// holds the history, in shortest round-trip form (the doubles exactly), and finish()
  /// reads it back.
  void step(const Particles<D>& P, const CellList<D>& cells, double t) {
    if (gauges_.empty() || (std::isfinite(lastRow_) && t - lastRow_ < interval_ * (1.0 - 1e-9))) return;
    lastRow_ = t;
    // Formatted straight into the files' buffers: a row a step, and no string allocated for it.
    const auto to = [](std::ofstream& out) { return std::ostreambuf_iterator<char>(out); };
    fmt::format_to(to(all_), "{}", t);
    for (std::size_t g = 0; g < gauges_.size(); ++g) {
      const PointState<D> s = interpolateState(P, cells, toVec(gauges_[g].position), conditionLimit_);
      fmt::format_to(to(all_), ",{}", s.p);
      fmt::format_to(to(single_[g]), "{:.9g},{:.6g},{:.9g}", t, s.p, s.rho);
      for (int k = 0; k < D; ++k) fmt::format_to(to(single_[g]), ",{:.9g}", s.v[k]);
      single_[g] << "\n";
    }
    all_ << "\n";
  }

  /// At a snapshot time: the state at every point of every probe.
  void snapshot(const Particles<D>& P, const CellList<D>& cells, double t) {
    for (std::size_t k = 0; k < probes_.size(); ++k) {
      const ProbeSpec& pr = probes_[k];
      const Vec<D> a = toVec(pr.start), b = toVec(pr.end);
      std::ofstream& out = probe_[k];
      for (int i = 0; i < pr.points; ++i) {
        const double f = static_cast<double>(i) / (pr.points - 1);
        const Vec<D> x = a + f * (b - a);
        const PointState<D> s = interpolateState(P, cells, x, conditionLimit_);
        out << fmt::format("{:.9g},{:.9g}", t, f * norm(b - a));
        for (int c = 0; c < D; ++c) out << fmt::format(",{:.9g}", x[c]);
        out << fmt::format(",{:.6g},{:.9g}", s.p, s.rho);
        for (int c = 0; c < D; ++c) out << fmt::format(",{:.9g}", s.v[c]);
        out << "\n";
      }
      out.flush();
    }
    flush();
  }

  /// At the end: the summary of every gauge's pressure history, read back from gauges.csv
  /// in two passes (GaugeSummarizer), to gauge_summary.csv.
  void finish() {
    flush();
    if (gauges_.empty()) return;
    results_.clear();
    std::vector<GaugeSummarizer> summarizers(gauges_.size());
    forEachHistoryRow([&](double t, const std::vector<double>& p) {
      for (std::size_t g = 0; g < gauges_.size(); ++g) summarizers[g].add(t, p[g]);
    });
    forEachHistoryRow([&](double t, const std::vector<double>& p) {
      for (std::size_t g = 0; g < gauges_.size(); ++g) summarizers[g].arrival(t, p[g]);
    });
    AtomicFile f(dir_ / "gauge_summary.csv");
    auto& out = f.stream();
    out << "name";
    for (const auto& a : axes_) out << "," << a;
    out << ",p_ambient,p_peak,t_peak,t_arrival,impulse\n";
    for (std::size_t g = 0; g < gauges_.size(); ++g) {
      const GaugeSummary& s = summarizers[g].summary();
      results_.push_back({gauges_[g].name, gauges_[g].position, s});
      out << gauges_[g].name;
      for (const double x : gauges_[g].position) out << fmt::format(",{:.9g}", x);
      out << fmt::format(",{:.6g},{:.6g},{:.9g},{:.9g},{:.6g}\n", s.ambient, s.peak, s.peakTime, s.arrivalTime,
                         s.impulse);
    }
    f.commit();
  }

  /// The gauges' summaries, after finish().
  const std::vector<GaugeResult>& summaries() const { return results_; }

  void flush() {
    if (all_.is_open()) all_.flush();
    for (auto& out : single_) out.flush();
    for (auto& out : probe_) out.flush();
  }
  /// The files rows are appended to.
  std::vector<std::filesystem::path> rowFiles() const {
    std::vector<std::filesystem::path> files;
    if (!gauges_.empty()) files.push_back(dir_ / "gauges.csv");
    for (const auto& g : gauges_) files.push_back(dir_ / ("gauge_" + g.name + ".csv"));
    for (const auto& pr : probes_) files.push_back(dir_ / ("probe_" + pr.name + ".csv"));
    return files;
  }
  /// For a checkpoint: the time of the last gauge row (gauge_last_row, empty before the
  /// first), which output.gauge_interval counts from. The histories are in gauges.csv.
  std::map<std::string, std::vector<double>> saveState() const {
    std::map<std::string, std::vector<double>> s;
    if (gauges_.empty()) return s;
    s["gauge_last_row"] = std::isfinite(lastRow_) ? std::vector<double>{lastRow_} : std::vector<double>{};
    return s;
  }
  void restoreState(const std::map<std::string, std::vector<double>>& s) {
    if (gauges_.empty()) return;
    const auto it = s.find("gauge_last_row");
    if (it == s.end()) throw std::invalid_argument("the time of the last gauge row, gauge_last_row, is missing");
    if (it->second.size() > 1)
      throw std::invalid_argument(fmt::format("gauge_last_row has {} entries, at most 1", it->second.size()));
    lastRow_ = it->second.empty() ? kNone : it->second[0];
  }

 private:
  static constexpr double kNone = -std::numeric_limits<double>::infinity();  ///< no gauge row yet

  /// Calls f(t, p) for every row of gauges.csv, p the pressure per gauge, reading one row at
  /// a time. Throws std::runtime_error naming the file and line of a row it cannot read.
  template <class F>
  void forEachHistoryRow(F&& f) const {
    const std::filesystem::path file = dir_ / "gauges.csv";
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file.string() + " back for the gauge summary");
    in.exceptions(std::ios::badbit);  // a failed allocation (or read) throws, not ends the history early
    std::string line;
    std::getline(in, line);  // the header
    std::vector<double> p(gauges_.size());
    for (long lineNo = 2; std::getline(in, line); ++lineNo) {
      const char* at = line.data();
      const char* end = line.data() + line.size();
      auto next = [&](double& v) {
        const auto [stop, ec] = std::from_chars(at, end, v);
        const bool ok = ec == std::errc() && (stop == end || *stop == ',');
        at = stop == end ? end : stop + 1;
        return ok;
      };
      double t = 0.0;
      bool ok = next(t);
      for (std::size_t g = 0; ok && g < p.size(); ++g) ok = next(p[g]);
      if (!ok || at != end)
        throw std::runtime_error(fmt::format("{}:{}: expected the time and {} pressures, got '{}'", file.string(),
                                             lineNo, p.size(), line));
      f(t, p);
    }
  }

  static Vec<D> toVec(const std::vector<double>& x) {
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = x[k];
    return v;
  }
  std::filesystem::path dir_;
  std::vector<std::string> axes_;
  std::vector<GaugeSpec> gauges_;
  std::vector<ProbeSpec> probes_;
  double interval_, conditionLimit_;
  std::ofstream all_;
  std::vector<std::ofstream> single_, probe_;  ///< per gauge, per probe
  double lastRow_ = kNone;  ///< the time of the last gauge row
  std::vector<GaugeResult> results_;
};

}  // namespace undex
