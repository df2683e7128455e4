// Scenario loading: walk the *input* keys (so typos are caught), check each value against the
// declared parameter, gather every problem, then build resolved.yaml with all defaults explicit.
#include "ejecta/core/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/gravity.hpp"
#include "ejecta/sdk/sdk_build.hpp"
#include "scenario_validation.hpp"

namespace ejecta::core {

namespace fs = std::filesystem;
using sdk::ParameterSchema;
using sdk::ParamSpec;
using sdk::ParamType;
using sdk::ParamValue;

std::string format_real(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact round trip
  return std::string(buf, end);
}

double BodySpec::volume() const {
  if (shape == sdk::BodyShape::box) return size.prod();
  return 4.0 / 3.0 * sdk::constants::pi * radius * radius * radius;
}

namespace {

const CoreSection& section(std::string_view path) {
  for (const auto& s : core_sections())
    if (s.path == path) return s;
  throw std::logic_error("no core section " + std::string(path));
}

}  // namespace

using namespace detail;

std::optional<double> parse_plain_number(const std::string& s) {
  if (s == ".inf" || s == ".Inf" || s == "+.inf" || s == "inf") return HUGE_VAL;
  if (s == "-.inf" || s == "-.Inf" || s == "-inf") return -HUGE_VAL;
  double v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e) return std::nullopt;
  return v;
}

std::string describe_dimension(const sdk::Dimension& d) {
  if (d.dimensionless()) return "a plain number";
  const std::string name = d.name(), unit = d.si_unit();
  if (name == unit) return "[" + unit + "]";
  const bool vowel = std::string_view("aeiou").find(name.front()) != std::string_view::npos;
  return (vowel ? "an " : "a ") + name + " [" + unit + "]";
}

sdk::Parameters resolve_parameters(const ParameterSchema& schema, const std::string& yaml_map_text,
                                   const std::string& source, const std::string& path,
                                   const sdk::UnitTable* scene_units) {
  Ctx c;
  c.file = source;
  c.units = scene_units;
  c.problems.add_source(source, yaml_map_text);
  YAML::Node map;
  try {
    map = YAML::Load(yaml_map_text.empty() ? "{}" : yaml_map_text);
  } catch (const YAML::ParserException& e) {
    c.problems.add({source, e.mark.line + 1, e.mark.column + 1, {}}, "not valid YAML: " + e.msg);
    throw ScenarioError(c.problems);
  }
  YAML::Node out(YAML::NodeType::Map);
  auto p = resolve_map(c, map, path, {{path, &schema}}, {}, out);
  if (!c.problems.empty()) throw ScenarioError(c.problems);
  return p[0];
}

Scenario load_scenario(const fs::path& file, const ScenarioOptions& options, PluginLoader& loader) {
  Scenario s = load_scenario_text(read_scenario_file(file), file.string(), options, loader);
  s.source = file;
  return s;
}

namespace {
Scenario load_scenario_text_unguarded(const std::string& text, const std::string& display_name,
                                      const ScenarioOptions& options, PluginLoader& loader);
}  // namespace

// yaml-cpp throws from conversions the validation does not expect of valid YAML (a key that is a
// list, `? [a, b]`, found by the fuzzer): reported like any other problem, at the node's place.
Scenario load_scenario_text(const std::string& text, const std::string& display_name,
                            const ScenarioOptions& options, PluginLoader& loader) {
  try {
    return load_scenario_text_unguarded(text, display_name, options, loader);
  } catch (const YAML::Exception& e) {
    ProblemList problems;
    problems.add_source(display_name, text);
    const int line = e.mark.is_null() ? 1 : e.mark.line + 1, column = e.mark.is_null() ? 1 : e.mark.column + 1;
    problems.add({display_name, line, column, {}},
                 "cannot read this as a scenario (" + e.msg +
                     "): keys are plain words, values numbers, words, lists or maps");
    throw ScenarioError(problems);
  }
}

namespace {
Scenario load_scenario_text_unguarded(const std::string& text, const std::string& display_name,
                                      const ScenarioOptions& options, PluginLoader& loader) {
  Ctx c;
  c.file = display_name;
  c.loader = &loader;
  c.problems.add_source(display_name, text);
  YAML::Node root = load_document(c, text, display_name);
  if (!root.IsMap()) {
    c.problems.add({display_name, 1, 1, {}}, "a scenario is a map of sections (schema_version, bodies, run, ...)");
    throw ScenarioError(c.problems);
  }
  for (const auto& o : options.overrides) apply_override(c, root, o);

  Scenario s;
  s.source = display_name;
  YAML::Node out(YAML::NodeType::Map);

  // Top level: the core keys plus the sections.
  const std::vector<std::string> sections{"domain", "materials", "bodies", "impact", "physics", "timestep", "run", "output", "analysis"};
  {
    YAML::Node top_out(YAML::NodeType::Map);
    auto p = resolve_map(c, root, "", {{"(top level)", &section("(top level)").schema}}, sections, top_out);
    s.schema_version = static_cast<int>(p[0].has("schema_version") ? p[0].integer("schema_version") : 1);
    s.plugin_paths = p[0].string_list("plugin_paths");
    out["schema_version"] = top_out["schema_version"];
    out["plugin_paths"] = use_plugin_paths(c, root, s.plugin_paths, display_name, loader);
  }

  // Domain: open space, or a box periodic along some axes.
  {
    YAML::Node d_out(YAML::NodeType::Map);
    const YAML::Node dom = root["domain"];
    auto p = resolve_map(c, dom, "domain", {{"domain", &section("domain").schema}}, {}, d_out)[0];
    const std::string axes = p.string("periodic");
    if (axes != "none") {
      const bool has_lo = p.has("lower"), has_hi = p.has("upper");
      if (!has_lo || !has_hi)
        c.error(dom, "domain", std::string("domain: a periodic box needs ") + (!has_lo ? "'lower'" : "") +
                                   (!has_lo && !has_hi ? " and " : "") + (!has_hi ? "'upper'" : "") +
                                   " (its corners, e.g. lower: [-1 m, -0.05 m, -0.05 m], upper: [1 m, 0.05 m, 0.05 m])");
      else {
        const Eigen::Vector3d lo = p.vec3("lower"), hi = p.vec3("upper");
        for (int k = 0; k < 3; ++k) {
          s.domain.periodic[k] = axes.find("xyz"[k]) != std::string::npos;
          s.domain.lower[k] = lo[k];
          s.domain.upper[k] = hi[k];
          if (s.domain.periodic[k] && !(hi[k] > lo[k]))
            c.error(dom["upper"], "domain.upper", std::string("domain.upper: along ") + "xyz"[k] + " the box must have upper > lower, got " +
                                                     format_real(lo[k]) + " m to " + format_real(hi[k]) + " m");
        }
      }
    }
    if (dom.IsDefined()) out["domain"] = d_out;
  }

  // Materials: an EOS chosen by `eos`, its parameters inline.
  std::vector<std::string> material_names;  // every material the file declares, valid or not
  {
    const YAML::Node mats = root["materials"];
    material_names = map_keys(mats);
    YAML::Node mats_out(YAML::NodeType::Map);
    if (mats.IsDefined() && !mats.IsNull() && !mats.IsMap())
      c.error(mats, "materials", "materials: expected a map of material names to {eos: NAME, ...}");
    for (const auto& name : map_keys(mats)) {
      const std::string path = "materials." + name;
      const YAML::Node m = mats[name];
      MaterialSpec spec;
      spec.name = name;
      YAML::Node m_out(YAML::NodeType::Map);
      const YAML::Node eos = m.IsMap() ? m["eos"] : YAML::Node();
      if (!eos.IsDefined() || !eos.IsScalar()) {
        c.error(m, path, "missing required key 'eos' in " + path + " (the equation of state: `ejecta plugins` lists them)");
        continue;
      }
      spec.eos = {"eos", eos.Scalar(), {}};
      m_out["eos"] = eos.Scalar();
      const RegistryEntry* e = find_component(c, loader, eos, path + ".eos", "eos", eos.Scalar());
      if (!e) continue;
      const std::size_t before = c.problems.size();
      spec.eos.params = resolve_map(c, m, path, {{qualified("eos", e->info.name), &e->info.schema}}, {"eos"}, m_out)[0];
      mats_out[name] = m_out;
      if (c.problems.size() == before) {
        try {
          spec.eos_instance = loader.registry().create<sdk::Eos>(spec.eos.name, spec.eos.params);
        } catch (const sdk::InputError& err) {
          c.error(m, path, path + ": " + err.what());
        }
      }
      s.materials.push_back(std::move(spec));
    }
    if (mats.IsDefined()) out["materials"] = mats_out;
  }

  // Bodies: the core keys plus the chosen placer's parameters inline.
  {
    const YAML::Node bodies = root["bodies"];
    YAML::Node bodies_out(YAML::NodeType::Map);
    if (!bodies.IsDefined() || bodies.IsNull())
      c.problems.add({display_name, 1, 1, {}}, "missing required section 'bodies' (at least one body: radius, placer, nodes_across or count)");
    else if (!bodies.IsMap())
      c.error(bodies, "bodies", "bodies: expected a map of body names to their settings");
    const auto& body_schema = section("bodies.NAME").schema;
    // The impactor of an impact block may leave its resolution to the node-mass match.
    const YAML::Node impact = root["impact"];
    const std::string impactor_name =
        impact.IsMap() && impact["impactor"].IsScalar() ? impact["impactor"].Scalar() : std::string{};
    const std::string impact_target_name =
        impact.IsMap() && impact["target"].IsScalar() ? impact["target"].Scalar() : std::string{};
    const YAML::Node phys = root["physics"];
    const bool hydro_scene = phys.IsMap() && phys["hydro"].IsDefined() && !phys["hydro"].IsNull();
    const bool gravity_scene = phys.IsMap() && phys["gravity"].IsDefined() && !phys["gravity"].IsNull();
    for (const auto& name : map_keys(bodies)) {
      const std::string path = "bodies." + name;
      const YAML::Node b = bodies[name];
      // Given in the file (even with a bad value, already reported), not only defaulted.
      auto in_file = [&](const char* key) { return b.IsMap() && b[key].IsDefined() && !b[key].IsNull(); };
      YAML::Node b_out(YAML::NodeType::Map);
      std::vector<SchemaPart> parts{{"bodies.NAME", &body_schema}};
      const YAML::Node placer = b.IsMap() ? b["placer"] : YAML::Node();
      const RegistryEntry* pe = nullptr;
      if (placer.IsDefined() && placer.IsScalar()) {
        pe = find_component(c, loader, placer, path + ".placer", "placer", placer.Scalar());
        if (pe) parts.push_back({qualified("placer", pe->info.name), &pe->info.schema});
      }
      // Without a known placer its keys cannot be checked; report only the core's problems.
      auto p = resolve_map(c, b, path, parts, {}, b_out, pe != nullptr || !placer.IsDefined());
      BodySpec body;
      body.name = name;
      body.shape = p[0].string("shape") == "box" ? sdk::BodyShape::box : sdk::BodyShape::sphere;
      body.radius = p[0].has("radius") ? p[0].real("radius") : 0.0;
      if (p[0].has("size")) body.size = p[0].vec3("size");
      if (b.IsMap()) {
        if (p[0].has("size"))
          for (int k = 0; k < 3; ++k)
            if (!(body.size[k] > 0))
              c.error(b["size"], path + ".size", path + ".size: every edge must be > 0, got " + format_real(body.size[k]) +
                                                     " m for edge " + "xyz"[k]);
      }
      // The radial density profile (spheres only; radial_profile.hpp).
      if (p[0].has("profile")) body.profile = parse_profile_kind(p[0].string("profile"));
      if (p[0].has("profile_exponent")) body.profile_exponent = p[0].real("profile_exponent");
      if (p[0].has("scale_radius")) body.scale_radius = p[0].real("scale_radius");
      if (b.IsMap()) {
        auto given = [&](const char* key) { return b[key].IsDefined() && !b[key].IsNull(); };
        const std::string profile{profile_name(body.profile)};
        if (body.shape == sdk::BodyShape::box && body.profile != ProfileKind::uniform)
          c.error(b["profile"], path + ".profile", path + ".profile: a box body is uniform; `profile: " + profile +
                                                       "` needs a sphere (`shape: sphere` with `radius`)");
        if (body.profile == ProfileKind::power_law && !given("profile_exponent"))
          b_out["profile_exponent"] = format_real(body.profile_exponent);  // resolved.yaml: every default explicit
      }
      body.position = p[0].vec3("position");
      body.velocity = p[0].vec3("velocity");
      body.internal_energy = p[0].real("internal_energy");
      body.cold = p[0].string("internal_energy_profile") == "cold";
      if (body.cold && in_file("internal_energy") && body.internal_energy != 0.0)
        c.error(b["internal_energy"], path + ".internal_energy",
                path + ".internal_energy: `internal_energy_profile: cold` starts every node at u = 0; remove "
                       "internal_energy or use internal_energy_profile: constant");
      if (body.cold) body.internal_energy = 0.0;
      body.relax = p[0].real("relax");
      body.relax_damping = p[0].real("relax_damping");
      body.relax_sound_clock = p[0].string("relax_clock") == "sound-crossing";
      if (body.relax > 0 && body.relax_sound_clock && !p[0].has("material"))
        c.error(b["relax_clock"], path + ".relax_clock",
                path + ".relax_clock: a sound-crossing time needs the body's material (its sound speed); use relax_clock: gravity");
      if (body.relax > 0 && !gravity_scene && !hydro_scene)
        c.error(b["relax"], path + ".relax", path + ".relax: nothing moves a body without physics.gravity or physics.hydro; set relax: 0");
      body.blast_energy = p[0].real("blast_energy");
      body.blast_radius = p[0].has("blast_radius") ? p[0].real("blast_radius") : 0.0;
      if (b.IsMap() && hydro_scene && !p[0].has("material"))
        c.error(b, path, path + ": a scene with physics.hydro needs a 'material' for every body (its equation of state)");
      if (b.IsMap() && !hydro_scene && body.blast_energy > 0)
        c.error(b["blast_energy"], path + ".blast_energy", path + ".blast_energy: a blast heats the gas, so it needs physics.hydro");
      body.seed = static_cast<std::uint64_t>(p[0].integer("seed"));
      body.nodes_across = p[0].has("nodes_across") ? p[0].integer("nodes_across") : 0;
      body.count = p[0].has("count") ? p[0].integer("count") : 0;
      if (b.IsMap()) {
        const bool across = b["nodes_across"].IsDefined() && !b["nodes_across"].IsNull(),
                   count = b["count"].IsDefined() && !b["count"].IsNull();
        if (!across && !count && name != impactor_name)
          c.error(b, path, path + ": give exactly one of 'nodes_across' and 'count' (neither is set" +
                               (impactor_name.empty() ? std::string{} : "; only the impact's impactor may leave it to the node-mass match") + ")");
      }
      if (pe) body.placer = {"placer", pe->info.name, p[1]};
      if (p[0].has("material")) {
        const std::string mat = p[0].string("material");
        for (std::size_t i = 0; i < s.materials.size(); ++i)
          if (s.materials[i].name == mat) body.material = static_cast<int>(i);
        // A declared material that has errors of its own was reported where it is defined.
        if (body.material < 0 &&
            std::find(material_names.begin(), material_names.end(), mat) == material_names.end()) {
          const std::string msg = path + ".material: " +
                                  unknown_name("material", mat, material_names, "the scenario defines no materials");
          c.error(b["material"], path + ".material", msg);
        }
      }
      body.hydrostatic = parse_hydrostatic(p[0].string("hydrostatic"));
      if (body.hydrostatic != HydrostaticMethod::none && b.IsMap()) {
        const std::string hpath = path + ".hydrostatic";
        const YAML::Node at = b["hydrostatic"];
        const MaterialSpec* mat = body.material >= 0 ? &s.materials[body.material] : nullptr;
        if (body.shape != sdk::BodyShape::sphere)
          c.error(at, hpath, hpath + ": only a sphere can be hydrostatic (this body is a box)");
        else if (in_file("density"))
          c.error(b["density"], path + ".density", path + ".density: a hydrostatic body's density follows from its "
                                                          "equation of state; remove `density` (or set hydrostatic: none)");
        else if (in_file("profile") && body.profile != ProfileKind::uniform)
          c.error(b["profile"], path + ".profile", path + ".profile: give either `profile` or `hydrostatic`, not both "
                                                          "(the hydrostatic structure is the profile)");
        else if (!p[0].has("material"))
          c.error(at, hpath, hpath + ": hydrostatic equilibrium needs the body's material (its equation of state)");
        else if (!gravity_scene)
          c.error(at, hpath, hpath + ": hydrostatic equilibrium balances self-gravity; add physics.gravity or set hydrostatic: none");
        else if (mat && mat->eos_instance) {
          HydrostaticRequest req;
          req.radius = body.radius;
          req.eos = mat->eos_instance.get();
          req.internal_energy = body.internal_energy;
          req.method = body.hydrostatic;
          try {
            auto st = std::make_shared<const HydrostaticProfile>(hydrostatic_profile(req));
            body.table = std::make_shared<const DensityProfile>(DensityProfile::tabulated(st->r, st->density, st->enclosed_mass));
            body.structure = std::move(st);
            body.profile = ProfileKind::tabulated;
            body.density = body.table->mean_density();
          } catch (const std::runtime_error& err) {
            c.error(at, hpath, hpath + ": " + err.what());
          }
        }
      }
      if (body.hydrostatic != HydrostaticMethod::none) {
        // The density is the structure's (resolved.yaml leaves it out, so that it loads back).
      } else if (p[0].has("density")) {
        body.density = p[0].real("density");
      } else if (body.material >= 0 && s.materials[body.material].eos_instance) {
        body.density = s.materials[body.material].eos_instance->reference_density();
        b_out["density"] = format_real(body.density);
      } else if (!p[0].has("material") && b.IsMap()) {
        c.error(b, path, path + ": a body without a material needs a 'density'");
      }
      // The impact block sets its bodies' positions and velocities: resolved.yaml leaves them
      // out, so that it loads back.
      if (name == impactor_name || name == impact_target_name) {
        b_out.remove("position");
        b_out.remove("velocity");
      }
      bodies_out[name] = b_out;
      s.bodies.push_back(std::move(body));
    }
    out["bodies"] = bodies_out;
  }

  // Impact: places the impactor touching the target and moves the system to its frame.
  if (const YAML::Node im = root["impact"]; im.IsDefined() && !im.IsNull()) {
    YAML::Node im_out(YAML::NodeType::Map);
    const std::size_t before = c.problems.size();
    auto p = resolve_map(c, im, "impact", {{"impact", &section("impact").schema}}, {}, im_out)[0];
    ImpactSpec spec;
    spec.where = c.where(im, "impact");
    const YAML::Node bodies = root["bodies"];
    std::vector<std::string> names;
    for (const auto& b : s.bodies) names.push_back(b.name);
    auto body_index = [&](const char* key) {
      if (!p.has(key)) return -1;
      const std::string name = p.string(key);
      for (std::size_t i = 0; i < s.bodies.size(); ++i)
        if (s.bodies[i].name == name) return static_cast<int>(i);
      c.error(im[key], std::string("impact.") + key,
              std::string("impact.") + key + ": " + unknown_name("body", name, names, "the scenario defines no bodies"));
      return -1;
    };
    spec.target = body_index("target");
    spec.impactor = body_index("impactor");
    if (spec.target >= 0 && spec.target == spec.impactor)
      c.error(im["impactor"], "impact.impactor", "impact.impactor: the impactor must be another body than the target");
    for (const int i : {spec.target, spec.impactor}) {
      if (i < 0) continue;
      const BodySpec& b = s.bodies[i];
      const YAML::Node bn = bodies[b.name];
      for (const char* key : {"position", "velocity"})
        if (bn.IsMap() && bn[key].IsDefined() && !bn[key].IsNull())
          c.error(bn[key], "bodies." + b.name + "." + key,
                  "bodies." + b.name + "." + key + ": set by the impact block (impact.target and impact.impactor are "
                  "placed from speed and angle); remove it");
      if (b.shape != sdk::BodyShape::sphere)
        c.error(im[i == spec.target ? "target" : "impactor"], "impact", "impact: bodies." + b.name + " is a box; an impact places spheres");
    }
    if (spec.impactor >= 0)
      spec.match_node_mass = s.bodies[spec.impactor].count == 0 && s.bodies[spec.impactor].nodes_across == 0;
    spec.speed = p.has("speed") ? p.real("speed") : 0.0;
    spec.angle = p.real("angle");
    spec.offset_angle = p.real("offset_angle");
    spec.separation = p.real("separation");
    spec.node_mass_ratio_limit = p.real("node_mass_ratio_limit");
    spec.centre_of_momentum = p.string("frame") == "centre-of-momentum";
    if (c.problems.size() == before && spec.target >= 0 && spec.impactor >= 0) {
      // The line of centres at contact: angle `angle` from the approach direction (+x, the
      // impactor moving along -x) in the x-y plane, tilted out of it by `offset_angle`, so the
      // impact parameter is d sin(angle) for a zero offset.
      BodySpec& t = s.bodies[spec.target];
      BodySpec& m = s.bodies[spec.impactor];
      const double d = t.radius + m.radius + spec.separation;
      const double a = spec.angle, o = spec.offset_angle;
      const Eigen::Vector3d direction(std::cos(a) * std::cos(o), std::sin(a) * std::cos(o), std::sin(o));
      t.position.setZero();
      t.velocity.setZero();
      m.position = d * direction;
      m.velocity = Eigen::Vector3d(-spec.speed, 0.0, 0.0);
      if (spec.centre_of_momentum) {
        double mass = 0;
        Eigen::Vector3d com = Eigen::Vector3d::Zero(), p_tot = Eigen::Vector3d::Zero();
        for (const auto& b : s.bodies) {
          mass += b.mass();
          com += b.mass() * b.position;
          p_tot += b.mass() * b.velocity;
        }
        if (mass > 0)
          for (auto& b : s.bodies) {
            b.position -= com / mass;
            b.velocity -= p_tot / mass;
          }
      }
      s.impact = spec;
    }
    out["impact"] = im_out;
  }

  // Scene units from the target (the impact's target, else the most massive body): t_grav =
  // (G rho)^-1/2 (seed A1), and the free-fall time of a uniform sphere, t_ff =
  // sqrt(3 pi / (32 G rho)). "3 t_grav" in run.end_time is then the seed's "a few gravity times".
  if (s.impact && s.bodies[s.impact->target].density > 0 && s.bodies[s.impact->target].volume() > 0)
    s.reference_body = s.impact->target;
  else
    for (std::size_t i = 0; i < s.bodies.size(); ++i)
      if (s.bodies[i].density > 0 && s.bodies[i].volume() > 0 &&
          (s.reference_body < 0 || s.bodies[i].mass() > s.bodies[s.reference_body].mass()))
        s.reference_body = static_cast<int>(i);
  if (s.reference_body >= 0) {
    const double rho = s.bodies[s.reference_body].density;
    s.scene_units["t_grav"] = {1.0 / std::sqrt(sdk::constants::G * rho), sdk::dim::time};
    s.scene_units["t_ff"] = {std::sqrt(3.0 * sdk::constants::pi / (32.0 * sdk::constants::G * rho)), sdk::dim::time};
  } else if (!c.problems.empty()) {
    // The bodies have errors, already reported: define the scene units anyway so that times
    // written in them do not add "unknown unit" errors. Nothing runs, so the values are unused.
    s.scene_units["t_grav"] = {1.0, sdk::dim::time};
    s.scene_units["t_ff"] = {1.0, sdk::dim::time};
  }
  c.units = &s.scene_units;

  // Physics: each entry selects a solver by `solver`, its parameters inline.
  {
    const YAML::Node phys = root["physics"];
    const std::size_t physics_errors_before = c.problems.size();
    YAML::Node phys_out(YAML::NodeType::Map);
    const std::vector<std::string> kinds{"gravity", "hydro"};
    resolve_map(c, phys, "physics", {}, kinds, phys_out);
    for (const auto& kind : kinds) {
      const YAML::Node n = phys.IsMap() ? phys[kind] : YAML::Node();
      if (!n.IsDefined() || n.IsNull()) continue;
      const std::string path = "physics." + kind;
      const YAML::Node solver = n.IsMap() ? n["solver"] : YAML::Node();
      if (!solver.IsDefined() || !solver.IsScalar()) {
        c.error(n, path, "missing required key 'solver' in " + path + " (known: " + join(loader.known_names(kind)) + ")");
        continue;
      }
      const RegistryEntry* e = find_component(c, loader, solver, path + ".solver", kind, solver.Scalar());
      if (!e) continue;
      YAML::Node k_out(YAML::NodeType::Map);
      k_out["solver"] = solver.Scalar();
      std::vector<SchemaPart> parts;
      parts.push_back({path, &section(path).schema});
      parts.push_back({qualified(kind, e->info.name), &e->info.schema});
      auto p = resolve_map(c, n, path, parts, {"solver"}, k_out);
      if (kind == "hydro") s.hydro_kernel = p[0].string("kernel");
      if (kind == "gravity") s.gravity_softening_kernel = p[0].string("softening_kernel");
      ComponentChoice choice{kind, e->info.name, p.back()};
      if (kind == "gravity" && s.domain.any_periodic())
        c.error(solver, path + ".solver", path + ".solver: self-gravity in a periodic domain is not supported (no Ewald sums); "
                                                   "remove physics.gravity or set domain.periodic: none");
      (kind == "gravity" ? s.gravity : s.hydro) = choice;
      phys_out[kind] = k_out;
    }
    out["physics"] = phys_out;
    // A solver may refuse a softening law (the octree needs compact support): ask it now, so
    // the error points at the key. Only for a section without other errors.
    if (s.gravity && c.problems.size() == physics_errors_before) {
      const YAML::Node g = phys["gravity"];
      const YAML::Node at = g["softening_kernel"].IsDefined() ? g["softening_kernel"] : g["solver"];
      try {
        auto solver = loader.registry().create<sdk::Gravity>(s.gravity->name, s.gravity->params);
        sdk::GravityBindings bind;
        const std::string law = s.softening_law();
        if (law != "plummer" && loader.ensure("kernel", law))
          bind.softening_kernel = loader.registry().create<sdk::Kernel>(law, sdk::Parameters{})->table();
        solver->bind(bind);
      } catch (const sdk::InputError& err) {
        c.error(at, "physics.gravity.softening_kernel", std::string("physics.gravity: ") + err.what());
      }
    }
  }

  // Timestep: the core keys, and one entry per criterion keyed by its name.
  {
    const YAML::Node ts = root["timestep"];
    YAML::Node ts_out(YAML::NodeType::Map);
    const auto& schema = section("timestep").schema;
    std::vector<std::string> criteria;
    for (const auto& key : map_keys(ts))
      if (!schema.find(key)) criteria.push_back(key);
    // Walk the keys ourselves: an unknown key here is an unknown criterion.
    s.timestep = resolve_map(c, ts, "timestep", {{"timestep", &schema}}, criteria, ts_out, false)[0];
    for (const auto& name : criteria) {
      const std::string path = "timestep." + name;
      const RegistryEntry* e = find_component(c, loader, ts[name].IsNull() ? ts : ts[name], path, "timestep", name);
      if (!e) continue;
      YAML::Node k_out(YAML::NodeType::Map);
      s.timestep_criteria.push_back(
          {"timestep", name, resolve_map(c, ts[name], path, {{qualified("timestep", name), &e->info.schema}}, {}, k_out)[0]});
      ts_out[name] = k_out;
    }
    out["timestep"] = ts_out;
  }

  // Run and output.
  {
    YAML::Node run_out(YAML::NodeType::Map), out_out(YAML::NodeType::Map);
    const YAML::Node run = root["run"];
    if (!run.IsDefined())
      c.problems.add({display_name, 1, 1, {}}, "missing required section 'run' (run: {end_time: ...})");
    s.run = resolve_map(c, run.IsDefined() ? run : YAML::Node(YAML::NodeType::Map), "run", {{"run", &section("run").schema}}, {}, run_out)[0];
    s.output = resolve_map(c, root["output"], "output", {{"output", &section("output").schema}}, {}, out_out)[0];
    if (s.output.string("directory").empty()) {
      const std::string stem = fs::path(display_name).stem().string();
      s.output.set("directory", std::string("output/") + (stem.empty() ? "run" : stem));
      out_out["directory"] = s.output.string("directory");
    }
    out["run"] = run_out;
    out["output"] = out_out;
  }

  // Analysis passes, keyed by name, each with a cadence.
  {
    const YAML::Node an = root["analysis"];
    YAML::Node an_out(YAML::NodeType::Map);
    if (an.IsDefined() && !an.IsNull() && !an.IsMap())
      c.error(an, "analysis", "analysis: expected a map of analysis pass names to their settings");
    for (const auto& name : map_keys(an)) {
      const std::string path = "analysis." + name;
      const RegistryEntry* e = find_component(c, loader, an[name].IsNull() ? an : an[name], path, "analysis", name);
      if (!e) continue;
      YAML::Node a_out(YAML::NodeType::Map);
      auto p = resolve_map(c, an[name], path,
                           {{"analysis.NAME", &section("analysis.NAME").schema}, {qualified("analysis", name), &e->info.schema}},
                           {}, a_out);
      AnalysisSpec a;
      a.pass = {"analysis", name, p[1]};
      a.at = p[0].string("at");
      a.every_steps = p[0].integer("every_steps");
      a.every_time = p[0].has("every_time") ? p[0].real("every_time") : 0.0;
      a.stop_when_steady = p[0].string("stop_when_steady");
      a.steady_tolerance = p[0].real("steady_tolerance");
      if (!a.stop_when_steady.empty()) {
        const YAML::Node key = an[name].IsMap() && an[name]["stop_when_steady"] ? an[name]["stop_when_steady"] : an[name];
        a.where = c.where(key, path + ".stop_when_steady");
        if (a.every_time <= 0 && a.every_steps <= 0)
          c.error(key, path + ".stop_when_steady",
                  path + ".stop_when_steady needs the pass on a cadence: set " + path + ".every_time (such as 0.1 t_grav) or " +
                      path + ".every_steps");
        if (!p[0].has("steady_over"))
          c.error(key, path + ".stop_when_steady",
                  path + ".stop_when_steady needs " + path + ".steady_over, the interval over which the value must be steady (such as 0.5 t_grav)");
        else
          a.steady_over = p[0].real("steady_over");
      }
      s.analyses.push_back(std::move(a));
      an_out[name] = a_out;
    }
    out["analysis"] = an_out;
  }

  if (!c.problems.empty()) throw ScenarioError(c.problems);

  YAML::Emitter em;
  em << out;
  s.resolved_yaml = std::string("# Resolved by ejecta " EJECTA_VERSION_STRING ": every default explicit, values in SI units.\n") +
                    em.c_str() + "\n";
  return s;
}
}  // namespace

}  // namespace ejecta::core
