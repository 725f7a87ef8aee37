// The sizes a case asks for are bounded before anything is allocated or written, in `undex
// run` and `undex info` (as a process, as a user meets them): the particle count and its
// memory against the machine's memory or --max-memory, a spacing or domain that cannot be
// counted, the number of snapshots; and `undex info` prints its step estimates in a form of
// bounded length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "support/undex_process.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;

const std::string kSod = std::string(UNDEX_SOURCE_DIR) + "/cases/sod.toml";
const std::string kWaterShock = std::string(UNDEX_SOURCE_DIR) + "/cases/water_shock.toml";

using testing::Outcome;

Outcome undex(const std::vector<std::string>& args) {
  const testing::TempDir dir("size_bounds_log");
  return testing::runUndexOutput(args, dir.path / "undex.log");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(SizeBounds, ASubnormalSpacingIsRefused) {
  // It was accepted as a one-particle case: extent / dx = inf, which lround wrapped.
  const Outcome o = undex({"info", kSod, "--set", "particles.dx=5e-320"});
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_TRUE(contains(o.output, "key 'particles.dx': must be a normal number")) << o.output;
}

TEST(SizeBounds, AnUncountableDomainIsRefusedWithItsEstimate) {
  // A domain of 1e300 m was also accepted as a one-particle case.
  const Outcome o = undex({"info", kSod, "--set", "geometry.max=[1e300]", "--set", "regions.1.max=[1e300]"});
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_TRUE(contains(o.output, "key 'particles.dx': dx = 0.0025 m over the domain [0, 1e+300] m lays ~4e+302 "
                                 "particles"))
      << o.output;
  EXPECT_TRUE(contains(o.output, "more than the memory limit")) << o.output;
}

TEST(SizeBounds, ACaseBeyondTheMachinesMemoryIsRefusedBeforeAllocating) {
  // 10¹² particles need about a petabyte: it was a bare std::bad_alloc (exit 1) after the
  // allocation failed, or minutes of set-up with the memory growing.
  for (const char* command : {"info", "run"}) {
    SCOPED_TRACE(command);
    const testing::TempDir dir("size_bounds_machine");
    std::vector<std::string> args{command, kSod, "--set", "particles.dx=1e-12"};
    if (std::string(command) == "run") args.insert(args.end(), {"-o", (dir.path / "out").string(), "-q"});
    const Outcome o = undex(args);
    EXPECT_EQ(o.status, 2) << o.output;
    EXPECT_TRUE(contains(o.output, "key 'particles.dx': dx = 1e-12 m over the domain [0, 1] m lays ~1e+12 particles "
                                   "and ~6 mirror particles: ~"))
        << o.output;
    EXPECT_TRUE(contains(o.output, "at 700 bytes per particle, more than the memory limit")) << o.output;
    EXPECT_TRUE(contains(o.output, "physical memory") || contains(o.output, "cgroup memory limit")) << o.output;
    EXPECT_FALSE(fs::exists(dir.path / "out")) << "a refused run writes nothing";
  }
}

TEST(SizeBounds, MaxMemoryLowersTheLimit) {
  // 10⁵ particles at 700 bytes: ~67 MiB.
  const testing::TempDir dir("size_bounds_option");
  const Outcome refused = undex({"run", kSod, "--set", "particles.dx=1e-5", "--max-memory=50M", "-q", "-o",
                                 (dir.path / "out").string()});
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_TRUE(contains(refused.output, "lays ~1e+05 particles and ~6 mirror particles: ~66.8 MiB at 700 bytes per "
                                       "particle, more than the memory limit 50 MiB (--max-memory=50M) (use a larger "
                                       "particles.dx, a smaller domain (geometry.min, geometry.max) or a larger "
                                       "--max-memory)"))
      << refused.output;
  EXPECT_FALSE(fs::exists(dir.path / "out"));
  const Outcome info = undex({"info", kSod, "--set", "particles.dx=1e-4", "--max-memory", "1G"});
  EXPECT_EQ(info.status, 0) << info.output;
  EXPECT_TRUE(contains(info.output, "limit 1 GiB (--max-memory=1G)")) << info.output;
  // The estimate, printed before set-up, is the count the set-up lays.
  EXPECT_TRUE(contains(info.output, "\nsize        ~10000 lattice sites and ~6 mirror particles before set-up: ~6.68 "
                                    "MiB at 700 bytes per particle"))
      << info.output;
  EXPECT_TRUE(contains(info.output, "\nparticles   10000 real, 6 mirror at t = 0 s\n")) << info.output;
  EXPECT_LT(info.output.find("\nsize "), info.output.find("\nparticles ")) << info.output;
  const Outcome bad = undex({"info", kSod, "--max-memory=lots"});
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_TRUE(contains(bad.output, "undex: error: --max-memory: expected a size such as 8G")) << bad.output;
}

TEST(SizeBounds, AnIntervalBelowAnyStepIsRefused) {
  // 1e-12 s over 10 µs: 10⁷ snapshots. Every step was shortened to the next one and wrote a
  // snapshot after it (5457 snapshots, 386 MB, in 40 s).
  const testing::TempDir dir("size_bounds_interval");
  const Outcome o =
      undex({"run", kWaterShock, "--set", "output.interval=1e-12", "-q", "-o", (dir.path / "out").string()});
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_TRUE(contains(o.output, "key 'output.interval': gives 1e+07 snapshots")) << o.output;
  EXPECT_FALSE(fs::exists(dir.path / "out"));
}

/// The longest run of digits in `text`.
std::size_t longestDigitRun(const std::string& text) {
  std::size_t longest = 0, run = 0;
  for (const char ch : text) {
    run = std::isdigit(static_cast<unsigned char>(ch)) ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

TEST(SizeBounds, InfoPrintsStepEstimatesInBoundedForm) {
  // time.end = 1e300: the estimates were 300-digit integers.
  const Outcome o = undex({"info", kSod, "--set", "time.end=1e300"});
  ASSERT_EQ(o.status, 0) << o.output;
  std::istringstream lines(o.output.substr(0, o.output.find("# resolved case")));
  int estimates = 0;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_LE(longestDigitRun(line), 8u) << line;
    if (line.starts_with("first dt") || line.starts_with("estimate")) {
      ++estimates;
      EXPECT_TRUE(contains(line, "e+")) << "scientific notation: " << line;
    }
  }
  EXPECT_EQ(estimates, 2) << o.output;
}

}  // namespace
}  // namespace undex
