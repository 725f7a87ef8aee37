// The `undex` command line: run a case, describe a case, print the version.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "core/version.hpp"
#include "io/case.hpp"
#include "sim/run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"undex — SPH hydrocode for explosions in water"};
  app.set_version_flag("--version", std::string("undex ") + undex::kVersion);
  app.require_subcommand(1);

  std::string casePath;
  std::vector<std::string> overrides;
  std::string outDir;
  int threads = 0;
  bool quiet = false;

  auto* run = app.add_subcommand("run", "Run a case file");
  run->add_option("case", casePath, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", outDir, "Output directory (default: runs/<case name>)");
  run->add_option("--set", overrides, "Override a case key: --set time.end=0.1 (repeatable)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::NonNegativeNumber);
  run->add_flag("-q,--quiet", quiet, "No progress line");

  std::string infoPath;
  std::vector<std::string> infoOverrides;
  auto* info = app.add_subcommand("info", "Describe a case: particle counts, memory, first dt, resolved case");
  info->add_option("case", infoPath, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  info->add_option("--set", infoOverrides, "Override a case key (as for run)");

  CLI11_PARSE(app, argc, argv);

  try {
    if (*run) {
      const undex::CaseSpec c = undex::readCaseFile(casePath, overrides);
      undex::RunOptions o;
      o.outDir = outDir.empty() ? std::filesystem::path("runs") / c.name : std::filesystem::path(outDir);
      o.threads = threads;
      o.quiet = quiet;
      const undex::RunOutcome r = undex::runCase(c, o);
      if (r.exitCode != 0) {
        std::cerr << "undex: run " << r.status << ": " << r.message << "\n"
                  << "undex: the last state and the summary are in " << o.outDir.string() << "\n";
        return r.exitCode;
      }
      std::cout << "undex: " << c.name << " " << r.status << "; outputs in " << o.outDir.string()
                << " (summary.json, snapshots/, undex.log)\n";
      return 0;
    }
    if (*info) {
      const undex::CaseSpec c = undex::readCaseFile(infoPath, infoOverrides);
      std::cout << undex::caseInfo(c);
      return 0;
    }
  } catch (const undex::CaseError& e) {
    std::cerr << "undex: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "undex: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
