// The particle store: every member is in the registry, and the loops over the registry
// (resize, ghost copy, select) treat each field by its role; ids are found in id order
// with gaps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/particles.hpp"

namespace undex {
namespace {

/// Gives every entry of every field a value that names its field and slot.
template <int D>
void fillDistinct(Particles<D>& P) {
  int field = 0;
  P.forEachField([&field](const FieldInfo&, auto& vec) {
    using T = typename std::decay_t<decltype(vec)>::value_type;
    for (std::size_t i = 0; i < vec.size(); ++i) vec[i] = static_cast<T>(100 * field + static_cast<int>(i) + 1);
    ++field;
  });
}

template <int D>
void checkRegistryCoversEveryMember() {
  // All members are std::vectors (of one size in bytes) or arrays of them, besides nReal:
  // a member left out of zipFields makes the sizes disagree.
  static_assert(sizeof(std::vector<std::uint8_t>) == sizeof(std::vector<double>));
  std::size_t arrays = 0;
  std::set<std::string> keys;
  Particles<D> P;
  P.forEachField([&](const FieldInfo& f, auto&) {
    ++arrays;
    EXPECT_TRUE(keys.insert(f.key()).second) << f.key() << " registered twice";
  });
  EXPECT_EQ(sizeof(Particles<D>), sizeof(std::size_t) + arrays * sizeof(std::vector<double>))
      << "a member of Particles<" << D << "> is missing from zipFields";
}

TEST(Particles, TheRegistryCoversEveryMember) {
  checkRegistryCoversEveryMember<1>();
  checkRegistryCoversEveryMember<2>();
  checkRegistryCoversEveryMember<3>();
}

TEST(Particles, ResizeSizesEachFieldByItsRole) {
  Particles<2> P;
  P.resizeState(5);
  P.nReal = 3;
  P.resizeDerivatives();
  P.forEachField([&](const FieldInfo& f, const auto& vec) {
    EXPECT_EQ(vec.size(), f.role == FieldRole::State ? 5u : 3u) << f.key();
    for (const auto value : vec) EXPECT_EQ(static_cast<double>(value), f.fill) << f.key();
  });
  EXPECT_EQ(P.burn[4], 1.0);  // inert until a burn says otherwise
  EXPECT_EQ(P.size(), 5u);
  EXPECT_EQ(P.owned().size(), 3u);
  EXPECT_EQ(P.ghosts().size(), 2u);
  EXPECT_EQ(*P.ghosts().begin(), 3u);
}

TEST(Particles, AGhostCopiesTheStateAndHasNoId) {
  Particles<2> P;
  P.resizeState(3);
  P.nReal = 2;
  P.resizeDerivatives();
  fillDistinct(P);
  P.copyState(1, 2);
  P.forEachField([&](const FieldInfo& f, const auto& vec) {
    if (f.role != FieldRole::State) return;
    if (f.name == "id")
      EXPECT_EQ(vec[2], -1);
    else
      EXPECT_EQ(vec[2], vec[1]) << f.key();
  });
}

TEST(Particles, SelectKeepsStateAndDiagnosticsAndZeroesDerivatives) {
  Particles<2> P;
  P.resizeState(4);
  P.nReal = 4;
  P.resizeDerivatives();
  fillDistinct(P);
  const std::vector<std::size_t> slots{3, 0, 2};
  const Particles<2> Q = P.select(slots);
  EXPECT_EQ(Q.nReal, 3u);
  Particles<2>::zipFields(
      [&](const FieldInfo& f, const auto& q, const auto& p) {
        ASSERT_EQ(q.size(), 3u) << f.key();
        for (std::size_t s = 0; s < slots.size(); ++s)
          EXPECT_EQ(q[s], f.role == FieldRole::Derivative ? 0 : p[slots[s]]) << f.key() << " at " << s;
      },
      Q, P);
}

TEST(Particles, OrderByIdFollowsIdsWithGaps) {
  Particles<1> P;
  P.resizeState(5);
  P.nReal = 4;  // the fifth is a ghost: not listed
  P.id = {7, 2, 9, 3, -1};
  EXPECT_EQ(orderById(P), (std::vector<std::size_t>{1, 3, 0, 2}));
  P.id = {1000000, 5, 0, 40000, -1};  // sparse ids: sorted rather than bucketed
  EXPECT_EQ(orderById(P), (std::vector<std::size_t>{2, 1, 3, 0}));
  P.id = {3, 0, 2, 1, -1};
  EXPECT_EQ(orderById(P), (std::vector<std::size_t>{1, 3, 2, 0}));
}

TEST(Particles, SnapshotFlagsPickTheColumns) {
  std::vector<std::string> csv, csvInert, vtu;
  Particles<2> P;
  P.forEachField([&](const FieldInfo& f, const auto&) {
    if (inSnapshot(f, kInCsv, true)) csv.push_back(f.key());
    if (inSnapshot(f, kInCsv, false)) csvInert.push_back(f.key());
    if (inSnapshot(f, kInVtu, true)) vtu.push_back(f.key());
  });
  EXPECT_EQ(csv, (std::vector<std::string>{"rho", "p", "e", "h", "mat", "burn"}));
  EXPECT_EQ(csvInert, (std::vector<std::string>{"rho", "p", "e", "h", "mat"}));
  EXPECT_EQ(vtu, (std::vector<std::string>{"rho", "p", "e", "h", "mat", "id", "burn"}));
}

}  // namespace
}  // namespace undex
