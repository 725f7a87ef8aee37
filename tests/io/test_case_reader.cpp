// The case-file reader: every error names the source, the line, the key and the reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "io/case.hpp"
#include "support/case_text.hpp"

namespace undex {
namespace {

// A Sod shock tube. Tests edit it with `replaced` and find lines with `lineAt`, so the
// expected line numbers are computed from the text, not typed by hand.
const std::string kSod = R"(name = "sod"
[geometry]
type = "planar"
min = [0.0]
max = [1.0]
[time]
start = 0.0
end = 0.2
[output]
times = [0.1, 0.2]
[particles]
dx = 0.0025
[solver]
formulation = "mls"
[materials.gas]
eos = "ideal-gas"
gamma = 1.4
[materials.gas.viscosity]
alpha = 1.0
[[regions]]
material = "gas"
min = [0.0]
max = [0.5]
density = 1.0
pressure = 1.0
edge_smoothing = 1.0
[[regions]]
material = "gas"
min = [0.5]
max = [1.0]
density = 0.125
pressure = 0.1
[boundaries]
xmin = "wall"
xmax = "wall"
)";

/// `text` with the first occurrence of `from` replaced by `to` (which must exist).
/// 1-based line of the first occurrence of `needle` in `text`.
bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

using testing::lineAt;
using testing::replaced;

CaseError errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return testing::caseErrorOf(text, "sod.toml", overrides);
}

TEST(CaseReader, ReadsTheSodCase) {
  const CaseSpec c = readCaseText(kSod, "sod.toml");
  EXPECT_EQ(c.source, "sod.toml");
  EXPECT_EQ(c.name, "sod");
  EXPECT_EQ(c.geometry.type, GeometryType::Planar);
  EXPECT_EQ(c.geometry.max, std::vector<double>{1.0});
  EXPECT_DOUBLE_EQ(c.time.end, 0.2);
  EXPECT_DOUBLE_EQ(c.time.cfl, 0.3);  // default
  EXPECT_EQ(c.output.times, (std::vector<double>{0.1, 0.2}));
  EXPECT_DOUBLE_EQ(c.particles.dx, 0.0025);
  ASSERT_EQ(c.materials.size(), 1u);
  EXPECT_EQ(c.materials[0].name, "gas");
  EXPECT_DOUBLE_EQ(std::get<IdealGas>(c.materials[0].eos).gamma, 1.4);
  EXPECT_DOUBLE_EQ(c.materials[0].viscosity.beta, 2.0);  // default
  ASSERT_EQ(c.regions.size(), 2u);
  EXPECT_DOUBLE_EQ(c.regions[1].density, 0.125);
  EXPECT_EQ(c.regions[1].velocity, std::vector<double>{0.0});
  EXPECT_FALSE(c.regions[1].energy.has_value());
  EXPECT_DOUBLE_EQ(c.regions[0].edgeSmoothing, 1.0);
  EXPECT_EQ(c.boundaries[0][1].kind, BoundaryKind::Wall);
}

TEST(CaseReader, AcceptsIntegersForNumbersAndDefaultsTheNameToTheStem) {
  const auto path = std::filesystem::temp_directory_path() / "undex_test_tube.toml";
  {
    std::ofstream out(path);
    out << replaced(replaced(kSod, "name = \"sod\"\n", ""), "end = 0.2", "end = 1");
  }
  const CaseSpec c = readCaseFile(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(c.name, "undex_test_tube");
  EXPECT_EQ(c.source, path.string());
  EXPECT_DOUBLE_EQ(c.time.end, 1.0);
}

TEST(CaseReader, UnknownKeyNamesItAndSuggestsTheClosest) {
  const std::string text = replaced(kSod, "end = 0.2", "end = 0.2\ncfll = 0.5");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.source(), "sod.toml");
  EXPECT_EQ(e.line(), lineAt(text, "cfll"));
  EXPECT_EQ(e.key(), "time.cfll");
  EXPECT_EQ(std::string(e.what()),
            "sod.toml:9: key 'time.cfll': unknown key in [time] (did you mean 'cfl'?)");

  // At the top level and in a nested material table too.
  const std::string top = replaced(kSod, "[particles]", "[partcles]");
  EXPECT_EQ(errorOf(top).key(), "partcles");
  EXPECT_TRUE(contains(errorOf(top).what(), "did you mean 'particles'?"));
  const std::string nested = replaced(kSod, "alpha = 1.0", "alpah = 1.0");
  const CaseError n = errorOf(nested);
  EXPECT_EQ(n.key(), "materials.gas.viscosity.alpah");
  EXPECT_EQ(n.line(), lineAt(nested, "alpah"));
  EXPECT_TRUE(contains(n.what(), "did you mean 'alpha'?"));
}

TEST(CaseReader, UnknownKeyFarFromAnyListsTheAllowedOnes) {
  const std::string text = replaced(kSod, "dx = 0.0025", "dx = 0.0025\nresolution = 3");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "particles.resolution");
  EXPECT_TRUE(contains(e.what(), "allowed keys: dx, h_factor")) << e.what();
}

TEST(CaseReader, MissingRequiredKeyNamesItAndTheTableLine) {
  const std::string text = replaced(kSod, "end = 0.2\n", "");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "time.end");
  EXPECT_EQ(e.line(), lineAt(text, "[time]"));
  EXPECT_TRUE(contains(e.what(), "missing required key in [time]")) << e.what();

  const std::string noTable = replaced(kSod, "[particles]\ndx = 0.0025\n", "");
  EXPECT_EQ(errorOf(noTable).key(), "particles");
  EXPECT_TRUE(contains(errorOf(noTable).what(), "missing required table [particles]"));
}

TEST(CaseReader, WrongTypeSaysWhatWasFound) {
  const std::string text = replaced(kSod, "density = 0.125", "density = \"heavy\"");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "regions[1].density");
  EXPECT_EQ(e.line(), lineAt(text, "density = \"heavy\""));
  EXPECT_TRUE(contains(e.what(), "expected a number, got a string 'heavy'")) << e.what();

  const std::string flag = replaced(kSod, "times = [0.1, 0.2]", "times = [0.1, 0.2]\nfinal = 1");
  EXPECT_EQ(errorOf(flag).key(), "output.final");
  EXPECT_TRUE(contains(errorOf(flag).what(), "expected a boolean"));
}

TEST(CaseReader, WrongArrayLengthSaysHowManyPerAxis) {
  const std::string text = replaced(kSod, "max = [0.5]", "max = [0.5, 1.0]");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "regions[0].max");
  EXPECT_EQ(e.line(), lineAt(text, "max = [0.5, 1.0]"));
  EXPECT_TRUE(contains(e.what(), "expected 1 number (one per axis x), got 2")) << e.what();
}

TEST(CaseReader, NegativeDensityIsRejected) {
  const std::string text = replaced(kSod, "density = 0.125", "density = -0.125");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.source(), "sod.toml");
  EXPECT_EQ(e.key(), "regions[1].density");
  EXPECT_EQ(e.line(), lineAt(text, "density = -0.125"));
  EXPECT_TRUE(contains(e.what(), "must be greater than 0, got -0.125")) << e.what();
}

TEST(CaseReader, DxLargerThanTheDomainIsRejected) {
  const std::string text = replaced(kSod, "dx = 0.0025", "dx = 2");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "particles.dx");
  EXPECT_EQ(e.line(), lineAt(text, "dx = 2"));
  EXPECT_TRUE(contains(e.what(), "must not exceed the smallest domain extent, 1 along x"))
      << e.what();
}

TEST(CaseReader, EndBeforeStartIsRejected) {
  const std::string text =
      replaced(replaced(kSod, "start = 0.0", "start = 0.3"), "end = 0.2", "end = 0.1");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "time.end");
  EXPECT_EQ(e.line(), lineAt(text, "end = 0.1"));
  EXPECT_TRUE(contains(e.what(), "must be greater than time.start = 0.3, got 0.1")) << e.what();
}

TEST(CaseReader, UnknownMaterialInARegionSuggestsTheClosest) {
  const std::string text =
      replaced(kSod, "material = \"gas\"\nmin = [0.5]", "material = \"gsa\"\nmin = [0.5]");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "regions[1].material");
  EXPECT_EQ(e.line(), lineAt(text, "\"gsa\""));
  EXPECT_TRUE(contains(e.what(), "unknown material 'gsa' (defined: gas)")) << e.what();
  EXPECT_TRUE(contains(e.what(), "did you mean 'gas'?")) << e.what();
}

TEST(CaseReader, ExactlyOneOfPressureAndEnergy) {
  const std::string none = replaced(kSod, "pressure = 0.1\n", "");
  const CaseError e = errorOf(none);
  EXPECT_EQ(e.key(), "regions[1].pressure");
  EXPECT_EQ(e.line(), lineAt(none, "[[regions]]", none.find("edge_smoothing")));
  EXPECT_TRUE(contains(e.what(), "exactly one of pressure [Pa] and energy [J/kg] is required"))
      << e.what();

  const std::string both = replaced(kSod, "pressure = 0.1", "pressure = 0.1\nenergy = 2.5");
  const CaseError b = errorOf(both);
  EXPECT_EQ(b.key(), "regions[1].energy");
  EXPECT_EQ(b.line(), lineAt(both, "energy = 2.5"));
  EXPECT_TRUE(contains(b.what(), "got both")) << b.what();
}

TEST(CaseReader, NegativePressureOfAnIdealGasIsRejected) {
  const std::string text = replaced(kSod, "pressure = 0.1", "pressure = -0.1");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "regions[1].pressure");
  EXPECT_TRUE(contains(e.what(), "must be at least 0 for material 'gas' (eos ideal-gas)"))
      << e.what();
}

TEST(CaseReader, BadGeometryTypeListsTheTypesAndSuggests) {
  const std::string text = replaced(kSod, "type = \"planar\"", "type = \"planer\"");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "geometry.type");
  EXPECT_EQ(e.line(), lineAt(text, "planer"));
  EXPECT_TRUE(contains(e.what(), "unknown value 'planer'")) << e.what();
  EXPECT_TRUE(contains(e.what(), "cartesian-3d")) << e.what();
  EXPECT_TRUE(contains(e.what(), "did you mean 'planar'?")) << e.what();
}

TEST(CaseReader, UnknownEosIsRejected) {
  const std::string text = replaced(kSod, "eos = \"ideal-gas\"", "eos = \"idealgas\"");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "materials.gas.eos");
  EXPECT_TRUE(contains(e.what(), "did you mean 'ideal-gas'?")) << e.what();
}

TEST(CaseReader, OutputTimesMustAscendWithinTheRun) {
  const std::string text = replaced(kSod, "times = [0.1, 0.2]", "times = [0.1, 0.05]");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "output.times[1]");
  EXPECT_TRUE(contains(e.what(), "strictly ascending")) << e.what();
  const CaseError late = errorOf(replaced(kSod, "times = [0.1, 0.2]", "times = [0.1, 0.3]"));
  EXPECT_TRUE(contains(late.what(), "within [time.start, time.end] = [0, 0.2], got 0.3"))
      << late.what();
}

TEST(CaseReader, BoundaryKeysFollowTheGeometryAxes) {
  const std::string text = replaced(kSod, "xmin = \"wall\"", "rmin = \"wall\"");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.key(), "boundaries.rmin");
  EXPECT_TRUE(contains(e.what(), "(axes: x)")) << e.what();
}

TEST(CaseReader, OverridesAreAppliedBeforeValidation) {
  const CaseSpec c = readCaseText(kSod, "sod.toml",
                                  {"time.end=0.15", "particles.dx = 0.005", "regions.0.density=2",
                                   "solver.formulation=conservative", "output.times=[0.05, 0.1]"});
  EXPECT_DOUBLE_EQ(c.time.end, 0.15);
  EXPECT_DOUBLE_EQ(c.particles.dx, 0.005);
  EXPECT_DOUBLE_EQ(c.regions[0].density, 2.0);
  EXPECT_DOUBLE_EQ(c.regions[1].density, 0.125);
  EXPECT_EQ(c.solver.formulation, Formulation::Conservative);
  EXPECT_EQ(c.output.times, (std::vector<double>{0.05, 0.1}));

  // A table the file lacks is created.
  const std::string noSolver = replaced(kSod, "[solver]\nformulation = \"mls\"\n", "");
  EXPECT_EQ(
      readCaseText(noSolver, "sod.toml", {"solver.formulation=conservative"}).solver.formulation,
      Formulation::Conservative);
}

TEST(CaseReader, SmoothingLengthSamplingFloorFollowsTheFormulation) {
  // On by default for the conservative MLS form only, and refused for the others.
  EXPECT_EQ(readCaseText(kSod, "sod.toml", {}).solver.hSamplingFloor, 0.0);
  EXPECT_EQ(readCaseText(kSod, "sod.toml", {"solver.formulation=mls_conservative"}).solver.hSamplingFloor, 0.8);
  const std::string noSolver = replaced(kSod, "[solver]\nformulation = \"mls\"\n", "");
  EXPECT_EQ(readCaseText(noSolver, "sod.toml", {}).solver.hSamplingFloor, 0.0);
  EXPECT_EQ(readCaseText(kSod, "sod.toml", {"solver.formulation=mls_conservative", "solver.h_sampling_floor=0"})
                .solver.hSamplingFloor,
            0.0);
  const CaseError other = errorOf(kSod, {"solver.h_sampling_floor=0.8"});
  EXPECT_EQ(other.key(), "solver.h_sampling_floor");
  EXPECT_TRUE(contains(other.what(), "applies only to formulation = \"mls_conservative\"")) << other.what();
  const CaseError range = errorOf(kSod, {"solver.formulation=mls_conservative", "solver.h_sampling_floor=1.2"});
  EXPECT_EQ(range.key(), "solver.h_sampling_floor");
}

TEST(CaseReader, TimeSteppingKeys) {
  const CaseSpec d = readCaseText(kSod, "sod.toml", {});
  EXPECT_EQ(d.solver.timeStepping, TimeStepping::Global);
  EXPECT_EQ(d.solver.limiterRatio, 2);
  EXPECT_EQ(d.solver.maxRung, 6);
  const CaseSpec c = readCaseText(
      kSod, "sod.toml", {"solver.time_stepping=individual", "solver.limiter_ratio=8", "solver.max_rung=0"});
  EXPECT_EQ(c.solver.timeStepping, TimeStepping::Individual);
  EXPECT_EQ(c.solver.limiterRatio, 8);
  EXPECT_EQ(c.solver.maxRung, 0);
  EXPECT_EQ(readCaseText(kSod, "sod.toml", {"solver.limiter_ratio=0"}).solver.limiterRatio, 0) << "no limiter";
  const CaseError notPow2 = errorOf(kSod, {"solver.limiter_ratio=3"});
  EXPECT_EQ(notPow2.key(), "solver.limiter_ratio");
  EXPECT_TRUE(contains(notPow2.what(), "power of two")) << notPow2.what();
  EXPECT_EQ(errorOf(kSod, {"solver.limiter_ratio=1"}).key(), "solver.limiter_ratio");
  EXPECT_EQ(errorOf(kSod, {"solver.max_rung=21"}).key(), "solver.max_rung");
  EXPECT_EQ(errorOf(kSod, {"solver.time_stepping=block"}).key(), "solver.time_stepping");
  EXPECT_TRUE(d.solver.compatibleEnergy);
  const CaseSpec plain = readCaseText(kSod, "sod.toml", {"solver.compatible_energy=false"});
  EXPECT_FALSE(plain.solver.compatibleEnergy);
  EXPECT_EQ(errorOf(kSod, {"solver.compatible_energy=1"}).key(), "solver.compatible_energy");
  EXPECT_FALSE(readCaseText(resolvedCaseToml(plain), "case.toml", {}).solver.compatibleEnergy);
  // The resolved case carries the keys, and reads back to the same values.
  const CaseSpec back = readCaseText(resolvedCaseToml(c), "case.toml", {});
  EXPECT_EQ(back.solver.timeStepping, TimeStepping::Individual);
  EXPECT_EQ(back.solver.limiterRatio, 8);
  EXPECT_EQ(back.solver.maxRung, 0);
}

TEST(CaseReader, OverriddenValuesGoThroughTheSameValidation) {
  const CaseError e = errorOf(kSod, {"regions.1.density=-1"});
  EXPECT_EQ(e.source(), "--set");
  EXPECT_EQ(e.key(), "regions[1].density");
  EXPECT_TRUE(
      contains(e.what(), "must be greater than 0, got -1 (from --set regions.1.density=-1)"))
      << e.what();
  // output.times = [0.1, 0.2] now lies beyond the new end time: reported against the file.
  const CaseError late = errorOf(kSod, {"time.end=0.15"});
  EXPECT_EQ(late.source(), "sod.toml");
  EXPECT_EQ(late.key(), "output.times[1]");
}

TEST(CaseReader, BadOverridesNameTheKey) {
  const CaseError unknown = errorOf(kSod, {"time.ned=0.1"});
  EXPECT_EQ(unknown.source(), "--set");
  EXPECT_EQ(unknown.line(), 0);
  EXPECT_EQ(unknown.key(), "time.ned");
  EXPECT_TRUE(contains(unknown.what(), "did you mean 'end'?")) << unknown.what();

  const CaseError noEquals = errorOf(kSod, {"time.end"});
  EXPECT_EQ(noEquals.source(), "--set");
  EXPECT_TRUE(contains(noEquals.what(), "expected KEY=VALUE")) << noEquals.what();

  const CaseError range = errorOf(kSod, {"regions.5.density=1"});
  EXPECT_EQ(range.source(), "--set");
  EXPECT_EQ(range.key(), "regions[5]");
  EXPECT_TRUE(contains(range.what(), "index 5 is out of range: 'regions' has 2 elements"))
      << range.what();

  const CaseError through = errorOf(kSod, {"time.end.value=1"});
  EXPECT_EQ(through.source(), "--set");
  EXPECT_EQ(through.key(), "time.end");
  EXPECT_TRUE(contains(through.what(), "not a table")) << through.what();

  const CaseError noIndex = errorOf(kSod, {"regions.density=1"});
  EXPECT_EQ(noIndex.key(), "regions");
  EXPECT_TRUE(contains(noIndex.what(), "must be an index")) << noIndex.what();
}

TEST(CaseReader, TomlSyntaxErrorReportsItsLine) {
  const std::string text = replaced(kSod, "gamma = 1.4", "gamma = = 1.4");
  const CaseError e = errorOf(text);
  EXPECT_EQ(e.source(), "sod.toml");
  EXPECT_EQ(e.line(), lineAt(text, "gamma = = 1.4"));
  EXPECT_TRUE(contains(e.what(), "TOML syntax error")) << e.what();
}

TEST(CaseReader, ResolvedTomlReadsBackToTheSameCase) {
  const CaseSpec a =
      readCaseText(kSod, "sod.toml", {"time.max_steps=100", "time.dt_collapse=1e-7"});
  const std::string resolved = resolvedCaseToml(a);
  // Every default is written out, and numbers in their shortest form.
  EXPECT_TRUE(contains(resolved, "dt_max = 0.0")) << resolved;
  EXPECT_TRUE(contains(resolved, "dx = 0.0025")) << resolved;
  const CaseSpec b = readCaseText(resolved, "resolved.toml");

  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.geometry.type, a.geometry.type);
  EXPECT_EQ(b.geometry.min, a.geometry.min);
  EXPECT_EQ(b.geometry.max, a.geometry.max);
  EXPECT_EQ(b.time.start, a.time.start);
  EXPECT_EQ(b.time.end, a.time.end);
  EXPECT_EQ(b.time.cfl, a.time.cfl);
  EXPECT_EQ(b.time.accelFactor, a.time.accelFactor);
  EXPECT_EQ(b.time.dtMax, a.time.dtMax);
  EXPECT_EQ(b.time.maxSteps, 100);
  EXPECT_EQ(b.time.dtCollapse, 1e-7);
  EXPECT_EQ(b.output.times, a.output.times);
  EXPECT_EQ(b.output.interval, a.output.interval);
  EXPECT_EQ(b.output.initial, a.output.initial);
  EXPECT_EQ(b.output.final, a.output.final);
  EXPECT_EQ(b.output.progressSeconds, a.output.progressSeconds);
  EXPECT_EQ(b.particles.dx, a.particles.dx);
  EXPECT_EQ(b.particles.hFactor, a.particles.hFactor);
  EXPECT_EQ(b.solver.formulation, a.solver.formulation);
  EXPECT_EQ(b.solver.mlsConditionLimit, a.solver.mlsConditionLimit);
  ASSERT_EQ(b.materials.size(), a.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    EXPECT_EQ(b.materials[i].name, a.materials[i].name);
    EXPECT_EQ(b.materials[i].eos.index(), a.materials[i].eos.index());
    EXPECT_EQ(std::get<IdealGas>(b.materials[i].eos).gamma,
              std::get<IdealGas>(a.materials[i].eos).gamma);
    EXPECT_EQ(b.materials[i].viscosity.alpha, a.materials[i].viscosity.alpha);
    EXPECT_EQ(b.materials[i].viscosity.beta, a.materials[i].viscosity.beta);
    EXPECT_EQ(b.materials[i].viscosity.eta, a.materials[i].viscosity.eta);
  }
  ASSERT_EQ(b.regions.size(), a.regions.size());
  for (std::size_t i = 0; i < a.regions.size(); ++i) {
    EXPECT_EQ(b.regions[i].material, a.regions[i].material);
    EXPECT_EQ(b.regions[i].shape.min, a.regions[i].shape.min);
    EXPECT_EQ(b.regions[i].shape.max, a.regions[i].shape.max);
    EXPECT_EQ(b.regions[i].density, a.regions[i].density);
    EXPECT_EQ(b.regions[i].velocity, a.regions[i].velocity);
    EXPECT_EQ(b.regions[i].pressure, a.regions[i].pressure);
    EXPECT_EQ(b.regions[i].energy, a.regions[i].energy);
    EXPECT_EQ(b.regions[i].edgeSmoothing, a.regions[i].edgeSmoothing);
  }
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t side = 0; side < 2; ++side) {
      EXPECT_EQ(b.boundaries[k][side].kind, a.boundaries[k][side].kind);
    }
  }
  // And the text itself is a fixed point.
  EXPECT_EQ(resolvedCaseToml(b), replaced(resolved, "(from sod.toml)", "(from resolved.toml)"));
}

TEST(CaseReader, RoundTripKeepsAwkwardNumbersExactly) {
  const CaseSpec a = readCaseText(
      kSod, "sod.toml", {"particles.h_factor=1.3333333333333333", "regions.1.density=1e-300"});
  const CaseSpec b = readCaseText(resolvedCaseToml(a), "resolved.toml");
  EXPECT_EQ(b.particles.hFactor, a.particles.hFactor);
  EXPECT_EQ(b.regions[1].density, 1e-300);
}

TEST(CaseReader, MieGruneisenWaterReadsDefaultsChecksAndRoundTrips) {
  const std::string text = R"(name = "water"
[geometry]
type = "planar"
min = [0.0]
max = [0.1]
[time]
end = 1e-5
[particles]
dx = 0.001
[materials.water]
eos = "mie-gruneisen"
c0 = 1500.0
[[regions]]
material = "water"
min = [0.0]
max = [0.05]
density = 990.0
pressure = -2e7
[[regions]]
material = "water"
min = [0.05]
max = [0.1]
density = 1000.0
energy = -100.0
)";
  const CaseSpec a = readCaseText(text, "water.toml");
  ASSERT_EQ(a.materials.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<MieGruneisen>(a.materials[0].eos));
  const auto& water = std::get<MieGruneisen>(a.materials[0].eos);
  EXPECT_EQ(water.c0, 1500.0);
  EXPECT_EQ(water.rho0, 1000.0);  // defaults: the paper's water
  EXPECT_EQ(water.s, 1.79);
  EXPECT_EQ(water.gamma, 1.65);
  // Tension and a negative energy are valid starting states.
  EXPECT_EQ(a.regions[0].pressure, -2e7);
  EXPECT_EQ(a.regions[1].energy, -100.0);

  // `eos = "mie-gruneisen"` alone is the paper's water.
  const CaseSpec d = readCaseText(replaced(text, "c0 = 1500.0\n", ""), "water.toml");
  const auto& paper = std::get<MieGruneisen>(d.materials[0].eos);
  EXPECT_EQ(paper.c0, 1490.0);
  EXPECT_EQ(paper.rho0, 1000.0);

  const std::string bad = replaced(text, "c0 = 1500.0", "c0 = -1");
  const CaseError e = errorOf(bad);
  EXPECT_EQ(e.key(), "materials.water.c0");
  EXPECT_EQ(e.line(), lineAt(bad, "c0 = -1"));
  EXPECT_TRUE(contains(e.what(), "greater than 0")) << e.what();

  const std::string resolved = resolvedCaseToml(a);
  EXPECT_TRUE(contains(resolved, "eos = 'mie-gruneisen'") ||
              contains(resolved, "eos = \"mie-gruneisen\""))
      << resolved;
  const CaseSpec b = readCaseText(resolved, "resolved.toml");
  ASSERT_TRUE(std::holds_alternative<MieGruneisen>(b.materials[0].eos));
  const auto& back = std::get<MieGruneisen>(b.materials[0].eos);
  EXPECT_EQ(back.rho0, water.rho0);
  EXPECT_EQ(back.c0, water.c0);
  EXPECT_EQ(back.s, water.s);
  EXPECT_EQ(back.gamma, water.gamma);
  EXPECT_EQ(b.regions[0].pressure, a.regions[0].pressure);
  EXPECT_EQ(b.regions[1].energy, a.regions[1].energy);
  EXPECT_EQ(resolvedCaseToml(b), replaced(resolved, "(from water.toml)", "(from resolved.toml)"));
}

TEST(Geometry, DimensionsRadialIndexAndAxisNames) {
  EXPECT_EQ(dimension(GeometryType::Spherical), 1);
  EXPECT_EQ(dimension(GeometryType::Axisymmetric), 2);
  EXPECT_EQ(dimension(GeometryType::Cartesian3D), 3);
  EXPECT_EQ(radialIndex(GeometryType::Cylindrical), 1);
  EXPECT_EQ(radialIndex(GeometryType::Spherical), 2);
  EXPECT_EQ(radialIndex(GeometryType::Axisymmetric), 1);
  EXPECT_EQ(radialIndex(GeometryType::Cartesian2D), 0);
  EXPECT_EQ(axisNames(GeometryType::Axisymmetric), (std::vector<std::string>{"r", "z"}));
  EXPECT_EQ(geometryName(GeometryType::Cartesian2D), "cartesian-2d");
}

TEST(CaseReader, AxisymmetricCaseReadsItsAxesAndBoundaries) {
  const std::string text = R"(
[geometry]
type = "axisymmetric"
min = [0, -0.1]
max = [0.05, 0.1]
[time]
end = 1e-5
[particles]
dx = 0.001
[materials.air]
eos = "ideal-gas"
gamma = 1.4
[[regions]]
material = "air"
min = [0, -0.1]
max = [0.05, 0.1]
density = 1.2
energy = 2.1e5
velocity = [0, 10]
[boundaries]
zmax = "wall"
)";
  const CaseSpec c = readCaseText(text, "<text>");
  EXPECT_EQ(c.name, "case");
  EXPECT_EQ(c.regions[0].velocity, (std::vector<double>{0.0, 10.0}));
  // A domain that starts at r = 0 has the symmetry axis there, without being told.
  EXPECT_EQ(c.boundaries[0][0].kind, BoundaryKind::Axis);
  EXPECT_EQ(c.boundaries[0][1].kind, BoundaryKind::Open);
  EXPECT_EQ(c.boundaries[1][1].kind, BoundaryKind::Wall);

  // Saying so is allowed; calling the axis a wall is not.
  EXPECT_EQ(readCaseText(replaced(text, "zmax = \"wall\"", "rmin = \"axis\"\nzmax = \"wall\""), "<text>")
                .boundaries[0][0].kind,
            BoundaryKind::Axis);
  const CaseError wallOnAxis = errorOf(replaced(text, "zmax = \"wall\"", "rmin = \"wall\"\nzmax = \"wall\""));
  EXPECT_EQ(wallOnAxis.key(), "boundaries.rmin");
  EXPECT_TRUE(contains(wallOnAxis.what(), "axis")) << wallOnAxis.what();

  const CaseError negativeR = errorOf(replaced(text, "min = [0, -0.1]", "min = [-0.01, -0.1]"));
  EXPECT_EQ(negativeR.key(), "geometry.min[0]");
  EXPECT_TRUE(contains(negativeR.what(), "radial coordinate")) << negativeR.what();
}

// ---- Pistons, the radial piston, radial region velocities and the polar lattice ----

// A planar piston into water at rest (cases/water_shock.toml, trimmed).
const std::string kPlanarPiston = R"(name = "piston"
[geometry]
type = "planar"
min = [0.0]
max = [0.05]
[time]
end = 1e-5
[particles]
dx = 1e-4
[materials.water]
eos = "mie-gruneisen"
[[regions]]
material = "water"
min = [0.0]
max = [0.05]
density = 1000.0
pressure = 0.0
[boundaries]
xmin = { type = "piston", velocity = 1000.0 }
xmax = "wall"
)";

// The paper's piston problem in 2D (cases/piston_cartesian.toml, trimmed).
const std::string kRadialPiston = R"(name = "radial"
[geometry]
type = "cartesian-2d"
min = [0.0, 0.0]
max = [0.035, 0.035]
[time]
end = 12e-6
[particles]
dx = 2.5e-4
lattice = "polar"
center = [0.0, 0.0]
inner_radius = 0.005
[materials.water]
eos = "mie-gruneisen"
[[regions]]
material = "water"
min = [0.0, 0.0]
max = [0.035, 0.035]
density = 1000.0
pressure = 0.0
[boundaries]
xmin = "wall"
ymin = "wall"
radial_piston = { center = [0.0, 0.0], radius = 0.005, velocity = 200.0 }
)";

// Noh's implosion on the axis (cases/noh_cylindrical.toml, trimmed).
const std::string kOnAxis = R"(name = "noh"
[geometry]
type = "cylindrical"
min = [0.0]
max = [1.0]
[time]
end = 0.6
[particles]
dx = 0.01
[materials.gas]
eos = "ideal-gas"
gamma = 1.6666666666666667
[[regions]]
material = "gas"
min = [0.0]
max = [1.0]
density = 1.0
velocity = [-1.0]
energy = 1e-6
[boundaries]
rmax = "open"
)";

/// Reads `text`, writes it resolved, reads that back, and checks the resolved text is a
/// fixed point; returns the case read back.
CaseSpec pistonRoundTrip(const std::string& text, const std::string& source) {
  const CaseSpec a = readCaseText(text, source);
  const std::string resolved = resolvedCaseToml(a);
  const CaseSpec b = readCaseText(resolved, "resolved.toml");
  EXPECT_EQ(resolvedCaseToml(b),
            replaced(resolved, "(from " + source + ")", "(from resolved.toml)"))
      << resolved;
  return b;
}

TEST(CaseReader, PistonWithAConstantVelocityReadsAndRoundTrips) {
  const CaseSpec c = readCaseText(kPlanarPiston, "piston.toml");
  const BoundarySpec& piston = c.boundaries[0][0];
  EXPECT_EQ(piston.kind, BoundaryKind::Piston);
  // A constant is a one-point program.
  EXPECT_EQ(piston.velocity.times, std::vector<double>{0.0});
  EXPECT_EQ(piston.velocity.velocities, std::vector<double>{1000.0});
  EXPECT_EQ(piston.velocity.at(5e-6), 1000.0);
  EXPECT_EQ(c.boundaries[0][1].kind, BoundaryKind::Wall);

  const CaseSpec b = pistonRoundTrip(kPlanarPiston, "piston.toml");
  EXPECT_EQ(b.boundaries[0][0].kind, BoundaryKind::Piston);
  EXPECT_EQ(b.boundaries[0][0].velocity.times, piston.velocity.times);
  EXPECT_EQ(b.boundaries[0][0].velocity.velocities, piston.velocity.velocities);
  EXPECT_EQ(b.boundaries[0][1].kind, BoundaryKind::Wall);

  // The same as a sub-table, and a signed velocity (a max face pushed in: u < 0).
  const std::string table = replaced(kPlanarPiston, "xmax = \"wall\"\n",
                                     "[boundaries.xmax]\ntype = \"piston\"\nvelocity = -50\n");
  const CaseSpec t = readCaseText(table, "piston.toml");
  EXPECT_EQ(t.boundaries[0][1].kind, BoundaryKind::Piston);
  EXPECT_EQ(t.boundaries[0][1].velocity.velocities, std::vector<double>{-50.0});
  // The default for a face that is not named is still open.
  EXPECT_EQ(readCaseText(replaced(kPlanarPiston, "xmax = \"wall\"\n", ""), "piston.toml")
                .boundaries[0][1]
                .kind,
            BoundaryKind::Open);
}

TEST(CaseReader, PistonWithAVelocityTableReadsAndRoundTrips) {
  const std::string text = replaced(kPlanarPiston, "velocity = 1000.0",
                                    "times = [0.0, 2e-6, 5e-6], velocities = [0.0, 500.0, 250.0]");
  const CaseSpec c = readCaseText(text, "piston.toml");
  const VelocityProgram& u = c.boundaries[0][0].velocity;
  EXPECT_EQ(c.boundaries[0][0].kind, BoundaryKind::Piston);
  EXPECT_EQ(u.times, (std::vector<double>{0.0, 2e-6, 5e-6}));
  EXPECT_EQ(u.velocities, (std::vector<double>{0.0, 500.0, 250.0}));
  EXPECT_DOUBLE_EQ(u.at(1e-6), 250.0);
  EXPECT_EQ(u.at(8e-6), 250.0);  // held after the last point

  const CaseSpec b = pistonRoundTrip(text, "piston.toml");
  EXPECT_EQ(b.boundaries[0][0].kind, BoundaryKind::Piston);
  EXPECT_EQ(b.boundaries[0][0].velocity.times, u.times);
  EXPECT_EQ(b.boundaries[0][0].velocity.velocities, u.velocities);
}

TEST(CaseReader, PistonErrorsNameTheKey) {
  const std::string both = replaced(kPlanarPiston, "velocity = 1000.0",
                                    "velocity = 1000.0, times = [0.0], velocities = [1.0]");
  const CaseError e = errorOf(both);
  EXPECT_EQ(e.key(), "boundaries.xmin.velocity");
  EXPECT_EQ(e.line(), lineAt(both, "xmin ="));
  EXPECT_TRUE(contains(e.what(), "give either velocity or times/velocities, not both")) << e.what();

  const std::string descending =
      replaced(kPlanarPiston, "velocity = 1000.0",
               "times = [0.0, 2e-6, 1e-6], velocities = [0.0, 1.0, 2.0]");
  const CaseError d = errorOf(descending);
  EXPECT_EQ(d.key(), "boundaries.xmin.times[2]");
  EXPECT_EQ(d.line(), lineAt(descending, "xmin ="));
  EXPECT_TRUE(
      contains(d.what(), "must be strictly ascending, got " + std::string("1e-06 after 2e-06")))
      << d.what();
  const CaseError repeated =
      errorOf(replaced(kPlanarPiston, "velocity = 1000.0",
                       "times = [0.0, 1e-6, 1e-6], velocities = [0.0, 1.0, 2.0]"));
  EXPECT_EQ(repeated.key(), "boundaries.xmin.times[2]");
  EXPECT_TRUE(contains(repeated.what(), "strictly ascending")) << repeated.what();

  const CaseError lengths = errorOf(replaced(kPlanarPiston, "velocity = 1000.0",
                                             "times = [0.0, 1e-6, 2e-6], velocities = [0.0, 1.0]"));
  EXPECT_EQ(lengths.key(), "boundaries.xmin.velocities");
  EXPECT_TRUE(contains(lengths.what(), "expected 3 numbers (one per entry of times), got 2"))
      << lengths.what();

  const CaseError empty =
      errorOf(replaced(kPlanarPiston, "velocity = 1000.0", "times = [], velocities = []"));
  EXPECT_EQ(empty.key(), "boundaries.xmin.times");
  EXPECT_TRUE(contains(empty.what(), "must not be empty")) << empty.what();

  const CaseError none = errorOf(replaced(kPlanarPiston, ", velocity = 1000.0", ""));
  EXPECT_EQ(none.key(), "boundaries.xmin.velocity");
  EXPECT_TRUE(
      contains(none.what(), "a piston needs velocity [m/s] or times [s] with velocities [m/s]"))
      << none.what();
  const CaseError onlyTimes =
      errorOf(replaced(kPlanarPiston, "velocity = 1000.0", "times = [0.0]"));
  EXPECT_EQ(onlyTimes.key(), "boundaries.xmin.velocities");
  EXPECT_TRUE(contains(onlyTimes.what(), "missing required key in [boundaries.xmin]"))
      << onlyTimes.what();

  const CaseError noType = errorOf(replaced(kPlanarPiston, "type = \"piston\", ", ""));
  EXPECT_EQ(noType.key(), "boundaries.xmin.type");
  EXPECT_TRUE(contains(noType.what(), "missing required key")) << noType.what();
  const CaseError wrongType =
      errorOf(replaced(kPlanarPiston, "type = \"piston\"", "type = \"pistn\""));
  EXPECT_EQ(wrongType.key(), "boundaries.xmin.type");
  EXPECT_TRUE(contains(wrongType.what(), "did you mean 'piston'?")) << wrongType.what();
  const CaseError unknown = errorOf(replaced(kPlanarPiston, "velocity = 1000.0", "speed = 1000.0"));
  EXPECT_EQ(unknown.key(), "boundaries.xmin.speed");
  EXPECT_TRUE(contains(unknown.what(), "unknown key in [boundaries.xmin]")) << unknown.what();
}

TEST(CaseReader, PistonCannotBeTheAxisButMayStartOffIt) {
  // The face r = 0 of a domain on the axis.
  const std::string onAxis =
      replaced(kOnAxis, "rmax = \"open\"", "rmin = { type = \"piston\", velocity = 1.0 }");
  const CaseError e = errorOf(onAxis);
  EXPECT_EQ(e.key(), "boundaries.rmin.type");
  EXPECT_EQ(e.line(), lineAt(onAxis, "rmin ="));
  EXPECT_TRUE(contains(e.what(), "the face r = 0 is the symmetry axis; it cannot be a piston"))
      << e.what();

  // Off the axis (cases/piston_cylindrical.toml) the inner face may be a piston, and is
  // open unless told; "axis" is then not a value it can take.
  const std::string off = replaced(
      replaced(replaced(onAxis, "min = [0.0]", "min = [0.005]"), "min = [0.0]", "min = [0.005]"),
      "velocity = 1.0", "velocity = 200.0");
  const CaseSpec c = readCaseText(off, "piston.toml");
  EXPECT_EQ(c.boundaries[0][0].kind, BoundaryKind::Piston);
  EXPECT_EQ(c.boundaries[0][0].velocity.velocities, std::vector<double>{200.0});
  EXPECT_EQ(readCaseText(
                replaced(off, "rmin = { type = \"piston\", velocity = 200.0 }", "rmax = \"open\""),
                "piston.toml")
                .boundaries[0][0]
                .kind,
            BoundaryKind::Open);
  const CaseError axisOff =
      errorOf(replaced(off, "rmin = { type = \"piston\", velocity = 200.0 }", "rmin = \"axis\""));
  EXPECT_EQ(axisOff.key(), "boundaries.rmin");
  EXPECT_TRUE(contains(axisOff.what(), "unknown value 'axis'")) << axisOff.what();
}

TEST(CaseReader, RadialPistonAndPolarLatticeReadAndRoundTrip) {
  const CaseSpec c = readCaseText(kRadialPiston, "radial.toml");
  ASSERT_TRUE(c.radialPiston.has_value());
  EXPECT_EQ(c.radialPiston->center, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(c.radialPiston->radius, 0.005);
  EXPECT_EQ(c.radialPiston->velocity.velocities, std::vector<double>{200.0});
  EXPECT_EQ(c.boundaries[0][0].kind, BoundaryKind::Wall);
  EXPECT_EQ(c.boundaries[1][0].kind, BoundaryKind::Wall);
  EXPECT_EQ(c.boundaries[0][1].kind, BoundaryKind::Open);
  EXPECT_EQ(c.particles.lattice, LatticeKind::Polar);
  EXPECT_EQ(c.particles.center, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(c.particles.innerRadius, 0.005);

  const CaseSpec b = pistonRoundTrip(kRadialPiston, "radial.toml");
  ASSERT_TRUE(b.radialPiston.has_value());
  EXPECT_EQ(b.radialPiston->center, c.radialPiston->center);
  EXPECT_EQ(b.radialPiston->radius, c.radialPiston->radius);
  EXPECT_EQ(b.radialPiston->velocity.times, c.radialPiston->velocity.times);
  EXPECT_EQ(b.radialPiston->velocity.velocities, c.radialPiston->velocity.velocities);
  EXPECT_EQ(b.particles.lattice, LatticeKind::Polar);
  EXPECT_EQ(b.particles.center, c.particles.center);
  EXPECT_EQ(b.particles.innerRadius, c.particles.innerRadius);

  // A table for the radial piston too, and the polar lattice's defaults.
  const std::string table =
      replaced(replaced(replaced(kRadialPiston, "velocity = 200.0 }",
                                 "times = [0.0, 1e-6], velocities = [0.0, 200.0] }"),
                        "center = [0.0, 0.0]\ninner_radius = 0.005\n", ""),
               "center = [0.0, 0.0], radius", "center = [0.001, 0.002], radius");
  const CaseSpec t = readCaseText(table, "radial.toml");
  EXPECT_EQ(t.radialPiston->center, (std::vector<double>{0.001, 0.002}));
  EXPECT_EQ(t.radialPiston->velocity.times, (std::vector<double>{0.0, 1e-6}));
  EXPECT_EQ(t.radialPiston->velocity.velocities, (std::vector<double>{0.0, 200.0}));
  EXPECT_EQ(t.particles.center, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(t.particles.innerRadius, 0.0);
  const CaseSpec tb = pistonRoundTrip(table, "radial.toml");
  EXPECT_EQ(tb.radialPiston->velocity.times, t.radialPiston->velocity.times);
  EXPECT_EQ(tb.radialPiston->center, t.radialPiston->center);

  // No radial piston: none in the case, none in the resolved text.
  const std::string without =
      replaced(kRadialPiston,
               "radial_piston = { center = [0.0, 0.0], radius = 0.005, velocity = 200.0 }\n", "");
  EXPECT_FALSE(readCaseText(without, "radial.toml").radialPiston.has_value());
  EXPECT_FALSE(contains(resolvedCaseToml(readCaseText(without, "radial.toml")), "radial_piston"));

  // In 3D Cartesian: a sphere, three coordinates for its centre.
  const std::string cube = R"(
[geometry]
type = "cartesian-3d"
min = [0, 0, 0]
max = [0.02, 0.02, 0.02]
[time]
end = 1e-6
[particles]
dx = 1e-3
[materials.water]
eos = "mie-gruneisen"
[[regions]]
material = "water"
min = [0, 0, 0]
max = [0.02, 0.02, 0.02]
density = 1000.0
pressure = 0.0
[boundaries]
radial_piston = { center = [0.0, 0.0, 0.0], radius = 0.005, velocity = 100.0 }
)";
  EXPECT_EQ(readCaseText(cube, "cube.toml").radialPiston->center,
            (std::vector<double>{0.0, 0.0, 0.0}));
  const CaseError cube2 =
      errorOf(replaced(cube, "center = [0.0, 0.0, 0.0]", "center = [0.0, 0.0]"));
  EXPECT_EQ(cube2.key(), "boundaries.radial_piston.center");
  EXPECT_TRUE(contains(cube2.what(), "expected 3 numbers (one per axis x, y, z), got 2"))
      << cube2.what();
}

TEST(CaseReader, RadialPistonErrorsNameTheKey) {
  // Only the Cartesian 2D and 3D geometries have it.
  const std::string planar =
      replaced(kPlanarPiston, "xmax = \"wall\"",
               "radial_piston = { center = [0.0], radius = 0.005, velocity = 200.0 }");
  const CaseError p = errorOf(planar);
  EXPECT_EQ(p.key(), "boundaries.radial_piston");
  EXPECT_EQ(p.line(), lineAt(planar, "radial_piston"));
  EXPECT_TRUE(contains(p.what(), "unknown key in [boundaries] for planar geometry (axes: x)"))
      << p.what();
  const CaseError spherical = errorOf(replaced(
      replaced(kOnAxis, "type = \"cylindrical\"", "type = \"spherical\""), "rmax = \"open\"",
      "radial_piston = { center = [0.0], radius = 0.1, velocity = 1.0 }"));
  EXPECT_EQ(spherical.key(), "boundaries.radial_piston");
  EXPECT_TRUE(contains(spherical.what(), "for spherical geometry (axes: r)")) << spherical.what();

  const CaseError radius =
      errorOf(replaced(kRadialPiston, "radius = 0.005, velocity", "radius = 0, velocity"));
  EXPECT_EQ(radius.key(), "boundaries.radial_piston.radius");
  EXPECT_TRUE(contains(radius.what(), "must be greater than 0, got 0")) << radius.what();
  const CaseError noRadius = errorOf(replaced(kRadialPiston, "radius = 0.005, ", ""));
  EXPECT_EQ(noRadius.key(), "boundaries.radial_piston.radius");
  EXPECT_TRUE(contains(noRadius.what(), "missing required key in [boundaries.radial_piston]"))
      << noRadius.what();
  const CaseError center =
      errorOf(replaced(kRadialPiston, "{ center = [0.0, 0.0]", "{ center = [0.0]"));
  EXPECT_EQ(center.key(), "boundaries.radial_piston.center");
  EXPECT_TRUE(contains(center.what(), "expected 2 numbers (one per axis x, y), got 1"))
      << center.what();
  const CaseError both = errorOf(replaced(kRadialPiston, "velocity = 200.0",
                                          "velocity = 200.0, times = [0.0], velocities = [200.0]"));
  EXPECT_EQ(both.key(), "boundaries.radial_piston.velocity");
  EXPECT_TRUE(contains(both.what(), "not both")) << both.what();
  const CaseError descending = errorOf(replaced(kRadialPiston, "velocity = 200.0",
                                                "times = [1e-6, 0.0], velocities = [0.0, 200.0]"));
  EXPECT_EQ(descending.key(), "boundaries.radial_piston.times[1]");
  const CaseError noVelocity = errorOf(replaced(kRadialPiston, ", velocity = 200.0", ""));
  EXPECT_EQ(noVelocity.key(), "boundaries.radial_piston.velocity");
  EXPECT_TRUE(contains(noVelocity.what(), "a piston needs velocity")) << noVelocity.what();
  const CaseError typed =
      errorOf(replaced(kRadialPiston, "{ center", "{ type = \"piston\", center"));
  EXPECT_EQ(typed.key(), "boundaries.radial_piston.type");
  EXPECT_TRUE(contains(typed.what(), "unknown key in [boundaries.radial_piston]")) << typed.what();
}

TEST(CaseReader, RadialVelocityOfARegion) {
  const std::string text = replaced(kOnAxis, "velocity = [-1.0]", "radial_velocity = -1.0");
  const CaseSpec c = readCaseText(text, "noh.toml");
  ASSERT_TRUE(c.regions[0].radialVelocity.has_value());
  EXPECT_EQ(*c.regions[0].radialVelocity, -1.0);
  EXPECT_EQ(c.regions[0].center, std::vector<double>{0.0});  // the origin by default
  const std::string centred =
      replaced(text, "radial_velocity = -1.0", "radial_velocity = -1.0\ncenter = [0.25]");
  const CaseSpec cc = readCaseText(centred, "noh.toml");
  EXPECT_EQ(cc.regions[0].center, std::vector<double>{0.25});
  const CaseSpec b = pistonRoundTrip(centred, "noh.toml");
  EXPECT_EQ(b.regions[0].radialVelocity, cc.regions[0].radialVelocity);
  EXPECT_EQ(b.regions[0].center, cc.regions[0].center);
  // Without it the region keeps its uniform velocity and has no radial one.
  EXPECT_FALSE(readCaseText(kOnAxis, "noh.toml").regions[0].radialVelocity.has_value());

  const std::string both =
      replaced(kOnAxis, "velocity = [-1.0]", "velocity = [-1.0]\nradial_velocity = -1.0");
  const CaseError e = errorOf(both);
  EXPECT_EQ(e.key(), "regions[0].radial_velocity");
  EXPECT_EQ(e.line(), lineAt(both, "radial_velocity"));
  EXPECT_TRUE(
      contains(e.what(), "give either velocity or radial_velocity, not both (velocity on line " +
                             std::to_string(lineAt(both, "velocity = [-1.0]")) + ")"))
      << e.what();

  const std::string lone =
      replaced(kOnAxis, "velocity = [-1.0]", "velocity = [-1.0]\ncenter = [0.0]");
  const CaseError l = errorOf(lone);
  EXPECT_EQ(l.key(), "regions[0].center");
  EXPECT_EQ(l.line(), lineAt(lone, "center"));
  EXPECT_TRUE(contains(l.what(), "center only goes with radial_velocity")) << l.what();

  const CaseError length = errorOf(
      replaced(text, "radial_velocity = -1.0", "radial_velocity = -1.0\ncenter = [0.0, 0.0]"));
  EXPECT_EQ(length.key(), "regions[0].center");
  EXPECT_TRUE(contains(length.what(), "expected 1 number (one per axis r), got 2"))
      << length.what();
}

TEST(CaseReader, PolarLatticeIsForCartesian2dOnly) {
  const std::string planar = replaced(kSod, "dx = 0.0025", "dx = 0.0025\nlattice = \"polar\"");
  const CaseError e = errorOf(planar);
  EXPECT_EQ(e.key(), "particles.lattice");
  EXPECT_EQ(e.line(), lineAt(planar, "lattice"));
  EXPECT_TRUE(
      contains(e.what(), "a polar lattice exists for cartesian-2d geometry only, got planar"))
      << e.what();
  const CaseError axi = errorOf(replaced(kOnAxis, "dx = 0.01", "dx = 0.01\nlattice = \"polar\""));
  EXPECT_EQ(axi.key(), "particles.lattice");
  EXPECT_TRUE(contains(axi.what(), "got cylindrical")) << axi.what();

  const std::string lone = replaced(kSod, "dx = 0.0025", "dx = 0.0025\ncenter = [0.0]");
  const CaseError c = errorOf(lone);
  EXPECT_EQ(c.key(), "particles.center");
  EXPECT_EQ(c.line(), lineAt(lone, "center"));
  EXPECT_TRUE(contains(c.what(), "center only goes with lattice = \"polar\"")) << c.what();
  // Also when the lattice is named Cartesian, and for inner_radius.
  const CaseError named =
      errorOf(replaced(kRadialPiston, "lattice = \"polar\"", "lattice = \"cartesian\""));
  EXPECT_EQ(named.key(), "particles.center");
  const CaseError inner = errorOf(replaced(kSod, "dx = 0.0025", "dx = 0.0025\ninner_radius = 0.1"));
  EXPECT_EQ(inner.key(), "particles.inner_radius");
  EXPECT_TRUE(contains(inner.what(), "inner_radius only goes with lattice = \"polar\""))
      << inner.what();

  const CaseError typo =
      errorOf(replaced(kRadialPiston, "lattice = \"polar\"", "lattice = \"polr\""));
  EXPECT_EQ(typo.key(), "particles.lattice");
  EXPECT_TRUE(contains(typo.what(), "did you mean 'polar'?")) << typo.what();
  const CaseError negative =
      errorOf(replaced(kRadialPiston, "inner_radius = 0.005", "inner_radius = -0.005"));
  EXPECT_EQ(negative.key(), "particles.inner_radius");
  EXPECT_TRUE(contains(negative.what(), "must be at least 0")) << negative.what();
  const CaseError centre3 = errorOf(
      replaced(kRadialPiston, "center = [0.0, 0.0]\ninner", "center = [0.0, 0.0, 0.0]\ninner"));
  EXPECT_EQ(centre3.key(), "particles.center");
  EXPECT_TRUE(contains(centre3.what(), "expected 2 numbers (one per axis x, y), got 3"))
      << centre3.what();
  // The default lattice is Cartesian and writes no lattice keys.
  EXPECT_EQ(readCaseText(kSod, "sod.toml").particles.lattice, LatticeKind::Cartesian);
  EXPECT_FALSE(contains(resolvedCaseToml(readCaseText(kSod, "sod.toml")), "lattice"));
}


// ---- Explosives: [materials.X.detonation], pressure_floor, unburnt regions, [interface],
// [cutout], [[gauges]] (docs/case-file.md: "Detonation", "Cavitation", [interface], ...).

// A TNT block in water, 2D: a programmed burn lit by a plane and a point.
const std::string kCharge = R"(name = "charge"
[geometry]
type = "cartesian-2d"
min = [0.0, 0.0]
max = [0.04, 0.04]
[time]
end = 1e-6
[particles]
dx = 0.002
[materials.water]
eos = "mie-gruneisen"
pressure_floor = 0.0
[materials.tnt]
eos = "jwl"
rho0 = 1630.0
A = 371.2e9
B = 3.231e9
R1 = 4.15
R2 = 0.95
omega = 0.30
e0 = 4294478.5
[materials.tnt.detonation]
model = "programmed"
velocity = 6930.0
cj_pressure = 21e9
width = 2.0
[[materials.tnt.detonation.initiators]]
type = "plane"
point = [0.0, 0.0]
normal = [0.0, 2.0]
time = 1e-7
[[materials.tnt.detonation.initiators]]
type = "point"
point = [0.01, 0.01]
[[regions]]
material = "water"
min = [0.0, 0.0]
max = [0.04, 0.04]
density = 1000.0
pressure = 101325.0
[[regions]]
material = "tnt"
min = [0.0, 0.0]
max = [0.01, 0.02]
density = 1630.0
[interface]
strength = 4e6
range = 0.6
n1 = 8
n2 = 2
[cutout]
material = "water"
speed = 2000.0
margin = 0.001
[[gauges]]
name = "near"
position = [0.015, 0.01]
[[gauges]]
position = [0.03, 0.01]
)";

/// kCharge without its two initiators.
std::string withoutInitiators(const std::string& text) {
  const auto from = text.find("[[materials.tnt.detonation.initiators]]");
  const auto to = text.find("[[regions]]");
  return text.substr(0, from) + text.substr(to);
}

TEST(CaseReader, DetonationWithAPlaneAndAPointInitiatorReadsAndRoundTrips) {
  const CaseSpec c = readCaseText(kCharge, "charge.toml");
  ASSERT_EQ(c.materials.size(), 2u);
  const MaterialSpec& tnt = c.materials[0];  // materials are listed by name
  const MaterialSpec& water = c.materials[1];
  ASSERT_EQ(tnt.name, "tnt");
  ASSERT_EQ(water.name, "water");
  EXPECT_FALSE(water.detonation.has_value());
  ASSERT_TRUE(water.pressureFloor.has_value());
  EXPECT_EQ(*water.pressureFloor, 0.0);
  EXPECT_FALSE(tnt.pressureFloor.has_value());
  ASSERT_TRUE(tnt.detonation.has_value());
  const DetonationSpec& d = *tnt.detonation;
  EXPECT_EQ(d.model, BurnModel::Programmed);
  EXPECT_EQ(d.velocity, 6930.0);
  EXPECT_EQ(d.cjPressure, 21e9);
  EXPECT_EQ(d.width, 2.0);
  ASSERT_EQ(d.initiators.size(), 2u);
  EXPECT_EQ(d.initiators[0].kind, InitiatorSpec::Kind::Plane);
  EXPECT_EQ(d.initiators[0].point, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(d.initiators[0].direction, (std::vector<double>{0.0, 1.0}));  // normalised
  EXPECT_EQ(d.initiators[0].time, 1e-7);
  EXPECT_EQ(d.initiators[1].kind, InitiatorSpec::Kind::Point);
  EXPECT_EQ(d.initiators[1].point, (std::vector<double>{0.01, 0.01}));
  EXPECT_TRUE(d.initiators[1].direction.empty());
  EXPECT_EQ(d.initiators[1].time, 0.0);  // default
  EXPECT_TRUE(c.interface.enabled);
  EXPECT_EQ(c.interface.strength, 4e6);
  EXPECT_EQ(c.interface.range, 0.6);
  EXPECT_EQ(c.interface.n1, 8);
  EXPECT_EQ(c.interface.n2, 2);
  EXPECT_EQ(c.cutout.material, "water");
  EXPECT_EQ(c.cutout.speed, 2000.0);
  EXPECT_EQ(c.cutout.margin, 0.001);
  ASSERT_EQ(c.gauges.size(), 2u);
  EXPECT_EQ(c.gauges[0].name, "near");
  EXPECT_EQ(c.gauges[0].position, (std::vector<double>{0.015, 0.01}));
  EXPECT_EQ(c.gauges[1].name, "gauge1");  // default: gauge<index>

  const CaseSpec b = pistonRoundTrip(kCharge, "charge.toml");
  ASSERT_TRUE(b.materials[0].detonation.has_value());
  const DetonationSpec& e = *b.materials[0].detonation;
  EXPECT_EQ(e.model, d.model);
  EXPECT_EQ(e.velocity, d.velocity);
  EXPECT_EQ(e.cjPressure, d.cjPressure);
  EXPECT_EQ(e.width, d.width);
  ASSERT_EQ(e.initiators.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(e.initiators[k].kind, d.initiators[k].kind) << k;
    EXPECT_EQ(e.initiators[k].point, d.initiators[k].point) << k;
    EXPECT_EQ(e.initiators[k].direction, d.initiators[k].direction) << k;
    EXPECT_EQ(e.initiators[k].time, d.initiators[k].time) << k;
  }
  EXPECT_EQ(b.materials[1].pressureFloor, water.pressureFloor);
  EXPECT_FALSE(b.materials[0].pressureFloor.has_value());
  EXPECT_EQ(b.regions[1].energy, c.regions[1].energy);
  EXPECT_FALSE(b.regions[1].pressure.has_value());
  EXPECT_EQ(b.interface.strength, 4e6);
  EXPECT_EQ(b.interface.range, 0.6);
  EXPECT_EQ(b.interface.n1, 8);
  EXPECT_EQ(b.interface.n2, 2);
  EXPECT_EQ(b.cutout.material, "water");
  EXPECT_EQ(b.cutout.speed, 2000.0);
  EXPECT_EQ(b.cutout.margin, 0.001);
  ASSERT_EQ(b.gauges.size(), 2u);
  EXPECT_EQ(b.gauges[1].name, "gauge1");
  EXPECT_EQ(b.gauges[1].position, c.gauges[1].position);

  // The other kinds, with their defaults: max model, width 1, D from the constants.
  const std::string line = replaced(
      replaced(replaced(kCharge, "model = \"programmed\"\nvelocity = 6930.0\ncj_pressure = 21e9\nwidth = 2.0\n", ""),
               "type = \"point\"\n", "type = \"line\"\ndirection = [3.0, 4.0]\n"),
      "normal = [0.0, 2.0]", "normal = [0.0, -1.0]");
  const CaseSpec l = pistonRoundTrip(line, "charge.toml");
  const DetonationSpec& ld = *l.materials[0].detonation;
  EXPECT_EQ(ld.model, BurnModel::Max);
  EXPECT_FALSE(ld.velocity.has_value());
  EXPECT_FALSE(ld.cjPressure.has_value());
  EXPECT_EQ(ld.width, 1.0);
  EXPECT_EQ(ld.initiators[0].direction, (std::vector<double>{0.0, -1.0}));
  EXPECT_EQ(ld.initiators[1].kind, InitiatorSpec::Kind::Line);
  EXPECT_NEAR(ld.initiators[1].direction[0], 0.6, 1e-15);
  EXPECT_NEAR(ld.initiators[1].direction[1], 0.8, 1e-15);
}

TEST(CaseReader, ExplosiveRegionWithoutPressureOrEnergyStartsAtE0) {
  const CaseSpec c = readCaseText(kCharge, "charge.toml");
  ASSERT_EQ(c.regions.size(), 2u);
  EXPECT_FALSE(c.regions[1].pressure.has_value());
  ASSERT_TRUE(c.regions[1].energy.has_value());
  EXPECT_EQ(*c.regions[1].energy, 4294478.5);  // e0 of [materials.tnt]
  EXPECT_EQ(*c.regions[1].energy, std::get<Jwl>(c.materials[0].eos).e0);
  // An energy that is given is kept.
  const CaseSpec g = readCaseText(replaced(kCharge, "density = 1630.0\n", "density = 1630.0\nenergy = 1e6\n"),
                                  "charge.toml");
  EXPECT_EQ(g.regions[1].energy, 1e6);
  // Without a detonation table a JWL region of products still needs one of them.
  const std::string products = replaced(withoutInitiators(kCharge), "[materials.tnt.detonation]\nmodel = \"programmed\"\n"
                                                                    "velocity = 6930.0\ncj_pressure = 21e9\nwidth = 2.0\n",
                                        "");
  const CaseError e = errorOf(products);
  EXPECT_EQ(e.key(), "regions[1].pressure");
  EXPECT_TRUE(contains(e.what(), "missing: exactly one of pressure [Pa] and energy [J/kg]")) << e.what();
}

TEST(CaseReader, DetonationErrorsNameTheKey) {
  // Only JWL products detonate.
  const std::string water =
      replaced(kCharge, "pressure_floor = 0.0\n", "pressure_floor = 0.0\n[materials.water.detonation]\nvelocity = 1500.0\n");
  const CaseError nonJwl = errorOf(water);
  EXPECT_EQ(nonJwl.key(), "materials.water.detonation");
  EXPECT_EQ(nonJwl.line(), lineAt(water, "[materials.water.detonation]"));
  EXPECT_EQ(nonJwl.reason(), "only a material with eos = \"jwl\" can detonate, got eos = \"mie-gruneisen\"");

  // JWL constants with no Chapman-Jouguet state (R1 = 0.01: D² has no interior minimum) are
  // this material's error, named at read time, not a bare failure when the run sets up.
  const std::string noCj = replaced(kCharge, "R1 = 4.15", "R1 = 0.01");
  const CaseError cj = errorOf(noCj);
  EXPECT_EQ(cj.key(), "materials.tnt.detonation");
  EXPECT_EQ(cj.line(), lineAt(noCj, "[materials.tnt.detonation]"));
  EXPECT_TRUE(contains(cj.what(), "describe no detonation")) << cj.what();
  EXPECT_TRUE(contains(cj.what(), "check eos = \"jwl\" and its A, B, R1")) << cj.what();

  // The programmed (and the default max) burn needs an initiator; the volume burn does not.
  const std::string none = withoutInitiators(kCharge);
  const CaseError missing = errorOf(none);
  EXPECT_EQ(missing.key(), "materials.tnt.detonation.initiators");
  EXPECT_EQ(missing.line(), lineAt(none, "[materials.tnt.detonation]"));
  EXPECT_TRUE(contains(missing.what(), "missing: a detonation needs at least one [[...detonation.initiators]]"))
      << missing.what();
  EXPECT_EQ(errorOf(replaced(none, "model = \"programmed\"", "model = \"max\"")).key(),
            "materials.tnt.detonation.initiators");
  const CaseError empty = errorOf(replaced(none, "width = 2.0\n", "width = 2.0\ninitiators = []\n"));
  EXPECT_EQ(empty.key(), "materials.tnt.detonation.initiators");
  EXPECT_TRUE(contains(empty.what(), "at least one initiator is needed")) << empty.what();
  const CaseSpec volume = readCaseText(replaced(none, "model = \"programmed\"", "model = \"volume\""), "charge.toml");
  EXPECT_EQ(volume.materials[0].detonation->model, BurnModel::Volume);
  EXPECT_TRUE(volume.materials[0].detonation->initiators.empty());

  // A point has no direction.
  const std::string pointNormal = replaced(kCharge, "type = \"point\"\n", "type = \"point\"\nnormal = [1.0, 0.0]\n");
  const CaseError pn = errorOf(pointNormal);
  EXPECT_EQ(pn.key(), "materials.tnt.detonation.initiators[1].normal");
  EXPECT_EQ(pn.line(), lineAt(pointNormal, "normal = [1.0, 0.0]"));
  EXPECT_TRUE(contains(pn.what(), "not for an initiator of type 'point'")) << pn.what();
  const CaseError pd =
      errorOf(replaced(kCharge, "type = \"point\"\n", "type = \"point\"\ndirection = [1.0, 0.0]\n"));
  EXPECT_EQ(pd.key(), "materials.tnt.detonation.initiators[1].direction");
  EXPECT_TRUE(contains(pd.what(), "a point initiator has no direction")) << pd.what();
  // A plane has a normal, not a direction.
  const CaseError planeDir = errorOf(replaced(kCharge, "normal = [0.0, 2.0]", "direction = [0.0, 2.0]"));
  EXPECT_EQ(planeDir.key(), "materials.tnt.detonation.initiators[0].direction");
  EXPECT_TRUE(contains(planeDir.what(), "not for an initiator of type 'plane'")) << planeDir.what();

  // The zero normal, and one of the wrong length.
  const std::string zero = replaced(kCharge, "normal = [0.0, 2.0]", "normal = [0.0, 0.0]");
  const CaseError z = errorOf(zero);
  EXPECT_EQ(z.key(), "materials.tnt.detonation.initiators[0].normal");
  EXPECT_EQ(z.line(), lineAt(zero, "normal = [0.0, 0.0]"));
  EXPECT_EQ(z.reason(), "must not be the zero vector");
  const CaseError len = errorOf(replaced(kCharge, "normal = [0.0, 2.0]", "normal = [1.0]"));
  EXPECT_EQ(len.key(), "materials.tnt.detonation.initiators[0].normal");
  EXPECT_TRUE(contains(len.what(), "expected 2 numbers (one per axis x, y), got 1")) << len.what();
  const CaseError line = errorOf(replaced(kCharge, "type = \"point\"\n", "type = \"line\"\n"));
  EXPECT_EQ(line.key(), "materials.tnt.detonation.initiators[1].direction");
  EXPECT_TRUE(contains(line.what(), "missing required key")) << line.what();

  // An unknown model or initiator type, with a suggestion.
  const std::string model = replaced(kCharge, "model = \"programmed\"", "model = \"volum\"");
  const CaseError m = errorOf(model);
  EXPECT_EQ(m.key(), "materials.tnt.detonation.model");
  EXPECT_EQ(m.line(), lineAt(model, "model = \"volum\""));
  EXPECT_TRUE(contains(m.what(), "unknown value 'volum' (allowed: max, programmed, volume) (did you mean 'volume'?)"))
      << m.what();
  const CaseError type = errorOf(replaced(kCharge, "type = \"plane\"", "type = \"plan\""));
  EXPECT_EQ(type.key(), "materials.tnt.detonation.initiators[0].type");
  EXPECT_TRUE(contains(type.what(), "did you mean 'plane'?")) << type.what();

  // Ranges and unknown keys.
  const CaseError width = errorOf(replaced(kCharge, "width = 2.0", "width = 0.0"));
  EXPECT_EQ(width.key(), "materials.tnt.detonation.width");
  EXPECT_TRUE(contains(width.what(), "must be greater than 0, got 0")) << width.what();
  const CaseError speed = errorOf(replaced(kCharge, "velocity = 6930.0", "velocity = -6930.0"));
  EXPECT_EQ(speed.key(), "materials.tnt.detonation.velocity");
  const CaseError typo = errorOf(replaced(kCharge, "cj_pressure = 21e9", "cj_presure = 21e9"));
  EXPECT_EQ(typo.key(), "materials.tnt.detonation.cj_presure");
  EXPECT_TRUE(contains(typo.what(), "did you mean 'cj_pressure'?")) << typo.what();
  const CaseError floorTypo = errorOf(replaced(kCharge, "pressure_floor = 0.0", "pressure_flor = 0.0"));
  EXPECT_EQ(floorTypo.key(), "materials.water.pressure_flor");
  EXPECT_TRUE(contains(floorTypo.what(), "did you mean 'pressure_floor'?")) << floorTypo.what();

  // An unburnt explosive has no pressure.
  const std::string pressure = replaced(kCharge, "density = 1630.0\n", "density = 1630.0\npressure = 1e5\n");
  const CaseError p = errorOf(pressure);
  EXPECT_EQ(p.key(), "regions[1].pressure");
  EXPECT_EQ(p.line(), lineAt(pressure, "pressure = 1e5"));
  EXPECT_TRUE(contains(p.what(), "unburnt explosive 'tnt' has no pressure until it burns")) << p.what();
}

TEST(CaseReader, InterfaceCutoutAndGaugeErrorsNameTheKey) {
  // Defaults when the tables are left out: those of InterfaceSpec (documented in
  // docs/case-file.md), with n2 < n1 so that the default layer repels.
  const CaseSpec sod = readCaseText(kSod, "sod.toml");
  const InterfaceSpec defaults;
  EXPECT_TRUE(sod.interface.enabled);
  EXPECT_EQ(sod.interface.strength, defaults.strength);
  EXPECT_EQ(sod.interface.range, defaults.range);
  EXPECT_EQ(sod.interface.n1, 12);
  EXPECT_EQ(sod.interface.n2, 4);
  EXPECT_LE(sod.interface.range, 0.5);  // at most dx/2, the particles' initial distance: no force at the start
  EXPECT_TRUE(sod.cutout.material.empty());
  EXPECT_TRUE(sod.gauges.empty());

  const std::string cut = replaced(kCharge, "material = \"water\"\nspeed", "material = \"watr\"\nspeed");
  const CaseError c = errorOf(cut);
  EXPECT_EQ(c.key(), "cutout.material");
  EXPECT_EQ(c.line(), lineAt(cut, "material = \"watr\""));
  EXPECT_TRUE(contains(c.what(), "unknown material 'watr' (defined: tnt, water) (did you mean 'water'?)")) << c.what();
  const CaseError noSpeed = errorOf(replaced(kCharge, "speed = 2000.0\n", ""));
  EXPECT_EQ(noSpeed.key(), "cutout.speed");
  EXPECT_TRUE(contains(noSpeed.what(), "missing required key in [cutout]")) << noSpeed.what();

  const std::string n2 = replaced(kCharge, "n2 = 2", "n2 = 8");
  const CaseError i = errorOf(n2);
  EXPECT_EQ(i.key(), "interface.n2");
  EXPECT_EQ(i.line(), lineAt(n2, "n2 = 8"));
  EXPECT_EQ(i.reason(), "must be smaller than n1 (repulsive at short range)");
  // Also against the default n1 = 12.
  EXPECT_EQ(errorOf(replaced(kCharge, "n1 = 8\nn2 = 2", "n2 = 12")).key(), "interface.n2");
  EXPECT_EQ(errorOf(replaced(kCharge, "n1 = 8", "n1 = 8.5")).key(), "interface.n1");

  const std::string shortPos = replaced(kCharge, "position = [0.015, 0.01]", "position = [0.015]");
  const CaseError g = errorOf(shortPos);
  EXPECT_EQ(g.key(), "gauges[0].position");
  EXPECT_EQ(g.line(), lineAt(shortPos, "position = [0.015]"));
  EXPECT_TRUE(contains(g.what(), "expected 2 numbers (one per axis x, y), got 1")) << g.what();

  const std::string dup =
      replaced(kCharge, "[[gauges]]\nposition = [0.03", "[[gauges]]\nname = \"near\"\nposition = [0.03");
  const CaseError d = errorOf(dup);
  EXPECT_EQ(d.key(), "gauges[1].name");
  EXPECT_EQ(d.line(), lineAt(dup, "name = \"near\"", dup.rfind("[[gauges]]")));
  EXPECT_EQ(d.reason(), "a gauge of this name exists already");
  // A typed name that equals a later default name is a duplicate too.
  EXPECT_EQ(errorOf(replaced(kCharge, "name = \"near\"", "name = \"gauge1\"")).key(), "gauges[1].name");
}

}  // namespace
}  // namespace undex
