// Cell-linked list: particles binned into cubic cells; queries of any radius.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include <omp.h>

#include "core/parallel.hpp"
#include "core/scratch_vectors.hpp"
#include "core/vec.hpp"

namespace undex {

/// Bins particles into a uniform grid of cells over their bounding box (counting sort,
/// stable in particle index, so neighbour order — and hence every sum — is deterministic).
/// A query of radius R visits, row by row, only the cells that meet the ball of radius R
/// about the point, so cells may be smaller than R: with smoothing lengths that vary
/// across the domain, cells sized for the typical particle keep the candidates of every
/// particle close to its true neighbours.
template <int D>
class CellList {
 public:
  using Index = std::uint32_t;

  /// Bin the first n particles of x (x[k][i] is coordinate k of particle i) into cells of
  /// side cellSize (grown if the grid would be too large); `defaultRadius` (default: the
  /// cell size) is the radius of the queries that do not give one.
  void build(const std::array<std::vector<double>, D>& x, std::size_t n, double cellSize,
             double defaultRadius = 0.0) {
    n_ = n;
    radius_ = defaultRadius > 0.0 ? defaultRadius : cellSize;
    const auto ln = static_cast<long>(n);
    for (int k = 0; k < D; ++k) {
      double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
      const double* xk = x[k].data();
      // min and max are exact: the same box on any number of threads.
#pragma omp parallel for schedule(static) reduction(min : lo) reduction(max : hi) if (ln > kParallelThreshold)
      for (long li = 0; li < ln; ++li) {
        const double v = xk[li];
        if (!std::isfinite(v)) continue;  // binned into an edge cell, never sizes the grid
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      if (!(hi >= lo)) lo = hi = 0.0;  // no particle, or none at a finite place
      lo_[k] = lo;
      extent_[k] = std::min(hi - lo, std::numeric_limits<double>::max());  // ±1e308 apart: not inf
    }
    // Keep the grid at most ~4 cells per particle: a particle flung far away must not
    // make the grid explode. A cell size that is not a positive finite number (from an h
    // gone bad) becomes the one that spans the box: the list stays whole, only slower.
    cell_ = cellSize > 0.0 && std::isfinite(cellSize) ? cellSize : 1.0;
    for (;;) {
      double total = 1.0;  // counted in doubles: converted to long only once it is small
      for (int k = 0; k < D; ++k) total *= std::floor(extent_[k] / cell_) + 1.0;
      if (total <= 4.0 * static_cast<double>(n) + 64.0) break;
      cell_ *= 1.5;
    }
    for (int k = 0; k < D; ++k) dims_[k] = static_cast<long>(std::floor(extent_[k] / cell_)) + 1;
    std::size_t nCells = 1;
    for (int k = 0; k < D; ++k) nCells *= static_cast<std::size_t>(dims_[k]);
    invCell_ = 1.0 / cell_;
    pad_ = 1e-300;
    for (int k = 0; k < D; ++k) pad_ = std::max(pad_, 1e-13 * (extent_[k] + cell_));

    // A counting sort, stable in particle index. On T threads each takes a contiguous range
    // of particles and counts them per cell; a particle's slot is then its cell's start,
    // plus the counts of the earlier threads' ranges in that cell, plus its place in its own
    // range: the same order as one thread's, whatever T.
    cellOf_.resize(n);
    order_.resize(n);
    assignGrowing(cellStart_, nCells + 1, Index{0});
    const int threads = ln > kParallelThreshold ? omp_get_max_threads() : 1;
    assignGrowing(threadCounts_, static_cast<std::size_t>(threads) * nCells, Index{0});
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const auto nt = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t first = n * t / nt, last = n * (t + 1) / nt;
      Index* counts = threadCounts_.data() + t * nCells;
      for (std::size_t i = first; i < last; ++i) {
        Vec<D> p;
        for (int k = 0; k < D; ++k) p[k] = x[k][i];
        const auto c = static_cast<Index>(linearCell(cellCoords(p)));
        cellOf_[i] = c;
        ++counts[c];
      }
#pragma omp barrier
      // Each cell's count, and each thread's offset within the cell.
#pragma omp for schedule(static)
      for (long lc = 0; lc < static_cast<long>(nCells); ++lc) {
        const auto c = static_cast<std::size_t>(lc);
        Index run = 0;
        for (std::size_t u = 0; u < nt; ++u) {
          Index& k = threadCounts_[u * nCells + c];
          const Index here = k;
          k = run;
          run += here;
        }
        cellStart_[c + 1] = run;
      }
#pragma omp single
      for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
      for (std::size_t i = first; i < last; ++i) {
        const Index c = cellOf_[i];
        order_[cellStart_[c] + counts[c]++] = static_cast<Index>(i);
      }
    }
    // The positions again in cell order, so a sweep over a run of candidates reads them
    // contiguously instead of through order().
    for (int k = 0; k < D; ++k) sortedX_[k].resize(n);
#pragma omp parallel for schedule(static) if (ln > kParallelThreshold)
    for (long ls = 0; ls < ln; ++ls) {
      const auto s = static_cast<std::size_t>(ls);
      for (int k = 0; k < D; ++k) sortedX_[k][s] = x[k][order_[s]];
    }
  }

  /// Calls f(first, last) for each run of candidates (particle indices, contiguous in
  /// order()) in the cells that meet the ball of radius `radius` about p: one run per row
  /// of cells, so a caller can sweep each run as a flat loop.
  template <class F>
  void forEachCandidateRun(const Vec<D>& p, double radius, F&& f) const {
    const Index* base = order_.data();
    forEachCellRun(p, radius, [&](long c0, long c1) { f(base + cellStart_[c0], base + cellStart_[c1 + 1]); });
  }

  /// The cells of the grid, and the binned particles of cell c (indices, in order()).
  std::size_t cellCount() const { return cellStart_.size() - 1; }
  std::span<const Index> particlesOf(std::size_t c) const {
    return {order_.data() + cellStart_[c], order_.data() + cellStart_[c + 1]};
  }
  /// forEachCandidateRun for every point of cell c at once: the runs of the cells that meet
  /// the ball of radius `radius` + half a cell diagonal about c's centre, a superset of the
  /// runs of any point of the cell for `radius`, in the same order (row by row, each row's
  /// cells in turn). Called once per cell, it spares each of the cell's particles its own
  /// walk over the rows.
  template <class F>
  void forEachCellCandidateRun(std::size_t c, double radius, F&& f) const {
    const Index* base = order_.data();
    const double reach = radius + 0.5 * std::sqrt(static_cast<double>(D)) * cell_;
    forEachCellRun(cellCentre(static_cast<long>(c)), reach,
                   [&](long c0, long c1) { f(base + cellStart_[c0], base + cellStart_[c1 + 1]); });
  }

  /// For every binned particle i, the largest values[j] over the particles j in the cells
  /// that meet the ball of radius `radius` + half a cell diagonal about the centre of i's
  /// cell: a bound on values[j] for every j within `radius` of x_i (e.g. the largest h a
  /// particle can meet). Computed once per cell; `cellMax` and `nearMax` are scratch.
  void maxNearby(const std::vector<double>& values, double radius, std::vector<double>& out,
                 std::vector<double>& cellMax, std::vector<double>& nearMax) const {
    const std::size_t nCells = cellStart_.size() - 1;
    assignGrowing(cellMax, nCells, 0.0);
    for (std::size_t i = 0; i < n_; ++i) cellMax[cellOf_[i]] = std::max(cellMax[cellOf_[i]], values[i]);
    assignGrowing(nearMax, nCells, 0.0);
    const double reach = radius + 0.5 * std::sqrt(static_cast<double>(D)) * cell_;
    const auto lc = static_cast<long>(nCells);
#pragma omp parallel for schedule(static) if (lc > kParallelThreshold)
    for (long c = 0; c < lc; ++c) {
      if (cellStart_[static_cast<std::size_t>(c) + 1] == cellStart_[static_cast<std::size_t>(c)]) continue;  // empty
      double m = 0.0;
      forEachCellRun(cellCentre(c), reach, [&](long c0, long c1) {
        for (long d = c0; d <= c1; ++d) m = std::max(m, cellMax[static_cast<std::size_t>(d)]);
      });
      nearMax[static_cast<std::size_t>(c)] = m;
    }
    out.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) out[i] = nearMax[cellOf_[i]];
  }

  /// maxNearby for the binned particles `only`: out[i] is set for i in `only` (out grows to
  /// the binned count; its other entries are left as they were), and the neighbourhood
  /// maximum is taken only for the cells holding one of them, so the cost follows `only`
  /// rather than every cell. The same values as maxNearby where set. `cellMax`, `nearMax`
  /// and `cells` are scratch (no allocation once grown).
  void maxNearbyOf(std::span<const Index> only, const std::vector<double>& values, double radius,
                   std::vector<double>& out, std::vector<double>& cellMax, std::vector<double>& nearMax,
                   std::vector<Index>& cells) const {
    const std::size_t nCells = cellStart_.size() - 1;
    assignGrowing(cellMax, nCells, 0.0);
    for (std::size_t i = 0; i < n_; ++i) cellMax[cellOf_[i]] = std::max(cellMax[cellOf_[i]], values[i]);
    assignGrowing(nearMax, nCells, -1.0);  // −1: not taken (values are ≥ 0 where they are used: h)
    cells.clear();
    reserveGrowing(cells, nCells);  // its bound: no growth later, when more cells hold one
    for (const Index i : only)
      if (nearMax[cellOf_[i]] < 0.0) {
        nearMax[cellOf_[i]] = 0.0;
        cells.push_back(cellOf_[i]);
      }
    const double reach = radius + 0.5 * std::sqrt(static_cast<double>(D)) * cell_;
    const auto lc = static_cast<long>(cells.size());
#pragma omp parallel for schedule(static) if (lc > kParallelThreshold)
    for (long s = 0; s < lc; ++s) {
      const long c = cells[static_cast<std::size_t>(s)];
      double m = 0.0;
      forEachCellRun(cellCentre(c), reach, [&](long c0, long c1) {
        for (long d = c0; d <= c1; ++d) m = std::max(m, cellMax[static_cast<std::size_t>(d)]);
      });
      nearMax[static_cast<std::size_t>(c)] = m;
    }
    if (out.size() < n_) out.resize(n_);
    for (const Index i : only) out[i] = nearMax[cellOf_[i]];
  }

  /// The binned particles of every cell that meets the ball of radius scale · radiusOf[i] + a
  /// cell diagonal about the centre of the cell of each seed i (the largest radius of the seeds
  /// of a cell for all of them): a superset of the particles within radiusOf[i] of seed i,
  /// in cell order (radiusOf is read for the seeds only). Each seed reaches only as far as its own radius, so a few seeds with a
  /// long reach (the expanded products) do not widen the others'. The cells are marked
  /// from the seeds' cells, serially: the cost follows the seeds. `seedRadius`, `seedCells`
  /// and `nearCells` are scratch; nothing is allocated once the vectors have grown.
  void particlesNear(std::span<const Index> seeds, const std::vector<double>& radiusOf, double scale,
                     std::vector<Index>& out,
                     std::vector<double>& seedRadius, std::vector<Index>& seedCells,
                     std::vector<std::uint8_t>& nearCells) const {
    const std::size_t nCells = cellStart_.size() - 1;
    assignGrowing(seedRadius, nCells, -1.0);
    seedCells.clear();
    for (const Index i : seeds) {
      double& r = seedRadius[cellOf_[i]];
      if (r < 0.0) seedCells.push_back(cellOf_[i]);
      r = std::max(r, scale * radiusOf[i]);
    }
    assignGrowing(nearCells, nCells, std::uint8_t{0});
    const double diagonal = std::sqrt(static_cast<double>(D)) * cell_;
    for (const Index c : seedCells)
      forEachCellRun(cellCentre(c), seedRadius[c] + diagonal, [&](long c0, long c1) {
        std::fill(nearCells.begin() + c0, nearCells.begin() + c1 + 1, std::uint8_t{1});
      });
    out.clear();
    reserveGrowing(out, n_);  // its bound: no growth later, when more cells are near
    for (std::size_t c = 0; c < nCells; ++c)
      if (nearCells[c] != 0) out.insert(out.end(), order_.begin() + cellStart_[c], order_.begin() + cellStart_[c + 1]);
  }

  /// Calls f(j) for every binned particle j in the cells that meet the ball of radius
  /// `radius` about p (a superset of the particles within it; the caller filters by distance).
  template <class F>
  void forEachCandidate(const Vec<D>& p, double radius, F&& f) const {
    forEachCandidateRun(p, radius, [&](const Index* first, const Index* last) {
      for (const Index* s = first; s != last; ++s) f(*s);
    });
  }

  /// As above with the radius given to build().
  template <class F>
  void forEachCandidate(const Vec<D>& p, F&& f) const {
    forEachCandidate(p, radius_, std::forward<F>(f));
  }

  /// Particle indices in cell order (for re-sorting the particle arrays).
  std::span<const Index> order() const { return order_; }
  /// The binned particles ordered along a Z-order (Morton) curve over the cells, cells
  /// visited in curve order and particles within a cell by index: neighbouring cells in
  /// every direction stay close in memory, unlike the rows of order(). For re-sorting the
  /// particle arrays; `keys` is scratch (no allocation once grown).
  void curveOrder(std::vector<Index>& out, std::vector<std::uint64_t>& keys) const {
    keys.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      long rem = static_cast<long>(cellOf_[i]);
      std::uint64_t key = 0;
      for (int k = 0; k < D; ++k) {
        const auto c = static_cast<std::uint64_t>(rem % dims_[k]);
        rem /= dims_[k];
        for (int b = 0; b < 63 / D; ++b) key |= ((c >> b) & 1u) << (b * D + k);
      }
      keys[i] = key;
    }
    out.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) out[i] = static_cast<Index>(i);
    // By key, then by index: the order of a stable sort by key, without the buffer that
    // std::stable_sort allocates at every call.
    std::sort(out.begin(), out.end(), [&](Index a, Index b) { return keys[a] < keys[b] || (keys[a] == keys[b] && a < b); });
  }

  /// Coordinate k of the particles in cell order: sortedPosition(k)[s] = x[k][order()[s]].
  const double* sortedPosition(int k) const { return sortedX_[k].data(); }
  double cellSize() const { return cell_; }
  double defaultRadius() const { return radius_; }
  std::size_t size() const { return n_; }

 private:
  /// Calls g(c0, c1) for each row of cells [c0, c1] (linear cell indices, contiguous in
  /// memory) that meets the ball of radius `radius` about p.
  template <class G>
  void forEachCellRun(const Vec<D>& p, double radius, G&& g) const {
    if (n_ == 0) return;
    // A hair wider than asked, so that rounding in the cell arithmetic never drops a
    // particle the caller's own distance test would keep.
    // No ball (a negative or NaN radius, from an h gone bad): no cells, never an inverted
    // range that would read outside cellStart_.
    if (!(radius >= 0.0)) return;
    const double R = radius * (1.0 + 1e-12) + pad_;
    std::array<long, D> from, to;
    for (int k = 0; k < D; ++k) {
      const double a = (p[k] - R - lo_[k]) * invCell_, b = (p[k] + R - lo_[k]) * invCell_;
      if (!(b >= 0.0) || !(a < static_cast<double>(dims_[k]))) return;  // the ball misses the grid
      from[k] = a <= 0.0 ? 0 : static_cast<long>(a);
      to[k] = b >= static_cast<double>(dims_[k] - 1) ? dims_[k] - 1 : static_cast<long>(b);
    }
    const double R2 = R * R;
    if constexpr (D == 1) {
      g(from[0], to[0]);
    } else if constexpr (D == 2) {
      for (long cy = from[1]; cy <= to[1]; ++cy) {
        const double dy = slabDistance(p[1], 1, cy);
        const auto [x0, x1] = rowRange(p[0], R2 - dy * dy);
        if (x0 > x1) continue;
        const long row = cy * dims_[0];
        g(row + x0, row + x1);
      }
    } else {
      for (long cz = from[2]; cz <= to[2]; ++cz) {
        const double dz = slabDistance(p[2], 2, cz);
        for (long cy = from[1]; cy <= to[1]; ++cy) {
          const double dy = slabDistance(p[1], 1, cy);
          const auto [x0, x1] = rowRange(p[0], R2 - dz * dz - dy * dy);
          if (x0 > x1) continue;
          const long row = (cz * dims_[1] + cy) * dims_[0];
          g(row + x0, row + x1);
        }
      }
    }
  }

  /// The centre of the cell with linear index c.
  Vec<D> cellCentre(long c) const {
    Vec<D> centre;
    for (int k = 0; k < D; ++k) {
      centre[k] = lo_[k] + (static_cast<double>(c % dims_[k]) + 0.5) * cell_;
      c /= dims_[k];
    }
    return centre;
  }

  std::array<long, D> cellCoords(const Vec<D>& p) const {
    std::array<long, D> c;
    for (int k = 0; k < D; ++k) {
      // Clamped before the conversion: a position far off the grid, or not finite, is
      // binned into the nearest edge cell (cell 0 when NaN) without an out-of-range cast.
      const double f = (p[k] - lo_[k]) * invCell_;
      c[k] = f >= 0.0 ? (f < static_cast<double>(dims_[k] - 1) ? static_cast<long>(f) : dims_[k] - 1) : 0;
    }
    return c;
  }
  long linearCell(const std::array<long, D>& c) const {
    long idx = c[D - 1];
    for (int k = D - 2; k >= 0; --k) idx = idx * dims_[k] + c[k];
    return idx;
  }

  /// Distance along axis k from coordinate y to the slab of cells with index c (0 inside).
  double slabDistance(double y, int k, long c) const {
    const double below = lo_[k] + static_cast<double>(c) * cell_ - y;
    const double above = y - (lo_[k] + static_cast<double>(c + 1) * cell_);
    return std::max(0.0, std::max(below, above));
  }
  /// The cells along axis 0 within half-width √rem2 of x (x0 > x1: none).
  [[gnu::always_inline]] std::pair<long, long> rowRange(double x, double rem2) const {
    if (rem2 < 0.0) return {1, 0};
    const double hw = std::sqrt(rem2);
    const double a = (x - hw - lo_[0]) * invCell_, b = (x + hw - lo_[0]) * invCell_;
    if (!(b >= 0.0) || !(a < static_cast<double>(dims_[0]))) return {1, 0};
    return {a <= 0.0 ? 0 : static_cast<long>(a),
            b >= static_cast<double>(dims_[0] - 1) ? dims_[0] - 1 : static_cast<long>(b)};
  }

  std::size_t n_ = 0;
  double cell_ = 1.0, invCell_ = 1.0, radius_ = 1.0;
  double pad_ = 0.0;  ///< rounding allowance of the cell arithmetic, ~1e-13 of the grid extent
  Vec<D> lo_{}, extent_{};
  std::array<long, D> dims_{};
  std::vector<Index> cellOf_, cellStart_, order_;
  std::vector<Index> threadCounts_;  ///< the counting sort's counts, then offsets, per thread and cell
  std::array<std::vector<double>, D> sortedX_;
};

}  // namespace undex
