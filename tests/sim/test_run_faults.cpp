// `undex run` as a process when its files cannot be written: a full disk (a file-size
// limit, the same failed write(2) as ENOSPC) and writes failed by the test hook
// UNDEX_FAIL_WRITE (src/io/fault_injection.hpp). A failed checkpoint fails the run (exit 4,
// status `failed`) and leaves the previous checkpoint whole, to restart from; a failed
// snapshot stops the run naming the file.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/checkpoint.hpp"
#include "support/undex_process.hpp"
#include "support/temp_dir.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;
using testing::filesUnder;
using testing::runUndex;
using testing::slurp;
using testing::summaryOf;

using testing::TempDir;

/// The TNT slab to 4 µs, CSV snapshots every µs (~1 s on one thread): a checkpoint of
/// 230 kB, snapshots of at most 64 kB.
std::vector<std::string> tntSlab(const fs::path& out, const std::vector<std::string>& extra = {}) {
  return testing::runCaseArgs("tnt_slab", {"time.end=4e-6", "output.interval=1e-6", "output.formats=[\"csv\"]"}, out,
                              extra);
}

std::string lastLine(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text.substr(text.rfind('\n') + 1);  // npos + 1 = 0: the one line
}

TEST(RunFaults, AFullDiskAtTheLastCheckpointFailsTheRunWithoutACrash) {
  const TempDir dir("faults_full_disk");
  const fs::path run = dir.path / "run";
  // 128 KiB per file: every snapshot fits, the checkpoint does not.
  const int status = runUndex(tntSlab(run), dir.path / "run.log", {.fileSizeLimit = 128 * 1024});
  const std::string out = slurp(dir.path / "run.log");
  ASSERT_EQ(status, 4) << out;  // was 139: HDF5's exit cleanup crashed on the file its failed close left open
  EXPECT_NE(out.find("undex: run failed: checkpoint " + (run / "checkpoint.h5").string() + ": cannot write it"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(run / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(run / "checkpoint.h5.tmp"));
  const auto summary = summaryOf(run);
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_FALSE(summary.contains("checkpoint"));
  EXPECT_EQ(summary["end_time"], 4e-6);
  const std::string log = slurp(run / "undex.log");
  EXPECT_EQ(lastLine(log).rfind("failed: ", 0), 0u) << log;
  EXPECT_NE(log.find("ERROR: checkpoint " + (run / "checkpoint.h5").string() + ": cannot write it"),
            std::string::npos)
      << log;
}

TEST(RunFaults, AFailedCheckpointStopsTheRunAndKeepsThePreviousOneToRestartFrom) {
  const TempDir dir("faults_second_checkpoint");
  const fs::path ref = dir.path / "ref", run = dir.path / "run";
  const std::vector<std::string> every{"--set", "output.checkpoint_interval=1.5e-6"};
  ASSERT_EQ(runUndex(tntSlab(ref, every), dir.path / "ref.log"), 0) << slurp(dir.path / "ref.log");

  // The checkpoint at 1.5 µs is written, the one at 3 µs fails.
  const int status =
      runUndex(tntSlab(run, every), dir.path / "run.log", {.env = {"UNDEX_FAIL_WRITE=2:checkpoint.h5"}});
  const std::string out = slurp(dir.path / "run.log");
  ASSERT_EQ(status, 4) << out;
  EXPECT_NE(out.find("injected by UNDEX_FAIL_WRITE"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(run / "checkpoint.h5.tmp"));
  const fs::path checkpoint = run / "checkpoint.h5";
  const auto summary = summaryOf(run);
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["checkpoint"], checkpoint.string());
  const double stoppedAt = summary["end_time"];
  EXPECT_GE(stoppedAt, 3e-6);
  EXPECT_LT(stoppedAt, 4e-6) << "the run should stop at the checkpoint that failed";
  EXPECT_NE(summary["message"].get<std::string>().find("the previous checkpoint " + checkpoint.string()),
            std::string::npos)
      << summary["message"];

  const CheckpointInfo info = readCheckpointInfo(checkpoint);
  EXPECT_GE(info.time, 1.5e-6);
  EXPECT_LT(info.time, 3e-6);
  ASSERT_NO_THROW(readCheckpoint<1>(checkpoint));

  // Continued from it, the run ends as the one never stopped, snapshot for snapshot.
  ASSERT_EQ(runUndex({"run", "--restart", checkpoint.string(), "--threads", "1", "-q"}, dir.path / "restart.log"), 0)
      << slurp(dir.path / "restart.log");
  EXPECT_EQ(summaryOf(run)["status"], "completed");
  for (const char* snapshot : {"0000.csv", "0001.csv", "0002.csv", "0003.csv", "0004.csv", "index.csv"})
    EXPECT_TRUE(slurp(ref / "snapshots" / snapshot) == slurp(run / "snapshots" / snapshot)) << snapshot << " differs";
}

TEST(RunFaults, AnInterruptedRunWhoseCheckpointFailsSaysBoth) {
  const TempDir dir("faults_interrupted");
  const fs::path run = dir.path / "run";
  const pid_t pid =
      testing::spawnUndex(tntSlab(run), dir.path / "run.log", {.env = {"UNDEX_FAIL_WRITE=1:checkpoint.h5"}});
  ASSERT_GT(pid, 0);
  ASSERT_EQ(testing::signalWhen(pid, run / "snapshots" / "0001.csv", SIGINT), 4) << slurp(dir.path / "run.log");
  const auto summary = summaryOf(run);
  EXPECT_EQ(summary["status"], "failed");
  const std::string message = summary["message"];
  EXPECT_EQ(message.rfind("stopped by SIGINT at t = ", 0), 0u) << message;
  EXPECT_NE(message.find("; checkpoint " + (run / "checkpoint.h5").string() + ": cannot write it: "), std::string::npos)
      << message;
  EXPECT_NE(message.find("there is no earlier checkpoint"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(run / "checkpoint.h5"));
}

TEST(RunFaults, AFailedSnapshotStopsTheRunNamingTheFile) {
  const TempDir dir("faults_snapshot");
  const fs::path run = dir.path / "run";
  const int status = runUndex(tntSlab(run), dir.path / "run.log", {.env = {"UNDEX_FAIL_WRITE=1:0002.csv"}});
  const std::string out = slurp(dir.path / "run.log");
  ASSERT_EQ(status, 1) << out;
  EXPECT_NE(out.find("undex: error: error writing " + (run / "snapshots" / "0002.csv.tmp").string()), std::string::npos)
      << out;
  EXPECT_TRUE(fs::exists(run / "snapshots" / "0001.csv"));
  EXPECT_FALSE(fs::exists(run / "snapshots" / "0002.csv"));
  EXPECT_FALSE(fs::exists(run / "snapshots" / "0002.csv.tmp"));
}

TEST(RunFaults, AnUnphysicalCheckpointIsRefusedBeforeTheRestartWritesAnything) {
  const TempDir dir("faults_unphysical");
  const fs::path run = dir.path / "run";
  ASSERT_EQ(runUndex(tntSlab(run, {"--set", "time.max_steps=200"}), dir.path / "first.log"), 0)
      << slurp(dir.path / "first.log");
  const fs::path checkpoint = run / "checkpoint.h5";
  Checkpoint<1> ck = readCheckpoint<1>(checkpoint);
  ck.state.particles.e[321] = std::numeric_limits<double>::quiet_NaN();
  writeCheckpoint(checkpoint, ck);
  const auto before = filesUnder(run);

  const int status = runUndex({"run", "--restart", checkpoint.string(), "--set", "time.max_steps=0", "--threads", "1",
                               "-q"},
                              dir.path / "restart.log");
  const std::string out = slurp(dir.path / "restart.log");
  EXPECT_EQ(status, 2) << out;  // was 3: restored, logged, then unstable at the first step
  EXPECT_NE(out.find(fmt::format("undex: error: checkpoint {}: particles/e[321] (particle id {}) is nan; e must be "
                                 "finite",
                                 checkpoint.string(), ck.state.particles.id[321])),
            std::string::npos)
      << out;
  EXPECT_TRUE(filesUnder(run) == before) << "the restart wrote into " << run;
}

}  // namespace
}  // namespace undex
