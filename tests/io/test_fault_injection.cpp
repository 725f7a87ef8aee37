// The UNDEX_FAIL_WRITE hook (src/io/fault_injection.hpp): which write it fails, and the
// values it refuses. tests/sim/test_run_faults.cpp uses it on whole runs.
#include <gtest/gtest.h>

#include <stdexcept>

#include "io/fault_injection.hpp"

namespace undex {
namespace {

TEST(FaultInjection, FailsExactlyTheNthWrite) {
  WriteFaults third("3");
  EXPECT_FALSE(third.failsNow("run/case.toml"));
  EXPECT_FALSE(third.failsNow("run/snapshots/0000.csv"));
  EXPECT_TRUE(third.failsNow("run/snapshots/index.csv"));
  EXPECT_FALSE(third.failsNow("run/summary.json")) << "only the n-th fails";
}

TEST(FaultInjection, WithANameCountsOnlyTheWritesOfThatFile) {
  WriteFaults second("2:checkpoint.h5");
  EXPECT_FALSE(second.failsNow("run/checkpoint.h5"));
  EXPECT_FALSE(second.failsNow("run/summary.json"));
  EXPECT_FALSE(second.failsNow("run/checkpoint.h5.old")) << "the file name must match whole";
  EXPECT_TRUE(second.failsNow("run/checkpoint.h5"));
  EXPECT_FALSE(second.failsNow("run/checkpoint.h5"));
}

TEST(FaultInjection, UnsetOrEmptyFailsNothingAndNonsenseIsRefused) {
  for (const char* none : {static_cast<const char*>(nullptr), ""}) {
    WriteFaults faults(none);
    for (int k = 0; k < 5; ++k) EXPECT_FALSE(faults.failsNow("summary.json"));
  }
  for (const char* bad : {"0", "-1", "x", "2x", "2:", ":checkpoint.h5", " 2"})
    EXPECT_THROW(WriteFaults{bad}, std::invalid_argument) << bad;
}

}  // namespace
}  // namespace undex
