// `undex run` killed with SIGKILL at 20 random moments, each time continued from its last
// checkpoint (from the start before the first one), ends byte for byte as the run never
// killed: every snapshot, diagnostics and gauge file, and summary.json but for the keys of
// the wall clock and the restarts. With individual and with global time steps.
//
// The moments are drawn over the uninterrupted run's wall time with a seeded std::mt19937:
// the seed is in every failure message, and UNDEX_KILL_SEED=<seed> draws the same moments
// again. Two of the kills land inside a checkpoint write: their session writes its
// checkpoints slowly (UNDEX_SLOW_WRITE, src/io/fault_injection.hpp) and is killed while
// checkpoint.h5.tmp is on disk, which the next start must delete.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/checkpoint.hpp"
#include "support/temp_dir.hpp"
#include "support/undex_process.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;
using testing::slurp;
using testing::summaryOf;

constexpr int kKills = 20;

/// The spherical TNT charge in water of cases/tnt_sphere_1d.toml at dx = 0.25 mm, to its
/// end (16 µs): 240 particles, a detonation, interface markers, water cut out, three
/// gauges; snapshots every µs in both formats and a checkpoint every 0.5 µs (32 of them).
/// About 1 s on one thread, a good part of it writing checkpoints, so that kills land in
/// them too.
std::vector<std::string> caseArgs(const std::string& stepping, const fs::path& out) {
  return testing::runCaseArgs("tnt_sphere_1d",
                              {"particles.dx=0.25e-3", "output.interval=1e-6", "output.checkpoint_interval=0.5e-6",
                               fmt::format("solver.time_stepping=\"{}\"", stepping)},
                              out);
}

/// Every file of a finished run that must come out byte for byte the same, by its path in
/// the directory: all but undex.log (the wall times, a line per session), checkpoint.h5
/// (its wall_seconds and restarts) and summary.json (compared by key).
std::map<std::string, std::string> comparedFiles(const fs::path& dir) {
  return testing::filesUnder(dir, {"undex.log", "checkpoint.h5", "summary.json"});
}

/// summary.json without what legitimately differs between a run killed and restarted and
/// one never stopped: the wall-clock time and the rates divided by it, the restarts, and
/// the checkpoint's path (each run is in its own directory).
nlohmann::json comparedSummary(const fs::path& dir) {
  nlohmann::json j = summaryOf(dir);
  for (const char* key : {"wall_seconds", "pairs_per_second", "particle_steps_per_second", "stepping_seconds",
                          "stepping_pairs_per_second", "restarts", "checkpoint"})
    j.erase(key);
  return j;
}

/// The top-level keys in which two summaries differ.
std::string differingKeys(const nlohmann::json& a, const nlohmann::json& b) {
  std::string keys;
  for (const auto& [key, value] : a.items())
    if (!b.contains(key) || b[key] != value) keys += " " + key;
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) keys += " " + key;
  return keys;
}

unsigned killSeed() {
  if (const char* s = std::getenv("UNDEX_KILL_SEED"); s != nullptr && *s != '\0')
    return static_cast<unsigned>(std::stoul(s));
  return std::random_device{}();
}

class KillAnywhere : public ::testing::TestWithParam<std::string> {};

TEST_P(KillAnywhere, TwentyKillsEndByteForByteAsTheRunNeverKilled) {
  const std::string stepping = GetParam();
  const testing::TempDir dir("kill_anywhere_" + stepping);
  const fs::path ref = dir.path / "ref";
  ASSERT_EQ(testing::runUndex(caseArgs(stepping, ref), dir.path / "ref.log"), 0) << slurp(dir.path / "ref.log");
  const auto refFiles = comparedFiles(ref);
  const nlohmann::json refSummary = comparedSummary(ref);
  ASSERT_GE(refFiles.size(), 40u);  // 17 snapshots in two formats, index.csv, the .pvd, the diagnostics
  const double wall = summaryOf(ref)["wall_seconds"];

  const unsigned seed = killSeed();
  SCOPED_TRACE(fmt::format("kill moments drawn with seed {} (UNDEX_KILL_SEED={} draws them again)", seed, seed));
  std::mt19937 rng(seed);
  // Moments on the run's own clock (its wall_seconds, summed over the sessions up to each
  // checkpoint): from its set-up to well before its end, so that a killed session cannot
  // have finished even when it runs faster than the reference did.
  std::uniform_real_distribution<double> momentOf(0.0, 0.85 * wall);
  std::vector<double> moments(kKills);
  for (double& m : moments) m = momentOf(rng);
  std::sort(moments.begin(), moments.end());
  std::set<int> inWrite;  // two kills in a checkpoint write, after the first checkpoint
  std::uniform_int_distribution<int> killOf(2, kKills - 1);
  while (inWrite.size() < 2) inWrite.insert(killOf(rng));

  int chain = 0;
  fs::path run;
  auto startChain = [&] { run = dir.path / fmt::format("run{}", ++chain); };
  auto expectSameAsReference = [&] {
    const auto files = comparedFiles(run);
    for (const auto& [rel, bytes] : refFiles) {
      const auto it = files.find(rel);
      if (it == files.end()) ADD_FAILURE() << run / rel << " is missing";
      else EXPECT_TRUE(it->second == bytes) << run / rel << " differs from " << ref / rel;
    }
    for (const auto& [rel, bytes] : files)
      EXPECT_TRUE(refFiles.count(rel) == 1) << run / rel << " is not in the uninterrupted run";
    const nlohmann::json summary = comparedSummary(run);
    EXPECT_TRUE(summary == refSummary) << run / "summary.json" << " differs in:" << differingKeys(summary, refSummary);
  };
  startChain();
  int kills = 0, sessions = 0, staleStarts = 0, staleDeleted = 0;
  while (true) {
    const fs::path checkpoint = run / "checkpoint.h5", tmp = run / "checkpoint.h5.tmp";
    const bool restart = fs::exists(checkpoint);
    const double done = restart ? readCheckpoint<1>(checkpoint).output.wallSeconds : 0.0;
    // A checkpoint.h5.tmp that a kill left: this start must delete it and say so in undex.log,
    // which it flushes at its first checkpoint (so it is not killed before that).
    const bool stale = fs::exists(tmp);
    staleStarts += stale ? 1 : 0;
    const bool slowWrite = kills < kKills && inWrite.count(kills) > 0;
    const auto logBefore = restart && fs::exists(run / "undex.log") ? fs::file_size(run / "undex.log") : 0;
    auto saidDeleted = [&] {  // in this session's part of undex.log (a start from scratch rewrites it)
      const std::string log = slurp(run / "undex.log");
      const std::string part = log.size() >= logBefore ? log.substr(logBefore) : log;
      return part.find("deleted the temporary files a killed run left: checkpoint.h5.tmp") != std::string::npos ||
             (!restart && part.find("deleted the files of the earlier run") != std::string::npos);
    };
    const fs::path sessionLog = dir.path / fmt::format("session{}.log", ++sessions);
    const std::vector<std::string> args =
        restart ? std::vector<std::string>{"run", "--restart", checkpoint.string(), "--threads", "1", "-q"}
                : caseArgs(stepping, run);
    const auto spawned = std::chrono::steady_clock::now();
    const pid_t pid = testing::spawnUndex(
        args, sessionLog, {.env = slowWrite ? std::vector<std::string>{"UNDEX_SLOW_WRITE=400:checkpoint.h5"}
                                            : std::vector<std::string>{}});
    ASSERT_GT(pid, 0);
    int status = 0;
    if (kills == kKills) {
      status = testing::waitFor(pid);
    } else if (slowWrite) {
      // Inside a checkpoint write of its own: once the stale .tmp, if any, was deleted
      // and a checkpoint written since (the line is flushed with it).
      status = testing::signalWhen(
          pid, [&] { return (!stale || saidDeleted()) && fs::exists(tmp); }, "a checkpoint.h5.tmp of its own", SIGKILL);
    } else {
      const auto killAt = spawned + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(std::max(0.0, moments[kills] - done)));
      status = stale ? testing::signalWhen(
                           pid, [&] { return std::chrono::steady_clock::now() >= killAt && saidDeleted(); },
                           "its note of the deleted checkpoint.h5.tmp", SIGKILL)
                     : testing::signalAfter(pid, killAt - std::chrono::steady_clock::now(), SIGKILL);
    }
    if (stale && saidDeleted()) ++staleDeleted;
    if (status == 1000 + SIGKILL) {
      ++kills;
      if (slowWrite) {
        ASSERT_TRUE(fs::exists(tmp)) << "a kill inside a checkpoint write leaves " << tmp;
      }
      continue;
    }
    ASSERT_EQ(status, 0) << slurp(sessionLog);
    expectSameAsReference();
    if (kills == kKills) break;
    // It finished before the kill meant for it (it ran faster than the reference): the
    // remaining kills go to a new run from the start.
    startChain();
  }
  EXPECT_EQ(kills, kKills);
  EXPECT_GE(staleStarts, 2) << "the kills inside checkpoint writes leave a checkpoint.h5.tmp";
  EXPECT_EQ(staleDeleted, staleStarts) << "a start did not delete the checkpoint.h5.tmp a kill left";
  RecordProperty("sessions", sessions);
  RecordProperty("chains", chain);
}

INSTANTIATE_TEST_SUITE_P(TimeStepping, KillAnywhere, ::testing::Values("individual", "global"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace undex
