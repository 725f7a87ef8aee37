#include "sim/run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/progress.hpp"
#include "io/diagnostics_writer.hpp"
#include "io/json_tree.hpp"
#include "io/row_file.hpp"
#include "io/snapshot_outputs.hpp"
#include "sim/initial_conditions.hpp"
#include "sim/interrupt.hpp"
#include "sim/region_laying.hpp"
#include "sim/run_output_dir.hpp"
#include "sim/simulation.hpp"

namespace undex {

std::vector<double> snapshotTimes(const CaseSpec& c) {
  std::vector<double> t = c.output.times;
  const double span = c.time.end - c.time.start;
  if (c.output.interval > 0.0) {
    const double count = intervalSnapshotCount(span, c.output.interval);
    if (!(count <= kMaxSnapshots))  // the case reader refuses such an interval
      throw std::invalid_argument(fmt::format("output.interval = {:g} s gives {:.3g} snapshots, more than {}",
                                              c.output.interval, count, kMaxSnapshots));
    const auto n = static_cast<long>(count);
    for (long k = 1; k <= n; ++k) t.push_back(c.time.start + static_cast<double>(k) * c.output.interval);
  }
  if (c.output.initial) t.push_back(c.time.start);
  if (c.output.final) t.push_back(c.time.end);
  std::sort(t.begin(), t.end());
  std::vector<double> u;
  for (const double x : t)
    if (u.empty() || x - u.back() > 1e-12 * std::max(1.0, std::fabs(span))) u.push_back(x);
    else u.back() = std::max(u.back(), x);
  return u;
}

namespace {

template <int D>
nlohmann::json sumsJson(const ConservationSums<D>& s) {
  nlohmann::json j = nlohmann::json::object();
  j["mass"] = s.mass;
  j["momentum"] = std::vector<double>(s.momentum.begin(), s.momentum.end());
  j["kinetic_energy"] = s.kinetic;
  j["internal_energy"] = s.internal;
  j["total_energy"] = s.energy();
  return j;
}

/// A count or a duration for `undex info`, bounded in length whatever its size: whole
/// below a million, three significant digits in scientific notation above ("2.17e+299").
std::string approxCount(double x) { return x < 1e6 ? fmt::format("{:.0f}", x) : fmt::format("{:.3g}", x); }

/// "estimate ..." from a few real steps of `sim` (at most ~1 s of them), which it advances.
template <int D>
std::string timeEstimate(Simulation<D>& sim, const CaseSpec& c) {
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  long n = 0;
  double simulated = 0.0;
  try {
    if (sim.time() < c.time.end) sim.step(c.time.end);  // warm-up: first touch of the buffers
    start = Clock::now();
    while (n < 50 && (n < 3 || elapsed() < 1.0) && sim.time() < c.time.end) {
      simulated += sim.step(c.time.end);
      ++n;
    }
  } catch (const InstabilityError& e) {
    return fmt::format("estimate    none: the run goes unstable within {} steps ({})\n", n, e.what());
  }
  if (n == 0 || simulated <= 0.0) return {};
  const double perStep = elapsed() / static_cast<double>(n);
  const double steps = (c.time.end - c.time.start) / (simulated / static_cast<double>(n));
  const double wall = steps * perStep;
  return fmt::format("estimate    ~{} steps, ~{} s wall on {} threads ({:.3g} ms per step over {} trial steps; "
                     "the step shrinks once an explosive burns, so take it as a lower bound)\n",
                     approxCount(steps), approxCount(wall), omp_get_max_threads(), 1e3 * perStep, n);
}

template <int D>
void infoTyped(const CaseSpec& c, const MemoryLimit& memory, std::ostream& out) {
  // What is known before set-up first, at once: a case of millions of particles takes
  // seconds to lay out and step.
  const SizeEstimate before = estimateSize(c, kMaxLatticeSites);  // checkMemory has bounded it
  out << fmt::format("case        {} ({})\n", c.name, c.source);
  out << fmt::format("geometry    {}, dimension {}, alpha {}\n", geometryName(c.geometry.type), D,
                     radialIndex(c.geometry.type));
  out << fmt::format("size        ~{} lattice sites and ~{} mirror particles before set-up: ~{} at {:.0f} bytes per "
                     "particle (the measured peak of undex run); limit {} ({})\n",
                     approxCount(before.lattice), approxCount(before.ghosts), formatBytes(before.bytes),
                     bytesPerParticle(D), formatBytes(memory.bytes), memory.source);
  out.flush();
  Simulation<D> sim(c);
  const auto& P = sim.particles();
  std::map<int, std::size_t> perMat;
  for (std::size_t i = 0; i < P.nReal; ++i) ++perMat[P.mat[i]];
  std::string s;
  s += fmt::format("particles   {} real, {} mirror at t = {:g} s\n", P.nReal, P.size() - P.nReal, c.time.start);
  if (!c.cutout.material.empty())
    s += fmt::format("cut-out     {} particles of '{}' dropped (unreachable by t = {:g} s at {:g} m/s), {} kept\n",
                     sim.cutCount(), c.cutout.material, c.time.end, c.cutout.speed, P.nReal);
  if (sim.interfaceLayer().size() > 0)
    s += fmt::format("interface   {} fictitious particles on the explosive surface\n", sim.interfaceLayer().size());
  for (const auto& [m, n] : perMat)
    s += fmt::format("  {:<12} {:>10} ({})\n", c.materials[m].name, n, eosName(c.materials[m].eos));
  s += describeRegions(c, sim.regionLaying());
  s += fmt::format("memory      ~{} for these particles at {:.0f} bytes each\n",
                   formatBytes(bytesPerParticle(D) * static_cast<double>(P.size())), bytesPerParticle(D));
  s += fmt::format("first dt    {:.4e} s  (~{} steps to t = {:g} s at that step)\n", sim.firstTimeStep(),
                   approxCount((c.time.end - c.time.start) / sim.firstTimeStep()), c.time.end);
  s += fmt::format("formulation {}\n", formulationName(c.solver.formulation));
  s += timeEstimate(sim, c);
  for (const auto& x : sim.explosives()) {
    s += fmt::format("explosive   {}: C-J state from its JWL constants: D = {:.1f} m/s, P_CJ = {:.4g} GPa, "
                     "rho_CJ = {:.1f} kg/m3, u_CJ = {:.1f} m/s; burns at D = {:.1f} m/s\n",
                     x.name, x.cj.D, x.cj.p * 1e-9, x.cj.rho, x.cj.u, x.burn.velocity);
    for (const auto& w : x.warnings) s += "  WARNING: " + w + "\n";
  }
  s += "\n# resolved case\n";
  s += resolvedCaseToml(c);
  out << s;
}

/// The keys a restart may override: they change neither the particles nor their steps.
constexpr const char* kRestartKeys[] = {"output.progress_seconds", "output.checkpoint_interval",
                                        "output.checkpoint_wall_seconds", "time.max_steps"};

/// The real particles' positions in id order (ids are stable: the r-th of a run is the
/// same particle at its start and its end).
template <int D>
std::vector<std::array<double, D>> positionsById(const Particles<D>& P) {
  std::vector<std::array<double, D>> x;
  x.reserve(P.nReal);
  for (const std::size_t i : orderById(P)) {
    std::array<double, D>& xi = x.emplace_back();
    for (int k = 0; k < D; ++k) xi[k] = P.x[k][i];
  }
  return x;
}

/// Reads the checkpoint into `sim` (built from the checkpoint's case) and returns where
/// the outputs stood.
template <int D>
OutputProgress restoreCheckpoint(Simulation<D>& sim, const std::filesystem::path& file) {
  Checkpoint<D> ck = readCheckpoint<D>(file);
  try {
    sim.restore(std::move(ck.state));
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(file.string(), e.what());
  }
  return std::move(ck.output);
}

/// The first checkpoint time time.start + k·interval after t (∞ without an interval).
double nextCheckpointTime(const CaseSpec& c, double t) {
  const double dt = c.output.checkpointInterval;
  if (!(dt > 0.0)) return INFINITY;
  return c.time.start + dt * (std::floor((t - c.time.start) / dt * (1.0 + 1e-12)) + 1.0);
}

using Clock = std::chrono::steady_clock;

/// What a run makes before it writes anything: an error here (OutputDirError, CaseError,
/// CheckpointError, std::bad_alloc) leaves no output and changes no file.
template <int D>
struct SetUp {
  OutputDirPlan outputDirPlan;
  Simulation<D> sim;
  // Not in a checkpoint: the start sums and positions, rebuilt with the Simulation.
  ConservationSums<D> start;
  std::vector<std::array<double, D>> initialPositions;
  OutputProgress resumed;  // where a restarted run's outputs stood

  SetUp(const CaseSpec& c, const RunOptions& o)
      : outputDirPlan(planOutputDir(c, o)),
        sim(c),
        start(sim.conservation()),
        initialPositions(positionsById(sim.particles())) {
    if (!o.restart.empty()) resumed = restoreCheckpoint(sim, o.restart);
  }
};

/// The run once set up: its outputs, the time loop, the checkpoints and the summary.
template <int D>
RunOutcome runSetUp(SetUp<D>& setUp, const CaseSpec& c, const RunOptions& o, Clock::time_point wallStart) {
  namespace fs = std::filesystem;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - wallStart).count(); };
  const OutputDirPlan& outputDirPlan = setUp.outputDirPlan;
  Simulation<D>& sim = setUp.sim;
  const ConservationSums<D>& start = setUp.start;
  const std::vector<std::array<double, D>>& initialPositions = setUp.initialPositions;
  const OutputProgress& resumed = setUp.resumed;
  const bool restart = !o.restart.empty();
  const long restarts = restart ? resumed.restarts + 1 : 0;

  fs::create_directories(o.outDir);
  const OutputDirNotes outputDirNotes = prepareOutputDir(outputDirPlan, c, o, resumed);
  {
    AtomicFile f(o.outDir / "case.toml");
    f.stream() << resolvedCaseToml(c);
    f.commit();
  }
  std::ofstream log(o.outDir / "undex.log", restart ? std::ios::app : std::ios::trunc);
  const int threads = omp_get_max_threads();
  if (restart)
    log << fmt::format("undex {} — restart {} of case {} ({}) from {} at t = {:.6e} s, step {}\n", kVersion, restarts,
                       c.name, c.source, o.restart.string(), sim.time(), sim.counters().steps);
  else
    log << fmt::format("undex {} — case {} ({})\n", kVersion, c.name, c.source);
  log << fmt::format("geometry {}, {} particles, {} threads, formulation {}\n", geometryName(c.geometry.type),
                     sim.particles().nReal, threads, formulationName(c.solver.formulation));
  if (!restart) log << fmt::format("first dt {:.4e} s\n", sim.firstTimeStep());
  for (const std::string& note : outputDirNotes.notes) log << note << "\n";
  for (const std::string& w : outputDirNotes.warnings) {
    log << "WARNING: " << w << "\n";
    std::fprintf(stderr, "undex: warning: %s\n", w.c_str());
  }

  SnapshotOutputs snaps(o.outDir, c, !sim.explosives().empty());
  std::vector<double> snapshotTimesWritten = resumed.snapshotTimes;
  if (restart) snaps.resume(snapshotTimesWritten);
  for (const auto& x : sim.explosives())
    for (const auto& w : x.warnings) {
      log << "WARNING: " << w << "\n";
      std::fprintf(stderr, "undex: warning: %s\n", w.c_str());
    }
  const std::vector<double> outTimes = snapshotTimes(c);
  std::size_t next = resumed.nextSnapshot;
  std::optional<DiagnosticsWriter<D>> diag;
  if (!sim.explosives().empty() || !c.gauges.empty() || !c.probes.empty()) {
    MaterialClasses cls;
    for (std::size_t k = 0; k < c.materials.size(); ++k) cls.explosive.push_back(c.materials[k].detonation.has_value());
    for (const auto& [file, size] : resumed.appendedFiles) truncateRowFile(o.outDir / file, size);
    diag.emplace(o.outDir, c, cls, restart);
    if (restart) {
      try {
        diag->restoreState(resumed.accumulators);
      } catch (const std::invalid_argument& e) {
        throw CheckpointError(o.restart.string(), e.what());
      }
    }
    log << fmt::format("interface markers {}, water particles cut out {}\n", sim.interfaceLayer().size(),
                       sim.cutCount());
  }
  // The rungs at each snapshot (individual steps), of the whole run. The JSON of this file
  // is built without initializer lists and taken down by JsonTree: see io/json_tree.hpp.
  JsonTree censusTree(nlohmann::json::parse(resumed.rungsAtSnapshots));
  nlohmann::json& censuses = censusTree.value;
  auto writeOutput = [&] {
    snaps.write(sim.particles(), sim.time());
    snapshotTimesWritten.push_back(sim.time());
    std::string extra;
    if (diag) {
      const MixingCounts m = diag->output(sim);
      extra = fmt::format(", mixed water {}, mixed gas {}, interface gaps {}", m.mixedWater, m.mixedGas, m.gaps);
    }
    const StepClasses steps = sim.stepClasses();
    const double longer = std::accumulate(steps.fraction.begin() + 3, steps.fraction.end(), 0.0);  // ≥ 8 dt
    log << fmt::format("snapshot {} at t = {:.6e} s, step {}{}, own steps ≥ 8 dt {:.1f} % (individual-step work "
                       "{:.3f})\n",
                       snaps.count() - 1, sim.time(), sim.counters().steps, extra, 100.0 * longer, steps.work);
    const RungCensus& rc = sim.rungCensus();
    if (!rc.limited.empty()) {
      log << "  rungs of the big step from t = " << fmt::format("{:.6e} s (Δ = {:.4e} s)", rc.start, rc.dtBig)
          << ", particles per rung (own step → limited):";
      for (std::size_t r = 0; r < std::max(rc.own.size(), rc.limited.size()); ++r)
        log << fmt::format(" {}: {} → {}", r, r < rc.own.size() ? rc.own[r] : 0, r < rc.limited.size() ? rc.limited[r] : 0);
      log << fmt::format("; rung {} set by", rc.deepest);
      JsonTree census(nlohmann::json::object());
      nlohmann::json& e = census.value;
      e["deepest_set_by"] = nlohmann::json::array();
      for (std::size_t m = 0; m < c.materials.size(); ++m)
        for (StepLimit l : {StepLimit::signal, StepLimit::acceleration, StepLimit::burn}) {
          const std::size_t k = rc.settersOf(static_cast<int>(m), l);
          if (k == 0) continue;
          log << fmt::format(" {} {} ({})", k, c.materials[m].name, stepLimitName(l));
          nlohmann::json setter = nlohmann::json::object();
          setter["material"] = c.materials[m].name;
          setter["limit"] = stepLimitName(l);
          setter["particles"] = k;
          e["deepest_set_by"].push_back(std::move(setter));
        }
      log << "\n";
      e["snapshot_time"] = sim.time();
      e["big_step_start"] = rc.start;
      e["big_step"] = rc.dtBig;
      e["own_rungs"] = rc.own;
      e["limited_rungs"] = rc.limited;
      e["deepest_rung"] = rc.deepest;
      censuses.push_back(std::move(e));
    }
  };

  // Checkpoints: every output.checkpoint_interval of simulated time (after the step that
  // reaches it: steps are not shortened for them, so they do not change the run), every
  // output.checkpoint_wall_seconds, at the end and on SIGINT/SIGTERM. One that cannot be
  // written (a full disk) fails the run there; the previous one stays whole.
  const fs::path checkpointFile = o.outDir / "checkpoint.h5";
  std::optional<fs::path> lastCheckpoint;
  if (restart) lastCheckpoint = o.restart;
  double nextCheckpoint = nextCheckpointTime(c, sim.time()), lastCheckpointWall = 0.0;
  auto saveCheckpoint = [&]() -> std::optional<RunOutcome> {  // the failed outcome, if it fails
    OutputProgress progress;
    progress.nextSnapshot = next;
    progress.snapshotTimes = snapshotTimesWritten;
    progress.wallSeconds = resumed.wallSeconds + elapsed();
    progress.restarts = restarts;
    progress.rungsAtSnapshots = censuses.dump();
    if (diag) {
      diag->flush();
      for (const auto& f : diag->rowFiles())
        progress.appendedFiles.emplace_back(fs::relative(f, o.outDir).generic_string(),
                                            fs::exists(f) ? fs::file_size(f) : 0);
      progress.accumulators = diag->saveState();
    }
    const std::string version = kVersion, caseToml = resolvedCaseToml(c);
    try {
      // The particles read in place: a copy would double the run's memory while it writes.
      writeCheckpoint(checkpointFile, CheckpointView<D>{version, caseToml, c.source, sim.stateView(), progress});
    } catch (const CheckpointError& e) {
      log << "ERROR: " << e.what() << "\n";
      log.flush();
      const std::string kept =
          lastCheckpoint ? fmt::format("the previous checkpoint {} is kept (continue with: undex run --restart {})",
                                       lastCheckpoint->string(), lastCheckpoint->string())
                         : "there is no earlier checkpoint";
      return RunOutcome{4, "failed", fmt::format("{}; {}", e.what(), kept)};
    }
    lastCheckpoint = checkpointFile;
    lastCheckpointWall = elapsed();
    log << fmt::format("checkpoint at t = {:.6e} s, step {}: {}\n", sim.time(), sim.counters().steps,
                       checkpointFile.string());
    log.flush();
    return std::nullopt;
  };

  InterruptGuard interrupt;  // before the first snapshot: once it exists, SIGINT checkpoints
  if (!restart && !outTimes.empty() && outTimes[0] <= c.time.start) {
    writeOutput();
    ++next;
  }

  Progress progress(o.quiet, isatty(STDERR_FILENO) != 0, c.output.progressSeconds);
  RunOutcome out{0, "completed", ""};
  const double span = c.time.end - c.time.start;
  // The time steps alone (this session's: a restart's own, from its restored counters on).
  double steppingSeconds = 0.0;
  const std::size_t pairsBeforeStepping = sim.counters().pairs;
  try {
    while (sim.time() < c.time.end) {
      if (c.time.maxSteps > 0 && sim.counters().steps >= c.time.maxSteps) {
        out.status = "stopped at time.max_steps";
        break;
      }
      const double target = next < outTimes.size() ? std::min(outTimes[next], c.time.end) : c.time.end;
      const auto stepStart = Clock::now();
      const double dt = sim.step(target);
      steppingSeconds += std::chrono::duration<double>(Clock::now() - stepStart).count();
      if (diag) diag->step(sim);
      if (next < outTimes.size() && sim.time() >= outTimes[next]) {
        writeOutput();
        ++next;
      }
      if (const int sig = interrupt.received(); sig != 0 && sim.time() < c.time.end) {  // at the end: completed
        out = RunOutcome{128 + sig, "interrupted",
                         fmt::format("stopped by {} at t = {:.6e} s, step {}", signalName(sig), sim.time(),
                                     sim.counters().steps)};
        break;
      }
      const bool wallDue =
          c.output.checkpointWallSeconds > 0.0 && elapsed() - lastCheckpointWall >= c.output.checkpointWallSeconds;
      if (sim.time() < c.time.end && (sim.time() >= nextCheckpoint || wallDue)) {  // the end writes one anyway
        if (auto failed = saveCheckpoint()) {
          out = *failed;
          break;
        }
        nextCheckpoint = nextCheckpointTime(c, sim.time());
      }
      progress.update(sim.counters().steps, sim.time(), dt, (sim.time() - c.time.start) / span,
                      resumed.wallSeconds + elapsed(),
                      sim.particles().nReal);
    }
  } catch (const InstabilityError& e) {
    out = RunOutcome{3, "unstable", e.what()};
    const double tBad = std::isfinite(e.stateTime()) ? e.stateTime() : sim.time();
    snaps.write(sim.particles(), tBad);  // the state that went bad, for a post-mortem
    log << "UNSTABLE: " << e.what() << "\n";
  }
  progress.finish();
  if (diag) diag->finish(sim, initialPositions);
  if (out.status != "unstable" && out.status != "failed") {  // after an instability the last good one stays
    if (auto failed = saveCheckpoint()) {
      if (out.status == "interrupted") failed->message = out.message + "; " + failed->message;
      out = *failed;
    } else if (out.status == "interrupted") {
      out.message += fmt::format("; checkpoint {}; continue with: undex run --restart {}", checkpointFile.string(),
                                 checkpointFile.string());
    }
  }
  const double wall = resumed.wallSeconds + elapsed();
  const auto end = sim.conservation();
  const auto& cnt = sim.counters();

  JsonTree summary(nlohmann::json::object());
  nlohmann::json& j = summary.value;
  j["undex_version"] = kVersion;
  j["case"] = c.name;
  j["case_file"] = c.source;
  j["geometry"] = geometryName(c.geometry.type);
  j["dimension"] = D;
  j["formulation"] = formulationName(c.solver.formulation);
  j["particles"] = sim.particles().nReal;
  j["threads"] = threads;
  j["steps"] = cnt.steps;
  j["start_time"] = c.time.start;
  j["end_time"] = sim.time();
  j["first_dt"] = sim.firstTimeStep();
  j["last_dt"] = sim.lastTimeStep();
  j["wall_seconds"] = wall;
  j["neighbour_pairs"] = cnt.pairs;
  j["pairs_per_second"] = wall > 0 ? static_cast<double>(cnt.pairs) / wall : 0.0;
  j["particle_steps_per_second"] = wall > 0 ? static_cast<double>(cnt.particleSteps) / wall : 0.0;
  j["stepping_seconds"] = steppingSeconds;
  j["stepping_pairs_per_second"] =
      steppingSeconds > 0 ? static_cast<double>(cnt.pairs - pairsBeforeStepping) / steppingSeconds : 0.0;
  j["time_stepping"] = nlohmann::json::object();
  j["time_stepping"]["mode"] = timeSteppingName(c.solver.timeStepping);
  j["time_stepping"]["sync_steps"] = cnt.syncSteps;
  j["time_stepping"]["particle_steps"] = cnt.particleSteps;
  // Against every particle stepping at every time level, as with global steps.
  j["time_stepping"]["work_fraction"] =
      cnt.steps > 0 ? static_cast<double>(cnt.particleSteps) /
                          (static_cast<double>(cnt.steps) * static_cast<double>(sim.particles().nReal))
                    : 1.0;
  j["time_stepping"]["wake_ups"] = cnt.wakeUps;
  j["time_stepping"]["rungs_at_snapshots"] = std::move(censuses);
  j["mls_fallbacks"] = cnt.fallbacks;
  {
    // What individual (block) time steps would save (src/integrate/timestep.hpp, StepClasses).
    const StepClasses steps = sim.stepClasses();
    j["step_classes"] = nlohmann::json::object();
    j["step_classes"]["fraction"] = steps.fraction;
    j["step_classes"]["individual_step_work"] = steps.work;
  }
  j["interface_markers"] = sim.interfaceLayer().size();
  j["particles_cut_out"] = sim.cutCount();
  j["wall_crossings"] = cnt.wallCrossings;
  j["snapshots"] = snaps.count();
  j["restarts"] = restarts;
  if (lastCheckpoint) j["checkpoint"] = lastCheckpoint->string();
  j["conservation"] = nlohmann::json::object();
  j["conservation"]["start"] = sumsJson(start);
  j["conservation"]["end"] = sumsJson(end);
  // Energy balance: what the fluid gained minus what the boundaries did on it, relative
  // to the largest of the energies involved (the start energy may be zero, e.g. cold water).
  const double work = sim.boundaryWork();
  const double scale = std::max({std::fabs(start.energy()), std::fabs(end.energy()), std::fabs(work), 1e-300});
  j["conservation"]["energy_change"] = end.energy() - start.energy();
  j["conservation"]["boundary_work"] = work;
  j["conservation"]["energy_balance_error"] = (end.energy() - start.energy() - work) / scale;
  j["conservation"]["relative_mass_change"] = (end.mass - start.mass) / start.mass;
  j["materials"] = nlohmann::json::array();
  for (std::size_t k = 0; k < c.materials.size(); ++k) {
    nlohmann::json m = nlohmann::json::object();
    m["index"] = k;
    m["name"] = c.materials[k].name;
    m["eos"] = std::string(eosName(c.materials[k].eos));
    j["materials"].push_back(std::move(m));
  }
  if (!sim.explosives().empty()) {
    j["explosives"] = nlohmann::json::array();
    for (const auto& x : sim.explosives()) {
      nlohmann::json e = nlohmann::json::object();
      e["material"] = x.name;
      e["cj_computed"] = nlohmann::json::object();
      e["cj_computed"]["D"] = x.cj.D;
      e["cj_computed"]["p"] = x.cj.p;
      e["cj_computed"]["rho"] = x.cj.rho;
      e["cj_computed"]["u"] = x.cj.u;
      e["cj_computed"]["c"] = x.cj.c;
      e["burn_velocity"] = x.burn.velocity;
      e["warnings"] = x.warnings;
      j["explosives"].push_back(std::move(e));
    }
    j["conservation"]["chemical_energy_released"] = sim.chemicalEnergyReleased();
  }
  if (diag && !c.gauges.empty()) {
    j["gauges"] = nlohmann::json::array();
    for (const auto& g : diag->gaugeSummaries()) {
      nlohmann::json e = nlohmann::json::object();
      e["name"] = g.name;
      e["position"] = g.position;
      e["p_ambient"] = g.summary.ambient;
      e["p_peak"] = g.summary.peak;
      e["t_peak"] = g.summary.peakTime;
      e["arrival_time"] = g.summary.arrivalTime;
      e["impulse"] = g.summary.impulse;
      j["gauges"].push_back(std::move(e));
    }
  }
  j["status"] = out.status;
  if (!out.message.empty()) j["message"] = out.message;
  {
    AtomicFile f(o.outDir / "summary.json");
    f.stream() << j.dump(2) << "\n";
    f.commit();
  }
  log << fmt::format("{}: {} steps to t = {:.6e} s in {:.2f} s wall, {:.3e} pairs/s, energy balance error {:.3e}\n",
                     out.status, cnt.steps, sim.time(), wall, j["pairs_per_second"].get<double>(),
                     j["conservation"]["energy_balance_error"].get<double>());
  return out;
}

template <int D>
RunOutcome runTyped(const CaseSpec& c, const RunOptions& o) {
  const auto wallStart = Clock::now();
  SetUp<D> setUp(c, o);
  try {
    return runSetUp(setUp, c, o, wallStart);
  } catch (const std::bad_alloc& e) {  // the files written whole are whole, the last checkpoint kept
    throw RunOutOfMemory(setUp.sim.time(), setUp.sim.counters().steps, e.what());
  }
}

}  // namespace

CaseSpec checkpointCase(const std::filesystem::path& checkpoint, const std::vector<std::string>& overrides) {
  const CheckpointInfo info = readCheckpointInfo(checkpoint);
  for (const std::string& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    const auto trimmed = key.substr(0, key.find_last_not_of(" \t") + 1);
    if (std::find(std::begin(kRestartKeys), std::end(kRestartKeys), trimmed) == std::end(kRestartKeys))
      throw CaseError("--set", 0, trimmed,
                      fmt::format("cannot be changed on a restart (from --set {}): the run continues the case of its "
                                  "checkpoint; only output.progress_seconds, output.checkpoint_interval, "
                                  "output.checkpoint_wall_seconds and time.max_steps may be",
                                  o));
  }
  CaseSpec c = readCaseText(info.caseToml, fmt::format("{} (its case)", checkpoint.string()), overrides);
  c.source = info.caseSource;
  return c;
}

RunOutcome runCase(const CaseSpec& c, const RunOptions& o) {
  checkMemory(c, o.memory);  // before anything is allocated or written
  if (o.threads > 0) omp_set_num_threads(o.threads);
  switch (dimension(c.geometry.type)) {
    case 1: return runTyped<1>(c, o);
    case 2: return runTyped<2>(c, o);
    default: return runTyped<3>(c, o);
  }
}

void caseInfo(const CaseSpec& c, const MemoryLimit& memory, std::ostream& out) {
  checkMemory(c, memory);  // before anything is allocated
  switch (dimension(c.geometry.type)) {
    case 1: return infoTyped<1>(c, memory, out);
    case 2: return infoTyped<2>(c, memory, out);
    default: return infoTyped<3>(c, memory, out);
  }
}

}  // namespace undex
