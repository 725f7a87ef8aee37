// The rung census of a big step: rungs per particle before and after the limiter, and who
// sets the deepest rung.
#include <gtest/gtest.h>

#include "integrate/rung_census.hpp"

namespace undex {
namespace {

TEST(RungCensus, RungOfAPowerOfTwoLength) {
  constexpr std::int64_t kTicks = std::int64_t{1} << 40;
  EXPECT_EQ(rungOf(kTicks, kTicks), 0);
  EXPECT_EQ(rungOf(kTicks >> 1, kTicks), 1);
  EXPECT_EQ(rungOf(kTicks >> 6, kTicks), 6);
  EXPECT_EQ(rungOf(1, kTicks), 40);
}

TEST(RungCensus, CountsRungsAndTheDeepestRungsSetters) {
  constexpr std::int64_t kTicks = 1024;
  // Five particles: own rungs 0, 2, 3, 3, 1; the limiter moves the first two down one rung.
  const std::vector<std::int64_t> own{1024, 256, 128, 128, 512}, limited{512, 128, 128, 128, 512};
  const std::vector<std::int32_t> mat{0, 0, 1, 0, 1};
  const std::vector<StepLimit> limit{StepLimit::signal, StepLimit::signal, StepLimit::burn, StepLimit::acceleration,
                                     StepLimit::signal};
  RungCensus c;
  c.own = {9, 9, 9, 9, 9, 9};  // stale counts from an earlier big step must go
  takeRungCensus(c, 1e-6, 2e-7, kTicks, own, limited, mat, own.size(), 2, [&](std::size_t i) { return limit[i]; });
  EXPECT_EQ(c.start, 1e-6);
  EXPECT_EQ(c.dtBig, 2e-7);
  EXPECT_EQ(c.own, (std::vector<std::size_t>{1, 1, 1, 2}));
  EXPECT_EQ(c.limited, (std::vector<std::size_t>{0, 2, 0, 3}));
  EXPECT_EQ(c.deepest, 3);
  EXPECT_EQ(c.settersOf(1, StepLimit::burn), 1u);
  EXPECT_EQ(c.settersOf(0, StepLimit::acceleration), 1u);
  EXPECT_EQ(c.settersOf(0, StepLimit::signal), 0u) << "particles 0 and 1 are not on the deepest rung";
  EXPECT_EQ(c.settersOf(5, StepLimit::signal), 0u) << "an unknown material has none";
}

}  // namespace
}  // namespace undex
