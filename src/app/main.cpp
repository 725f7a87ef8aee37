// The `undex` command line: run a case, describe a case, run the validation, print the version.
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "core/version.hpp"
#include "io/case.hpp"
#include "sim/memory_budget.hpp"
#include "sim/run.hpp"
#include "allocation_faults.hpp"
#include "validate_command.hpp"

namespace {

/// The exit status of a run or set-up that ran out of memory (docs/outputs.md).
constexpr int kExitOutOfMemory = 5;

/// CLI::ExistingFile, with its messages: CLI11 2.1's own check builds a std::filesystem::path
/// in a noexcept function, where a failed allocation would end the program.
CLI::Validator existingFile() {
  return CLI::Validator(
      [](std::string& file) {
        struct stat st {};
        if (stat(file.c_str(), &st) != 0) return "File does not exist: " + file;
        if (S_ISDIR(st.st_mode)) return "File is actually a directory: " + file;
        return std::string();
      },
      "FILE");
}

/// The command line: parse it and do what it says. Errors are exceptions, mapped to exit
/// statuses by main.
int command(int argc, char** argv) {
  CLI::App app{"undex — SPH hydrocode for explosions in water"};
  app.set_version_flag("--version", std::string("undex ") + undex::kVersion);
  app.require_subcommand(1);

  std::string casePath;
  std::vector<std::string> overrides;
  std::string outDir;
  int threads = 0;
  bool quiet = false;
  bool overwrite = false;
  std::string restartPath;

  auto* run = app.add_subcommand("run", "Run a case file, or continue a run from its checkpoint");
  run->add_option("case", casePath, "Case file (TOML); not with --restart")->check(existingFile());
  run->add_option("--restart", restartPath,
                  "Continue the run of this checkpoint (DIR/checkpoint.h5); its case comes from the checkpoint");
  run->add_option("-o,--output", outDir,
                  "Output directory (default: runs/<case name>; with --restart, the checkpoint's directory, and another "
                  "one gets a copy of the run up to the checkpoint). "
                  "An earlier run of the same case there is replaced; of another case, refused");
  run->add_flag("--overwrite", overwrite,
                "The output directory holds another case's run: delete that run's files (not others) and run");
  run->add_option("--set", overrides, "Override a case key: --set time.end=0.1 (repeatable)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::NonNegativeNumber);
  run->add_flag("-q,--quiet", quiet, "No progress line");
  std::string maxMemory;  // of run or info
  const char* maxMemoryHelp =
      "Refuse a case whose memory estimate exceeds this (8G, 500M; units of 1024 bytes) before set-up; the limit is "
      "never above the machine's physical memory";
  run->add_option("--max-memory", maxMemory, maxMemoryHelp);

  std::string infoPath;
  std::vector<std::string> infoOverrides;
  auto* info = app.add_subcommand("info", "Describe a case: particle counts, memory, first dt, resolved case");
  info->add_option("case", infoPath, "Case file (TOML)")->required()->check(existingFile());
  info->add_option("--set", infoOverrides, "Override a case key (as for run)");
  info->add_option("--max-memory", maxMemory, maxMemoryHelp);

  undex::app::ValidateOptions validateOptions;
  auto* validate = app.add_subcommand(
      "validate", "Run every validation case against its reference and write validation/report.md");
  validate->add_flag("--quick", validateOptions.quick,
                     "Coarse, fast variants only; report in runs/validation/report-quick.md");
  validate->add_option("--only", validateOptions.only,
                       "Only these cases: sod noh water_shock piston tnt_slab sep_cylinder");
  validate->add_option("--threads", validateOptions.threads, "OpenMP threads per run (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  validate->add_flag("--reuse-runs", validateOptions.reuseRuns,
                     "Keep completed run directories of an earlier validation (for developing the checks)");

  CLI11_PARSE(app, argc, argv);

  if (*validate) return undex::app::runValidate(validateOptions, argv[0]);

  undex::MemoryLimit memory;
  try {
    memory = undex::memoryLimit(maxMemory.empty() ? 0.0 : undex::parseMemorySize(maxMemory), maxMemory);
  } catch (const std::invalid_argument& e) {
    std::cerr << "undex: error: --max-memory: " << e.what() << "\n";
    return 2;
  }

  if (*run) {
    if (casePath.empty() == restartPath.empty()) {
      std::cerr << "undex: error: "
                << (casePath.empty() ? "give a case file, or --restart CHECKPOINT to continue a run"
                                     : "--restart takes the case from the checkpoint: leave out the case file")
                << "\n";
      return 2;
    }
    const bool restart = !restartPath.empty();
    const undex::CaseSpec c =
        restart ? undex::checkpointCase(restartPath, overrides) : undex::readCaseFile(casePath, overrides);
    undex::RunOptions o;
    const std::filesystem::path checkpointDir = std::filesystem::path(restartPath).parent_path();
    o.outDir = !outDir.empty() ? std::filesystem::path(outDir)
               : restart       ? (checkpointDir.empty() ? std::filesystem::path(".") : checkpointDir)
                               : std::filesystem::path("runs") / c.name;
    o.restart = restartPath;
    o.threads = threads;
    o.quiet = quiet;
    o.overwrite = overwrite;
    o.memory = memory;
    undex::RunOutcome r;
    try {
      r = undex::runCase(c, o);
    } catch (const undex::RunOutOfMemory& e) {  // reported without allocating
      std::fprintf(stderr,
                   "undex: error: out of memory while running, at t = %.6e s, step %ld: %s\n"
                   "undex: the run in %s stops here, with no summary; continue it from its last checkpoint with "
                   "undex run --restart\n",
                   e.time(), e.step(), e.cause(), o.outDir.c_str());
      return kExitOutOfMemory;
    }
    // From here on nothing allocates (native(), not string()): a std::bad_alloc reaching
    // main is one of the set-up.
    if (r.exitCode != 0) {
      std::cerr << "undex: run " << r.status << ": " << r.message << "\n"
                << "undex: the last state and the summary are in " << o.outDir.native() << "\n";
      return r.exitCode;
    }
    std::cout << "undex: " << c.name << " " << r.status << "; outputs in " << o.outDir.native()
              << " (summary.json, snapshots/, undex.log)\n";
    return 0;
  }
  if (*info) {
    const undex::CaseSpec c = undex::readCaseFile(infoPath, infoOverrides);
    undex::caseInfo(c, memory, std::cout);
    return 0;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // UNDEX_FAIL_ALLOC (src/app/allocation_faults.hpp): counted from here, so that every
  // allocation of the command (the command line, the case, the set-up, the run) can be
  // the one to fail, and none before main, where no handler could catch it.
  undex::app::AllocationFaultSpec faults;
  try {
    faults = undex::app::AllocationFaultSpec::parse(std::getenv("UNDEX_FAIL_ALLOC"));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "undex: error: %s\n", e.what());
    return 2;
  }
  if ((faults.failAt != 0 || faults.count) && !undex::app::allocationFaultsAvailable()) {
    std::fprintf(stderr, "undex: error: UNDEX_FAIL_ALLOC is not available in this build (UNDEX_SANITIZE keeps "
                         "AddressSanitizer's operator new)\n");
    return 2;
  }
  undex::app::armAllocationFaults(faults);

  int status = 0;
  try {
    status = command(argc, argv);
  } catch (const std::bad_alloc& e) {
    std::fprintf(stderr, "undex: error: out of memory during set-up: %s\n", e.what());
    status = kExitOutOfMemory;
  } catch (const undex::CaseError& e) {
    std::cerr << "undex: error: " << e.what() << "\n";
    status = 2;
  } catch (const undex::CheckpointError& e) {
    std::cerr << "undex: error: " << e.what() << "\n";
    status = 2;
  } catch (const undex::OutputDirError& e) {
    std::cerr << "undex: error: " << e.what() << "\n";
    status = 2;
  } catch (const std::exception& e) {
    std::cerr << "undex: error: " << e.what() << "\n";
    status = 1;
  }
  if (faults.count)
    std::fprintf(stderr, "undex: UNDEX_FAIL_ALLOC=count: %llu heap allocations from the start of main\n",
                 static_cast<unsigned long long>(undex::app::allocationCount()));
  return status;
}
