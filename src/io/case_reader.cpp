// Case file (TOML) → validated CaseSpec. The schema and every message are documented in
// docs/case-file.md; keep the two in step.
#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <iterator>

#include "core/error.hpp"
#include "io/case.hpp"
#include "io/case_overrides.hpp"
#include "io/case_reader_sections.hpp"
#include "io/eos_reader.hpp"
#include "io/toml_nesting.hpp"
#include "io/toml_table_reader.hpp"

namespace undex {

namespace {

using namespace case_reader;

constexpr GeometryType kGeometries[] = {
    GeometryType::Planar,      GeometryType::Cylindrical,  GeometryType::Spherical,
    GeometryType::Cartesian2D, GeometryType::Axisymmetric, GeometryType::Cartesian3D,
};


GeometrySpec readGeometry(const TableReader& root) {
  const TableReader g = root.requireTable("geometry");
  g.allowOnly({"type", "min", "max"});
  std::vector<std::string> names;
  for (GeometryType t : kGeometries) names.push_back(geometryName(t));
  const std::string typeName = g.choice("type", names);

  GeometrySpec spec;
  for (GeometryType t : kGeometries) {
    if (geometryName(t) == typeName) spec.type = t;
  }
  const auto dim = static_cast<std::size_t>(dimension(spec.type));
  const auto axes = axisNames(spec.type);
  spec.min = g.requireNumbers("min", dim, perAxis(spec.type));
  spec.max = g.requireNumbers("max", dim, perAxis(spec.type));
  for (std::size_t k = 0; k < dim; ++k) {
    if (spec.max[k] <= spec.min[k]) {
      g.failElement("max", k,
                    fmt::format("must be greater than geometry.min[{}] = {} (axis {}), got {}", k,
                                formatNumber(spec.min[k]), axes[k], formatNumber(spec.max[k])));
    }
    if (!std::isfinite(spec.max[k] - spec.min[k]))
      g.failElement("max", k,
                    fmt::format("the extent geometry.max[{0}] - geometry.min[{0}] = {1} - ({2}) along {3} overflows a "
                                "double",
                                k, formatNumber(spec.max[k]), formatNumber(spec.min[k]), axes[k]));
  }
  if (radialIndex(spec.type) > 0 && spec.min[0] < 0.0) {
    g.failElement("min", 0,
                  fmt::format("the radial coordinate r must be at least 0 in {} geometry, got {}",
                              typeName, formatNumber(spec.min[0])));
  }
  return spec;
}

TimeSpec readTime(const TableReader& root) {
  const TableReader t = root.requireTable("time");
  t.allowOnly({"start", "end", "cfl", "accel_factor", "dt_max", "max_steps", "dt_collapse"});
  TimeSpec spec;
  spec.start = t.number("start", spec.start);
  spec.end = t.requireNumber("end");
  if (spec.end <= spec.start) {
    t.fail("end", fmt::format("must be greater than time.start = {}, got {}",
                              formatNumber(spec.start), formatNumber(spec.end)));
  }
  spec.cfl = t.number("cfl", spec.cfl, Range::between(0.0, false, 1.0, true));
  spec.accelFactor = t.number("accel_factor", spec.accelFactor, Range::above(0.0));
  spec.dtMax = t.number("dt_max", spec.dtMax, Range::atLeast(0.0));
  spec.maxSteps = t.integer("max_steps", spec.maxSteps, Range::atLeast(0.0));
  spec.dtCollapse =
      t.number("dt_collapse", spec.dtCollapse, Range::between(0.0, false, 1.0, false));
  return spec;
}

/// output.formats: distinct strings, each "csv" or "vtu".
void readFormats(const TableReader& o, OutputSpec& spec) {
  const toml::node* node = o.find("formats");
  if (!node) return;
  const std::vector<std::string> allowed{"csv", "vtu"};
  const toml::array* arr = node->as_array();
  if (!arr) o.fail("formats", "expected an array of strings (allowed: csv, vtu), got " + describeNode(*node));
  spec.csv = spec.vtu = false;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& el = *arr->get(i);
    const auto value = el.value_exact<std::string>();
    if (!value) o.failElement("formats", i, "expected a string (allowed: csv, vtu), got " + describeNode(el));
    if (std::find(allowed.begin(), allowed.end(), *value) == allowed.end())
      o.context().fail(lineOf(&el), elementPath(o.keyPath("formats"), i),
                       "unknown value '" + *value + "' (allowed: " + join(allowed) + ")", suggestion(*value, allowed));
    bool& on = *value == "csv" ? spec.csv : spec.vtu;
    if (on) o.failElement("formats", i, "'" + *value + "' is listed twice");
    on = true;
  }
}

OutputSpec readOutput(const TableReader& root, const TimeSpec& time, const GeometrySpec& geometry) {
  OutputSpec spec;
  const auto o = root.optionalTable("output");
  if (!o) return spec;
  o->allowOnly({"times", "interval", "initial", "final", "progress_seconds", "formats", "revolve_segments",
                "gauge_interval", "checkpoint_interval", "checkpoint_wall_seconds"});
  spec.times = o->numbers("times", {});
  for (std::size_t i = 0; i < spec.times.size(); ++i) {
    const double ti = spec.times[i];
    if (ti < time.start || ti > time.end) {
      o->failElement(
          "times", i,
          fmt::format("must lie within [time.start, time.end] = [{}, {}], got {}",
                      formatNumber(time.start), formatNumber(time.end), formatNumber(ti)));
    }
    if (i > 0 && ti <= spec.times[i - 1]) {
      o->failElement("times", i,
                     fmt::format("must be greater than output.times[{}] = {} (times must be "
                                 "strictly ascending), got {}",
                                 i - 1, formatNumber(spec.times[i - 1]), formatNumber(ti)));
    }
  }
  spec.interval = o->number("interval", spec.interval, Range::atLeast(0.0));
  spec.initial = o->boolean("initial", spec.initial);
  spec.final = o->boolean("final", spec.final);
  // At most kMaxSnapshots snapshot times, counted before any list of them is made.
  const double others = static_cast<double>(spec.times.size()) + (spec.initial ? 1 : 0) + (spec.final ? 1 : 0);
  if (others > kMaxSnapshots)
    o->fail("times", fmt::format("lists {} times; with output.initial and output.final a run may have at most {} "
                                 "snapshots",
                                 spec.times.size(), kMaxSnapshots));
  const double span = time.end - time.start;
  if (spec.interval > 0.0 && intervalSnapshotCount(span, spec.interval) + others > kMaxSnapshots)
    o->fail("interval",
            fmt::format("gives {:.3g} snapshots over [time.start, time.end] = [{}, {}], more than the {} a run may have "
                        "(with output.times, initial and final); the smallest interval is {}",
                        intervalSnapshotCount(span, spec.interval), formatNumber(time.start), formatNumber(time.end),
                        kMaxSnapshots, formatNumber(span / (kMaxSnapshots - others))));
  spec.progressSeconds = o->number("progress_seconds", spec.progressSeconds, Range::above(0.0));
  readFormats(*o, spec);
  spec.revolveSegments =
      static_cast<int>(o->integer("revolve_segments", spec.revolveSegments, Range::between(0.0, true, 360.0, true)));
  if (spec.revolveSegments > 0 && geometry.type != GeometryType::Axisymmetric)
    o->fail("revolve_segments", "revolved snapshots are for axisymmetric geometry only, got " +
                                    geometryName(geometry.type) + " (set it to 0 or leave it out)");
  if (spec.revolveSegments > 0 && !spec.vtu)
    o->fail("revolve_segments", "revolved snapshots are VTU files: output.formats must list \"vtu\"");
  spec.gaugeInterval = o->number("gauge_interval", spec.gaugeInterval, Range::atLeast(0.0));
  spec.checkpointInterval = o->number("checkpoint_interval", spec.checkpointInterval, Range::atLeast(0.0));
  spec.checkpointWallSeconds = o->number("checkpoint_wall_seconds", spec.checkpointWallSeconds, Range::atLeast(0.0));
  return spec;
}

ParticlesSpec readParticles(const TableReader& root, const GeometrySpec& geometry) {
  const TableReader p = root.requireTable("particles");
  p.allowOnly({"dx", "h_factor", "lattice", "center", "inner_radius"});
  ParticlesSpec spec;
  spec.dx = p.requireNumber("dx", Range::above(0.0));
  if (spec.dx < std::numeric_limits<double>::min())
    p.fail("dx", fmt::format("must be a normal number, at least {:g} (a subnormal spacing divides no domain into a "
                             "number of particles), got {}",
                             std::numeric_limits<double>::min(), formatNumber(spec.dx)));
  const auto axes = axisNames(geometry.type);
  std::size_t narrowest = 0;
  for (std::size_t k = 1; k < geometry.min.size(); ++k) {
    if (geometry.max[k] - geometry.min[k] < geometry.max[narrowest] - geometry.min[narrowest]) {
      narrowest = k;
    }
  }
  const double extent = geometry.max[narrowest] - geometry.min[narrowest];
  if (spec.dx > extent) {
    p.fail("dx", fmt::format("must not exceed the smallest domain extent, {} along {} "
                             "(geometry.max - geometry.min), got {}",
                             formatNumber(extent), axes[narrowest], formatNumber(spec.dx)));
  }
  spec.hFactor = p.number("h_factor", spec.hFactor, Range::between(1.0, true, 4.0, true));
  const std::string lattice = p.choice("lattice", {"cartesian", "polar"}, "cartesian");
  if (lattice == "polar") {
    if (geometry.type != GeometryType::Cartesian2D)
      p.fail("lattice", "a polar lattice exists for cartesian-2d geometry only, got " + geometryName(geometry.type));
    spec.lattice = LatticeKind::Polar;
    spec.center = p.numbers("center", std::vector<double>(2, 0.0), 2, perAxis(geometry.type));
    spec.innerRadius = p.number("inner_radius", 0.0, Range::atLeast(0.0));
  } else {
    if (p.has("center")) p.fail("center", "center only goes with lattice = \"polar\"");
    if (p.has("inner_radius")) p.fail("inner_radius", "inner_radius only goes with lattice = \"polar\"");
  }
  return spec;
}

SolverSpec readSolver(const TableReader& root) {
  SolverSpec spec;
  const auto s = root.optionalTable("solver");
  if (!s) {
    spec.hSamplingFloor = defaultHSamplingFloor(spec.formulation);
    return spec;
  }
  s->allowOnly({"formulation", "mls_condition_limit", "h_sampling_floor", "time_stepping", "limiter_ratio",
                "max_rung", "compatible_energy"});
  const std::string formulation = s->choice("formulation", {"mls", "conservative", "mls_conservative"}, "mls");
  for (const auto f : {Formulation::Mls, Formulation::Conservative, Formulation::MlsConservative})
    if (formulation == formulationName(f)) spec.formulation = f;
  spec.mlsConditionLimit =
      s->number("mls_condition_limit", spec.mlsConditionLimit, Range::above(1.0));
  spec.hSamplingFloor = s->number("h_sampling_floor", defaultHSamplingFloor(spec.formulation),
                                  Range::between(0.0, true, 0.9, true));
  if (spec.hSamplingFloor > 0.0 && spec.formulation != Formulation::MlsConservative)
    s->fail("h_sampling_floor",
            fmt::format("applies only to formulation = \"mls_conservative\" (this case uses \"{}\"); set 0 or "
                        "leave it out",
                        formulationName(spec.formulation)));
  const std::string stepping = s->choice("time_stepping", {"global", "individual"}, "global");
  spec.timeStepping = stepping == "individual" ? TimeStepping::Individual : TimeStepping::Global;
  spec.limiterRatio = static_cast<int>(s->integer("limiter_ratio", spec.limiterRatio, Range::between(0.0, true, 64.0, true)));
  if (spec.limiterRatio == 1 || (spec.limiterRatio & (spec.limiterRatio - 1)) != 0)
    s->fail("limiter_ratio", fmt::format("must be 0 (no limiter) or a power of two from 2 to 64, got {}", spec.limiterRatio));
  spec.maxRung = static_cast<int>(s->integer("max_rung", spec.maxRung, Range::between(0.0, true, 20.0, true)));
  spec.compatibleEnergy = s->boolean("compatible_energy", spec.compatibleEnergy);
  return spec;
}

/// `velocity = U` (constant) or `times = [...]` with `velocities = [...]` (piecewise linear).
VelocityProgram readVelocityProgram(const TableReader& t) {
  VelocityProgram prog;
  const bool constant = t.has("velocity");
  if (constant && (t.has("times") || t.has("velocities")))
    t.fail("velocity", "give either velocity or times/velocities, not both");
  if (constant) {
    prog.times = {0.0};
    prog.velocities = {t.requireNumber("velocity")};
    return prog;
  }
  if (!t.has("times") && !t.has("velocities"))
    t.fail("velocity", "missing: a piston needs velocity [m/s] or times [s] with velocities [m/s]");
  prog.times = t.requireNumbers("times");
  prog.velocities = t.requireNumbers("velocities", prog.times.size(), "one per entry of times");
  if (prog.times.empty()) t.fail("times", "must not be empty");
  for (std::size_t k = 1; k < prog.times.size(); ++k)
    if (!(prog.times[k] > prog.times[k - 1]))
      t.failElement("times", k, fmt::format("must be strictly ascending, got {} after {}",
                                            formatNumber(prog.times[k]), formatNumber(prog.times[k - 1])));
  return prog;
}

void readBoundaries(const TableReader& root, CaseSpec& c) {
  const auto axes = axisNames(c.geometry.type);
  const bool radial = radialIndex(c.geometry.type) > 0;
  // In radial geometries a domain that starts at r = 0 has the axis there.
  const bool onAxis = radial && c.geometry.min[0] == 0.0;
  if (onAxis) c.boundaries[0][0].kind = BoundaryKind::Axis;
  const auto b = root.optionalTable("boundaries");
  if (!b) return;
  std::vector<std::string> keys;
  for (const auto& a : axes) {
    keys.push_back(a + "min");
    keys.push_back(a + "max");
  }
  std::vector<std::string> allowed = keys;
  const bool cartesian = c.geometry.type == GeometryType::Cartesian2D || c.geometry.type == GeometryType::Cartesian3D;
  if (cartesian) allowed.push_back("radial_piston");
  b->allowOnly(allowed, "for " + geometryName(c.geometry.type) + " geometry (axes: " + join(axes) + ")");
  for (std::size_t k = 0; k < axes.size(); ++k) {
    for (std::size_t side = 0; side < 2; ++side) {
      const std::string& key = keys[2 * k + side];
      BoundarySpec& spec = c.boundaries[k][side];
      const bool axisFace = onAxis && k == 0 && side == 0;
      const toml::node* node = b->find(key);
      if (node && node->is_table()) {
        const TableReader t(*node->as_table(), b->keyPath(key), b->context());
        t.allowOnly({"type", "velocity", "times", "velocities"});
        t.choice("type", {"piston"});
        if (axisFace) t.fail("type", "the face r = 0 is the symmetry axis; it cannot be a piston");
        spec.kind = BoundaryKind::Piston;
        spec.velocity = readVelocityProgram(t);
        continue;
      }
      if (axisFace && node && node->is_string() && node->value<std::string>() != "axis")
        b->fail(key, fmt::format("the face r = 0 is the symmetry axis (mirrored, v_r negated), got '{}'",
                                 *node->value<std::string>()),
                "write " + key + " = \"axis\" or leave it out");
      std::vector<std::string> kinds{"wall", "open"};
      if (axisFace) kinds = {"axis"};
      const std::string kind = b->choice(key, kinds, axisFace ? "axis" : "open");
      spec.kind = kind == "wall" ? BoundaryKind::Wall : kind == "axis" ? BoundaryKind::Axis : BoundaryKind::Open;
    }
  }
  if (const auto rp = cartesian ? b->optionalTable("radial_piston") : std::nullopt) {
    rp->allowOnly({"center", "radius", "velocity", "times", "velocities"});
    RadialPistonSpec spec;
    spec.center = rp->requireNumbers("center", axes.size(), perAxis(c.geometry.type));
    spec.radius = rp->requireNumber("radius", Range::above(0.0));
    spec.velocity = readVelocityProgram(*rp);
    c.radialPiston = spec;
  }
}

/// A point given under `key` of table t (a gauge's position, a probe's end) must lie in the
/// domain, axis by axis; the error names the element that does not.
void checkWithinDomain(const TableReader& t, const char* key, const std::vector<double>& x, const CaseSpec& c) {
  const auto axes = axisNames(c.geometry.type);
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k] < c.geometry.min[k] || x[k] > c.geometry.max[k])
      t.failElement(key, k,
                    fmt::format("must lie within the domain along {}, [{}, {}] (geometry.min, geometry.max), got {}",
                                axes[k], formatNumber(c.geometry.min[k]), formatNumber(c.geometry.max[k]),
                                formatNumber(x[k])));
}

/// A name that becomes part of the file name `file` (gauge_<name>.csv): letters, digits,
/// '_', '-' and '.', not starting with '.'.
void checkFileNamePart(const TableReader& t, std::string_view key, const std::string& name, const std::string& file) {
  const bool safe = !name.empty() && name[0] != '.' && std::all_of(name.begin(), name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
           ch == '-' || ch == '.';
  });
  if (!safe)
    t.fail(key, fmt::format("must be letters, digits, '_', '-' and '.' (not first): it names the file {}, got '{}'",
                            file, name));
}

/// [interface], [cutout], [[gauges]].
void readExtras(const TableReader& root, CaseSpec& c) {
  if (const auto t = root.optionalTable("interface")) {
    t->allowOnly({"enabled", "strength", "range", "n1", "n2"});
    c.interface.enabled = t->boolean("enabled", c.interface.enabled);
    c.interface.strength = t->number("strength", c.interface.strength, Range::above(0.0));
    c.interface.range = t->number("range", c.interface.range, Range::above(0.0));
    c.interface.n1 = static_cast<int>(t->integer("n1", c.interface.n1, Range::atLeast(1.0)));
    c.interface.n2 = static_cast<int>(t->integer("n2", c.interface.n2, Range::atLeast(1.0)));
    if (c.interface.n2 >= c.interface.n1) t->fail("n2", "must be smaller than n1 (repulsive at short range)");
  }
  if (const auto t = root.optionalTable("cutout")) {
    t->allowOnly({"material", "speed", "margin"});
    c.cutout.material = t->requireString("material");
    std::vector<std::string> names;
    for (const auto& m : c.materials) names.push_back(m.name);
    if (std::find(names.begin(), names.end(), c.cutout.material) == names.end())
      t->fail("material", "unknown material '" + c.cutout.material + "' (defined: " + join(names) + ")",
              suggestion(c.cutout.material, names));
    c.cutout.speed = t->requireNumber("speed", Range::above(0.0));
    c.cutout.margin = t->number("margin", 0.0, Range::atLeast(0.0));
  }
  if (const toml::node* node = root.find("gauges")) {
    const toml::array* arr = node->as_array();
    if (!arr) root.fail("gauges", "expected an array of tables ([[gauges]]), got " + describeNode(*node));
    if (arr->size() > kMaxGauges)
      root.fail("gauges", fmt::format("lists {} gauges, at most {}: each keeps its file gauge_<name>.csv open for the "
                                      "whole run",
                                      arr->size(), kMaxGauges));
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::node& el = *arr->get(i);
      if (!el.is_table()) root.failElement("gauges", i, "expected a table, got " + describeNode(el));
      const TableReader t(*el.as_table(), elementPath("gauges", i), root.context());
      t.allowOnly({"name", "position"});
      GaugeSpec g;
      g.name = t.string("name", fmt::format("gauge{}", i));
      checkFileNamePart(t, "name", g.name, "gauge_" + g.name + ".csv");
      if (g.name == "summary") t.fail("name", "'summary' is taken: gauge_summary.csv is the summary of all gauges");
      g.position = t.requireNumbers("position", c.geometry.min.size(), perAxis(c.geometry.type));
      checkWithinDomain(t, "position", g.position, c);
      for (const auto& other : c.gauges)
        if (other.name == g.name) t.fail("name", "a gauge of this name exists already");
      c.gauges.push_back(g);
    }
  }
}

/// [[probes]]: lines from `start` to `end`, both inside the domain, sampled at `points` points.
void readProbes(const TableReader& root, CaseSpec& c) {
  const toml::node* node = root.find("probes");
  if (!node) return;
  const toml::array* arr = node->as_array();
  if (!arr) root.fail("probes", "expected an array of tables ([[probes]]), got " + describeNode(*node));
  if (arr->size() > kMaxProbes)
    root.fail("probes", fmt::format("lists {} probes, at most {}: each keeps its file probe_<name>.csv open for the "
                                    "whole run",
                                    arr->size(), kMaxProbes));
  const auto dim = c.geometry.min.size();
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& el = *arr->get(i);
    if (!el.is_table()) root.failElement("probes", i, "expected a table, got " + describeNode(el));
    const TableReader t(*el.as_table(), elementPath("probes", i), root.context());
    t.allowOnly({"name", "start", "end", "points"});
    ProbeSpec p;
    p.name = t.string("name", fmt::format("probe{}", i));
    checkFileNamePart(t, "name", p.name, "probe_" + p.name + ".csv");
    for (const auto& other : c.probes)
      if (other.name == p.name) t.fail("name", "a probe of this name exists already");
    p.start = t.requireNumbers("start", dim, perAxis(c.geometry.type));
    p.end = t.requireNumbers("end", dim, perAxis(c.geometry.type));
    checkWithinDomain(t, "start", p.start, c);
    checkWithinDomain(t, "end", p.end, c);
    if (p.start == p.end) t.fail("end", "must differ from start (a probe is a line)");
    if (!t.has("points")) t.fail("points", "missing required key in [" + t.path() + "]");
    p.points = static_cast<int>(t.integer("points", 0, Range::between(2.0, true, 10000.0, true)));
    c.probes.push_back(p);
  }
}

CaseSpec readCase(const std::string& text, const std::string& source,
                  const std::string& defaultName, const std::vector<std::string>& overrides) {
  checkTomlNesting(text, source);  // before toml++, which recurses once per level
  toml::table table;
  try {
    // Without the source path, which toml++ 3.3 copies in a noexcept constructor (a failed
    // allocation there would end the program); the errors name `source` themselves.
    table = toml::parse(std::string_view(text));
  } catch (const toml::parse_error& e) {
    throw CaseError(source, static_cast<int>(e.source().begin.line), "",
                    "TOML syntax error: " + std::string(e.description()));
  }
  ReadContext ctx(source);
  applyOverrides(table, overrides, ctx);

  const TableReader root(table, "", ctx);
  root.allowOnly({"name", "geometry", "time", "output", "particles", "solver", "materials",
                  "regions", "boundaries", "interface", "cutout", "gauges", "probes"});
  CaseSpec c;
  c.source = source;
  c.name = root.string("name", defaultName);
  if (c.name.empty()) root.fail("name", "must not be empty");
  c.geometry = readGeometry(root);
  c.time = readTime(root);
  c.output = readOutput(root, c.time, c.geometry);
  c.particles = readParticles(root, c.geometry);
  c.solver = readSolver(root);
  c.materials = readMaterials(root, ctx, c.geometry);
  c.regions = readRegions(root, c.geometry, c.materials, ctx);
  readBoundaries(root, c);
  readExtras(root, c);
  readProbes(root, c);
  return c;
}

}  // namespace

CaseSpec readCaseFile(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(path, 0, "", "cannot open the case file");
  // Through an iterator, not `text << in.rdbuf()`: the stream would take a failed
  // allocation for the end of the file.
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw CaseError(path, 0, "", "cannot read the case file");
  return readCase(text, path, std::filesystem::path(path).stem().string(), overrides);
}

CaseSpec readCaseText(const std::string& text, const std::string& sourceName,
                      const std::vector<std::string>& overrides) {
  return readCase(text, sourceName, "case", overrides);
}

}  // namespace undex
