// The size of a case before it is laid out: the lattice count against the lattice laid, the
// mirror particles against those the walls make, the memory limit and its message.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "sim/initial_conditions.hpp"
#include "sim/memory_budget.hpp"
#include "support/run_case.hpp"

namespace undex {
namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

TEST(MemoryBudget, ParsesSizesInUnitsOf1024) {
  EXPECT_EQ(parseMemorySize("8G"), 8.0 * kGiB);
  EXPECT_EQ(parseMemorySize("8GB"), 8.0 * kGiB);
  EXPECT_EQ(parseMemorySize("8GiB"), 8.0 * kGiB);
  EXPECT_EQ(parseMemorySize("8g"), 8.0 * kGiB);
  EXPECT_EQ(parseMemorySize("1.5G"), 1.5 * kGiB);
  EXPECT_EQ(parseMemorySize("500M"), 500.0 * 1024 * 1024);
  EXPECT_EQ(parseMemorySize("64K"), 64.0 * 1024);
  EXPECT_EQ(parseMemorySize("2T"), 2048.0 * kGiB);
  EXPECT_EQ(parseMemorySize("123456"), 123456.0);
  EXPECT_EQ(parseMemorySize("100B"), 100.0);
  for (const char* bad : {"", "G", "lots", "8X", "8 G", "-1G", "0", "0.5", "inf", "nan", "8GG"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parseMemorySize(bad), std::invalid_argument);
  }
  try {
    parseMemorySize("8X");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "expected a size such as 8G, 500M or 1.5G (units of 1024 bytes: K, M, G, T), got '8X': "
                           "unknown unit 'X'");
  }
}

TEST(MemoryBudget, TheLimitIsTheLowerOfTheMachineAndTheOption) {
  const MemoryLimit machine = machineMemory();
  EXPECT_GT(machine.bytes, 0.0);
  EXPECT_TRUE(machine.source == "physical memory" || machine.source == "cgroup memory limit") << machine.source;
  const MemoryLimit lower = memoryLimit(1e6, "1e6");
  EXPECT_EQ(lower.bytes, 1e6);
  EXPECT_EQ(lower.source, "--max-memory=1e6");
  const MemoryLimit higher = memoryLimit(machine.bytes * 2.0, "lots");
  EXPECT_EQ(higher.bytes, machine.bytes);
  EXPECT_EQ(higher.source, machine.source);
  EXPECT_EQ(memoryLimit(0.0, "").bytes, machine.bytes);
}

// The count comes from the arithmetic that lays the lattice: equal to the sites laid, in
// every geometry, the polar lattice included.
TEST(MemoryBudget, TheLatticeCountIsTheLatticeLaid) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {"sod.toml", {"particles.dx=0.0033"}},
      {"sod_strip.toml", {"particles.dx=0.005"}},
      {"noh_spherical.toml", {}},
      {"noh_cylinder_rz.toml", {}},
      {"piston_cartesian.toml", {"particles.dx=1e-3"}},
      {"piston_cartesian.toml", {"particles.dx=1e-3", "particles.center=[0.01, 0.02]"}},
      {"tnt_slab.toml", {}},
  };
  for (const auto& [name, overrides] : cases) {
    SCOPED_TRACE(name + (overrides.empty() ? "" : " " + overrides.back()));
    const CaseSpec c = testing::loadCase(name, overrides);
    const auto laid = static_cast<double>(latticeSites(c).size());
    EXPECT_GT(laid, 10.0);
    EXPECT_EQ(latticeSiteCount(c), laid);
    EXPECT_EQ(estimateSize(c, 1e12).lattice, laid);
    // Counting stops above the bound it is given (the polar lattice counts site by site).
    EXPECT_GT(latticeSiteCount(c, laid / 2), laid / 2);
  }
}

// The mirror layers of the estimate are those the walls and the axis make at the start.
TEST(MemoryBudget, TheMirrorCountIsTheMirrorsMade) {
  auto mirrorsOf = [](const auto& sim) {
    return static_cast<double>(sim.particles().size() - sim.particles().nReal);
  };
  {
    const CaseSpec c = testing::loadCase("sod.toml");  // walls at both ends: 3 layers each
    EXPECT_EQ(estimateSize(c, 1e12).ghosts, 6.0);
    EXPECT_EQ(mirrorsOf(Simulation<1>(c)), 6.0);
  }
  {
    const CaseSpec c = testing::loadCase("sod_strip.toml", {"particles.dx=0.005"});  // walls on all four faces
    EXPECT_EQ(estimateSize(c, 1e12).ghosts, mirrorsOf(Simulation<2>(c)));
    EXPECT_GT(estimateSize(c, 1e12).ghosts, 0.5 * estimateSize(c, 1e12).lattice);  // 4 across: mirrors weigh
  }
  {
    const CaseSpec c = testing::loadCase("noh_cylindrical.toml");  // the axis, an open outer face
    EXPECT_EQ(estimateSize(c, 1e12).ghosts, mirrorsOf(Simulation<1>(c)));
  }
}

TEST(MemoryBudget, ARunBeyondTheLimitIsRefusedNamingTheEstimate) {
  // 10⁴ particles and 6 mirrors of 700 bytes in 1D: 6.68 MiB, above a 1 MiB limit.
  const CaseSpec c = testing::loadCase("sod.toml", {"particles.dx=1e-4"});
  EXPECT_NO_THROW(checkMemory(c, {100e6, "--max-memory=100M"}));
  try {
    checkMemory(c, {1024.0 * 1024.0, "--max-memory=1M"});
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "particles.dx");
    EXPECT_EQ(e.reason(), "dx = 0.0001 m over the domain [0, 1] m lays ~1e+04 particles and ~6 mirror particles: "
                          "~6.68 MiB at 700 bytes per particle, more than the memory limit 1 MiB (--max-memory=1M)");
    EXPECT_NE(std::string(e.what()).find("or a larger --max-memory"), std::string::npos) << e.what();
  }
  // 2D: the product of the axes' counts, mirrors included.
  const CaseSpec strip = testing::loadCase("sod_strip.toml", {"particles.dx=1e-5"});
  try {
    checkMemory(strip, {8.0 * kGiB, "physical memory"});
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.reason(), "dx = 1e-05 m over the domain [0, 1] × [0, 0.02] m lays ~2e+08 particles and ~6.12e+05 "
                          "mirror particles: ~177 GiB at 950 bytes per particle, more than the memory limit 8 GiB "
                          "(physical memory)");
    EXPECT_EQ(std::string(e.what()).find("--max-memory"), std::string::npos) << e.what();
  }
}

// A domain of 1e300 m: extent / dx overflowed lround, which made a one-particle case.
TEST(MemoryBudget, AnUncountableLatticeIsRefusedNotWrapped) {
  const CaseSpec c = testing::loadCase("sod.toml", {"geometry.max=[1e300]", "regions.1.max=[1e300]"});
  EXPECT_DOUBLE_EQ(latticeSiteCount(c), 4e302);
  try {
    makeLattice(c);
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "particles.dx");
  }
  EXPECT_THROW(Simulation<1>{c}, CaseError);
  try {
    checkMemory(c, machineMemory());
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_NE(e.reason().find("lays ~4e+302 particles"), std::string::npos) << e.reason();
  }
}

// A polar lattice about a point far outside the domain visits rings that never reach it;
// counting gives up after a bounded number of sites instead of taking hours.
TEST(MemoryBudget, APolarLatticeFarFromTheDomainIsRefused) {
  const CaseSpec c = testing::loadCase("piston_cartesian.toml", {"particles.center=[100.0, 100.0]"});
  try {
    latticeSiteCount(c, 1000.0);
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "particles.center");
    EXPECT_NE(e.reason().find("visits more than 1.01e+07 ring sites"), std::string::npos) << e.reason();
  }
}

}  // namespace
}  // namespace undex
