// `undex run` as a process with the test hook UNDEX_FAIL_ALLOC=n (src/app/allocation_faults.cpp):
// the n-th heap allocation from the start of main throws std::bad_alloc. Over the
// allocations of a small run, each one made to fail ends the process cleanly: exit status 5,
// "out of memory" on stderr, no signal (no std::terminate), and nothing half-written. In
// set-up nothing is written: a fresh run leaves no output directory, a restart leaves the
// run's files byte for byte as they were. After, the files written whole are whole and the
// last checkpoint continues the run to the uninterrupted run's outputs. And once their
// buffers have grown, the steps allocate nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/checkpoint.hpp"
#include "support/temp_dir.hpp"
#include "support/undex_process.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;

#ifdef UNDEX_SANITIZE
constexpr bool kHook = false;
#else
constexpr bool kHook = true;
#endif
constexpr const char* kNoHook =
    "UNDEX_FAIL_ALLOC needs undex's replaced operator new, which the sanitized build leaves out (AddressSanitizer "
    "keeps its own, for its new/delete checks)";

/// The spherical TNT charge in water (cases/tnt_sphere_1d.toml, 120 particles) to 4 µs: the
/// C-J solve, a detonation, interface markers, the cut-out, three gauges, a checkpoint every
/// µs. About 0.1 s.
std::vector<std::string> caseArgs(const fs::path& out, const std::vector<std::string>& extra = {}) {
  return testing::runCaseArgs("tnt_sphere_1d",
                              {"time.end=4e-6", "output.interval=1e-6", "output.checkpoint_interval=1e-6"}, out, extra);
}

using testing::Outcome;

Outcome runWith(const std::vector<std::string>& args, const std::string& failAlloc, const fs::path& log) {
  return testing::runUndexOutput(args, log, {.env = {"UNDEX_FAIL_ALLOC=" + failAlloc}});
}

/// The heap allocations of `args` from the start of main (UNDEX_FAIL_ALLOC=count).
long allocationCount(const std::vector<std::string>& args, const fs::path& log) {
  const Outcome o = runWith(args, "count", log);
  EXPECT_EQ(o.status, 0) << o.output;
  std::smatch m;
  if (!std::regex_search(o.output, m, std::regex("UNDEX_FAIL_ALLOC=count: ([0-9]+) heap allocations"))) {
    ADD_FAILURE() << "no count in: " << o.output;
    return 0;
  }
  return std::stol(m[1]);
}

bool inSetUp(const Outcome& o) { return o.output.find("out of memory during set-up") != std::string::npos; }

/// The last n in [1, count] whose allocation fails in set-up (every n up to it does, none
/// after it), bisected; probe(n) runs with UNDEX_FAIL_ALLOC=n.
template <class Probe>
long lastSetUpAllocation(long count, Probe&& probe) {
  long lo = 1, hi = count;
  EXPECT_TRUE(inSetUp(probe(lo))) << "the first allocation, of the command line";
  while (lo < hi) {
    const long mid = lo + (hi - lo + 1) / 2;
    if (inSetUp(probe(mid))) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/// `k` values spread over [a, b], both ends included.
std::vector<long> spread(long a, long b, int k) {
  std::vector<long> n;
  for (int i = 0; i < k; ++i) n.push_back(a + (b - a) * i / std::max(1, k - 1));
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

/// Every file of a run but those of the wall clock (undex.log, summary.json, checkpoint.h5).
std::map<std::string, std::string> outputsOf(const fs::path& dir) {
  return testing::filesUnder(dir, {"undex.log", "summary.json", "checkpoint.h5"});
}

void expectNoTemporaryFile(const fs::path& dir, long n) {
  if (!fs::exists(dir)) return;  // it ran out before it made the directory
  for (const auto& [rel, bytes] : testing::filesUnder(dir))
    EXPECT_FALSE(rel.ends_with(".tmp")) << "UNDEX_FAIL_ALLOC=" << n << " left " << dir / rel;
}

TEST(AllocationFaults, EveryAllocationOfARunEndsItCleanlyAsOutOfMemory) {
  if (!kHook) GTEST_SKIP() << kNoHook;
  const testing::TempDir dir("alloc_faults_run");
  const fs::path ref = dir.path / "ref", probeDir = dir.path / "probe";
  const long count = allocationCount(caseArgs(ref), dir.path / "ref.log");
  const auto refOutputs = outputsOf(ref);
  auto probe = [&](long n) {
    fs::remove_all(probeDir);
    return runWith(caseArgs(probeDir), std::to_string(n), dir.path / "probe.log");
  };
  const long setUp = lastSetUpAllocation(count, probe);
  RecordProperty("allocations", std::to_string(count));
  RecordProperty("set_up_allocations", std::to_string(setUp));
  ASSERT_GT(setUp, 500) << "the command line, the case reader, the C-J solve and the particles allocate";
  ASSERT_LT(setUp, count);

  for (const long n : spread(1, setUp, 30)) {
    const Outcome o = probe(n);
    ASSERT_EQ(o.status, 5) << "UNDEX_FAIL_ALLOC=" << n << ": " << o.output;
    EXPECT_NE(o.output.find("undex: error: out of memory during set-up: std::bad_alloc (injected by UNDEX_FAIL_ALLOC)"),
              std::string::npos)
        << "UNDEX_FAIL_ALLOC=" << n << ": " << o.output;
    EXPECT_FALSE(fs::exists(probeDir)) << "UNDEX_FAIL_ALLOC=" << n << ": a set-up that fails writes nothing";
  }

  const std::vector<long> running = spread(setUp + 1, count, 12);
  for (std::size_t k = 0; k < running.size(); ++k) {
    const long n = running[k];
    const Outcome o = probe(n);
    ASSERT_EQ(o.status, 5) << "UNDEX_FAIL_ALLOC=" << n << ": " << o.output;
    EXPECT_NE(o.output.find("undex: error: out of memory while running, at t = "), std::string::npos)
        << "UNDEX_FAIL_ALLOC=" << n << ": " << o.output;
    expectNoTemporaryFile(probeDir, n);
    const fs::path checkpoint = probeDir / "checkpoint.h5";
    if (fs::exists(checkpoint)) {
      EXPECT_NO_THROW(readCheckpoint<1>(checkpoint)) << "UNDEX_FAIL_ALLOC=" << n;
    }
    if (k % 4 != 1) continue;
    // Nothing lost: continued from its checkpoint (or run again), it ends as the reference.
    const std::vector<std::string> again =
        fs::exists(checkpoint) ? std::vector<std::string>{"run", "--restart", checkpoint.string(), "--threads", "1", "-q"}
                               : caseArgs(probeDir);
    ASSERT_EQ(testing::runUndex(again, dir.path / "again.log"), 0) << testing::slurp(dir.path / "again.log");
    EXPECT_TRUE(outputsOf(probeDir) == refOutputs) << "UNDEX_FAIL_ALLOC=" << n << ", then continued";
  }
}

TEST(AllocationFaults, ARestartOutOfMemoryInSetUpLeavesTheRunAsItWas) {
  if (!kHook) GTEST_SKIP() << kNoHook;
  const testing::TempDir dir("alloc_faults_restart");
  const fs::path run = dir.path / "run", copy = dir.path / "copy";
  ASSERT_EQ(testing::runUndex(caseArgs(run, {"--set", "time.max_steps=150"}), dir.path / "first.log"), 0)
      << testing::slurp(dir.path / "first.log");
  const auto before = testing::filesUnder(run);
  // Each probe in a copy (a failure after set-up changes the run, as it should).
  auto restartOf = [](const fs::path& d) {
    return std::vector<std::string>{"run", "--restart", (d / "checkpoint.h5").string(), "--set", "time.max_steps=0",
                                    "--threads", "1", "-q"};
  };
  auto probe = [&](long n) {
    fs::remove_all(copy);
    fs::copy(run, copy, fs::copy_options::recursive);
    return runWith(restartOf(copy), std::to_string(n), dir.path / "probe.log");
  };
  fs::copy(run, copy, fs::copy_options::recursive);
  const long count = allocationCount(restartOf(copy), dir.path / "count.log");
  const long setUp = lastSetUpAllocation(count, probe);
  RecordProperty("set_up_allocations", std::to_string(setUp));
  for (const long n : spread(1, setUp, 30)) {
    const Outcome o = runWith(restartOf(run), std::to_string(n), dir.path / "restart.log");
    ASSERT_EQ(o.status, 5) << "UNDEX_FAIL_ALLOC=" << n << ": " << o.output;
    EXPECT_TRUE(inSetUp(o)) << "UNDEX_FAIL_ALLOC=" << n << ": " << o.output;
    ASSERT_TRUE(testing::filesUnder(run) == before) << "UNDEX_FAIL_ALLOC=" << n << ": the restart changed " << run;
  }
}

/// `steps` steps of the case, with outputs whose sizes do not depend on them: the first
/// snapshot, one row of the gauges (read back at the end), and at the end the checkpoint
/// and the summary. `steps` of three digits: the case's text the same length.
std::vector<std::string> stepsOnly(const fs::path& out, const std::string& stepping, long steps) {
  return testing::runCaseArgs("tnt_sphere_1d",
                              {fmt::format("solver.time_stepping=\"{}\"", stepping),
                               fmt::format("time.max_steps={}", steps), "output.interval=1", "output.gauge_interval=1"},
                              out);
}

TEST(AllocationFaults, StepsAllocateNothingOnceTheirBuffersHaveGrown) {
  if (!kHook) GTEST_SKIP() << kNoHook;
  for (const std::string stepping : {"individual", "global"}) {
    SCOPED_TRACE(stepping);
    const testing::TempDir dir("alloc_faults_steps_" + stepping);
    // 100 steps grow the buffers (the first step sizes them, the neighbour lists and the
    // cell grid grow while the charge burns); 400 run far past the detonation, short of
    // the end (587 global steps).
    const long warm = allocationCount(stepsOnly(dir.path / "warm", stepping, 100), dir.path / "warm.log");
    const long longer = allocationCount(stepsOnly(dir.path / "long", stepping, 400), dir.path / "long.log");
    EXPECT_EQ(longer, warm) << "the 300 steps after the first 100 allocated";
    // So a hook set past the shorter run's count never fires in the longer one.
    const Outcome o = runWith(stepsOnly(dir.path / "armed", stepping, 400), std::to_string(warm + 1),
                              dir.path / "armed.log");
    ASSERT_EQ(o.status, 0) << o.output;
    EXPECT_TRUE(outputsOf(dir.path / "armed") == outputsOf(dir.path / "long"));
  }
}

TEST(AllocationFaults, AValueThatIsNeitherACountNorCountIsRefused) {
  const testing::TempDir dir("alloc_faults_value");
  for (const char* bad : {"0", "-3", "many", "12k"}) {
    const Outcome o = runWith(caseArgs(dir.path / "run"), bad, dir.path / "run.log");
    EXPECT_EQ(o.status, 2) << bad << ": " << o.output;
    EXPECT_NE(o.output.find(fmt::format("undex: error: UNDEX_FAIL_ALLOC={}: expected n >= 1", bad)), std::string::npos)
        << o.output;
    EXPECT_FALSE(fs::exists(dir.path / "run"));
  }
}

}  // namespace
}  // namespace undex
