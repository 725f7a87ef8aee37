// Checkpoint files (src/io/checkpoint.hpp): a mid-run state of the coarse SEP charge —
// burning explosive, interface markers, envelope — written and read back bit for bit, put
// back into a Simulation, and every way a checkpoint can be unusable named in the error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"
#include "core/version.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_file.hpp"
#include "sim/run.hpp"
#include "support/run_case.hpp"
#include "support/same_state.hpp"
#include "support/temp_dir.hpp"

namespace undex {
namespace {

namespace fs = std::filesystem;
using testing::expectSameBits;
using testing::expectSameState;

using testing::TempDir;

// Global steps: the fixture counts steps (a step of individual time steps is a big step of
// many time levels; IndividualSteps.RestartAtASynchronisationContinuesBitForBit covers those).
CaseSpec sepCase() {
  return testing::loadCase("sep_cylinder.toml", {"particles.dx=1e-3", "time.end=1e-6", "solver.time_stepping=\"global\""});
}

/// The SEP charge 25 steps in (the detonation has started; the markers have moved).
Checkpoint<2> midRunCheckpoint(const CaseSpec& c) {
  Simulation<2> sim(c);
  for (int k = 0; k < 25; ++k) sim.step(c.time.end);
  Checkpoint<2> ck{kVersion, resolvedCaseToml(c), c.source, sim.state(), {}};
  ck.output.nextSnapshot = 3;
  ck.output.snapshotTimes = {0.0, 2e-7, 4e-7};
  ck.output.wallSeconds = 12.5;
  ck.output.restarts = 2;
  ck.output.appendedFiles = {{"diagnostics/front.csv", 1234}, {"diagnostics/gauge_r10 z125.csv", 0}};
  ck.output.accumulators = {{"gauge_last_row", {2e-8}}, {"several", {1e5, 2e5, 3e5}}, {"empty", {}}};
  // A rung census as individual steps leave one (this fixture steps globally): 2 materials.
  ck.state.census = RungCensus{1.5e-7, 2.5e-8, {4, 120}, {0, 124}, 1, {0, 0, 0, 120, 0, 0}};
  ck.output.rungsAtSnapshots = R"([{"deepest_rung":1,"snapshot_time":2e-07}])";
  return ck;
}

TEST(Checkpoint, RoundTripIsBitwiseAndAtomic) {
  const TempDir dir("checkpoint_roundtrip");
  const CaseSpec c = sepCase();
  const Checkpoint<2> ck = midRunCheckpoint(c);
  ASSERT_GT(ck.state.particles.size(), ck.state.particles.nReal) << "the fixture should have mirror particles";
  ASSERT_GT(ck.state.markerX[0].size(), 0u) << "the fixture should have interface markers";
  bool burning = false;
  for (std::size_t i = 0; i < ck.state.particles.nReal; ++i) burning = burning || ck.state.particles.burn[i] < 1.0;
  ASSERT_TRUE(burning);

  const fs::path file = dir.path / "checkpoint.h5";
  writeCheckpoint(file, ck);
  EXPECT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  const Checkpoint<2> back = readCheckpoint<2>(file);
  expectSameState<2>(ck.state, back.state);
  EXPECT_EQ(back.undexVersion, kVersion);
  EXPECT_EQ(back.caseToml, ck.caseToml);
  EXPECT_EQ(back.caseSource, c.source);
  EXPECT_EQ(back.output.nextSnapshot, 3u);
  expectSameBits(back.output.snapshotTimes, ck.output.snapshotTimes, "snapshot times");
  expectSameBits(back.output.wallSeconds, 12.5, "wall seconds");
  EXPECT_EQ(back.output.restarts, 2);
  EXPECT_EQ(back.output.appendedFiles, ck.output.appendedFiles);
  EXPECT_EQ(back.output.accumulators, ck.output.accumulators);
  EXPECT_EQ(back.output.rungsAtSnapshots, ck.output.rungsAtSnapshots);

  const CheckpointInfo info = readCheckpointInfo(file);
  EXPECT_EQ(info.dimension, 2);
  EXPECT_EQ(info.steps, 25);
  EXPECT_EQ(info.time, ck.state.t);

  // A second write replaces the first whole.
  Checkpoint<2> later = ck;
  later.output.restarts = 3;
  writeCheckpoint(file, later);
  EXPECT_EQ(readCheckpoint<2>(file).output.restarts, 3);
}

// The fuzz targets read checkpoints from bytes, without a file: the same file, the same
// checks, the messages naming what the caller calls it.
TEST(Checkpoint, TheBytesOfAFileReadAsTheFile) {
  const TempDir dir("checkpoint_bytes");
  const CaseSpec c = sepCase();
  const Checkpoint<2> ck = midRunCheckpoint(c);
  const fs::path file = dir.path / "checkpoint.h5";
  writeCheckpoint(file, ck);
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(checkpointImage("elsewhere.h5", ck), bytes);  // the name is not in the file

  const Checkpoint<2> back = readCheckpoint<2>(bytes, "in memory");
  expectSameState<2>(ck.state, back.state);
  EXPECT_EQ(back.caseToml, ck.caseToml);
  EXPECT_EQ(back.output.accumulators, ck.output.accumulators);
  EXPECT_EQ(readCheckpointInfo(bytes, "in memory").steps, 25);

  auto reason = [](auto read) -> std::string {
    try {
      read();
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "no CheckpointError";
  };
  EXPECT_EQ(reason([&] { readCheckpoint<1>(bytes, "in memory"); }), "checkpoint in memory: dimension 2, expected 1");
  EXPECT_EQ(reason([&] { readCheckpointInfo(std::span<const char>(), "none"); }),
            "checkpoint none: not an HDF5 file (no bytes)");
  const std::vector<char> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2));
  EXPECT_EQ(reason([&] { readCheckpoint<2>(cut, "half"); }).rfind("checkpoint half: ", 0), 0u);
  EXPECT_FALSE(fs::exists("none")) << "an empty image must not open a file of its name";
}

TEST(Checkpoint, RestoreIntoTheCaseReadBackGivesTheSameState) {
  const TempDir dir("checkpoint_restore");
  const CaseSpec c = sepCase();
  const Checkpoint<2> ck = midRunCheckpoint(c);
  const fs::path file = dir.path / "checkpoint.h5";
  writeCheckpoint(file, ck);

  const CaseSpec rc = checkpointCase(file);
  EXPECT_EQ(rc.source, c.source);
  EXPECT_EQ(resolvedCaseToml(rc), resolvedCaseToml(c));
  Simulation<2> sim(rc);
  sim.restore(readCheckpoint<2>(file).state);
  expectSameState<2>(ck.state, sim.state());
  EXPECT_EQ(sim.time(), ck.state.t);
  EXPECT_EQ(sim.counters().steps, 25);

  // The cut-out keeps the lattice's ids (so they have gaps), and a state whose ids are not
  // the case's does not go in.
  const Particles<2>& P = ck.state.particles;
  ASSERT_GT(sim.cutCount(), 0u);
  const auto real = static_cast<std::ptrdiff_t>(P.nReal);
  const std::int64_t maxId = *std::max_element(P.id.begin(), P.id.begin() + real);
  EXPECT_GE(maxId, static_cast<std::int64_t>(P.nReal)) << "the ids were renumbered after the cut-out";
  Simulation<2>::State other = ck.state;
  other.particles.id[0] = maxId + 1;
  Simulation<2> fresh(rc);
  try {
    fresh.restore(other);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("where the case has id"), std::string::npos) << e.what();
  }
  // Nor a rung census of another number of materials.
  Simulation<2>::State threeMaterials = ck.state;
  threeMaterials.census.setters.resize(9);
  try {
    Simulation<2>(rc).restore(threeMaterials);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a rung census of 9 step-rule setters, the case has 6"), std::string::npos)
        << e.what();
  }
}

TEST(Checkpoint, UnusableCheckpointsNameTheFileAndTheReason) {
  const TempDir dir("checkpoint_errors");
  auto reason = [](auto&& read) -> std::string {
    try {
      read();
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "no CheckpointError";
  };
  const fs::path missing = dir.path / "missing.h5";
  EXPECT_EQ(reason([&] { readCheckpointInfo(missing); }), "checkpoint " + missing.string() + ": no such file");

  const fs::path text = dir.path / "text.h5";
  std::ofstream(text) << "not a checkpoint\n";
  EXPECT_EQ(reason([&] { readCheckpoint<2>(text); }), "checkpoint " + text.string() + ": not an HDF5 file");

  const CaseSpec c = sepCase();
  Checkpoint<2> ck = midRunCheckpoint(c);
  const fs::path good = dir.path / "good.h5";
  writeCheckpoint(good, ck);
  const fs::path cut = dir.path / "cut.h5";
  {
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  EXPECT_NE(reason([&] { readCheckpoint<2>(cut); }).find("checkpoint " + cut.string() + ": "), std::string::npos);
  EXPECT_NE(reason([&] { readCheckpoint<2>(cut); }), "no CheckpointError");

  EXPECT_EQ(reason([&] { readCheckpoint<1>(good); }), "checkpoint " + good.string() + ": dimension 2, expected 1");

  // A checkpoint of the format before (3: no digests) is refused by its format number.
  const fs::path format3 = dir.path / "format3.h5";
  writeCheckpoint(format3, ck);
  {
    const Hdf5Id f(H5Fopen(format3.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "cannot open it");
    const Hdf5Id a(H5Aopen(f.get(), "format", H5P_DEFAULT), H5Aclose, "no format");
    const std::int64_t three = 3;
    ASSERT_GE(H5Awrite(a.get(), H5T_NATIVE_INT64, &three), 0);
  }
  EXPECT_EQ(reason([&] { readCheckpointInfo(format3); }),
            fmt::format("checkpoint {}: checkpoint format 3, this undex reads format {} (written by an older undex: "
                        "continue it with that version, or run the case again)",
                        format3.string(), kCheckpointFormat));

  // A file in HDF5's default format (superblock 0, as undex wrote up to format 5) is
  // refused before HDF5 reads it: its metadata has no checksums.
  const fs::path unchecked = dir.path / "superblock0.h5";
  {
    const Hdf5Id f(H5Fcreate(unchecked.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "cannot create it");
  }
  EXPECT_EQ(reason([&] { readCheckpointInfo(unchecked); }),
            "checkpoint " + unchecked.string() + ": an HDF5 file without metadata checksums (superblock version 0), "
            "which this undex does not read: damaged, or written by an older undex (continue it with that version, or "
            "run the case again)");

  ck.undexVersion = "0.0.1";
  const fs::path old = dir.path / "old.h5";
  writeCheckpoint(old, ck);
  const std::string versionError = reason([&] { readCheckpointInfo(old); });
  EXPECT_NE(versionError.find("written by undex 0.0.1, this is undex " + std::string(kVersion)), std::string::npos)
      << versionError;
  EXPECT_NE(reason([&] { checkpointCase(old); }), "no CheckpointError");

  // Ids are stable and unique, not positions: a repeated one is named.
  Checkpoint<2> twice = ck;
  twice.undexVersion = kVersion;
  auto& ids = twice.state.particles.id;
  ids[1] = ids[0];
  const fs::path repeated = dir.path / "repeated_id.h5";
  writeCheckpoint(repeated, twice);
  EXPECT_EQ(reason([&] { readCheckpoint<2>(repeated); }),
            fmt::format("checkpoint {}: particles/id: two real particles have id {}", repeated.string(), ids[0]));

  // The state of one case does not go into a Simulation of another.
  Simulation<2> other(testing::loadCase("sep_cylinder.toml", {"particles.dx=1.25e-3", "time.end=1e-6"}));
  try {
    other.restore(readCheckpoint<2>(good).state);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("real particles"), std::string::npos) << e.what();
  }

  // On a restart only the keys that change nothing in the run may be overridden.
  EXPECT_EQ(checkpointCase(good, {"time.max_steps=10"}).time.maxSteps, 10);
  try {
    checkpointCase(good, {"time.end=2e-6"});
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "time.end");
    EXPECT_NE(e.reason().find("cannot be changed on a restart"), std::string::npos) << e.what();
  }
}

std::string fileBytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string bytesOf(double x) {
  std::string b(sizeof x, '\0');
  std::memcpy(b.data(), &x, sizeof x);
  return b;
}

/// Where `pattern` is in `bytes`, checking that it is there once.
std::size_t findOnce(const std::string& bytes, const std::string& pattern) {
  const std::size_t at = bytes.find(pattern);
  EXPECT_NE(at, std::string::npos);
  EXPECT_EQ(bytes.find(pattern, at + 1), std::string::npos) << "the pattern is in the file twice";
  return at;
}

// Damage that leaves every value in range, so that only a checksum can find it. Fletcher-32
// (the format-3 checksum) sums 16-bit words modulo 65535, where 0x0000 and 0xFFFF are the
// same: it accepted the first two; the attributes had no checksum at all. (The attributes
// are inside HDF5's object headers, whose own checksum, of the 1.8 format, now finds a
// changed byte there first; an attribute rewritten through HDF5, checksums and all, is
// found by its SHA-256.)
TEST(Checkpoint, DamagedBytesAreFoundByTheSha256OfTheirDatasetOrAttributes) {
  const TempDir dir("checkpoint_damaged");
  Checkpoint<2> ck = midRunCheckpoint(sepCase());
  auto& e = ck.state.particles.e;
  e[5] = 1234.5678901234567;  // a pattern found once in the file, around
  e[6] = 0.0;                 // eight zero bytes
  e[7] = 8765.4321098765;
  const fs::path good = dir.path / "good.h5";
  writeCheckpoint(good, ck);
  const std::string bytes = fileBytes(good);
  const std::size_t at = findOnce(bytes, bytesOf(e[5]) + bytesOf(e[6]) + bytesOf(e[7])) + 8;  // e[6]
  auto damaged = [&](const std::string& name, std::size_t from, const std::string& with) {
    std::string b = bytes;
    b.replace(from, with.size(), with);
    const fs::path f = dir.path / name;
    std::ofstream(f, std::ios::binary) << b;
    try {
      readCheckpoint<2>(f);
    } catch (const CheckpointError& err) {
      return std::string(err.what());
    }
    return std::string("accepted");
  };
  const std::string e6 = "checkpoint " + (dir.path / "%").string() + ": dataset 'particles/e' is damaged: its values do "
                         "not match their SHA-256";
  auto expected = [&](const std::string& name, std::string what) { return what.replace(what.find('%'), 1, name); };

  // One 16-bit word 0x0000 → 0xFFFF: e[6] = 3.2e-319, in range.
  EXPECT_EQ(damaged("word.h5", at, "\xff\xff"), expected("word.h5", e6));
  // The issue's 8 bytes of 0xFF: e[6] = NaN (which the range check would refuse too, later).
  EXPECT_EQ(damaged("nan.h5", at, std::string(8, '\xff')), expected("nan.h5", e6));
  // The last step, one bit of its mantissa: 1 ulp off, in range.
  const std::size_t dt = findOnce(bytes, bytesOf(ck.state.dtLast));
  std::string flipped = bytesOf(ck.state.dtLast);
  flipped[0] = static_cast<char>(flipped[0] ^ 1);
  EXPECT_EQ(damaged("time.h5", dt, flipped),
            "checkpoint " + (dir.path / "time.h5").string() + ": cannot read the attributes of '.': the file is damaged");
  const fs::path rewritten = dir.path / "rewritten.h5";
  std::ofstream(rewritten, std::ios::binary) << bytes;
  {
    const Hdf5Id f(H5Fopen(rewritten.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "cannot open it");
    const Hdf5Id a(H5Aopen(f.get(), "dt_last", H5P_DEFAULT), H5Aclose, "no dt_last");
    const double dtLast = std::nextafter(ck.state.dtLast, 1.0);
    ASSERT_GE(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &dtLast), 0);
  }
  try {
    readCheckpoint<2>(rewritten);
    ADD_FAILURE() << "accepted";
  } catch (const CheckpointError& err) {
    EXPECT_EQ(std::string(err.what()), "checkpoint " + rewritten.string() +
                                           ": the attributes of '.' are damaged: they do not match their SHA-256");
  }
}

// Damage anywhere in the file, its HDF5 structure included (the superblock, the object
// headers, where the attributes and links are): the reader refuses it, or reads the same
// checkpoint (an unused byte). fuzz_checkpoint_bytes found that HDF5 1.10.8 reads damaged
// metadata of its default format past its buffers: with it, one byte in seven of this file,
// changed, crashed the reader (SIGSEGV in H5A__close, heap overflows in
// H5A__compact_build_table) or made it ask for 4 GB to 1 TB.
TEST(Checkpoint, AChangedByteAnywhereIsRefusedOrReadsToTheSameCheckpoint) {
  const CaseSpec c = testing::loadCase("tnt_slab.toml", {"particles.dx=0.005"});
  Simulation<1> sim(c);
  for (int k = 0; k < 2; ++k) sim.step(c.time.end);
  Checkpoint<1> ck{kVersion, resolvedCaseToml(c), c.source, sim.state(), {}};
  ck.output.snapshotTimes = {0.0};
  ck.output.appendedFiles = {{"diagnostics/front.csv", 120}};
  ck.output.accumulators = {{"gauge_times", {0.0, 1e-7}}};
  const std::vector<char> good = checkpointImage("good.h5", ck);
  ASSERT_LT(good.size(), std::size_t{64} << 10) << "a small file, so that bytes all over it are tried";
  std::size_t refused = 0;
  std::size_t tried = 0;
  for (std::size_t i = 0; i < good.size(); i += 3, ++tried) {  // every third: each place in an 8-byte word, in 7 s
    std::vector<char> bytes = good;
    bytes[i] = static_cast<char>(bytes[i] ^ 0xff);
    try {
      const Checkpoint<1> back = readCheckpoint<1>(bytes, "damaged.h5");
      EXPECT_TRUE(checkpointImage("good.h5", back) == good) << "byte " << i << " changed, read to another checkpoint";
    } catch (const CheckpointError&) {
      ++refused;
    }
    // HDF5 1.10.8 loses memory of its own on some of these error paths (make sanitize and
    // fuzz/run.sh leave libhdf5's leaks out for that, fuzz/lsan.supp): this is what shows
    // that none of it is an id the reader failed to close.
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "byte " << i << " changed: the reader left ids open";
  }
  EXPECT_GT(refused, tried / 2) << "most bytes are values or structure";
}

// A checkpoint that reads back whole but holds a value no state can have (damaged before
// it was written, or written by a bug) is refused before it goes into a Simulation: the
// error names the file, the dataset, the entry and the particle.
TEST(Checkpoint, UnphysicalValuesAreRefusedNamingTheDatasetAndTheParticle) {
  const TempDir dir("checkpoint_unphysical");
  const CaseSpec c = sepCase();
  const Checkpoint<2> good = midRunCheckpoint(c);
  const Particles<2>& P = good.state.particles;
  const std::size_t mirror = P.nReal + 3;
  ASSERT_LT(mirror, P.size());
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto of = [&](std::size_t i) { return i < P.nReal ? fmt::format("particle id {}", P.id[i]) : "a mirror particle"; };
  struct Bad {
    std::string dataset;  // under particles/
    std::size_t index;
    double value;
    std::string is;  // the message: "... is <is>; <dataset> must <must>"
    std::string must;
  };
  const std::vector<Bad> cases{
      {"e", 7, nan, "nan", "be finite"},
      {"rho", 11, -1.0, "-1", "be finite and > 0"},
      {"h", 0, 0.0, "0", "be finite and > 0"},
      {"p", mirror, inf, "inf", "be finite"},
      {"burn", 5, 1.5, "1.5", "be in [0, 1]"},
      {"t_light", 2, nan, "nan", "not be NaN"},
      {"x1", 4, -inf, "-inf", "be finite"},
      {"v0", mirror, nan, "nan", "be finite"},
      {"m", 3, 0.0, "0", "be finite and > 0"},
      {"c", 9, -2.0, "-2", "be finite and >= 0"},
      {"peak_p", 1, nan, "nan", "not be NaN"},
      {"de", 6, inf, "inf", "be finite"},
  };
  for (const Bad& bad : cases) {
    Checkpoint<2> ck = good;
    bool found = false;
    ck.state.particles.forEachField([&](const FieldInfo& field, auto& v) {
      if constexpr (std::is_floating_point_v<typename std::decay_t<decltype(v)>::value_type>)
        if (field.key() == bad.dataset) v[bad.index] = bad.value, found = true;
    });
    ASSERT_TRUE(found) << bad.dataset;
    const fs::path file = dir.path / "bad.h5";
    writeCheckpoint(file, ck);
    const std::string expected = fmt::format("checkpoint {}: particles/{}[{}] ({}) is {}; {} must {}", file.string(),
                                             bad.dataset, bad.index, of(bad.index), bad.is, bad.dataset, bad.must);
    try {
      readCheckpoint<2>(file);
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const CheckpointError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
  // The values a run starts with are within range: ∞ lighting times of the inert water,
  // −∞ peak pressures of particles that have not stepped yet.
  Simulation<2> fresh(c);
  const fs::path start = dir.path / "start.h5";
  writeCheckpoint(start, Checkpoint<2>{kVersion, resolvedCaseToml(c), c.source, fresh.state(), {}});
  EXPECT_NO_THROW(readCheckpoint<2>(start));
}

}  // namespace
}  // namespace undex
