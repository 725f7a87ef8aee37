// Snapshots as VTK XML files for ParaView: DIR/snapshots/NNNN.vtu per output time, listed
// with their times in snapshots.pvd; axisymmetric runs also revolved about the axis into
// NNNN_3d.vtu, listed in snapshots_3d.pvd (docs/outputs.md).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/particles.hpp"
#include "io/vtk_xml.hpp"

namespace undex {

namespace vtu_detail {

/// A point-data array of one value per point; point k is particle byId[k mod n] (a file
/// of revolved rings holds the particles once per angle).
template <class Value>
vtk::DataArray scalarField(std::string name, const std::vector<std::size_t>& byId, const std::vector<Value>& f) {
  return {std::move(name), 1, std::function<void(std::span<Value>)>([&byId, &f](std::span<Value> out) {
            const std::size_t n = byId.size();
            for (std::size_t k = 0; k < out.size(); ++k) out[k] = f[byId[k % n]];
          })};
}

/// A 3-component array from the D components of `f`, padded with zeros: (f0, f1, 0) in 2D.
template <int D>
vtk::DataArray paddedVector(std::string name, const std::vector<std::size_t>& byId,
                            const std::array<std::vector<double>, D>& f) {
  return {std::move(name), 3, std::function<void(std::span<double>)>([&byId, &f](std::span<double> out) {
            for (std::size_t k = 0; k < byId.size(); ++k)
              for (int c = 0; c < 3; ++c) out[3 * k + c] = c < D ? f[c][byId[k]] : 0.0;
          })};
}

/// An (r, z) vector field revolved about the z axis: point k = s·n + i is particle byId[i]
/// at the angle θ_s, with the vector (f_r cos θ_s, f_r sin θ_s, f_z).
inline vtk::DataArray revolvedVector(std::string name, const std::vector<std::size_t>& byId,
                                     const std::array<std::vector<double>, 2>& f, const std::vector<double>& cosTheta,
                                     const std::vector<double>& sinTheta) {
  auto fill = [&byId, &f, &cosTheta, &sinTheta](std::span<double> out) {
    const std::size_t n = byId.size();
    for (std::size_t s = 0; s < cosTheta.size(); ++s)
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = s * n + i, j = byId[i];
        out[3 * k] = f[0][j] * cosTheta[s];
        out[3 * k + 1] = f[0][j] * sinTheta[s];
        out[3 * k + 2] = f[1][j];
      }
  };
  return {std::move(name), 3, std::function<void(std::span<double>)>(fill)};
}

}  // namespace vtu_detail

/// Writes DIR/snapshots/NNNN.vtu: every real particle, in id order, as a VTK_VERTEX cell
/// at its position padded to 3D, with point data velocity (3 components, padded), then
/// the particle fields flagged kInVtu in registry order (rho, p, e, h, mat (Int32), id
/// (Int64) and, when the case has an explosive, burn); and keeps
/// DIR/snapshots/snapshots.pvd (each file at its time) up to date after every snapshot.
/// With `revolveSegments` = N > 0 (axisymmetric runs) also NNNN_3d.vtu: each particle as
/// a ring of N points at θ_s = 2πs/N, (r cos θ_s, r sin θ_s, z), velocity
/// (v_r cos θ_s, v_r sin θ_s, v_z); points s·n … s·n + n − 1 are the half-plane θ_s, in
/// id order. Listed in snapshots_3d.pvd.
class VtuWriter {
 public:
  VtuWriter(std::filesystem::path dir, bool withBurn, int revolveSegments = 0)
      : dir_(std::move(dir) / "snapshots"), withBurn_(withBurn) {
    std::filesystem::create_directories(dir_);
    for (int s = 0; s < revolveSegments; ++s) {
      const double theta = 2.0 * std::numbers::pi * s / revolveSegments;
      cos_.push_back(std::cos(theta));
      sin_.push_back(std::sin(theta));
    }
  }

  /// The files of snapshot `index` in DIR/snapshots/: 0000.vtu, …, and revolved 0000_3d.vtu, ….
  static std::string fileName(std::size_t index) { return fmt::format("{:04d}.vtu", index); }
  static std::string revolvedFileName(std::size_t index) { return fmt::format("{:04d}_3d.vtu", index); }

  template <int D>
  void write(const Particles<D>& P, double time) {
    using namespace vtu_detail;
    const std::size_t index = planar_.size();
    const std::vector<std::size_t> byId = orderById(P);
    // The velocity, then the registry's VTU fields in its order.
    std::vector<vtk::DataArray> fields{paddedVector<D>("velocity", byId, P.v)};
    P.forEachField([&](const FieldInfo& field, const auto& vec) {
      if (inSnapshot(field, kInVtu, withBurn_)) fields.push_back(scalarField(field.key(), byId, vec));
    });
    vtk::writeVertexGrid(dir_ / fileName(index), byId.size(), paddedVector<D>("points", byId, P.x), fields, time);
    planar_.push_back({time, fileName(index)});
    vtk::writeCollection(dir_ / "snapshots.pvd", planar_);
    if constexpr (D == 2) {
      if (cos_.empty()) return;
      fields[0] = revolvedVector("velocity", byId, P.v, cos_, sin_);
      vtk::writeVertexGrid(dir_ / revolvedFileName(index), byId.size() * cos_.size(),
                           revolvedVector("points", byId, P.x, cos_, sin_), fields, time);
      revolved_.push_back({time, revolvedFileName(index)});
      vtk::writeCollection(dir_ / "snapshots_3d.pvd", revolved_);
    }
  }

  /// A restarted run: continue after the snapshots written at `times`, the .pvd files
  /// listing just those.
  void resume(const std::vector<double>& times) {
    planar_.clear();
    revolved_.clear();
    for (const double t : times) {
      if (!cos_.empty()) revolved_.push_back({t, revolvedFileName(planar_.size())});
      planar_.push_back({t, fileName(planar_.size())});
    }
    vtk::writeCollection(dir_ / "snapshots.pvd", planar_);
    if (!cos_.empty()) vtk::writeCollection(dir_ / "snapshots_3d.pvd", revolved_);
  }

  std::size_t count() const { return planar_.size(); }

 private:
  std::filesystem::path dir_;
  bool withBurn_ = false;
  std::vector<double> cos_, sin_;  ///< of the revolved output's angles; empty without it
  std::vector<vtk::CollectionEntry> planar_, revolved_;
};

}  // namespace undex
