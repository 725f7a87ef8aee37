// The cell-linked list against brute force, in 1D, 2D and 3D.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <omp.h>

#include "core/parallel.hpp"
#include "core/vec.hpp"
#include "neighbors/cell_list.hpp"

namespace undex {
namespace {

template <int D>
using Coords = std::array<std::vector<double>, D>;

template <int D>
Vec<D> pointOf(const Coords<D>& x, std::size_t i) {
  Vec<D> p;
  for (int k = 0; k < D; ++k) p[k] = x[k][i];
  return p;
}

/// n points uniform in [0, 1]^D, then `outliers` points far away (up to ±1e4 per axis),
/// so that the bounding box is huge and the grid-size cap must grow the cells.
template <int D>
Coords<D> randomCloud(std::size_t n, std::size_t outliers, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> far(-1e4, 1e4);
  Coords<D> x;
  for (int k = 0; k < D; ++k) x[k].resize(n + outliers);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < D; ++k) x[k][i] = unit(rng);
  for (std::size_t i = n; i < n + outliers; ++i)
    for (int k = 0; k < D; ++k) x[k][i] = far(rng);
  // Two outliers sitting next to each other far away: they must still find each other.
  if (outliers >= 2)
    for (int k = 0; k < D; ++k) x[k][n + 1] = x[k][n] + 0.3 * (k + 1) * 0.01;
  return x;
}

/// Checks, for every particle, that the cell-list neighbours within R (candidates filtered
/// by distance) are exactly the brute-force ones, and that no candidate is visited twice.
template <int D>
void expectMatchesBruteForce(const Coords<D>& x, std::size_t n, double R, const CellList<D>& cl) {
  std::size_t totalPairs = 0;
  std::vector<std::uint32_t> candidates, found, expected;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> xi = pointOf<D>(x, i);
    candidates.clear();
    cl.forEachCandidate(xi, [&](std::uint32_t j) { candidates.push_back(j); });
    std::sort(candidates.begin(), candidates.end());
    ASSERT_EQ(std::adjacent_find(candidates.begin(), candidates.end()), candidates.end())
        << "particle " << i << " visited a candidate twice";
    ASSERT_TRUE(candidates.empty() || candidates.back() < n) << "candidate beyond n";
    found.clear();
    for (const auto j : candidates)
      if (norm2(pointOf<D>(x, j) - xi) < R * R) found.push_back(j);
    expected.clear();
    for (std::size_t j = 0; j < n; ++j)
      if (norm2(pointOf<D>(x, j) - xi) < R * R) expected.push_back(static_cast<std::uint32_t>(j));
    ASSERT_EQ(found, expected) << "particle " << i;
    totalPairs += expected.size();
  }
  // The fixture must be dense enough for the comparison to mean something.
  EXPECT_GT(totalPairs, 5 * n);
}

template <int D>
void expectPermutation(const CellList<D>& cl, std::size_t n) {
  std::vector<std::uint32_t> ord(cl.order().begin(), cl.order().end());
  ASSERT_EQ(ord.size(), n);
  std::sort(ord.begin(), ord.end());
  std::vector<std::uint32_t> iota(n);
  std::iota(iota.begin(), iota.end(), 0u);
  EXPECT_EQ(ord, iota);
}

template <class T>
class CellListRandom : public ::testing::Test {};

using Dims = ::testing::Types<std::integral_constant<int, 1>, std::integral_constant<int, 2>,
                              std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(CellListRandom, Dims);

// Radii giving a few tens of neighbours per particle for 3000 points in the unit cube,
// with a grid small enough (< 4n + 64 cells) that the cap does not act.
template <int D>
constexpr double kRadius = D == 1 ? 0.004 : (D == 2 ? 0.05 : 0.12);

TYPED_TEST(CellListRandom, MatchesBruteForce) {
  constexpr int D = TypeParam::value;
  const std::size_t n = 3000;
  const auto x = randomCloud<D>(n, 0, 20240601u + D);
  CellList<D> cl;
  cl.build(x, n, kRadius<D>);
  EXPECT_EQ(cl.size(), n);
  EXPECT_EQ(cl.cellSize(), kRadius<D>);  // no cap: cells exactly the requested size
  expectMatchesBruteForce<D>(x, n, kRadius<D>, cl);
  expectPermutation<D>(cl, n);
}

TYPED_TEST(CellListRandom, MatchesBruteForceWithFarOutliers) {
  constexpr int D = TypeParam::value;
  const std::size_t n = 3000, outliers = 5;
  const auto x = randomCloud<D>(n, outliers, 777u + D);
  CellList<D> cl;
  cl.build(x, n + outliers, kRadius<D>);
  // The bounding box spans ~2e4 per axis, so the cap must have grown the cells.
  EXPECT_GT(cl.cellSize(), kRadius<D>);
  expectMatchesBruteForce<D>(x, n + outliers, kRadius<D>, cl);
  expectPermutation<D>(cl, n + outliers);
}

// Outliers as far as a double goes (a checkpoint's positions are only checked finite, and
// fuzz_checkpoint_edits restored one with a particle sent to ~1e20 m: the cell counts,
// cast to long before the cap, overflowed). Particles ±1.7e308 apart, whose extent is no
// longer a double, are still binned.
TYPED_TEST(CellListRandom, MatchesBruteForceWithOutliersAsFarAsADoubleGoes) {
  constexpr int D = TypeParam::value;
  for (const double far : {1e20, 1e300, 8e307}) {
    SCOPED_TRACE(far);
    const std::size_t n = 3000;
    auto x = randomCloud<D>(n, 0, 31u + D);
    for (int k = 0; k < D; ++k) x[k].push_back(far), x[k].push_back(-far), x[k].push_back(far);
    CellList<D> cl;
    cl.build(x, n + 3, kRadius<D>);
    EXPECT_EQ(cl.size(), n + 3);
    expectMatchesBruteForce<D>(x, n + 3, kRadius<D>, cl);
    expectPermutation<D>(cl, n + 3);
  }
  // ±1.7e308 apart (an extent past the largest double) and a cell size of 0: the extent is
  // capped and the cell size becomes 1, so the list stays whole (every particle binned once).
  auto x = randomCloud<D>(10, 0, 5u);
  x[0][3] = 1.7e308, x[0][4] = -1.7e308;
  CellList<D> cl;
  cl.build(x, 10, kRadius<D>);
  expectPermutation<D>(cl, 10);
  x[0][4] = 0.0;
  cl.build(x, 10, 0.0);
  expectPermutation<D>(cl, 10);
}

TYPED_TEST(CellListRandom, BinsOnlyTheFirstN) {
  constexpr int D = TypeParam::value;
  const std::size_t n = 2000;
  const auto x = randomCloud<D>(2 * n, 0, 99u + D);
  CellList<D> cl;
  cl.build(x, n, kRadius<D>);
  EXPECT_EQ(cl.size(), n);
  expectMatchesBruteForce<D>(x, n, kRadius<D>, cl);  // asserts every candidate < n
  expectPermutation<D>(cl, n);
}

TYPED_TEST(CellListRandom, EmptyAndSingleParticle) {
  constexpr int D = TypeParam::value;
  Coords<D> x;
  CellList<D> cl;
  cl.build(x, 0, 0.1);
  EXPECT_EQ(cl.size(), 0u);
  EXPECT_TRUE(cl.order().empty());
  int calls = 0;
  cl.forEachCandidate(Vec<D>{}, [&](std::uint32_t) { ++calls; });
  EXPECT_EQ(calls, 0);

  for (int k = 0; k < D; ++k) x[k] = {0.5 + k};
  cl.build(x, 1, 0.1);
  EXPECT_EQ(cl.size(), 1u);
  ASSERT_EQ(cl.order().size(), 1u);
  EXPECT_EQ(cl.order()[0], 0u);
  std::vector<std::uint32_t> seen;
  cl.forEachCandidate(pointOf<D>(x, 0), [&](std::uint32_t j) { seen.push_back(j); });
  EXPECT_EQ(seen, std::vector<std::uint32_t>{0u});
}

// Queries whose radius differs from the cell side, per particle (as when h varies):
// cells of a third, a half, one and 1.5 times the typical radius, radii varying by a factor
// of four between particles; candidates filtered by distance must be the brute-force set.
TYPED_TEST(CellListRandom, VariableRadiiMatchBruteForce) {
  constexpr int D = TypeParam::value;
  const std::size_t n = 3000;
  const auto x = randomCloud<D>(n, 0, 4242u + D);
  std::mt19937_64 rng(17u + D);
  std::uniform_real_distribution<double> scale(0.5, 2.0);
  std::vector<double> radius(n);
  for (auto& r : radius) r = kRadius<D> * scale(rng);
  for (const double cellFraction : {0.33, 0.5, 1.0, 1.5}) {
    CellList<D> cl;
    cl.build(x, n, cellFraction * kRadius<D>);
    std::size_t candidates = 0, pairs = 0, inBlock = 0;
    std::vector<std::uint32_t> found, expected;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec<D> xi = pointOf<D>(x, i);
      const double R = radius[i];
      found.clear();
      cl.forEachCandidate(xi, R, [&](std::uint32_t j) {
        ++candidates;
        if (norm2(pointOf<D>(x, j) - xi) < R * R) found.push_back(j);
      });
      std::sort(found.begin(), found.end());
      ASSERT_EQ(std::adjacent_find(found.begin(), found.end()), found.end()) << "visited twice";
      expected.clear();
      for (std::size_t j = 0; j < n; ++j)
        if (norm2(pointOf<D>(x, j) - xi) < R * R) expected.push_back(static_cast<std::uint32_t>(j));
      ASSERT_EQ(found, expected) << "particle " << i << ", cells of " << cellFraction << " R";
      pairs += expected.size();
      // What a plain (2⌈R/s⌉ + 1)^D block of cells would hold, for the efficiency check.
      const double side = (2.0 * std::ceil(R / cl.cellSize()) + 1.0) * cl.cellSize();
      inBlock += static_cast<std::size_t>(std::pow(side, D) * static_cast<double>(n));
    }
    EXPECT_GT(pairs, 5 * n);
    // Trimming rows to the ball must visit fewer candidates than the block in 2D and 3D.
    if (D > 1) {
      EXPECT_LT(candidates, inBlock) << "cells of " << cellFraction << " R";
    }
  }
}

TYPED_TEST(CellListRandom, MaxNearbyOfSomeEqualsMaxNearbyOfAll) {
  // The restricted form gives the same bound as the full one for the particles it is asked
  // about, and leaves the others alone.
  constexpr int D = TypeParam::value;
  const std::size_t n = 800;
  const Coords<D> x = randomCloud<D>(n, 0, 11u);
  std::mt19937_64 rng(12u);
  std::uniform_real_distribution<double> hOf(0.01, 0.04);
  std::vector<double> h(n);
  for (double& v : h) v = hOf(rng);
  CellList<D> cl;
  cl.build(x, n, 0.03);
  std::vector<double> all, some(n, -7.0), cellMax, nearMax;
  std::vector<std::uint32_t> cells, seeds;
  cl.maxNearby(h, 0.08, all, cellMax, nearMax);
  for (std::uint32_t i = 0; i < n; i += 7) seeds.push_back(i);
  cl.maxNearbyOf(seeds, h, 0.08, some, cellMax, nearMax, cells);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (i % 7 == 0)
      EXPECT_EQ(some[i], all[i]) << i;
    else
      EXPECT_EQ(some[i], -7.0) << i;
  }
}

TYPED_TEST(CellListRandom, ParticlesNearHoldsEverySeedsOwnBall) {
  // Every particle within radiusOf[s] of a seed s is listed, once, and a seed with a small
  // radius does not list the far side of the cloud.
  constexpr int D = TypeParam::value;
  const std::size_t n = 800;
  const Coords<D> x = randomCloud<D>(n, 0, 21u);
  CellList<D> cl;
  cl.build(x, n, 0.02);
  std::vector<double> radius(n, 0.0);
  const std::vector<std::uint32_t> seeds{3, 50, 400};
  radius[3] = 0.1;
  radius[50] = 0.05;
  radius[400] = 0.01;
  std::vector<std::uint32_t> out, cells;
  std::vector<double> seedRadius;
  std::vector<std::uint8_t> near;
  cl.particlesNear(seeds, radius, 2.0, out, seedRadius, cells, near);
  std::vector<std::uint8_t> listed(n, 0);
  for (const std::uint32_t j : out) {
    ASSERT_LT(j, n);
    EXPECT_EQ(listed[j], 0) << "listed twice: " << j;
    listed[j] = 1;
  }
  std::size_t inside = 0;
  for (const std::uint32_t s : seeds)
    for (std::uint32_t j = 0; j < n; ++j)
      if (norm2(pointOf<D>(x, j) - pointOf<D>(x, s)) < 4.0 * radius[s] * radius[s]) {
        EXPECT_EQ(listed[j], 1) << "seed " << s << " misses " << j;
        ++inside;
      }
  EXPECT_GT(inside, 3u);
  EXPECT_LT(out.size(), n) << "the seeds' balls do not cover the unit cloud";
}

/// Every run of candidates the list hands out lies inside its order array, first <= last.
template <int D>
std::size_t candidatesChecked(const CellList<D>& cl, const Vec<D>& p, double radius) {
  const std::uint32_t* begin = cl.order().data();
  const std::uint32_t* end = begin + cl.order().size();
  std::size_t count = 0;
  cl.forEachCandidateRun(p, radius, [&](const std::uint32_t* first, const std::uint32_t* last) {
    EXPECT_LE(begin, first);
    EXPECT_LE(first, last);
    EXPECT_LE(last, end);
    if (begin <= first && first <= last && last <= end) count += static_cast<std::size_t>(last - first);
  });
  return count;
}

// An unstable run hands the list h < 0, NaN or inf: a 1D query of negative radius made
// an inverted cell range, read outside cellStart_ (a heap-buffer-overflow under ASan).
TYPED_TEST(CellListRandom, BadRadiiAndPositionsStayInsideTheArrays) {
  constexpr int D = TypeParam::value;
  constexpr double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = 200;
  auto x = randomCloud<D>(n, 0, 4242u + D);
  const std::vector<double> odd{nan, inf, -inf, 1e308, -1e308, 1e300};
  for (std::size_t s = 0; s < odd.size(); ++s) x[0][s] = odd[s];
  for (const double cellSize : {kRadius<D>, -1.0, 0.0, nan, inf}) {
    CellList<D> cl;
    cl.build(x, n, cellSize);
    expectPermutation<D>(cl, n);
    Vec<D> inside;
    for (int k = 0; k < D; ++k) inside[k] = 0.5;
    EXPECT_EQ(candidatesChecked<D>(cl, inside, -kRadius<D>), 0u);  // no ball, no candidate
    EXPECT_EQ(candidatesChecked<D>(cl, inside, -1e300), 0u);
    EXPECT_EQ(candidatesChecked<D>(cl, inside, nan), 0u);
    EXPECT_EQ(candidatesChecked<D>(cl, inside, inf), n);  // the whole grid, each once
    for (const double q : odd) {
      Vec<D> p = inside;
      p[0] = q;
      for (const double r : {kRadius<D>, -kRadius<D>, nan, inf}) EXPECT_LE(candidatesChecked<D>(cl, p, r), n);
    }
  }
}

TYPED_TEST(CellListRandom, OrderIsByCellThenIndexOnAnyNumberOfThreads) {
  // The counting sort splits the particles among the threads (above kParallelThreshold):
  // its order must be one thread's, by cell and then by index, on 1, 2 and 3 threads.
  constexpr int D = TypeParam::value;
  const std::size_t n = 3 * static_cast<std::size_t>(kParallelThreshold) + 17;
  const auto x = randomCloud<D>(n, 2, 23);
  std::vector<std::vector<std::uint32_t>> orders;
  const int saved = omp_get_max_threads();
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    CellList<D> cl;
    cl.build(x, n + 2, 0.7 * kRadius<D>, kRadius<D>);
    orders.emplace_back(cl.order().begin(), cl.order().end());
    // By cell then index: each cell's run ascends, and every particle is in its cell's run.
    std::size_t seen = 0;
    for (std::size_t c = 0; c < cl.cellCount(); ++c) {
      const auto members = cl.particlesOf(c);
      EXPECT_TRUE(std::is_sorted(members.begin(), members.end())) << "cell " << c << ", " << threads << " threads";
      seen += members.size();
    }
    EXPECT_EQ(seen, n + 2);
    expectPermutation(cl, n + 2);
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(orders[0], orders[1]);
  EXPECT_EQ(orders[0], orders[2]);
}

TEST(CellList, OrderIsByCellThenIndex1D) {
  // Cells of 0.1 from x = 0: cell(0.95) = 9, cell(0.05) = 0, cell(0.55) = 5,
  // cell(0.15) = 1, cell(0.0) = 0. Counting sort, stable in index: 1, 4 | 3 | 2 | 0.
  Coords<1> x{std::vector<double>{0.95, 0.05, 0.55, 0.15, 0.0}};
  CellList<1> cl;
  cl.build(x, 5, 0.1);
  const std::vector<std::uint32_t> ord(cl.order().begin(), cl.order().end());
  EXPECT_EQ(ord, (std::vector<std::uint32_t>{1, 4, 3, 2, 0}));
  // Around 0.05 (cell 0) the candidates are cells 0 and 1: particles 1, 4, 3.
  std::vector<std::uint32_t> seen;
  cl.forEachCandidate(Vec<1>{{0.05}}, [&](std::uint32_t j) { seen.push_back(j); });
  EXPECT_EQ(seen, (std::vector<std::uint32_t>{1, 4, 3}));
}

TEST(CellList, RebuildReplacesPreviousState) {
  // A list reused for a smaller, different set must forget the old one.
  Coords<2> big = randomCloud<2>(500, 0, 5u);
  CellList<2> cl;
  cl.build(big, 500, 0.05);
  Coords<2> small{std::vector<double>{0.0, 0.01, 3.0}, std::vector<double>{0.0, 0.0, 3.0}};
  cl.build(small, 3, 0.05);
  EXPECT_EQ(cl.size(), 3u);
  expectPermutation<2>(cl, 3);
  std::vector<std::uint32_t> seen;
  cl.forEachCandidate(Vec<2>{{0.0, 0.0}}, [&](std::uint32_t j) { seen.push_back(j); });
  std::sort(seen.begin(), seen.end());
  // Particle 2 is 3 m away, but the 3 × 3 block may still contain it only if the cap
  // made the cells ≥ 1.5 m; either way 0 and 1 must be there and nothing ≥ 3.
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen[0], 0u);
  EXPECT_EQ(seen[1], 1u);
  EXPECT_LT(seen.back(), 3u);
}

}  // namespace
}  // namespace undex
