// `undex run` and its output directory, as a process: a directory that holds another
// case's run is refused unless --overwrite, which clears that run's files and keeps the
// user's; a re-run of the same case replaces its own; a restart into another directory
// copies the run up to its checkpoint, leaving the first directory as it was; a killed
// run's temporary files are gone at the next start (docs/outputs.md § The output directory).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "support/undex_process.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;
using testing::slurp;
using testing::spawnUndex;
using testing::summaryOf;
using testing::waitFor;

const std::string kCases = std::string(UNDEX_SOURCE_DIR) + "/cases/";

/// A fresh scratch directory for one test, removed at its end.
class RunOutputDir : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            fmt::format("undex_outdir_{}_{}", ::testing::UnitTest::GetInstance()->current_test_info()->name(), getpid());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }

  /// Runs `undex args...`; returns its exit status, its output in `output()`.
  int undex(std::vector<std::string> args) {
    args.insert(args.end(), {"--threads", "1", "-q"});
    const fs::path log = root_ / fmt::format("undex_{}.log", runs_++);
    const int status = waitFor(spawnUndex(args, log));
    output_ = slurp(log);
    return status;
  }
  const std::string& output() const { return output_; }

  fs::path root_;

 private:
  int runs_ = 0;
  std::string output_;
};

/// The coarse SEP charge (~0.2 s of CPU): explosive, markers, gauges, so every kind of output.
std::vector<std::string> sepRun(const fs::path& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"run",   kCases + "sep_cylinder.toml", "--set", "particles.dx=2e-3", "--set",
                             "time.end=4e-6", "--set", "output.interval=1e-6", "-o", dir.string()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// Sod's tube, coarse (100 particles).
std::vector<std::string> sodRun(const fs::path& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"run", kCases + "sod.toml", "--set", "particles.dx=0.01", "-o", dir.string()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// Every regular file under `dir`, by its path relative to it, with its contents.
std::map<std::string, std::string> filesUnder(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).generic_string()] = slurp(e.path());
  return files;
}

std::set<std::string> namesOf(const std::map<std::string, std::string>& files) {
  std::set<std::string> names;
  for (const auto& [name, contents] : files) names.insert(name);
  return names;
}

/// The files that are in one of `a` and `b` only, or in both with other contents.
std::vector<std::string> differences(const std::map<std::string, std::string>& a,
                                     const std::map<std::string, std::string>& b) {
  std::vector<std::string> names;
  for (const auto& [name, contents] : a)
    if (!b.contains(name) || b.at(name) != contents) names.push_back(name);
  for (const auto& [name, contents] : b)
    if (!a.contains(name)) names.push_back(name);
  return names;
}

void writeFile(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

TEST_F(RunOutputDir, ADirectoryHoldingAnotherCasesRunIsRefusedUnlessOverwrite) {
  const fs::path dir = root_ / "D";
  ASSERT_EQ(undex(sepRun(dir)), 0) << output();
  // The user's own files, beside the run's and among them.
  writeFile(dir / "notes.txt", "my notes\n");
  writeFile(dir / "snapshots" / "my_plot.png", "png");
  writeFile(dir / "diagnostics" / "my_fit.csv", "a,b\n");
  const auto before = filesUnder(dir);

  EXPECT_EQ(undex(sodRun(dir)), 2) << output();
  for (const std::string& needle : {dir.string(), std::string("'sep_cylinder'"), std::string("'sod'"),
                                    std::string("--overwrite"), std::string("snapshots")})
    EXPECT_NE(output().find(needle), std::string::npos) << "the error should name " << needle << ":\n" << output();
  EXPECT_EQ(differences(filesUnder(dir), before), std::vector<std::string>{}) << "a refused run writes nothing";

  ASSERT_EQ(undex(sodRun(dir, {"--overwrite"})), 0) << output();
  EXPECT_EQ(summaryOf(dir)["case"], "sod");
  // Exactly a fresh Sod run's files, and the user's.
  const fs::path fresh = root_ / "fresh";
  ASSERT_EQ(undex(sodRun(fresh)), 0) << output();
  std::set<std::string> expected = namesOf(filesUnder(fresh));
  expected.insert({"notes.txt", "snapshots/my_plot.png", "diagnostics/my_fit.csv"});
  const auto after = filesUnder(dir);
  EXPECT_EQ(namesOf(after), expected);
  EXPECT_EQ(after.at("notes.txt"), "my notes\n");
  EXPECT_EQ(after.at("snapshots/index.csv"), filesUnder(fresh).at("snapshots/index.csv"));
}

TEST_F(RunOutputDir, ReRunningTheSameCaseReplacesItsEarlierOutputs) {
  const fs::path dir = root_ / "D";
  ASSERT_EQ(undex(sodRun(dir)), 0) << output();  // 5 snapshots: 0, 0.05, 0.1, 0.15, 0.2
  ASSERT_TRUE(fs::exists(dir / "snapshots" / "0004.csv"));
  writeFile(dir / "notes.txt", "my notes\n");

  ASSERT_EQ(undex(sodRun(dir, {"--set", "output.times=[0.1]"})), 0) << output();  // 3: 0, 0.1, 0.2
  const fs::path fresh = root_ / "fresh";
  ASSERT_EQ(undex(sodRun(fresh, {"--set", "output.times=[0.1]"})), 0) << output();
  std::set<std::string> expected = namesOf(filesUnder(fresh));
  expected.insert("notes.txt");
  EXPECT_EQ(namesOf(filesUnder(dir)), expected) << "no snapshot of the earlier run is left";
  const std::string log = slurp(dir / "undex.log");
  EXPECT_EQ(log.find("undex "), 0u) << log;
  EXPECT_EQ(log.find("— case sod"), log.rfind("— case sod")) << "the log is this run's:\n" << log;
  EXPECT_NE(log.find("deleted the files of the earlier run in " + dir.string() + ": a run of case 'sod' (completed"),
            std::string::npos)
      << log;
}

TEST_F(RunOutputDir, ARestartIntoAnotherDirectoryCopiesTheRunUpToItsCheckpoint) {
  const fs::path ref = root_ / "ref", a = root_ / "A", b = root_ / "B";
  ASSERT_EQ(undex(sepRun(ref)), 0) << output();
  // Stopped after 50 of 142 steps, between snapshots 1 (step 33) and 2 (step 71).
  ASSERT_EQ(undex(sepRun(a, {"--set", "time.max_steps=50"})), 0) << output();
  ASSERT_EQ(summaryOf(a)["status"], "stopped at time.max_steps");
  ASSERT_TRUE(fs::exists(a / "snapshots" / "0001.csv"));
  ASSERT_FALSE(fs::exists(a / "snapshots" / "0002.csv"));
  const auto aBefore = filesUnder(a);

  ASSERT_EQ(undex({"run", "--restart", (a / "checkpoint.h5").string(), "-o", b.string(), "--set", "time.max_steps=0"}),
            0)
      << output();
  EXPECT_EQ(differences(filesUnder(a), aBefore), std::vector<std::string>{})
      << "the checkpoint's directory is left as it was";
  // B is the whole run, byte for byte the uninterrupted one.
  const auto refFiles = filesUnder(ref), bFiles = filesUnder(b);
  EXPECT_EQ(namesOf(bFiles), namesOf(refFiles));
  int compared = 0;
  for (const auto& [name, contents] : refFiles) {
    if (name == "summary.json" || name == "undex.log" || name == "checkpoint.h5") continue;
    ASSERT_TRUE(bFiles.contains(name)) << name;
    EXPECT_TRUE(bFiles.at(name) == contents) << name << " differs";
    ++compared;
  }
  EXPECT_GE(compared, 20);  // 5 snapshots in two formats, index.csv, the pvd, 10 diagnostics
  EXPECT_EQ(summaryOf(b)["snapshots"], 5);
  const std::string log = bFiles.at("undex.log");
  EXPECT_EQ(log.find(aBefore.at("undex.log")), 0u) << "B's log goes on from A's:\n" << log;
  EXPECT_NE(log.find("restart 1 of case sep_cylinder"), std::string::npos) << log;
}

TEST_F(RunOutputDir, ARestartIntoADirectoryHoldingAnotherCasesRunIsRefused) {
  const fs::path a = root_ / "A", b = root_ / "B";
  ASSERT_EQ(undex(sodRun(a, {"--set", "time.max_steps=20"})), 0) << output();
  ASSERT_EQ(undex(sepRun(b, {"--set", "time.end=1e-6"})), 0) << output();
  const auto bBefore = filesUnder(b);
  EXPECT_EQ(undex({"run", "--restart", (a / "checkpoint.h5").string(), "-o", b.string()}), 2) << output();
  EXPECT_NE(output().find("'sep_cylinder'"), std::string::npos) << output();
  EXPECT_EQ(differences(filesUnder(b), bBefore), std::vector<std::string>{});
}

TEST_F(RunOutputDir, AKilledRunsTemporaryFilesAreRemovedAtTheNextStart) {
  const fs::path dir = root_ / "D";
  ASSERT_EQ(undex(sodRun(dir, {"--set", "time.max_steps=20"})), 0) << output();  // snapshot 0 only
  ASSERT_FALSE(fs::exists(dir / "snapshots" / "0001.csv"));
  // What SIGKILL leaves in the middle of writing a checkpoint and a snapshot.
  writeFile(dir / "checkpoint.h5.tmp", "\x89HDF\r\n half a checkpoint");
  writeFile(dir / "snapshots" / "0001.csv.tmp", "x,vx\n0.1");
  writeFile(dir / "snapshots" / "mine.tmp", "the user's");

  // A restart in place that stops before snapshot 1: nothing of its own replaces them.
  ASSERT_EQ(undex({"run", "--restart", (dir / "checkpoint.h5").string(), "--set", "time.max_steps=25"}), 0)
      << output();
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "0001.csv.tmp"));
  EXPECT_FALSE(fs::exists(dir / "checkpoint.h5.tmp"));
  EXPECT_TRUE(fs::exists(dir / "snapshots" / "mine.tmp"));
  EXPECT_EQ(summaryOf(dir)["status"], "stopped at time.max_steps");

  // A fresh run that goes unstable at its first step, so writes no checkpoint of its own.
  writeFile(dir / "checkpoint.h5.tmp", "\x89HDF\r\n half a checkpoint");
  ASSERT_EQ(undex(sodRun(dir, {"--set", "time.dt_collapse=0.99"})), 3) << output();
  EXPECT_FALSE(fs::exists(dir / "checkpoint.h5.tmp"));
  EXPECT_TRUE(fs::exists(dir / "snapshots" / "mine.tmp"));
}

}  // namespace
}  // namespace undex
