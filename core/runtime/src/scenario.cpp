// Scenario loading: walk the *input* keys (so typos are caught), check each value against the
// declared parameter, gather every problem, then build resolved.yaml with all defaults explicit.
#include "ejecta/core/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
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
#include "ejecta/core/scenario_validation.hpp"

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

Scenario load_scenario_text_checked(const std::string& text, const std::string& display_name,
                                    const ScenarioOptions& options, PluginLoader& loader,
                                    const BodyDensities* densities);

}  // namespace

// yaml-cpp throws from conversions the validation does not expect of valid YAML (a key that is a
// list, `? [a, b]`, found by the fuzzer): reported like any other problem, at the node's place.
Scenario load_scenario_text(const std::string& text, const std::string& display_name,
                            const ScenarioOptions& options, PluginLoader& loader, const BodyDensities* densities) {
  try {
    return load_scenario_text_checked(text, display_name, options, loader, densities);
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

// Reads a scenario section by section: each method validates one section of the input against
// its schemas and resolves it into the Scenario and into resolved.yaml (`out_`). Nothing here
// creates a component or solves anything; with `densities` (the initial-conditions stage's
// second reading) the bodies' densities, and so the scene units, are known.
class ScenarioReader {
 public:
  ScenarioReader(Ctx& c, const YAML::Node& root, PluginLoader& loader, const BodyDensities* densities)
      : c_(c), root_(root), loader_(loader), densities_(densities), out_(YAML::NodeType::Map) {
    const YAML::Node impact = root_["impact"], phys = root_["physics"];
    if (impact.IsMap() && impact["impactor"].IsScalar()) impactor_name_ = impact["impactor"].Scalar();
    if (impact.IsMap() && impact["target"].IsScalar()) impact_target_name_ = impact["target"].Scalar();
    hydro_scene_ = phys.IsMap() && phys["hydro"].IsDefined() && !phys["hydro"].IsNull();
    gravity_scene_ = phys.IsMap() && phys["gravity"].IsDefined() && !phys["gravity"].IsNull();
  }

  Scenario read() {
    s_.source = c_.file;
    top_level();
    domain();
    materials();
    bodies();
    impact();
    scene_units();
    physics();
    timestep();
    run_and_output();
    analyses();
    return std::move(s_);
  }
  const YAML::Node& resolved() const { return out_; }

 private:
  // Given in the file (even with a bad value, already reported), not only defaulted.
  static bool given(const YAML::Node& map, const char* key) {
    return map.IsMap() && map[key].IsDefined() && !map[key].IsNull();
  }

  void top_level();
  void domain();
  void materials();
  void bodies();
  void body(const std::string& name);
  void body_shape(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body);
  void body_profile(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body,
                    YAML::Node& b_out);
  void body_state(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body);
  void body_resolution(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body);
  void body_material(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body);
  void body_density(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body,
                    YAML::Node& b_out);
  void impact();
  void scene_units();
  void physics();
  void timestep();
  void run_and_output();
  void analyses();
  void analysis(const std::string& name, YAML::Node& an_out);

  Ctx& c_;
  YAML::Node root_;
  PluginLoader& loader_;
  const BodyDensities* densities_;
  YAML::Node out_;
  Scenario s_;
  std::vector<std::string> material_names_;  // every material the file declares, valid or not
  std::string impactor_name_, impact_target_name_;
  bool hydro_scene_ = false, gravity_scene_ = false;
};

// Top level: the core keys plus the sections.
void ScenarioReader::top_level() {
  const std::vector<std::string> sections{"domain", "materials", "bodies", "impact", "physics", "timestep", "run", "output", "analysis"};
  YAML::Node top_out(YAML::NodeType::Map);
  auto p = resolve_map(c_, root_, "", {{"(top level)", &section("(top level)").schema}}, sections, top_out);
  s_.schema_version = static_cast<int>(p[0].has("schema_version") ? p[0].integer("schema_version") : 1);
  s_.plugin_paths = p[0].string_list("plugin_paths");
  out_["schema_version"] = top_out["schema_version"];
  out_["plugin_paths"] = use_plugin_paths(c_, root_, s_.plugin_paths, c_.file, loader_);
}

// Domain: open space, or a box periodic along some axes.
void ScenarioReader::domain() {
  YAML::Node d_out(YAML::NodeType::Map);
  const YAML::Node dom = root_["domain"];
  auto p = resolve_map(c_, dom, "domain", {{"domain", &section("domain").schema}}, {}, d_out)[0];
  const std::string axes = p.string("periodic");
  if (axes != "none") {
    const bool has_lo = p.has("lower"), has_hi = p.has("upper");
    if (!has_lo || !has_hi)
      c_.error(dom, "domain", std::string("domain: a periodic box needs ") + (!has_lo ? "'lower'" : "") +
                                  (!has_lo && !has_hi ? " and " : "") + (!has_hi ? "'upper'" : "") +
                                  " (its corners, e.g. lower: [-1 m, -0.05 m, -0.05 m], upper: [1 m, 0.05 m, 0.05 m])");
    else {
      const Eigen::Vector3d lo = p.vec3("lower"), hi = p.vec3("upper");
      for (int k = 0; k < 3; ++k) {
        s_.domain.periodic[k] = axes.find("xyz"[k]) != std::string::npos;
        s_.domain.lower[k] = lo[k];
        s_.domain.upper[k] = hi[k];
        if (s_.domain.periodic[k] && !(hi[k] > lo[k]))
          c_.error(dom["upper"], "domain.upper", std::string("domain.upper: along ") + "xyz"[k] + " the box must have upper > lower, got " +
                                                    format_real(lo[k]) + " m to " + format_real(hi[k]) + " m");
      }
    }
  }
  if (dom.IsDefined()) out_["domain"] = d_out;
}

// Materials: an EOS chosen by `eos`, its parameters inline. The EOS is created by the
// initial-conditions stage (its constructor's refusals are located at the material there).
void ScenarioReader::materials() {
  const YAML::Node mats = root_["materials"];
  material_names_ = map_keys(mats);
  YAML::Node mats_out(YAML::NodeType::Map);
  if (mats.IsDefined() && !mats.IsNull() && !mats.IsMap())
    c_.error(mats, "materials", "materials: expected a map of material names to {eos: NAME, ...}");
  for (const auto& name : map_keys(mats)) {
    const std::string path = "materials." + name;
    const YAML::Node m = mats[name];
    MaterialSpec spec;
    spec.name = name;
    spec.where = c_.where(m, path);
    YAML::Node m_out(YAML::NodeType::Map);
    const YAML::Node eos = m.IsMap() ? m["eos"] : YAML::Node();
    if (!eos.IsDefined() || !eos.IsScalar()) {
      c_.error(m, path, "missing required key 'eos' in " + path + " (the equation of state: `ejecta plugins` lists them)");
      continue;
    }
    spec.eos = {"eos", eos.Scalar(), {}};
    m_out["eos"] = eos.Scalar();
    const RegistryEntry* e = find_component(c_, loader_, eos, path + ".eos", "eos", eos.Scalar());
    if (!e) continue;
    spec.eos.params = resolve_map(c_, m, path, {{qualified("eos", e->info.name), &e->info.schema}}, {"eos"}, m_out)[0];
    mats_out[name] = m_out;
    s_.materials.push_back(std::move(spec));
  }
  if (mats.IsDefined()) out_["materials"] = mats_out;
}

// Bodies: the core keys plus the chosen placer's parameters inline.
void ScenarioReader::bodies() {
  const YAML::Node bodies = root_["bodies"];
  if (!bodies.IsDefined() || bodies.IsNull())
    c_.problems.add({c_.file, 1, 1, {}}, "missing required section 'bodies' (at least one body: radius, placer, nodes_across or count)");
  else if (!bodies.IsMap())
    c_.error(bodies, "bodies", "bodies: expected a map of body names to their settings");
  out_["bodies"] = YAML::Node(YAML::NodeType::Map);
  for (const auto& name : map_keys(bodies)) body(name);
}

void ScenarioReader::body(const std::string& name) {
  const std::string path = "bodies." + name;
  const YAML::Node b = root_["bodies"][name];
  YAML::Node b_out(YAML::NodeType::Map);
  std::vector<SchemaPart> parts{{"bodies.NAME", &section("bodies.NAME").schema}};
  const YAML::Node placer = b.IsMap() ? b["placer"] : YAML::Node();
  const RegistryEntry* pe = nullptr;
  if (placer.IsDefined() && placer.IsScalar()) {
    pe = find_component(c_, loader_, placer, path + ".placer", "placer", placer.Scalar());
    if (pe) parts.push_back({qualified("placer", pe->info.name), &pe->info.schema});
  }
  // Without a known placer its keys cannot be checked; report only the core's problems.
  auto p = resolve_map(c_, b, path, parts, {}, b_out, pe != nullptr || !placer.IsDefined());
  BodySpec body;
  body.name = name;
  body.where = c_.where(b, path);
  body_shape(b, p[0], path, body);
  body_profile(b, p[0], path, body, b_out);
  body_state(b, p[0], path, body);
  body_resolution(b, p[0], path, body);
  if (pe) body.placer = {"placer", pe->info.name, p[1]};
  body_material(b, p[0], path, body);
  body_density(b, p[0], path, body, b_out);
  // The impact block sets its bodies' positions and velocities: resolved.yaml leaves them
  // out, so that it loads back.
  if (name == impactor_name_ || name == impact_target_name_) {
    b_out.remove("position");
    b_out.remove("velocity");
  }
  out_["bodies"][name] = b_out;
  s_.bodies.push_back(std::move(body));
}

// A sphere has a radius, a box its edge lengths.
void ScenarioReader::body_shape(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body) {
  body.shape = p.string("shape") == "box" ? sdk::BodyShape::box : sdk::BodyShape::sphere;
  body.radius = p.has("radius") ? p.real("radius") : 0.0;
  if (p.has("size")) body.size = p.vec3("size");
  // Which of radius and size goes with which shape is a declared rule (scenario_schema.cpp).
  if (!b.IsMap()) return;
  if (p.has("size"))
    for (int k = 0; k < 3; ++k)
      if (!(body.size[k] > 0))
        c_.error(b["size"], path + ".size", path + ".size: every edge must be > 0, got " + format_real(body.size[k]) +
                                                " m for edge " + "xyz"[k]);
}

// The radial density profile (spheres only; radial_profile.hpp).
void ScenarioReader::body_profile(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body,
                                  YAML::Node& b_out) {
  if (p.has("profile")) body.profile = parse_profile_kind(p.string("profile"));
  if (p.has("profile_exponent")) body.profile_exponent = p.real("profile_exponent");
  if (p.has("scale_radius")) body.scale_radius = p.real("scale_radius");
  if (!b.IsMap()) return;
  // profile_exponent and scale_radius with their profiles are declared rules (scenario_schema.cpp).
  const std::string profile{profile_name(body.profile)};
  if (body.shape == sdk::BodyShape::box && body.profile != ProfileKind::uniform)
    c_.error(b["profile"], path + ".profile", path + ".profile: a box body is uniform; `profile: " + profile +
                                                  "` needs a sphere (`shape: sphere` with `radius`)");
  if (body.profile == ProfileKind::power_law && !given(b, "profile_exponent"))
    b_out["profile_exponent"] = format_real(body.profile_exponent);  // resolved.yaml: every default explicit
}

// Where the body starts and what it carries: motion, internal energy, settling, a blast.
void ScenarioReader::body_state(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body) {
  body.position = p.vec3("position");
  body.velocity = p.vec3("velocity");
  body.internal_energy = p.real("internal_energy");
  body.cold = p.string("internal_energy_profile") == "cold";
  if (body.cold && given(b, "internal_energy") && body.internal_energy != 0.0)
    c_.error(b["internal_energy"], path + ".internal_energy",
             path + ".internal_energy: `internal_energy_profile: cold` starts every node at u = 0; remove "
                    "internal_energy or use internal_energy_profile: constant");
  if (body.cold) body.internal_energy = 0.0;
  body.relax = p.real("relax");
  body.relax_damping = p.real("relax_damping");
  body.relax_sound_clock = p.string("relax_clock") == "sound-crossing";
  if (body.relax > 0 && body.relax_sound_clock && !p.has("material"))
    c_.error(b["relax_clock"], path + ".relax_clock",
             path + ".relax_clock: a sound-crossing time needs the body's material (its sound speed); use relax_clock: gravity");
  if (body.relax > 0 && !gravity_scene_ && !hydro_scene_)
    c_.error(b["relax"], path + ".relax", path + ".relax: nothing moves a body without physics.gravity or physics.hydro; set relax: 0");
  body.blast_energy = p.real("blast_energy");
  body.blast_radius = p.has("blast_radius") ? p.real("blast_radius") : 0.0;
  if (b.IsMap() && hydro_scene_ && !p.has("material"))
    c_.error(b, path, path + ": a scene with physics.hydro needs a 'material' for every body (its equation of state)");
  if (b.IsMap() && !hydro_scene_ && body.blast_energy > 0)
    c_.error(b["blast_energy"], path + ".blast_energy", path + ".blast_energy: a blast heats the gas, so it needs physics.hydro");
  body.seed = static_cast<std::uint64_t>(p.integer("seed"));
}

// One of nodes_across and count; the impact's impactor may leave both to the node-mass match.
void ScenarioReader::body_resolution(const YAML::Node& b, const sdk::Parameters& p, const std::string& path,
                                     BodySpec& body) {
  body.nodes_across = p.has("nodes_across") ? p.integer("nodes_across") : 0;
  body.count = p.has("count") ? p.integer("count") : 0;
  if (!b.IsMap()) return;
  // Both given is a declared rule (at_most_one_of); neither depends on the impact section.
  const bool across = given(b, "nodes_across"), count = given(b, "count");
  if (!across && !count && body.name != impactor_name_)
    c_.error(b, path, path + ": give exactly one of 'nodes_across' and 'count' (neither is set" +
                          (impactor_name_.empty() ? std::string{} : "; only the impact's impactor may leave it to the node-mass match") + ")");
}

// The body's material by name, and what a hydrostatic body needs of the scene.
void ScenarioReader::body_material(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body) {
  if (p.has("material")) {
    const std::string mat = p.string("material");
    for (std::size_t i = 0; i < s_.materials.size(); ++i)
      if (s_.materials[i].name == mat) body.material = static_cast<int>(i);
    // A declared material that has errors of its own was reported where it is defined.
    if (body.material < 0 && std::find(material_names_.begin(), material_names_.end(), mat) == material_names_.end())
      c_.error(b["material"], path + ".material",
               path + ".material: " + unknown_name("material", mat, material_names_, "the scenario defines no materials"));
  }
  body.hydrostatic = parse_hydrostatic(p.string("hydrostatic"));
  if (body.hydrostatic == HydrostaticMethod::none || !b.IsMap()) return;
  const std::string hpath = path + ".hydrostatic";
  const YAML::Node at = b["hydrostatic"];
  body.hydrostatic_where = c_.where(at, hpath);
  if (body.shape != sdk::BodyShape::sphere)
    c_.error(at, hpath, hpath + ": only a sphere can be hydrostatic (this body is a box)");
  else if (given(b, "density"))
    c_.error(b["density"], path + ".density", path + ".density: a hydrostatic body's density follows from its "
                                                     "equation of state; remove `density` (or set hydrostatic: none)");
  else if (given(b, "profile") && body.profile != ProfileKind::uniform)
    c_.error(b["profile"], path + ".profile", path + ".profile: give either `profile` or `hydrostatic`, not both "
                                                     "(the hydrostatic structure is the profile)");
  else if (!p.has("material"))
    c_.error(at, hpath, hpath + ": hydrostatic equilibrium needs the body's material (its equation of state)");
  else if (!gravity_scene_)
    c_.error(at, hpath, hpath + ": hydrostatic equilibrium balances self-gravity; add physics.gravity or set hydrostatic: none");
}

// The mean density: given; or the hydrostatic structure's, or the material's reference density,
// both known only from the initial-conditions stage (`densities_` on the second reading).
void ScenarioReader::body_density(const YAML::Node& b, const sdk::Parameters& p, const std::string& path, BodySpec& body,
                                  YAML::Node& b_out) {
  const auto known = [&]() -> std::optional<double> {
    if (!densities_) return std::nullopt;
    const auto it = densities_->find(body.name);
    return it == densities_->end() ? std::nullopt : std::optional<double>(it->second);
  }();
  if (body.hydrostatic != HydrostaticMethod::none) {
    // The density is the structure's (resolved.yaml leaves it out, so that it loads back).
    if (known) {
      body.profile = ProfileKind::tabulated;
      body.density = *known;
    }
  } else if (p.has("density")) {
    body.density = p.real("density");
  } else if (body.material >= 0) {
    body.density_from_material = true;
    if (known) {
      body.density = *known;
      b_out["density"] = format_real(body.density);
    }
  } else if (!p.has("material") && b.IsMap()) {
    c_.error(b, path, path + ": a body without a material needs a 'density'");
  }
}

// Impact: which bodies collide, how fast and at what angle. The initial-conditions stage places
// them (touching, then the centre-of-momentum frame) once their masses are known.
void ScenarioReader::impact() {
  const YAML::Node im = root_["impact"];
  if (!im.IsDefined() || im.IsNull()) return;
  YAML::Node im_out(YAML::NodeType::Map);
  const std::size_t before = c_.problems.size();
  auto p = resolve_map(c_, im, "impact", {{"impact", &section("impact").schema}}, {}, im_out)[0];
  ImpactSpec spec;
  spec.where = c_.where(im, "impact");
  const YAML::Node bodies = root_["bodies"];
  std::vector<std::string> names;
  for (const auto& b : s_.bodies) names.push_back(b.name);
  auto body_index = [&](const char* key) {
    if (!p.has(key)) return -1;
    const std::string name = p.string(key);
    for (std::size_t i = 0; i < s_.bodies.size(); ++i)
      if (s_.bodies[i].name == name) return static_cast<int>(i);
    c_.error(im[key], std::string("impact.") + key,
             std::string("impact.") + key + ": " + unknown_name("body", name, names, "the scenario defines no bodies"));
    return -1;
  };
  spec.target = body_index("target");
  spec.impactor = body_index("impactor");
  if (spec.target >= 0 && spec.target == spec.impactor)
    c_.error(im["impactor"], "impact.impactor", "impact.impactor: the impactor must be another body than the target");
  for (const int i : {spec.target, spec.impactor}) {
    if (i < 0) continue;
    const BodySpec& b = s_.bodies[i];
    const YAML::Node bn = bodies[b.name];
    for (const char* key : {"position", "velocity"})
      if (given(bn, key))
        c_.error(bn[key], "bodies." + b.name + "." + key,
                 "bodies." + b.name + "." + key + ": set by the impact block (impact.target and impact.impactor are "
                 "placed from speed and angle); remove it");
    if (b.shape != sdk::BodyShape::sphere)
      c_.error(im[i == spec.target ? "target" : "impactor"], "impact", "impact: bodies." + b.name + " is a box; an impact places spheres");
  }
  if (spec.impactor >= 0)
    spec.match_node_mass = s_.bodies[spec.impactor].count == 0 && s_.bodies[spec.impactor].nodes_across == 0;
  spec.speed = p.has("speed") ? p.real("speed") : 0.0;
  spec.angle = p.real("angle");
  spec.offset_angle = p.real("offset_angle");
  spec.separation = p.real("separation");
  spec.node_mass_ratio_limit = p.real("node_mass_ratio_limit");
  spec.centre_of_momentum = p.string("frame") == "centre-of-momentum";
  if (c_.problems.size() == before && spec.target >= 0 && spec.impactor >= 0) s_.impact = spec;
  out_["impact"] = im_out;
}

// Scene units from the target (the impact's target, else the most massive body): t_grav =
// (G rho)^-1/2 (seed A1), and the free-fall time of a uniform sphere, t_ff =
// sqrt(3 pi / (32 G rho)). "3 t_grav" in run.end_time is then the seed's "a few gravity times".
// On the first reading a body whose density comes from its material is not known yet: the units
// are placeholders then, and values written in them are checked on the second reading.
void ScenarioReader::scene_units() {
  const bool pending = std::any_of(s_.bodies.begin(), s_.bodies.end(), [](const BodySpec& b) {
    return b.density <= 0 && (b.density_from_material || b.hydrostatic != HydrostaticMethod::none);
  });
  if (pending) {
    s_.scene_units["t_grav"] = {1.0, sdk::dim::time};
    s_.scene_units["t_ff"] = {1.0, sdk::dim::time};
    c_.units = &s_.scene_units;
    c_.provisional_units = true;
    return;
  }
  if (s_.impact && s_.bodies[s_.impact->target].density > 0 && s_.bodies[s_.impact->target].volume() > 0)
    s_.reference_body = s_.impact->target;
  else
    for (std::size_t i = 0; i < s_.bodies.size(); ++i)
      if (s_.bodies[i].density > 0 && s_.bodies[i].volume() > 0 &&
          (s_.reference_body < 0 || s_.bodies[i].mass() > s_.bodies[s_.reference_body].mass()))
        s_.reference_body = static_cast<int>(i);
  if (s_.reference_body >= 0) {
    const double rho = s_.bodies[s_.reference_body].density;
    s_.scene_units["t_grav"] = {1.0 / std::sqrt(sdk::constants::G * rho), sdk::dim::time};
    s_.scene_units["t_ff"] = {std::sqrt(3.0 * sdk::constants::pi / (32.0 * sdk::constants::G * rho)), sdk::dim::time};
  } else if (!c_.problems.empty()) {
    // The bodies have errors, already reported: define the scene units anyway so that times
    // written in them do not add "unknown unit" errors. Nothing runs, so the values are unused.
    s_.scene_units["t_grav"] = {1.0, sdk::dim::time};
    s_.scene_units["t_ff"] = {1.0, sdk::dim::time};
  }
  c_.units = &s_.scene_units;
}

// Physics: each entry selects a solver by `solver`, its parameters inline.
void ScenarioReader::physics() {
  const YAML::Node phys = root_["physics"];
  const std::size_t errors_before = c_.problems.size();
  YAML::Node phys_out(YAML::NodeType::Map);
  const std::vector<std::string> kinds{"gravity", "hydro"};
  resolve_map(c_, phys, "physics", {}, kinds, phys_out);
  for (const auto& kind : kinds) {
    const YAML::Node n = phys.IsMap() ? phys[kind] : YAML::Node();
    if (!n.IsDefined() || n.IsNull()) continue;
    const std::string path = "physics." + kind;
    const YAML::Node solver = n.IsMap() ? n["solver"] : YAML::Node();
    if (!solver.IsDefined() || !solver.IsScalar()) {
      c_.error(n, path, "missing required key 'solver' in " + path + " (known: " + join(loader_.known_names(kind)) + ")");
      continue;
    }
    const RegistryEntry* e = find_component(c_, loader_, solver, path + ".solver", kind, solver.Scalar());
    if (!e) continue;
    YAML::Node k_out(YAML::NodeType::Map);
    k_out["solver"] = solver.Scalar();
    auto p = resolve_map(c_, n, path, {{path, &section(path).schema}, {qualified(kind, e->info.name), &e->info.schema}},
                         {"solver"}, k_out);
    if (kind == "hydro") s_.hydro_kernel = p[0].string("kernel");
    if (kind == "gravity") s_.gravity_softening_kernel = p[0].string("softening_kernel");
    ComponentChoice choice{kind, e->info.name, p.back()};
    if (kind == "gravity" && s_.domain.any_periodic())
      c_.error(solver, path + ".solver", path + ".solver: self-gravity in a periodic domain is not supported (no Ewald sums); "
                                                  "remove physics.gravity or set domain.periodic: none");
    (kind == "gravity" ? s_.gravity : s_.hydro) = choice;
    phys_out[kind] = k_out;
  }
  out_["physics"] = phys_out;
  // A solver may refuse the softening law (the octree needs compact support): its declared scene
  // check says so now, so that the error points at the key. Only for a section without other
  // errors, and after the hydro entry (`auto` is the hydro kernel).
  if (s_.gravity && c_.problems.size() == errors_before) {
    const RegistryEntry& e = loader_.registry().require("gravity", s_.gravity->name);
    if (!e.info.check_scene) return;
    const YAML::Node g = phys["gravity"];
    const YAML::Node at = g["softening_kernel"].IsDefined() ? g["softening_kernel"] : g["solver"];
    try {
      e.info.check_scene(s_.gravity->params, sdk::SceneChoices{s_.softening_law()});
    } catch (const sdk::InputError& err) {
      c_.error(at, "physics.gravity.softening_kernel", std::string("physics.gravity: ") + err.what());
    }
  }
}

// Timestep: the core keys, and one entry per criterion keyed by its name.
void ScenarioReader::timestep() {
  const YAML::Node ts = root_["timestep"];
  YAML::Node ts_out(YAML::NodeType::Map);
  const auto& schema = section("timestep").schema;
  std::vector<std::string> criteria;
  for (const auto& key : map_keys(ts))
    if (!schema.find(key)) criteria.push_back(key);
  // Walk the keys ourselves: an unknown key here is an unknown criterion.
  s_.timestep = resolve_map(c_, ts, "timestep", {{"timestep", &schema}}, criteria, ts_out, false)[0];
  for (const auto& name : criteria) {
    const std::string path = "timestep." + name;
    const RegistryEntry* e = find_component(c_, loader_, ts[name].IsNull() ? ts : ts[name], path, "timestep", name);
    if (!e) continue;
    YAML::Node k_out(YAML::NodeType::Map);
    s_.timestep_criteria.push_back(
        {"timestep", name, resolve_map(c_, ts[name], path, {{qualified("timestep", name), &e->info.schema}}, {}, k_out)[0]});
    ts_out[name] = k_out;
  }
  out_["timestep"] = ts_out;
}

void ScenarioReader::run_and_output() {
  YAML::Node run_out(YAML::NodeType::Map), out_out(YAML::NodeType::Map);
  const YAML::Node run = root_["run"];
  if (!run.IsDefined()) c_.problems.add({c_.file, 1, 1, {}}, "missing required section 'run' (run: {end_time: ...})");
  s_.run = resolve_map(c_, run.IsDefined() ? run : YAML::Node(YAML::NodeType::Map), "run", {{"run", &section("run").schema}}, {},
                       run_out)[0];
  s_.output = resolve_map(c_, root_["output"], "output", {{"output", &section("output").schema}}, {}, out_out)[0];
  if (s_.output.string("directory").empty()) {
    const std::string stem = fs::path(c_.file).stem().string();
    s_.output.set("directory", std::string("output/") + (stem.empty() ? "run" : stem));
    out_out["directory"] = s_.output.string("directory");
  }
  out_["run"] = run_out;
  out_["output"] = out_out;
}

// Analysis passes, keyed by name, each with a cadence.
void ScenarioReader::analyses() {
  const YAML::Node an = root_["analysis"];
  YAML::Node an_out(YAML::NodeType::Map);
  if (an.IsDefined() && !an.IsNull() && !an.IsMap())
    c_.error(an, "analysis", "analysis: expected a map of analysis pass names to their settings");
  for (const auto& name : map_keys(an)) analysis(name, an_out);
  out_["analysis"] = an_out;
}

void ScenarioReader::analysis(const std::string& name, YAML::Node& an_out) {
  const YAML::Node an = root_["analysis"];
  const std::string path = "analysis." + name;
  const RegistryEntry* e = find_component(c_, loader_, an[name].IsNull() ? an : an[name], path, "analysis", name);
  if (!e) return;
  YAML::Node a_out(YAML::NodeType::Map);
  auto p = resolve_map(c_, an[name], path,
                       {{"analysis.NAME", &section("analysis.NAME").schema}, {qualified("analysis", name), &e->info.schema}}, {},
                       a_out);
  AnalysisSpec a;
  a.pass = {"analysis", name, p[1]};
  a.at = p[0].string("at");
  a.every_steps = p[0].integer("every_steps");
  a.every_time = p[0].has("every_time") ? p[0].real("every_time") : 0.0;
  a.stop_when_steady = p[0].string("stop_when_steady");
  a.steady_tolerance = p[0].real("steady_tolerance");
  if (!a.stop_when_steady.empty()) {
    const YAML::Node key = an[name].IsMap() && an[name]["stop_when_steady"] ? an[name]["stop_when_steady"] : an[name];
    a.where = c_.where(key, path + ".stop_when_steady");
    if (a.every_time <= 0 && a.every_steps <= 0)
      c_.error(key, path + ".stop_when_steady",
               path + ".stop_when_steady needs the pass on a cadence: set " + path + ".every_time (such as 0.1 t_grav) or " + path +
                   ".every_steps");
    if (!p[0].has("steady_over"))
      c_.error(key, path + ".stop_when_steady",
               path + ".stop_when_steady needs " + path +
                   ".steady_over, the interval over which the value must be steady (such as 0.5 t_grav)");
    else
      a.steady_over = p[0].real("steady_over");
  }
  s_.analyses.push_back(std::move(a));
  an_out[name] = a_out;
}

Scenario load_scenario_text_checked(const std::string& text, const std::string& display_name,
                                    const ScenarioOptions& options, PluginLoader& loader,
                                    const BodyDensities* densities) {
  Ctx c;
  const YAML::Node root =
      open_document(c, text, display_name, loader, options.overrides, "scenario", "schema_version, bodies, run, ...");
  ScenarioReader reader(c, root, loader, densities);
  Scenario s = reader.read();
  if (!c.problems.empty()) throw ScenarioError(c.problems);
  s.source_text = text;
  s.overrides = options.overrides;
  if (!c.provisional_units) {
    YAML::Emitter em;
    em << reader.resolved();
    s.resolved_yaml = std::string("# Resolved by ejecta " EJECTA_VERSION_STRING ": every default explicit, values in SI units.\n") +
                      em.c_str() + "\n";
  }
  return s;
}

}  // namespace

}  // namespace ejecta::core
