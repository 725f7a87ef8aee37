// The hooks of src/io/fault_injection.hpp: UNDEX_FAIL_WRITE (which write it fails) and
// UNDEX_SLOW_WRITE (which writes it holds open), and the values they refuse.
// tests/sim/test_run_faults.cpp and tests/sim/test_kill_anywhere.cpp use them on whole runs.
#include <gtest/gtest.h>

#include <chrono>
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

TEST(FaultInjection, SlowWritesWaitForTheirFileOnly) {
  using std::chrono::milliseconds;
  const WriteDelays every("50");
  EXPECT_EQ(every.delayOf("run/summary.json"), milliseconds(50));
  EXPECT_EQ(every.delayOf("run/checkpoint.h5"), milliseconds(50));
  const WriteDelays checkpoints("400:checkpoint.h5");
  EXPECT_EQ(checkpoints.delayOf("run/checkpoint.h5"), milliseconds(400));
  EXPECT_EQ(checkpoints.delayOf("run/checkpoint.h5"), milliseconds(400)) << "every write of it, not the n-th";
  EXPECT_EQ(checkpoints.delayOf("run/snapshots/0001.csv"), milliseconds(0));
  for (const char* none : {static_cast<const char*>(nullptr), ""})
    EXPECT_EQ(WriteDelays(none).delayOf("run/checkpoint.h5"), milliseconds(0));
  for (const char* bad : {"0", "-5", "fast", "5ms", "5:", ":checkpoint.h5"})
    EXPECT_THROW(WriteDelays{bad}, std::invalid_argument) << bad;
}

}  // namespace
}  // namespace undex
