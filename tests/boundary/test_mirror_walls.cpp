// Mirror walls on a 2D box: which particles are mirrored, where, and with what state.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <omp.h>

#include "support/particle_fixtures.hpp"
#include "boundary/mirror_walls.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"

namespace undex {
namespace {

// Box [0, 1] × [0, 2]: fixed walls at x = 0 and y = 0, a wall at x = 1 moving at +0.3 m/s
// and one at y = 2 moving at −0.5 m/s (pistons).
constexpr double kVxMax = 0.3, kVyMax = -0.5;
MirrorPlane plane(int axis, double position, int side, double velocity) {
  MirrorPlane w;  // the other members (a piston's program) keep their defaults
  w.axis = axis;
  w.position = position;
  w.side = side;
  w.velocity = velocity;
  return w;
}
std::vector<MirrorPlane> boxPlanes() {
  return {plane(0, 0.0, 0, 0.0), plane(0, 1.0, 1, kVxMax), plane(1, 0.0, 0, 0.0),
          plane(1, 2.0, 1, kVyMax)};
}

/// Appends a real particle whose scalars are all distinct functions of its index, so every
/// mirror can be traced back to its source by its mass.
void addReal(Particles<2>& P, double x, double y, double vx, double vy) {
  const std::size_t i = P.size();
  P.resizeState(i + 1);
  P.nReal = i + 1;
  P.x[0][i] = x;
  P.x[1][i] = y;
  P.v[0][i] = vx;
  P.v[1][i] = vy;
  testing::setIdentifyingScalars(P, i);
}

struct State {
  double m, x, y, vx, vy, rho, e, h, p, c;
  std::int32_t mat;
  std::int64_t id;
  auto key() const { return std::tie(m, x, y); }
};

State stateOf(const Particles<2>& P, std::size_t i) {
  return {P.m[i], P.x[0][i], P.x[1][i], P.v[0][i], P.v[1][i], P.rho[i],
          P.e[i], P.h[i],    P.p[i],    P.c[i],    P.mat[i],  P.id[i]};
}

/// The mirrors expected of real particle i by construction: per axis, the identity and,
/// if the particle is within reach of a wall on that axis, its reflection; every
/// combination but the identity itself (so a corner particle has three).
std::vector<State> expectedMirrors(const Particles<2>& P, std::size_t i, double reach) {
  const State s = stateOf(P, i);
  // Per axis: (position, velocity) options.
  std::array<std::vector<std::pair<double, double>>, 2> opt;
  const std::array<double, 2> pos{s.x, s.y}, vel{s.vx, s.vy}, hi{1.0, 2.0}, vHi{kVxMax, kVyMax};
  for (int k = 0; k < 2; ++k) {
    opt[k].push_back({pos[k], vel[k]});
    if (pos[k] - 0.0 < reach) opt[k].push_back({-pos[k], -vel[k]});
    if (hi[k] - pos[k] < reach) opt[k].push_back({2.0 * hi[k] - pos[k], 2.0 * vHi[k] - vel[k]});
  }
  std::vector<State> out;
  for (std::size_t a = 0; a < opt[0].size(); ++a)
    for (std::size_t b = 0; b < opt[1].size(); ++b) {
      if (a == 0 && b == 0) continue;
      State g = s;
      g.x = opt[0][a].first;
      g.vx = opt[0][a].second;
      g.y = opt[1][b].first;
      g.vy = opt[1][b].second;
      g.id = -1;
      out.push_back(g);
    }
  return out;
}

void expectSameState(const State& a, const State& b) {
  // Reflections are one multiply-add: the header and this test compute the same
  // expression, up to an ulp of reordering.
  EXPECT_EQ(a.m, b.m);
  EXPECT_NEAR(a.x, b.x, 1e-15);
  EXPECT_NEAR(a.y, b.y, 1e-15);
  EXPECT_NEAR(a.vx, b.vx, 1e-15);
  EXPECT_NEAR(a.vy, b.vy, 1e-15);
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(a.e, b.e);
  EXPECT_EQ(a.h, b.h);
  EXPECT_EQ(a.p, b.p);
  EXPECT_EQ(a.c, b.c);
  EXPECT_EQ(a.mat, b.mat);
  EXPECT_EQ(a.id, b.id);
}

TEST(MirrorWalls, HandPickedParticles) {
  const double reach = 0.25;
  Particles<2> P;
  addReal(P, 0.5, 1.0, 0.1, 0.2);      // 0: centre, no mirror
  addReal(P, 0.1, 1.0, -0.4, 0.2);     // 1: near x = 0 → 1 mirror
  addReal(P, 0.95, 1.0, 0.7, -0.1);    // 2: near the moving x = 1 wall → 1 mirror
  addReal(P, 0.1, 0.2, -0.3, -0.6);    // 3: corner x = 0, y = 0 → 3 mirrors
  addReal(P, 0.8, 1.9, 0.2, 0.4);      // 4: corner of the two moving walls → 3 mirrors
  addReal(P, 0.25, 1.0, 1.0, 1.0);     // 5: exactly `reach` from x = 0 → none (d < reach)
  addReal(P, 0.5, 0.2499, 0.0, -1.0);  // 6: just inside reach of y = 0 → 1 mirror
  addReal(P, 0.75, 1.5, 0.5, 0.0);     // 7: exactly `reach` from x = 1 → none
  const std::size_t nReal = P.nReal;
  std::vector<State> real;
  for (std::size_t i = 0; i < nReal; ++i) real.push_back(stateOf(P, i));

  const MirrorWalls<2> walls(boxPlanes());
  walls.append(P, reach);
  ASSERT_EQ(P.nReal, nReal);
  ASSERT_EQ(P.size(), nReal + 9);  // 0 + 1 + 1 + 3 + 3 + 0 + 1 + 0

  // Real particles untouched.
  for (std::size_t i = 0; i < nReal; ++i) expectSameState(stateOf(P, i), real[i]);

  // The mirrors, as a set, are exactly the expected ones.
  std::vector<State> got, want;
  for (std::size_t g = nReal; g < P.size(); ++g) got.push_back(stateOf(P, g));
  for (std::size_t i = 0; i < nReal; ++i)
    for (const auto& s : expectedMirrors(P, i, reach)) want.push_back(s);
  ASSERT_EQ(got.size(), want.size());
  auto byKey = [](const State& a, const State& b) { return a.key() < b.key(); };
  std::sort(got.begin(), got.end(), byKey);
  std::sort(want.begin(), want.end(), byKey);
  for (std::size_t k = 0; k < got.size(); ++k) {
    SCOPED_TRACE("mirror of the particle of mass " + std::to_string(want[k].m));
    expectSameState(got[k], want[k]);
  }

  // A few by hand. Particle 2 (m = 3) across the moving x = 1 wall:
  // x' = 2 − 0.95 = 1.05, v_x' = 2·0.3 − 0.7 = −0.1, v_y unchanged.
  auto find = [&](double m, double x, double y) {
    for (const auto& s : got)
      if (s.m == m && std::fabs(s.x - x) < 1e-12 && std::fabs(s.y - y) < 1e-12) return s;
    ADD_FAILURE() << "no mirror of mass " << m << " at (" << x << ", " << y << ")";
    return State{};
  };
  const State m2 = find(3.0, 1.05, 1.0);
  EXPECT_NEAR(m2.vx, -0.1, 1e-15);
  EXPECT_EQ(m2.vy, -0.1);
  // Particle 3 (m = 4), the corner mirror of a mirror: both components negated.
  const State m3 = find(4.0, -0.1, -0.2);
  EXPECT_EQ(m3.vx, 0.3);
  EXPECT_EQ(m3.vy, 0.6);
  // Particle 4 (m = 5) at the corner of the moving walls: (1.2, 2.1),
  // v' = (2·0.3 − 0.2, 2·(−0.5) − 0.4) = (0.4, −1.4).
  const State m4 = find(5.0, 1.2, 2.1);
  EXPECT_NEAR(m4.vx, 0.4, 1e-15);
  EXPECT_NEAR(m4.vy, -1.4, 1e-15);
  EXPECT_EQ(m4.id, -1);
}

TEST(MirrorWalls, LatticeBoxGetsAFullGhostLayer) {
  // 5 × 10 particles at 0.1, 0.3, …: with reach 0.25 each wall mirrors its first row, and
  // the corners fill in, giving exactly the 7 × 12 lattice from −0.1 to 1.1 × −0.1 to 2.1.
  Particles<2> P;
  for (int b = 0; b < 10; ++b)
    for (int a = 0; a < 5; ++a) addReal(P, 0.1 + 0.2 * a, 0.1 + 0.2 * b, 0.0, 0.0);
  const MirrorWalls<2> walls(boxPlanes());
  walls.append(P, 0.25);
  ASSERT_EQ(P.size(), 7u * 12u);
  std::set<std::pair<long, long>> sites;
  for (std::size_t i = 0; i < P.size(); ++i) {
    // Site index from position: (x + 0.1)/0.2 is an integer up to round-off.
    const double a = (P.x[0][i] + 0.1) / 0.2, b = (P.x[1][i] + 0.1) / 0.2;
    EXPECT_NEAR(a, std::round(a), 1e-9);
    EXPECT_NEAR(b, std::round(b), 1e-9);
    sites.insert({std::lround(a), std::lround(b)});
  }
  EXPECT_EQ(sites.size(), 7u * 12u);  // no duplicates, no gaps
  EXPECT_EQ(sites.begin()->first, 0);
  EXPECT_EQ(sites.rbegin()->first, 6);
  EXPECT_EQ(sites.begin()->second, 0);
  EXPECT_EQ(sites.rbegin()->second, 11);

  // build() appends; after the caller drops the old mirrors a rebuild gives the same
  // layer again, and with a smaller reach only the real particles remain.
  P.resizeState(P.nReal);
  walls.append(P, 0.25);
  EXPECT_EQ(P.size(), 7u * 12u);
  P.resizeState(P.nReal);
  walls.append(P, 0.05);
  EXPECT_EQ(P.size(), 50u);
}

TEST(MirrorWalls, TheLayerIsTheSameOnAnyNumberOfThreads) {
  // Above kParallelThreshold each thread mirrors a range of the particles: the mirrors,
  // their order and every field must be one thread's, on 1, 2 and 3 threads.
  Particles<2> ref;
  for (int b = 0; b < 120; ++b)
    for (int a = 0; a < 60; ++a)  // 7200 particles, jittered off the lattice
      addReal(ref, (0.5 + a + 0.3 * std::sin(7.0 * a + b)) / 60.0, (0.5 + b + 0.3 * std::cos(a + 3.0 * b)) / 60.0,
              0.01 * a, -0.02 * b);
  ASSERT_GT(static_cast<long>(ref.size()), kParallelThreshold);
  const MirrorWalls<2> walls(boxPlanes());
  const int saved = omp_get_max_threads();
  std::vector<Particles<2>> layers;
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    Particles<2> P = ref;
    walls.append(P, 0.05);
    layers.push_back(std::move(P));
  }
  omp_set_num_threads(saved);
  ASSERT_GT(layers[0].size(), ref.size() + 1000);  // the fixture has a layer to compare
  for (std::size_t t = 1; t < layers.size(); ++t) {
    ASSERT_EQ(layers[t].size(), layers[0].size());
    for (std::size_t i = 0; i < layers[0].size(); ++i) {
      const State a = stateOf(layers[0], i), b = stateOf(layers[t], i);
      EXPECT_TRUE(std::tie(a.m, a.x, a.y, a.vx, a.vy, a.rho, a.e, a.h, a.p, a.c, a.mat, a.id) ==
                  std::tie(b.m, b.x, b.y, b.vx, b.vy, b.rho, b.e, b.h, b.p, b.c, b.mat, b.id))
          << "particle " << i << " on " << t + 1 << " threads";
    }
  }
}

TEST(MirrorWalls, MirrorsAlreadyPresentAreMirroredToo) {
  // A mirror appended by an earlier boundary (index ≥ nReal) within reach of a wall gets
  // its own image; one beyond reach does not.
  Particles<2> P;
  addReal(P, 0.5, 1.0, 0.0, 0.0);  // far from every wall
  addReal(P, 0.1, 1.0, 0.2, 0.0);  // becomes "mirror" 1 below
  addReal(P, 0.5, 0.5, 0.0, 0.0);  // becomes "mirror" 2 below
  P.nReal = 1;                     // particles 1 and 2 are now pre-existing mirrors
  const MirrorWalls<2> walls(boxPlanes());
  walls.append(P, 0.25);
  ASSERT_EQ(P.size(), 4u);
  EXPECT_EQ(P.m[3], P.m[1]);
  EXPECT_EQ(P.x[0][3], -0.1);
  EXPECT_EQ(P.x[1][3], 1.0);
  EXPECT_EQ(P.v[0][3], -0.2);
}

TEST(MirrorWalls, ReflectCrossingsPutsParticlesBack) {
  Particles<2> P;
  addReal(P, -0.05, 1.0, -2.0, 0.5);  // 0: through x = 0
  addReal(P, 1.1, 1.0, 1.0, 0.0);     // 1: through the moving x = 1 wall (v_w = 0.3)
  addReal(P, 0.5, 1.0, 3.0, -3.0);    // 2: inside, untouched
  addReal(P, 0.5, 2.02, 0.0, 0.1);    // 3: through y = 2 (v_w = −0.5)
  const MirrorWalls<2> walls(boxPlanes());
  EXPECT_EQ(walls.enforce(P), 3u);
  EXPECT_NEAR(P.x[0][0], 0.05, 1e-15);
  EXPECT_EQ(P.v[0][0], 2.0);
  EXPECT_EQ(P.v[1][0], 0.5);
  EXPECT_NEAR(P.x[0][1], 0.9, 1e-15);
  EXPECT_NEAR(P.v[0][1], 2.0 * 0.3 - 1.0, 1e-15);
  EXPECT_EQ(P.x[0][2], 0.5);
  EXPECT_EQ(P.x[1][2], 1.0);
  EXPECT_EQ(P.v[0][2], 3.0);
  EXPECT_EQ(P.v[1][2], -3.0);
  EXPECT_NEAR(P.x[1][3], 1.98, 1e-15);
  EXPECT_NEAR(P.v[1][3], 2.0 * -0.5 - 0.1, 1e-15);
  // Everything is inside now: a second pass finds nothing.
  EXPECT_EQ(walls.enforce(P), 0u);
}

TEST(MirrorWalls, ReflectCrossingsCornerAndMirrorsUntouched) {
  Particles<2> P;
  addReal(P, -0.1, -0.2, -1.0, -2.0);  // through both fixed walls at the corner
  addReal(P, 0.5, 0.1, 0.0, 0.0);
  const MirrorWalls<2> walls(boxPlanes());
  walls.append(P, 0.25);  // mirrors of particle 1 (and of 0, which lies outside)
  const std::size_t n = P.size();
  std::vector<State> mirrors;
  for (std::size_t g = P.nReal; g < n; ++g) mirrors.push_back(stateOf(P, g));
  const std::size_t crossed = walls.enforce(P);
  EXPECT_GE(crossed, 1u);
  EXPECT_NEAR(P.x[0][0], 0.1, 1e-15);
  EXPECT_NEAR(P.x[1][0], 0.2, 1e-15);
  EXPECT_EQ(P.v[0][0], 1.0);
  EXPECT_EQ(P.v[1][0], 2.0);
  ASSERT_EQ(P.size(), n);
  for (std::size_t g = P.nReal; g < n; ++g) expectSameState(stateOf(P, g), mirrors[g - P.nReal]);
}

}  // namespace
}  // namespace undex
