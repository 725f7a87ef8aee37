// Set-up: drop the particles that no signal from the explosives can reach by the end.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "io/case.hpp"

namespace undex {

/// Drop the particles of the cut-out material that no signal from the explosive, lit at its
/// lighting time and travelling at cutout.speed, can reach by time.end (+ margin); returns how many.
/// Needs the lighting times (tLight) set; `burnOf` maps a material to its explosive, or −1.
template <int D>
std::size_t applyCutout(Particles<D>& P, const CaseSpec& c, const std::vector<int>& burnOf) {
  const CutoutSpec& cut = c.cutout;
  if (cut.material.empty()) return 0;
  int mat = -1;
  for (std::size_t k = 0; k < c.materials.size(); ++k)
    if (c.materials[k].name == cut.material) mat = static_cast<int>(k);
  std::vector<std::size_t> sources;
  for (std::size_t i = 0; i < P.nReal; ++i)
    if (burnOf[static_cast<std::size_t>(P.mat[i])] >= 0) sources.push_back(i);
  const double horizon = c.time.end + cut.margin / cut.speed;
  // An explosive with no initiator (volume burn only) counts as lit at the start.
  auto lit = [&](std::size_t j) { return std::isfinite(P.tLight[j]) ? P.tLight[j] : c.time.start; };
  // The sources in blocks of consecutive particles (neighbours on the lattice), each with
  // its bounding box and the farthest any of its signals gets, (horizon − t_l)·speed: a
  // particle farther than that from a block's box is out of reach of all its sources, and
  // the block is skipped. Every other block is tried source by source with the same test,
  // so the result is exactly that of trying every source.
  struct Block {
    std::size_t begin, end;
    Vec<D> lo, hi;
    double reach;
  };
  constexpr std::size_t kBlock = 32;
  std::vector<Block> blocks;
  for (std::size_t b = 0; b < sources.size(); b += kBlock) {
    Block blk{b, std::min(b + kBlock, sources.size()), {}, {}, 0.0};
    for (int k = 0; k < D; ++k) blk.lo[k] = blk.hi[k] = P.x[k][sources[b]];
    for (std::size_t s = blk.begin; s < blk.end; ++s) {
      for (int k = 0; k < D; ++k) {
        blk.lo[k] = std::min(blk.lo[k], P.x[k][sources[s]]);
        blk.hi[k] = std::max(blk.hi[k], P.x[k][sources[s]]);
      }
      blk.reach = std::max(blk.reach, (horizon - lit(sources[s])) * cut.speed);
    }
    blocks.push_back(blk);
  }
  std::vector<std::uint8_t> kept(P.nReal, 0);
  const auto n = static_cast<long>(P.nReal);
#pragma omp parallel for schedule(dynamic, 1024) if (n > kParallelThreshold)
  for (long li = 0; li < n; ++li) {
    const auto i = static_cast<std::size_t>(li);
    bool reach = P.mat[i] != mat || sources.empty();
    for (std::size_t b = 0; !reach && b < blocks.size(); ++b) {
      const Block& blk = blocks[b];
      double box2 = 0.0;
      for (int k = 0; k < D; ++k) {
        const double d = std::max({blk.lo[k] - P.x[k][i], P.x[k][i] - blk.hi[k], 0.0});
        box2 += d * d;
      }
      if (box2 > blk.reach * blk.reach * (1.0 + 1e-9)) continue;  // the margin covers rounding
      for (std::size_t s = blk.begin; !reach && s < blk.end; ++s) {
        const std::size_t j = sources[s];
        double d2 = 0.0;
        for (int k = 0; k < D; ++k) d2 += (P.x[k][i] - P.x[k][j]) * (P.x[k][i] - P.x[k][j]);
        reach = lit(j) + std::sqrt(d2) / cut.speed <= horizon;
      }
    }
    kept[i] = reach ? 1 : 0;
  }
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < P.nReal; ++i)
    if (kept[i] != 0) keep.push_back(i);
  const std::size_t cutCount = P.nReal - keep.size();
  if (cutCount > 0) P = P.select(keep);  // ids kept: stable, with gaps where particles were cut
  return cutCount;
}

}  // namespace undex
