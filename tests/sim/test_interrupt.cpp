// `undex run` as a process: SIGINT, then SIGTERM on the restarted run, each stop it with a
// checkpoint and the conventional exit status (130, 143); restarting until it completes
// gives, byte for byte, the snapshots and diagnostics of a run never stopped.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/checkpoint.hpp"
#include "support/undex_process.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;

using testing::slurp;
using testing::spawnUndex;
using testing::summaryOf;
using testing::signalWhen;
using testing::waitFor;

TEST(Interrupt, SignalsCheckpointAndRestartsEndByteForByteAsAnUninterruptedRun) {
  const fs::path root = fs::temp_directory_path() / fmt::format("undex_interrupt_{}", getpid());
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path ref = root / "ref", run = root / "run";
  // The coarse SEP charge to 4 µs (~1 s on one thread): explosive, markers, gauges.
  const std::vector<std::string> args{"run",   std::string(UNDEX_SOURCE_DIR) + "/cases/sep_cylinder.toml",
                                      "--set", "particles.dx=1e-3",
                                      "--set", "time.end=4e-6",
                                      "--set", "output.interval=1e-6",
                                      "--set", "output.checkpoint_interval=1.5e-6",
                                      "--threads", "1", "-q"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = args;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  ASSERT_EQ(waitFor(spawnUndex(with({"-o", ref.string()}), root / "ref.log")), 0) << slurp(root / "ref.log");

  // SIGINT once the first snapshot after the start is out.
  const pid_t first = spawnUndex(with({"-o", run.string()}), root / "first.log");
  ASSERT_GT(first, 0);
  ASSERT_EQ(signalWhen(first, run / "snapshots" / "0001.csv", SIGINT), 130) << slurp(root / "first.log");
  const fs::path checkpoint = run / "checkpoint.h5";
  ASSERT_TRUE(fs::exists(checkpoint));
  const CheckpointInfo info = readCheckpointInfo(checkpoint);
  EXPECT_EQ(info.dimension, 2);
  EXPECT_GE(info.time, 1e-6);  // the step that wrote snapshot 1, or a later one
  EXPECT_LT(info.time, 4e-6);
  EXPECT_NO_THROW(readCheckpoint<2>(checkpoint));
  EXPECT_EQ(summaryOf(run)["status"], "interrupted");
  EXPECT_NE(slurp(root / "first.log").find("undex run --restart " + checkpoint.string()), std::string::npos)
      << slurp(root / "first.log");
  ASSERT_FALSE(fs::exists(run / "snapshots" / "0003.csv"));

  // SIGTERM on the restarted run, once it has written snapshot 3.
  const pid_t second = spawnUndex({"run", "--restart", checkpoint.string(), "--threads", "1", "-q"}, root / "second.log");
  ASSERT_EQ(signalWhen(second, run / "snapshots" / "0003.csv", SIGTERM), 143) << slurp(root / "second.log");
  EXPECT_EQ(summaryOf(run)["status"], "interrupted");

  ASSERT_EQ(waitFor(spawnUndex({"run", "--restart", checkpoint.string(), "--threads", "1", "-q"}, root / "third.log")),
            0)
      << slurp(root / "third.log");

  // Every snapshot and diagnostics file, byte for byte; case.toml too.
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(ref)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), ref);
    if (rel == "summary.json" || rel == "undex.log" || rel == "checkpoint.h5") continue;
    ASSERT_TRUE(fs::exists(run / rel)) << rel;
    EXPECT_TRUE(slurp(entry.path()) == slurp(run / rel)) << rel << " differs";
    ++compared;
  }
  EXPECT_GE(compared, 12);  // 5 snapshots in two formats, index.csv, the pvd, the diagnostics
  EXPECT_EQ(slurp(ref / "snapshots" / "0004.csv"), slurp(run / "snapshots" / "0004.csv"));

  // The summary covers the whole run: its numbers are the uninterrupted run's.
  const nlohmann::json a = summaryOf(ref), b = summaryOf(run);
  for (const char* key : {"status", "particles", "steps", "end_time", "first_dt", "last_dt", "neighbour_pairs",
                          "mls_fallbacks", "interface_markers", "particles_cut_out", "wall_crossings", "snapshots",
                          "conservation", "explosives", "gauges"})
    EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_EQ(a["restarts"], 0);
  EXPECT_EQ(b["restarts"], 2);
  // The time steps' own time and pairs: within the run's, without the set-up pass's pairs;
  // a restarted session's cover only its own steps.
  const auto steppingPairs = [](const nlohmann::json& s) {
    return s["stepping_pairs_per_second"].get<double>() * s["stepping_seconds"].get<double>();
  };
  EXPECT_GT(a["stepping_seconds"].get<double>(), 0.0);
  EXPECT_LE(a["stepping_seconds"].get<double>(), a["wall_seconds"].get<double>());
  EXPECT_GT(steppingPairs(a), 0.0);
  // Rounding of a rate times a time: ~1e-15 of the count, far below one pass's pairs.
  EXPECT_LT(steppingPairs(a), a["neighbour_pairs"].get<double>() * (1.0 - 1e-9));
  EXPECT_GT(steppingPairs(b), 0.0);
  EXPECT_LT(steppingPairs(b), steppingPairs(a) * (1.0 - 1e-9));
  fs::remove_all(root);
}

}  // namespace
}  // namespace undex
