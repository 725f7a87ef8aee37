// Case file: the materials (equation of state, artificial viscosity, detonation) and the
// initial regions. The schema and every message are documented in docs/case-file.md.
#include <fmt/format.h>
#include <toml++/toml.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "eos/chapman_jouguet.hpp"
#include "io/case.hpp"
#include "io/case_reader_sections.hpp"
#include "io/eos_reader.hpp"
#include "io/shape_reader.hpp"
#include "io/toml_table_reader.hpp"

namespace undex::case_reader {

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string s;
  for (const auto& item : items) {
    if (!s.empty()) s += sep;
    s += item;
  }
  return s;
}

std::string perAxis(GeometryType g) { return "one per axis " + join(axisNames(g)); }

namespace {

ViscositySpec readViscosity(const TableReader& material) {
  ViscositySpec spec;
  const auto v = material.optionalTable("viscosity");
  if (!v) return spec;
  v->allowOnly({"alpha", "beta", "eta"});
  spec.alpha = v->number("alpha", spec.alpha, Range::atLeast(0.0));
  spec.beta = v->number("beta", spec.beta, Range::atLeast(0.0));
  spec.eta = v->number("eta", spec.eta, Range::above(0.0));
  return spec;
}

DetonationSpec readDetonation(const TableReader& d, const GeometrySpec& geometry) {
  d.allowOnly({"model", "velocity", "cj_pressure", "width", "initiators"});
  DetonationSpec spec;
  const std::string model = d.choice("model", {"max", "programmed", "volume"}, "max");
  spec.model = model == "programmed" ? BurnModel::Programmed : model == "volume" ? BurnModel::Volume : BurnModel::Max;
  spec.velocity = d.optionalNumber("velocity", Range::above(0.0));
  spec.cjPressure = d.optionalNumber("cj_pressure", Range::above(0.0));
  spec.width = d.number("width", spec.width, Range::above(0.0));
  const toml::node* node = d.find("initiators");
  const bool needsInitiator = spec.model != BurnModel::Volume;
  if (!node) {
    if (needsInitiator)
      d.fail("initiators", "missing: a detonation needs at least one [[...detonation.initiators]] (point, plane or line)");
    return spec;
  }
  const toml::array* arr = node->as_array();
  if (!arr) d.fail("initiators", "expected an array of tables ([[...initiators]]), got " + describeNode(*node));
  const auto dim = geometry.min.size();
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& el = *arr->get(i);
    if (!el.is_table()) d.failElement("initiators", i, "expected a table, got " + describeNode(el));
    const TableReader t(*el.as_table(), elementPath(d.keyPath("initiators"), i), d.context());
    t.allowOnly({"type", "point", "normal", "direction", "time"});
    InitiatorSpec init;
    const std::string type = t.choice("type", {"point", "plane", "line"}, "point");
    init.kind = type == "plane" ? InitiatorSpec::Kind::Plane
                : type == "line" ? InitiatorSpec::Kind::Line
                                 : InitiatorSpec::Kind::Point;
    init.point = t.requireNumbers("point", dim, perAxis(geometry.type));
    init.time = t.number("time", 0.0);
    const char* dirKey = init.kind == InitiatorSpec::Kind::Plane ? "normal" : "direction";
    const char* otherKey = init.kind == InitiatorSpec::Kind::Plane ? "direction" : "normal";
    if (t.has(otherKey)) t.fail(otherKey, fmt::format("not for an initiator of type '{}'", type));
    if (init.kind != InitiatorSpec::Kind::Point) {
      init.direction = t.requireNumbers(dirKey, dim, perAxis(geometry.type));
      double n2 = 0.0;
      for (const double v : init.direction) n2 += v * v;
      if (!(n2 > 0.0)) t.fail(dirKey, "must not be the zero vector");
      for (double& v : init.direction) v /= std::sqrt(n2);
    } else if (t.has("normal") || t.has("direction")) {
      t.fail(t.has("normal") ? "normal" : "direction", "a point initiator has no direction");
    }
    spec.initiators.push_back(init);
  }
  if (needsInitiator && spec.initiators.empty())
    d.fail("initiators", "at least one initiator is needed for the programmed burn");
  return spec;
}

}  // namespace

std::vector<MaterialSpec> readMaterials(const TableReader& root, const ReadContext& ctx,
                                        const GeometrySpec& geometry) {
  const TableReader mats = root.requireTable("materials");
  if (mats.table().empty()) {
    ctx.fail(mats.line(), mats.path(), "at least one material is required ([materials.NAME])");
  }
  std::vector<MaterialSpec> materials;
  for (const auto& [key, node] : mats.table()) {
    const std::string name(key.str());
    if (!node.is_table()) {
      mats.fail(name, "expected a table [materials." + name +
                          "] holding eos and its parameters, got " + describeNode(node));
    }
    const TableReader m(*node.as_table(), mats.keyPath(name), ctx);
    std::vector<std::string> allowed = {"eos", "viscosity", "detonation", "pressure_floor"};
    if (!m.has("eos")) {
      // Catch a misspelt "eos" before reporting it missing.
      for (const auto& r : eosReaders())
        allowed.insert(allowed.end(), r.keys.begin(), r.keys.end());
      m.allowOnly(allowed);
    }
    const std::string eos = m.requireString("eos");
    const EosReader* reader = findEosReader(eos);
    if (!reader) {
      m.fail("eos", "unknown equation of state '" + eos + "' (known: " + join(eosNames()) + ")",
             suggestion(eos, eosNames()));
    }
    allowed.resize(4);
    allowed.insert(allowed.end(), reader->keys.begin(), reader->keys.end());
    m.allowOnly(allowed, "for eos = \"" + eos + "\"");
    MaterialSpec mat{name, reader->read(m), readViscosity(m), std::nullopt, m.optionalNumber("pressure_floor")};
    if (const auto d = m.optionalTable("detonation")) {
      if (!std::holds_alternative<Jwl>(mat.eos))
        m.fail("detonation", "only a material with eos = \"jwl\" can detonate, got eos = \"" + eos + "\"");
      mat.detonation = readDetonation(*d, geometry);
      // The burn needs the C-J state (sim/explosives.cpp): JWL constants without one are an
      // error of this material's table, found here rather than when the run sets up.
      try {
        (void)chapmanJouguet(std::get<Jwl>(mat.eos));
      } catch (const std::bad_alloc&) {  // memory, not the constants
        throw;
      } catch (const std::exception& e) {
        m.fail("detonation", std::string(e.what()) + "; check eos = \"jwl\" and its A, B, R1, R2, omega, rho0, e0");
      }
    }
    materials.push_back(std::move(mat));
  }
  return materials;
}

namespace {

RegionSpec readRegion(const TableReader& r, const GeometrySpec& geometry,
                      const std::vector<MaterialSpec>& materials) {
  std::vector<std::string> keys = {"material", "density", "velocity", "radial_velocity", "pressure", "energy",
                                   "edge_smoothing"};
  for (auto& k : shapeKeys()) keys.push_back(std::move(k));
  r.allowOnly(keys);
  RegionSpec spec;
  spec.material = r.requireString("material");
  const MaterialSpec* material = nullptr;
  std::vector<std::string> names;
  for (const auto& m : materials) {
    names.push_back(m.name);
    if (m.name == spec.material) material = &m;
  }
  if (!material) {
    r.fail("material", "unknown material '" + spec.material + "' (defined: " + join(names) + ")",
           suggestion(spec.material, names));
  }

  const auto dim = geometry.min.size();
  spec.shape = readShape(r, geometry);

  spec.density = r.requireNumber("density", Range::above(0.0));
  spec.velocity = r.numbers("velocity", std::vector<double>(dim, 0.0), dim, perAxis(geometry.type));
  spec.radialVelocity = r.optionalNumber("radial_velocity");
  if (spec.radialVelocity && r.has("velocity"))
    r.fail("radial_velocity", fmt::format("give either velocity or radial_velocity, not both (velocity on line {})",
                                          lineOf(r.find("velocity"))));
  // A sphere's or cylinder's centre is also the radial velocity's; a box has its own.
  const bool centred = spec.shape.kind == ShapeKind::Sphere || spec.shape.kind == ShapeKind::Cylinder;
  if (centred) {
    spec.center = spec.shape.center;
  } else {
    if (r.has("center") && !spec.radialVelocity) r.fail("center", "center only goes with radial_velocity");
    spec.center = r.numbers("center", std::vector<double>(dim, 0.0), dim, perAxis(geometry.type));
  }
  spec.pressure = r.optionalNumber("pressure");
  spec.energy = r.optionalNumber("energy");
  if (spec.pressure && spec.energy) {
    r.fail("energy", fmt::format("give exactly one of pressure and energy, got both (pressure on "
                                 "line {})",
                                 lineOf(r.find("pressure"))));
  }
  if (material->detonation) {
    // Unburnt explosive: ambient, no pressure, the chemical energy e0 (DESIGN §2).
    if (spec.pressure)
      r.fail("pressure", fmt::format("unburnt explosive '{}' has no pressure until it burns; leave pressure out "
                                     "(its energy defaults to e0)",
                                     material->name));
    if (!spec.energy) spec.energy = std::get<Jwl>(material->eos).e0;
  }
  if (!spec.pressure && !spec.energy) {
    r.fail("pressure",
           "missing: exactly one of pressure [Pa] and energy [J/kg] is required in [[regions]]");
  }
  const std::string eos(eosName(material->eos));
  const EosReader* reader = findEosReader(eos);
  if (spec.pressure && reader && *spec.pressure < reader->minPressure) {
    r.fail("pressure", fmt::format("must be at least {} for material '{}' (eos {}), got {}",
                                   formatNumber(reader->minPressure), material->name, eos,
                                   formatNumber(*spec.pressure)));
  }
  if (spec.energy && reader && *spec.energy < reader->minEnergy) {
    r.fail("energy", fmt::format("must be at least {} for material '{}' (eos {}), got {}",
                                 formatNumber(reader->minEnergy), material->name, eos,
                                 formatNumber(*spec.energy)));
  }
  spec.edgeSmoothing = r.number("edge_smoothing", spec.edgeSmoothing, Range::atLeast(0.0));
  return spec;
}

}  // namespace

std::vector<RegionSpec> readRegions(const TableReader& root, const GeometrySpec& geometry,
                                    const std::vector<MaterialSpec>& materials,
                                    const ReadContext& ctx) {
  const toml::node* node = root.find("regions");
  if (!node) root.fail("regions", "missing: at least one [[regions]] table is required");
  const toml::array* arr = node->as_array();
  if (!arr)
    root.fail("regions", "expected an array of tables ([[regions]]), got " + describeNode(*node));
  if (arr->empty()) root.fail("regions", "at least one [[regions]] table is required, got none");
  std::vector<RegionSpec> regions;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& element = *arr->get(i);
    if (!element.is_table()) {
      root.failElement("regions", i,
                       "expected a table ([[regions]]), got " + describeNode(element));
    }
    regions.push_back(readRegion(TableReader(*element.as_table(), elementPath("regions", i), ctx),
                                 geometry, materials));
  }
  return regions;
}

}  // namespace undex::case_reader
