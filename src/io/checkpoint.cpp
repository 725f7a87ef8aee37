// Checkpoint files: the layout is in docs/outputs.md § checkpoint.h5.
#include "io/checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "core/error.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/json_tree.hpp"

namespace undex {

namespace {

std::string appendedFilesText(const std::vector<std::pair<std::string, std::uint64_t>>& files) {
  std::string s;
  for (const auto& [name, size] : files) s += fmt::format("{} {}\n", size, name);
  return s;
}

std::vector<std::pair<std::string, std::uint64_t>> parseAppendedFiles(const std::string& text) {
  std::vector<std::pair<std::string, std::uint64_t>> files;
  std::istringstream in(text);
  in.exceptions(std::ios::badbit);  // a failed allocation throws, not ends the list early
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) throw std::runtime_error("output/appended_files: a line without a size");
    files.emplace_back(line.substr(space + 1), std::stoull(line.substr(0, space)));
  }
  return files;
}

void checkHeader(const Hdf5File& f) {
  const auto format = f.uncheckedAttribute<std::int64_t>(".", "format");  // older formats have no digests
  if (format != kCheckpointFormat) {
    const char* older = " (written by an older undex: continue it with that version, or run the case again)";
    throw std::runtime_error(fmt::format("checkpoint format {}, this undex reads format {}{}", format,
                                         kCheckpointFormat, format < kCheckpointFormat ? older : ""));
  }
  const std::string version = f.stringAttribute(".", "undex_version");
  if (version != kVersion)
    throw std::runtime_error(fmt::format("written by undex {}, this is undex {}; a run continues bit for bit only with "
                                         "the program that started it",
                                         version, kVersion));
}

/// Every floating-point field of the particles within its range (FieldInfo::range), mirror
/// particles included; throws naming the dataset, the first entry outside and its particle.
template <int D>
void checkRanges(const Particles<D>& P) {
  P.forEachField([&](const FieldInfo& field, const auto& v) {
    if constexpr (std::is_floating_point_v<typename std::decay_t<decltype(v)>::value_type>) {
      const auto bad = std::find_if(v.begin(), v.end(), [&](double x) { return !inRange(field.range, x); });
      if (bad == v.end()) return;
      const auto i = static_cast<std::size_t>(bad - v.begin());
      const std::string who = i < P.nReal ? fmt::format("particle id {}", P.id[i]) : "a mirror particle";
      throw std::runtime_error(fmt::format("particles/{}[{}] ({}) is {}; {} must {}", field.key(), i, who, *bad,
                                           field.key(), rangeRule(field.range)));
    }
  });
}

void checkFinite(const std::string& dataset, const std::vector<double>& v) {
  const auto bad = std::find_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); });
  if (bad != v.end())
    throw std::runtime_error(fmt::format("{}[{}] is {}; it must be finite", dataset, bad - v.begin(), *bad));
}

/// The scalars of the state that a step uses: the time, the last steps, the neighbour grid.
template <class State>
void checkScalars(const State& s) {
  auto check = [](const char* name, double x, bool ok) {
    if (!ok) throw std::runtime_error(fmt::format("attribute '{}' is {}, not a possible value", name, x));
  };
  check("time", s.t, std::isfinite(s.t));
  check("dt_first", s.dtFirst, std::isfinite(s.dtFirst) && s.dtFirst > 0.0);
  check("dt_last", s.dtLast, std::isfinite(s.dtLast) && s.dtLast >= 0.0);
  check("boundary_power", s.boundaryPower, std::isfinite(s.boundaryPower));
  check("boundary_work", s.boundaryWork, std::isfinite(s.boundaryWork));
  check("cell_size", s.cellSize, std::isfinite(s.cellSize) && s.cellSize > 0.0);
  check("cell_radius", s.cellRadius, std::isfinite(s.cellRadius) && s.cellRadius > 0.0);
}

Hdf5File openCheckpoint(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw std::runtime_error("no such file");
  if (!std::filesystem::is_regular_file(file, ec)) throw std::runtime_error("not a regular file");
  return Hdf5File::openReadOnly(file);
}

}  // namespace

namespace {

/// The header of the file that `open` opens; errors name the file `fileName`.
template <class Open>
CheckpointInfo readInfo(const std::string& fileName, Open&& open) {
  try {
    const Hdf5File f = open();
    checkHeader(f);
    CheckpointInfo info;
    info.undexVersion = f.stringAttribute(".", "undex_version");
    info.caseToml = f.readString("case_toml");
    info.caseSource = f.readString("case_source");
    info.dimension = static_cast<int>(f.attribute<std::int64_t>(".", "dimension"));
    info.time = f.attribute<double>(".", "time");
    info.steps = static_cast<long>(f.attribute<std::int64_t>(".", "steps"));
    if (info.dimension < 1 || info.dimension > 3) throw std::runtime_error(fmt::format("dimension {}", info.dimension));
    return info;
  } catch (const std::runtime_error& e) {
    throw CheckpointError(fileName, e.what());
  }
}

}  // namespace

CheckpointInfo readCheckpointInfo(const std::filesystem::path& file) {
  return readInfo(file.string(), [&] { return openCheckpoint(file); });
}

CheckpointInfo readCheckpointInfo(std::span<const char> image, const std::string& name) {
  return readInfo(name, [&] { return Hdf5File::openImage(image, name); });
}

template <int D>
std::vector<char> checkpointImage(const std::string& fileName, const CheckpointView<D>& c) {
  const auto& s = c.state;
  std::size_t expected = c.caseToml.size() + (std::size_t{1} << 16);  // the arrays, and room for the rest
  s.particles.forEachField([&](const FieldInfo&, const auto& v) { expected += v.size() * sizeof(v[0]); });
  Hdf5File f = Hdf5File::createInMemory(fileName, expected);
  f.setAttribute(".", "format", kCheckpointFormat);
  f.setAttribute(".", "undex_version", c.undexVersion);
  f.setAttribute(".", "dimension", std::int64_t{D});
  f.setAttribute(".", "time", s.t);
  f.setAttribute(".", "dt_first", s.dtFirst);
  f.setAttribute(".", "dt_last", s.dtLast);
  f.setAttribute(".", "boundary_power", s.boundaryPower);
  f.setAttribute(".", "boundary_work", s.boundaryWork);
  f.setAttribute(".", "cell_size", s.cellSize);
  f.setAttribute(".", "cell_radius", s.cellRadius);
  f.setAttribute(".", "steps", std::int64_t{s.counters.steps});
  f.setAttribute(".", "pairs", std::uint64_t{s.counters.pairs});
  f.setAttribute(".", "fallbacks", std::uint64_t{s.counters.fallbacks});
  f.setAttribute(".", "wall_crossings", std::uint64_t{s.counters.wallCrossings});
  f.setAttribute(".", "sync_steps", std::int64_t{s.counters.syncSteps});
  f.setAttribute(".", "particle_steps", std::uint64_t{s.counters.particleSteps});
  f.setAttribute(".", "wake_ups", std::uint64_t{s.counters.wakeUps});
  f.setAttribute(".", "cut_count", std::uint64_t{s.cutCount});
  f.writeString("case_toml", c.caseToml);
  f.writeString("case_source", c.caseSource);

  f.createGroup("particles");
  f.setAttribute("particles", "n_real", std::uint64_t{s.particles.nReal});
  s.particles.forEachField(
      [&](const FieldInfo& field, const auto& v) { f.writeArray("particles/" + field.key(), v); });

  f.createGroup("interface");
  for (int k = 0; k < D; ++k) {
    f.writeArray(fmt::format("interface/x{}", k), s.markerX[k]);
    f.writeArray(fmt::format("interface/v{}", k), s.markerV[k]);
  }

  const RungCensus& rc = s.census;
  f.createGroup("rung_census");
  f.setAttribute("rung_census", "start", rc.start);
  f.setAttribute("rung_census", "dt_big", rc.dtBig);
  f.setAttribute("rung_census", "deepest", std::int64_t{rc.deepest});
  f.writeArray("rung_census/own", rc.own);
  f.writeArray("rung_census/limited", rc.limited);
  f.writeArray("rung_census/setters", rc.setters);

  const OutputProgress& o = c.output;
  f.createGroup("output");
  f.setAttribute("output", "next_snapshot", std::uint64_t{o.nextSnapshot});
  f.setAttribute("output", "wall_seconds", o.wallSeconds);
  f.setAttribute("output", "restarts", std::int64_t{o.restarts});
  f.writeArray("output/snapshot_times", o.snapshotTimes);
  f.writeString("output/appended_files", appendedFilesText(o.appendedFiles));
  f.writeString("output/rungs_at_snapshots", o.rungsAtSnapshots);
  f.createGroup("output/accumulators");
  for (const auto& [name, values] : o.accumulators) f.writeArray("output/accumulators/" + name, values);
  return f.image();
}

template <int D>
void writeCheckpoint(const std::filesystem::path& file, const CheckpointView<D>& c) {
  try {
    const std::vector<char> image = checkpointImage(file.string(), c);
    AtomicFile out(file);
    out.stream().write(image.data(), static_cast<std::streamsize>(image.size()));
    out.commit();
  } catch (const std::bad_alloc&) {  // not the disk: the run reports memory running out
    throw;
  } catch (const std::exception& e) {  // the .tmp is gone, the previous checkpoint untouched
    throw CheckpointError(file.string(), std::string("cannot write it: ") + e.what());
  }
}

namespace {

/// The whole checkpoint of dimension D in the file that `open` opens; errors name the file `fileName`.
template <int D, class Open>
Checkpoint<D> readWhole(const std::string& fileName, Open&& open) {
  try {
    const Hdf5File f = open();
    checkHeader(f);
    Checkpoint<D> c;
    auto& s = c.state;
    const auto dim = f.attribute<std::int64_t>(".", "dimension");
    if (dim != D) throw std::runtime_error(fmt::format("dimension {}, expected {}", dim, D));
    c.undexVersion = f.stringAttribute(".", "undex_version");
    c.caseToml = f.readString("case_toml");
    c.caseSource = f.readString("case_source");
    s.t = f.attribute<double>(".", "time");
    s.dtFirst = f.attribute<double>(".", "dt_first");
    s.dtLast = f.attribute<double>(".", "dt_last");
    s.boundaryPower = f.attribute<double>(".", "boundary_power");
    s.boundaryWork = f.attribute<double>(".", "boundary_work");
    s.cellSize = f.attribute<double>(".", "cell_size");
    s.cellRadius = f.attribute<double>(".", "cell_radius");
    s.counters.steps = static_cast<long>(f.attribute<std::int64_t>(".", "steps"));
    s.counters.pairs = f.attribute<std::uint64_t>(".", "pairs");
    s.counters.fallbacks = f.attribute<std::uint64_t>(".", "fallbacks");
    s.counters.wallCrossings = f.attribute<std::uint64_t>(".", "wall_crossings");
    s.counters.syncSteps = static_cast<long>(f.attribute<std::int64_t>(".", "sync_steps"));
    s.counters.particleSteps = f.attribute<std::uint64_t>(".", "particle_steps");
    s.counters.wakeUps = f.attribute<std::uint64_t>(".", "wake_ups");
    s.cutCount = f.attribute<std::uint64_t>(".", "cut_count");

    auto& P = s.particles;
    P.nReal = f.attribute<std::uint64_t>("particles", "n_real");
    std::size_t nState = 0;
    bool first = true;
    // Every field of the registry: the state for real and mirror particles, the rest for
    // the real ones.
    P.forEachField([&](const FieldInfo& field, auto& v) {
      v = f.readArray<typename std::decay_t<decltype(v)>::value_type>("particles/" + field.key());
      const bool perReal = field.role != FieldRole::State;
      if (!perReal && first) nState = v.size(), first = false;
      const std::size_t want = perReal ? P.nReal : nState;
      if (v.size() != want || nState < P.nReal)
        throw std::runtime_error(fmt::format("particles/{} has {} entries, expected {}", field.key(), v.size(), want));
    });
    std::vector<std::int64_t> ids(P.id.begin(), P.id.begin() + static_cast<std::ptrdiff_t>(P.nReal));
    std::sort(ids.begin(), ids.end());
    if (!ids.empty() && ids.front() < 0)
      throw std::runtime_error(fmt::format("particles/id: a real particle has id {}", ids.front()));
    if (const auto twice = std::adjacent_find(ids.begin(), ids.end()); twice != ids.end())
      throw std::runtime_error(fmt::format("particles/id: two real particles have id {}", *twice));
    checkRanges(P);

    for (int k = 0; k < D; ++k) {
      s.markerX[k] = f.readArray<double>(fmt::format("interface/x{}", k));
      s.markerV[k] = f.readArray<double>(fmt::format("interface/v{}", k));
      if (s.markerX[k].size() != s.markerX[0].size() || s.markerV[k].size() != s.markerX[0].size())
        throw std::runtime_error("interface: the marker arrays differ in length");
      checkFinite(fmt::format("interface/x{}", k), s.markerX[k]);
      checkFinite(fmt::format("interface/v{}", k), s.markerV[k]);
    }
    checkScalars(s);

    RungCensus& rc = s.census;
    rc.start = f.attribute<double>("rung_census", "start");
    rc.dtBig = f.attribute<double>("rung_census", "dt_big");
    const auto deepest = f.attribute<std::int64_t>("rung_census", "deepest");
    rc.own = f.readArray<std::uint64_t>("rung_census/own");
    rc.limited = f.readArray<std::uint64_t>("rung_census/limited");
    rc.setters = f.readArray<std::uint64_t>("rung_census/setters");
    // rungOf gives rungs 0 … 62.
    if (!std::isfinite(rc.start) || !std::isfinite(rc.dtBig) || deepest < 0 || deepest > 62 || rc.own.size() > 63 ||
        rc.limited.size() > 63 || rc.setters.size() % RungCensus::kLimits != 0)
      throw std::runtime_error("rung_census: not the census of a big step");
    rc.deepest = static_cast<int>(deepest);

    OutputProgress& o = c.output;
    o.nextSnapshot = f.attribute<std::uint64_t>("output", "next_snapshot");
    o.wallSeconds = f.attribute<double>("output", "wall_seconds");
    o.restarts = static_cast<long>(f.attribute<std::int64_t>("output", "restarts"));
    o.snapshotTimes = f.readArray<double>("output/snapshot_times");
    o.appendedFiles = parseAppendedFiles(f.readString("output/appended_files"));
    o.rungsAtSnapshots = f.readString("output/rungs_at_snapshots");
    if (!JsonTree(nlohmann::json::parse(o.rungsAtSnapshots, nullptr, false)).value.is_array())
      throw std::runtime_error("output/rungs_at_snapshots is not a JSON array");
    for (const std::string& name : f.members("output/accumulators"))
      o.accumulators[name] = f.readArray<double>("output/accumulators/" + name);
    return c;
  } catch (const std::runtime_error& e) {
    throw CheckpointError(fileName, e.what());
  } catch (const std::bad_alloc&) {  // memory ran out: lengths beyond the file's size are refused first
    throw;
  } catch (const std::exception& e) {  // std::stoull
    throw CheckpointError(fileName, std::string("damaged: ") + e.what());
  }
}

}  // namespace

template <int D>
Checkpoint<D> readCheckpoint(const std::filesystem::path& file) {
  return readWhole<D>(file.string(), [&] { return openCheckpoint(file); });
}

template <int D>
Checkpoint<D> readCheckpoint(std::span<const char> image, const std::string& name) {
  return readWhole<D>(name, [&] { return Hdf5File::openImage(image, name); });
}

template void writeCheckpoint<1>(const std::filesystem::path&, const CheckpointView<1>&);
template void writeCheckpoint<2>(const std::filesystem::path&, const CheckpointView<2>&);
template void writeCheckpoint<3>(const std::filesystem::path&, const CheckpointView<3>&);
template Checkpoint<1> readCheckpoint<1>(const std::filesystem::path&);
template Checkpoint<2> readCheckpoint<2>(const std::filesystem::path&);
template Checkpoint<3> readCheckpoint<3>(const std::filesystem::path&);
template Checkpoint<1> readCheckpoint<1>(std::span<const char>, const std::string&);
template Checkpoint<2> readCheckpoint<2>(std::span<const char>, const std::string&);
template Checkpoint<3> readCheckpoint<3>(std::span<const char>, const std::string&);
template std::vector<char> checkpointImage<1>(const std::string&, const CheckpointView<1>&);
template std::vector<char> checkpointImage<2>(const std::string&, const CheckpointView<2>&);
template std::vector<char> checkpointImage<3>(const std::string&, const CheckpointView<3>&);

}  // namespace undex
