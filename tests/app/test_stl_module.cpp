// VTK lives in the module undex_stl.so beside the executable, loaded only by a case with an
// STL region (src/geometry/closed_surface.cpp): undex reads such a case with the module, runs
// a case without one when the module is missing, and refuses an STL case without it, naming
// the key and the module, before it writes anything.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/stl_files.hpp"
#include "support/temp_dir.hpp"
#include "support/undex_process.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;

// A 10 mm cube of dense gas (the STL region) in a 20 mm box of light gas: 1000 particles.
constexpr const char* kCase = R"(name = "stl_cube"
[geometry]
type = "cartesian-3d"
min = [0.0, 0.0, 0.0]
max = [0.02, 0.02, 0.02]
[time]
end = 1e-6
[output]
formats = []
interval = 1e-6
[particles]
dx = 2e-3
[materials.gas]
eos = "ideal-gas"
gamma = 1.4
[[regions]]
material = "gas"
min = [0.0, 0.0, 0.0]
max = [0.02, 0.02, 0.02]
density = 0.25
pressure = 0.25
[[regions]]
material = "gas"
shape = "stl"
file = "cube.stl"
density = 1.0
pressure = 1.0
)";

testing::Outcome undex(const std::vector<std::string>& args, const fs::path& dir, const std::string& program) {
  return testing::runUndexOutput(args, dir / "undex.out", {.program = program});
}

TEST(StlModule, AnStlCaseLoadsItAndOneWithoutItStopsNamingTheKeyAndTheModule) {
  const testing::TempDir dir("stl_module");
  std::ofstream(dir.path / "cube.stl") << testing::cubeStl(0.01);
  const std::string caseFile = (dir.path / "case.toml").string();
  std::ofstream(caseFile) << kCase;

  // Beside the built module: the region is laid from the surface.
  const testing::Outcome info = undex({"info", caseFile}, dir.path, testing::kUndex);
  EXPECT_EQ(info.status, 0) << info.output;
  EXPECT_NE(info.output.find("stl of 'gas': 125 sites"), std::string::npos) << info.output;

  // A copy of undex with no module beside it: cases without an STL region need none.
  const fs::path lone = dir.path / "bin" / "undex";
  fs::create_directories(lone.parent_path());
  fs::copy_file(testing::kUndex, lone);
  fs::permissions(lone, fs::perms::owner_all);
  const testing::Outcome sod = undex({"info", std::string(UNDEX_SOURCE_DIR) + "/cases/sod.toml"}, dir.path, lone.string());
  EXPECT_EQ(sod.status, 0) << sod.output;

  const fs::path out = dir.path / "out";
  const testing::Outcome refused = undex({"run", caseFile, "-q", "-o", out.string()}, dir.path, lone.string());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("key 'regions[1].file': cannot load the STL module " +
                                (lone.parent_path() / "undex_stl.so").string()),
            std::string::npos)
      << refused.output;
  EXPECT_FALSE(fs::exists(out)) << "a refused run writes nothing";
}

}  // namespace
}  // namespace undex
