// The checkpoint keys of [output]: checkpoint_interval and checkpoint_wall_seconds
// (docs/case-file.md). Errors name the file, line, key and reason.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/case.hpp"
#include "support/case_text.hpp"

namespace undex {
namespace {

const std::string kGas = R"(name = "gas"
[geometry]
type = "planar"
min = [0.0]
max = [1.0]
[time]
end = 0.2
[output]
checkpoint_interval = 0.05
checkpoint_wall_seconds = 600
[particles]
dx = 0.01
[materials.gas]
eos = "ideal-gas"
gamma = 1.4
[[regions]]
material = "gas"
min = [0.0]
max = [1.0]
density = 1.0
pressure = 1.0
)";

using testing::lineAt;
using testing::replaced;

CaseError errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return testing::caseErrorOf(text, "gas.toml", overrides);
}

TEST(CaseReaderCheckpoint, ReadsBothKeysDefaultsThemToZeroAndRoundTrips) {
  const CaseSpec c = readCaseText(kGas, "gas.toml");
  EXPECT_EQ(c.output.checkpointInterval, 0.05);
  EXPECT_EQ(c.output.checkpointWallSeconds, 600.0);
  const CaseSpec b = readCaseText(resolvedCaseToml(c), "resolved.toml");
  EXPECT_EQ(b.output.checkpointInterval, 0.05);
  EXPECT_EQ(b.output.checkpointWallSeconds, 600.0);

  const CaseSpec d = readCaseText(
      replaced(replaced(kGas, "checkpoint_interval = 0.05\n", ""), "checkpoint_wall_seconds = 600\n", ""), "gas.toml");
  EXPECT_EQ(d.output.checkpointInterval, 0.0);
  EXPECT_EQ(d.output.checkpointWallSeconds, 0.0);
  const std::string resolved = resolvedCaseToml(d);
  EXPECT_NE(resolved.find("checkpoint_interval = 0.0"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("checkpoint_wall_seconds = 0.0"), std::string::npos) << resolved;

  EXPECT_EQ(readCaseText(kGas, "gas.toml", {"output.checkpoint_interval=0.1"}).output.checkpointInterval, 0.1);
}

TEST(CaseReaderCheckpoint, NegativeOrNonNumericValuesNameTheKeyAndLine) {
  const CaseError neg = errorOf(replaced(kGas, "checkpoint_interval = 0.05", "checkpoint_interval = -1"));
  EXPECT_EQ(neg.key(), "output.checkpoint_interval");
  EXPECT_EQ(std::string(neg.what()), "gas.toml:9: key 'output.checkpoint_interval': must be at least 0, got -1");
  const CaseError str = errorOf(replaced(kGas, "checkpoint_wall_seconds = 600", "checkpoint_wall_seconds = \"1h\""));
  EXPECT_EQ(str.key(), "output.checkpoint_wall_seconds");
  EXPECT_EQ(str.line(), 10);
  EXPECT_EQ(str.reason(), "expected a number, got a string '1h'");
  const CaseError typo = errorOf(replaced(kGas, "checkpoint_interval", "checkpoint_intervall"));
  EXPECT_EQ(typo.key(), "output.checkpoint_intervall");
  EXPECT_NE(std::string(typo.what()).find("checkpoint_interval"), std::string::npos) << typo.what();
}

}  // namespace
}  // namespace undex
