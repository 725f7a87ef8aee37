// Cell-linked list: particles binned into cubic cells of side ≥ the search radius.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/vec.hpp"

namespace undex {

/// Bins particles into a uniform grid of cells over their bounding box (counting sort,
/// stable in particle index, so neighbour order — and hence every sum — is deterministic).
/// A query visits the 3^D block of cells around a point; with cell side ≥ the search
/// radius this finds every neighbour.
template <int D>
class CellList {
 public:
  using Index = std::uint32_t;

  /// Bin the first n particles of x (x[k][i] is coordinate k of particle i).
  void build(const std::array<std::vector<double>, D>& x, std::size_t n, double cellSize) {
    n_ = n;
    for (int k = 0; k < D; ++k) {
      lo_[k] = std::numeric_limits<double>::max();
      double hi = std::numeric_limits<double>::lowest();
      for (std::size_t i = 0; i < n; ++i) {
        lo_[k] = std::min(lo_[k], x[k][i]);
        hi = std::max(hi, x[k][i]);
      }
      if (n == 0) lo_[k] = hi = 0.0;
      extent_[k] = hi - lo_[k];
    }
    // Keep the grid at most ~4 cells per particle: a particle flung far away must not
    // make the grid explode.
    cell_ = cellSize;
    for (;;) {
      double total = 1.0;
      for (int k = 0; k < D; ++k) {
        dims_[k] = static_cast<long>(std::floor(extent_[k] / cell_)) + 1;
        total *= static_cast<double>(dims_[k]);
      }
      if (total <= 4.0 * static_cast<double>(n) + 64.0) break;
      cell_ *= 1.5;
    }
    std::size_t nCells = 1;
    for (int k = 0; k < D; ++k) nCells *= static_cast<std::size_t>(dims_[k]);
    invCell_ = 1.0 / cell_;

    cellOf_.resize(n);
    cellStart_.assign(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      Vec<D> p;
      for (int k = 0; k < D; ++k) p[k] = x[k][i];
      const auto c = static_cast<Index>(linearCell(cellCoords(p)));
      cellOf_[i] = c;
      ++cellStart_[c + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
    order_.resize(n);
    cursor_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[cursor_[cellOf_[i]]++] = static_cast<Index>(i);
  }

  /// Calls f(j) for every binned particle j in the cells around p (candidates within
  /// one cell side in each axis; the caller filters by distance).
  template <class F>
  void forEachCandidate(const Vec<D>& p, F&& f) const {
    const auto c = cellCoords(p);
    std::array<long, D> from, to;
    for (int k = 0; k < D; ++k) {
      from[k] = std::max(0L, c[k] - 1);
      to[k] = std::min(dims_[k] - 1, c[k] + 1);
    }
    if constexpr (D == 1) {
      const auto b = cellStart_[from[0]], e = cellStart_[to[0] + 1];
      for (auto s = b; s < e; ++s) f(order_[s]);
    } else if constexpr (D == 2) {
      for (long cy = from[1]; cy <= to[1]; ++cy) {
        const long row = cy * dims_[0];
        const auto b = cellStart_[row + from[0]], e = cellStart_[row + to[0] + 1];
        for (auto s = b; s < e; ++s) f(order_[s]);
      }
    } else {
      for (long cz = from[2]; cz <= to[2]; ++cz)
        for (long cy = from[1]; cy <= to[1]; ++cy) {
          const long row = (cz * dims_[1] + cy) * dims_[0];
          const auto b = cellStart_[row + from[0]], e = cellStart_[row + to[0] + 1];
          for (auto s = b; s < e; ++s) f(order_[s]);
        }
    }
  }

  /// Particle indices in cell order (for re-sorting the particle arrays).
  std::span<const Index> order() const { return order_; }
  double cellSize() const { return cell_; }
  std::size_t size() const { return n_; }

 private:
  std::array<long, D> cellCoords(const Vec<D>& p) const {
    std::array<long, D> c;
    for (int k = 0; k < D; ++k) {
      const long ck = static_cast<long>(std::floor((p[k] - lo_[k]) * invCell_));
      c[k] = std::clamp(ck, 0L, dims_[k] - 1);
    }
    return c;
  }
  long linearCell(const std::array<long, D>& c) const {
    long idx = c[D - 1];
    for (int k = D - 2; k >= 0; --k) idx = idx * dims_[k] + c[k];
    return idx;
  }

  std::size_t n_ = 0;
  double cell_ = 1.0, invCell_ = 1.0;
  Vec<D> lo_{}, extent_{};
  std::array<long, D> dims_{};
  std::vector<Index> cellOf_, cellStart_, order_, cursor_;
};

}  // namespace undex
