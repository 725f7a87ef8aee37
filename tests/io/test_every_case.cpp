// Every case in cases/ reads, sets up, and is described in docs/case-file.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/case.hpp"
#include "sim/simulation.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> caseFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(UNDEX_SOURCE_DIR) / "cases"))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

template <int D>
std::size_t setUp(const CaseSpec& c) {
  Simulation<D> sim(c);
  return sim.particles().nReal;
}

TEST(EveryCase, ReadsSetsUpAndIsDocumented) {
  std::ifstream docFile(fs::path(UNDEX_SOURCE_DIR) / "docs" / "case-file.md");
  std::stringstream doc;
  doc << docFile.rdbuf();
  const auto files = caseFiles();
  ASSERT_GE(files.size(), 12u) << "cases/ should hold the validation cases";
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const CaseSpec c = readCaseFile(f.string(), {"output.times=[]"});
    std::size_t n = 0;
    switch (dimension(c.geometry.type)) {
      case 1: n = setUp<1>(c); break;
      case 2: n = setUp<2>(c); break;
      default: n = setUp<3>(c); break;
    }
    EXPECT_GT(n, 0u);
    // The case table of docs/case-file.md names every case file.
    EXPECT_NE(doc.str().find("| `" + f.filename().string() + "` |"), std::string::npos)
        << f.filename() << " is not in the case table of docs/case-file.md";
  }
}

}  // namespace
}  // namespace undex
