// The CSV diagnostics of a run with explosives, in DIR/diagnostics/ (docs/outputs.md).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "diagnostics/explosion_diagnostics.hpp"
#include "io/atomic_file.hpp"
#include "io/case.hpp"

namespace undex {

/// front.csv (time,<along>,<across>,p), interface.csv (time,<axes>), detonation.csv
/// (time,<along>_front), mixing.csv (time,mixed_water,mixed_gas,gaps), gauges.csv
/// (time,<names>) every step, and at the end envelope.csv (<axes>0, <axes>, p_max, t_max).
template <int D>
class DiagnosticsWriter {
 public:
  DiagnosticsWriter(const std::filesystem::path& dir, const CaseSpec& c, MaterialClasses cls)
      : dir_(dir / "diagnostics"), axes_(axisNames(c.geometry.type)), cls_(std::move(cls)), gauges_(c.gauges),
        bin_(c.particles.dx), axisymmetric_(c.geometry.type == GeometryType::Axisymmetric) {
    std::filesystem::create_directories(dir_);
    const std::string along = axes_[D - 1], across = axes_[0];
    front_.open(dir_ / "front.csv");
    front_ << "time," << along << (D > 1 ? "," + across : std::string()) << ",p\n";
    iface_.open(dir_ / "interface.csv");
    iface_ << "time";
    for (const auto& a : axes_) iface_ << "," << a;
    iface_ << "\n";
    det_.open(dir_ / "detonation.csv");
    det_ << "time," << along << "_front\n";
    mix_.open(dir_ / "mixing.csv");
    mix_ << "time,mixed_water,mixed_gas,gaps\n";
    if (!gauges_.empty()) {
      gauge_.open(dir_ / "gauges.csv");
      gauge_ << "time";
      for (const auto& g : gauges_) gauge_ << "," << g.name;
      gauge_ << "\n";
    }
  }

  /// At an output time. Returns the mixing counts (for the log).
  template <class Sim>
  MixingCounts output(const Sim& sim) {
    const auto& P = sim.particles();
    const double t = sim.time();
    for (const auto& f : shockFront(P, cls_, bin_, 10.0 * kAtmosphere))
      front_ << (D > 1 ? fmt::format("{:.9g},{:.9g},{:.9g},{:.6g}\n", t, f.along, f.across, f.p)
                       : fmt::format("{:.9g},{:.9g},{:.6g}\n", t, f.along, f.p));
    const auto& layer = sim.interfaceLayer();
    for (std::size_t f = 0; f < layer.size(); ++f) {
      iface_ << fmt::format("{:.9g}", t);
      for (int k = 0; k < D; ++k) iface_ << fmt::format(",{:.9g}", layer.position(f)[k]);
      iface_ << "\n";
    }
    const double zf = detonationFront(P, cls_);
    if (std::isfinite(zf)) det_ << fmt::format("{:.9g},{:.9g}\n", t, zf);
    const MixingCounts m = mixing(P, sim.cells(), cls_, layer, axisymmetric_);
    mix_ << fmt::format("{:.9g},{},{},{}\n", t, m.mixedWater, m.mixedGas, m.gaps);
    front_.flush();
    iface_.flush();
    det_.flush();
    mix_.flush();
    return m;
  }

  /// After every step.
  template <class Sim>
  void step(const Sim& sim) {
    if (gauges_.empty()) return;
    gauge_ << fmt::format("{:.9g}", sim.time());
    for (const auto& g : gauges_) {
      Vec<D> x;
      for (int k = 0; k < D; ++k) x[k] = g.position[k];
      gauge_ << fmt::format(",{:.6g}", gaugePressure(sim.particles(), sim.cells(), x));
    }
    gauge_ << "\n";
  }

  /// At the end: the peak-pressure envelope of the non-explosive particles.
  template <class Sim>
  void finish(const Sim& sim, const std::vector<std::array<double, D>>& initial) {
    AtomicFile f(dir_ / "envelope.csv");
    auto& out = f.stream();
    for (const auto& a : axes_) out << a << "0,";
    for (const auto& a : axes_) out << a << ",";
    out << "p_max,t_max\n";
    const auto& P = sim.particles();
    const auto byId = orderById(P);
    const auto& env = sim.envelope();
    for (std::size_t id = 0; id < byId.size(); ++id) {
      if (cls_.explosive[static_cast<std::size_t>(P.mat[byId[id]])]) continue;
      for (int k = 0; k < D; ++k) out << fmt::format("{:.9g},", initial[id][k]);
      for (int k = 0; k < D; ++k) out << fmt::format("{:.9g},", env[id].x[k]);
      out << fmt::format("{:.6g},{:.9g}\n", env[id].p, env[id].t);
    }
    f.commit();
    if (gauge_.is_open()) gauge_.flush();
  }

  static constexpr double kAtmosphere = 101325.0;

 private:
  std::filesystem::path dir_;
  std::vector<std::string> axes_;
  MaterialClasses cls_;
  std::vector<GaugeSpec> gauges_;
  double bin_;
  bool axisymmetric_;
  std::ofstream front_, iface_, det_, mix_, gauge_;
};

}  // namespace undex
