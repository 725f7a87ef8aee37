// Bitwise comparison of two saved Simulation states (checkpoint and restart tests).
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace undex::testing {

/// Same length and the same bytes (NaN and −0 included, unlike ==).
template <class T>
void expectSameBits(const std::vector<T>& a, const std::vector<T>& b, const std::string& name) {
  ASSERT_EQ(a.size(), b.size()) << name;
  if (!a.empty()) {
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(T)), 0) << name << " differs";
  }
}

inline void expectSameBits(double a, double b, const std::string& name) {
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << name << ": " << a << " vs " << b;
}

/// Every array and scalar of the two states, bit for bit.
template <int D>
void expectSameState(const typename Simulation<D>::State& a, const typename Simulation<D>::State& b) {
  const Particles<D>&P = a.particles, &Q = b.particles;
  EXPECT_EQ(P.nReal, Q.nReal);
  Particles<D>::zipFields(
      [](const FieldInfo& f, const auto& p, const auto& q) { expectSameBits(p, q, f.key()); }, P, Q);
  for (int k = 0; k < D; ++k) {
    const std::string s = std::to_string(k);
    expectSameBits(a.markerX[k], b.markerX[k], "marker x" + s);
    expectSameBits(a.markerV[k], b.markerV[k], "marker v" + s);
  }
  EXPECT_EQ(a.counters.steps, b.counters.steps);
  EXPECT_EQ(a.counters.pairs, b.counters.pairs);
  EXPECT_EQ(a.counters.fallbacks, b.counters.fallbacks);
  EXPECT_EQ(a.counters.wallCrossings, b.counters.wallCrossings);
  expectSameBits(a.t, b.t, "t");
  expectSameBits(a.dtFirst, b.dtFirst, "dtFirst");
  expectSameBits(a.dtLast, b.dtLast, "dtLast");
  expectSameBits(a.boundaryPower, b.boundaryPower, "boundaryPower");
  expectSameBits(a.boundaryWork, b.boundaryWork, "boundaryWork");
  expectSameBits(a.cellSize, b.cellSize, "cellSize");
  expectSameBits(a.cellRadius, b.cellRadius, "cellRadius");
  EXPECT_EQ(a.cutCount, b.cutCount);
  expectSameBits(a.census.start, b.census.start, "census start");
  expectSameBits(a.census.dtBig, b.census.dtBig, "census dtBig");
  EXPECT_EQ(a.census.own, b.census.own);
  EXPECT_EQ(a.census.limited, b.census.limited);
  EXPECT_EQ(a.census.deepest, b.census.deepest);
  EXPECT_EQ(a.census.setters, b.census.setters);
}

}  // namespace undex::testing
