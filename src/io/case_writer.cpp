// CaseSpec → TOML text of the fully resolved case (every key, defaults included).
#include <fmt/format.h>
#include <toml++/toml.h>

#include <charconv>
#include <filesystem>
#include <sstream>

#include "io/case.hpp"
#include "io/eos_reader.hpp"
#include "io/toml_table_reader.hpp"

namespace undex {

namespace {

toml::array toArray(const std::vector<double>& values) {
  toml::array a;
  for (double v : values) a.push_back(v);
  return a;
}

/// toml++ prints doubles with 17 significant digits (0.10000000000000001); rewrite each
/// floating-point literal on the value side of a `key = value` line in its shortest
/// round-trip form (0.1). Strings are skipped, so names are never touched.
std::string shortenFloats(const std::string& text) {
  std::istringstream in(text);
  in.exceptions(std::ios::badbit);  // a failed allocation throws, not ends the text early
  std::string out;
  std::string line;
  while (std::getline(in, line)) {
    std::string result;
    bool valueSide = false;
    char quote = 0;
    for (std::size_t i = 0; i < line.size();) {
      const char c = line[i];
      if (quote) {
        result += c;
        if (c == '\\' && quote == '"' && i + 1 < line.size()) {
          result += line[++i];
        } else if (c == quote) {
          quote = 0;
        }
        ++i;
        continue;
      }
      if (c == '"' || c == '\'') {
        quote = c;
        result += c;
        ++i;
        continue;
      }
      if (c == '=') valueSide = true;
      const bool startsNumber = (c >= '0' && c <= '9') || c == '-' || c == '+';
      const bool afterDelimiter =
          result.empty() || result.back() == ' ' || result.back() == '[' || result.back() == ',';
      if (valueSide && startsNumber && afterDelimiter) {
        std::size_t j = i;
        while (j < line.size() && line[j] != ',' && line[j] != ' ' && line[j] != ']') ++j;
        const std::string token = line.substr(i, j - i);
        double v = 0.0;
        const char* first = token.data() + (token[0] == '+' ? 1 : 0);
        const auto res = std::from_chars(first, token.data() + token.size(), v);
        const bool isFloat = token.find_first_of(".eE") != std::string::npos;
        if (isFloat && res.ec == std::errc{} && res.ptr == token.data() + token.size()) {
          std::string shortest = formatNumber(v);
          if (shortest.find_first_of(".eEn") == std::string::npos) shortest += ".0";
          result += shortest;
        } else {
          result += token;
        }
        i = j;
        continue;
      }
      result += c;
      ++i;
    }
    out += result + "\n";
  }
  return out;
}

}  // namespace

std::string resolvedCaseToml(const CaseSpec& c) {
  toml::table root;
  root.insert("name", c.name);

  toml::table geometry;
  geometry.insert("type", geometryName(c.geometry.type));
  geometry.insert("min", toArray(c.geometry.min));
  geometry.insert("max", toArray(c.geometry.max));
  root.insert("geometry", std::move(geometry));

  toml::table time;
  time.insert("start", c.time.start);
  time.insert("end", c.time.end);
  time.insert("cfl", c.time.cfl);
  time.insert("accel_factor", c.time.accelFactor);
  time.insert("dt_max", c.time.dtMax);
  time.insert("max_steps", static_cast<int64_t>(c.time.maxSteps));
  time.insert("dt_collapse", c.time.dtCollapse);
  root.insert("time", std::move(time));

  toml::table output;
  output.insert("times", toArray(c.output.times));
  output.insert("interval", c.output.interval);
  output.insert("initial", c.output.initial);
  output.insert("final", c.output.final);
  output.insert("progress_seconds", c.output.progressSeconds);
  toml::array formats;
  if (c.output.csv) formats.push_back("csv");
  if (c.output.vtu) formats.push_back("vtu");
  output.insert("formats", std::move(formats));
  output.insert("revolve_segments", c.output.revolveSegments);
  output.insert("gauge_interval", c.output.gaugeInterval);
  output.insert("checkpoint_interval", c.output.checkpointInterval);
  output.insert("checkpoint_wall_seconds", c.output.checkpointWallSeconds);
  root.insert("output", std::move(output));

  toml::table particles;
  particles.insert("dx", c.particles.dx);
  particles.insert("h_factor", c.particles.hFactor);
  if (c.particles.lattice == LatticeKind::Polar) {
    particles.insert("lattice", "polar");
    particles.insert("center", toArray(c.particles.center));
    particles.insert("inner_radius", c.particles.innerRadius);
  }
  root.insert("particles", std::move(particles));

  toml::table solver;
  solver.insert("formulation", formulationName(c.solver.formulation));
  solver.insert("mls_condition_limit", c.solver.mlsConditionLimit);
  solver.insert("h_sampling_floor", c.solver.hSamplingFloor);
  solver.insert("time_stepping", timeSteppingName(c.solver.timeStepping));
  solver.insert("limiter_ratio", c.solver.limiterRatio);
  solver.insert("max_rung", c.solver.maxRung);
  solver.insert("compatible_energy", c.solver.compatibleEnergy);
  root.insert("solver", std::move(solver));

  toml::table materials;
  for (const auto& m : c.materials) {
    toml::table material;
    const std::string_view eos = eosName(m.eos);
    material.insert("eos", eos);
    if (const EosReader* reader = findEosReader(eos)) reader->write(m.eos, material);
    toml::table viscosity;
    viscosity.insert("alpha", m.viscosity.alpha);
    viscosity.insert("beta", m.viscosity.beta);
    viscosity.insert("eta", m.viscosity.eta);
    material.insert("viscosity", std::move(viscosity));
    if (m.pressureFloor) material.insert("pressure_floor", *m.pressureFloor);
    if (m.detonation) {
      const DetonationSpec& d = *m.detonation;
      toml::table det;
      det.insert("model", d.model == BurnModel::Max ? "max" : d.model == BurnModel::Volume ? "volume" : "programmed");
      if (d.velocity) det.insert("velocity", *d.velocity);
      if (d.cjPressure) det.insert("cj_pressure", *d.cjPressure);
      det.insert("width", d.width);
      toml::array inits;
      for (const auto& in : d.initiators) {
        toml::table t;
        const bool plane = in.kind == InitiatorSpec::Kind::Plane;
        t.insert("type", plane ? "plane" : in.kind == InitiatorSpec::Kind::Line ? "line" : "point");
        t.insert("point", toArray(in.point));
        if (in.kind != InitiatorSpec::Kind::Point) t.insert(plane ? "normal" : "direction", toArray(in.direction));
        t.insert("time", in.time);
        inits.push_back(std::move(t));
      }
      if (!inits.empty()) det.insert("initiators", std::move(inits));
      material.insert("detonation", std::move(det));
    }
    materials.insert(m.name, std::move(material));
  }
  root.insert("materials", std::move(materials));

  toml::array regions;
  for (const auto& r : c.regions) {
    toml::table region;
    region.insert("material", r.material);
    const Shape& shape = r.shape;
    region.insert("shape", shapeName(shape.kind));
    switch (shape.kind) {
      case ShapeKind::Box:
        region.insert("min", toArray(shape.min));
        region.insert("max", toArray(shape.max));
        break;
      case ShapeKind::Sphere:
        region.insert("center", toArray(shape.center));
        region.insert("radius", shape.radius);
        break;
      case ShapeKind::Cylinder:
        region.insert("center", toArray(shape.center));
        region.insert("axis", toArray(shape.axis));
        region.insert("radius", shape.radius);
        region.insert("length", shape.length);
        break;
      case ShapeKind::HalfSpace:
        region.insert("point", toArray(shape.point));
        region.insert("normal", toArray(shape.normal));
        break;
      case ShapeKind::Surface:  // absolute, so that the copy in a run directory reads it too
        region.insert("file", std::filesystem::absolute(shape.resolvedFile).lexically_normal().string());
        break;
    }
    region.insert("density", r.density);
    if (r.radialVelocity) {
      region.insert("radial_velocity", *r.radialVelocity);
      if (shape.kind != ShapeKind::Sphere && shape.kind != ShapeKind::Cylinder) region.insert("center", toArray(r.center));
    } else {
      region.insert("velocity", toArray(r.velocity));
    }
    if (r.pressure) region.insert("pressure", *r.pressure);
    if (r.energy) region.insert("energy", *r.energy);
    region.insert("edge_smoothing", r.edgeSmoothing);
    regions.push_back(std::move(region));
  }
  root.insert("regions", std::move(regions));

  toml::table boundaries;
  const auto axes = axisNames(c.geometry.type);
  auto program = [&](toml::table& t, const VelocityProgram& v) {
    t.insert("times", toArray(v.times));
    t.insert("velocities", toArray(v.velocities));
  };
  for (std::size_t k = 0; k < axes.size(); ++k) {
    for (std::size_t side = 0; side < 2; ++side) {
      const BoundarySpec& b = c.boundaries[k][side];
      const std::string key = axes[k] + (side == 0 ? "min" : "max");
      switch (b.kind) {
        case BoundaryKind::Open: boundaries.insert(key, "open"); break;
        case BoundaryKind::Wall: boundaries.insert(key, "wall"); break;
        case BoundaryKind::Axis: boundaries.insert(key, "axis"); break;
        case BoundaryKind::Piston: {
          toml::table t;
          t.insert("type", "piston");
          program(t, b.velocity);
          boundaries.insert(key, std::move(t));
          break;
        }
      }
    }
  }
  if (c.radialPiston) {
    toml::table t;
    t.insert("center", toArray(c.radialPiston->center));
    t.insert("radius", c.radialPiston->radius);
    program(t, c.radialPiston->velocity);
    boundaries.insert("radial_piston", std::move(t));
  }
  root.insert("boundaries", std::move(boundaries));

  toml::table iface;
  iface.insert("enabled", c.interface.enabled);
  iface.insert("strength", c.interface.strength);
  iface.insert("range", c.interface.range);
  iface.insert("n1", c.interface.n1);
  iface.insert("n2", c.interface.n2);
  root.insert("interface", std::move(iface));
  if (!c.cutout.material.empty()) {
    toml::table t;
    t.insert("material", c.cutout.material);
    t.insert("speed", c.cutout.speed);
    t.insert("margin", c.cutout.margin);
    root.insert("cutout", std::move(t));
  }
  if (!c.gauges.empty()) {
    toml::array gauges;
    for (const auto& g : c.gauges) {
      toml::table t;
      t.insert("name", g.name);
      t.insert("position", toArray(g.position));
      gauges.push_back(std::move(t));
    }
    root.insert("gauges", std::move(gauges));
  }
  if (!c.probes.empty()) {
    toml::array probes;
    for (const auto& p : c.probes) {
      toml::table t;
      t.insert("name", p.name);
      t.insert("start", toArray(p.start));
      t.insert("end", toArray(p.end));
      t.insert("points", p.points);
      probes.push_back(std::move(t));
    }
    root.insert("probes", std::move(probes));
  }

  std::string header = "# Resolved case '" + c.name + "'";
  if (!c.source.empty()) header += " (from " + c.source + ")";
  header += ": every key, defaults filled in.";
  // A TOML comment takes no control character but the tab (TOML 1.0, "Comment"), and the
  // name and the path may hold any (a name "a\u0000b" is a valid TOML string): each is
  // written as \uXXXX, so that the resolved case reads back and still shows it.
  std::string comment;
  for (const char ch : header) {
    const auto byte = static_cast<unsigned char>(ch);
    if ((byte < 0x20 && ch != '\t') || byte == 0x7f)
      comment += fmt::format("\\u{:04X}", byte);
    else
      comment += ch;
  }
  header = std::move(comment);
  std::ostringstream text;
  text.exceptions(std::ios::badbit);  // a failed allocation throws, not cuts the text short
  text << toml::toml_formatter{root, toml::toml_formatter::default_flags &
                                         ~toml::format_flags::indent_sub_tables}
       << "\n";
  return header + "\n" + shortenFloats(text.str());
}

}  // namespace undex
