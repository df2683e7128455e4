// Loading a bombardment scenario (`ejecta mc`): the same validation as a simulation scenario
// (scenario_validation.hpp), against the sections declared in bombardment_sections().
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <fstream>
#include <sstream>

#include "ejecta/core/limits.hpp"
#include "ejecta/tools/bombardment.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/core/scenario_validation.hpp"

namespace ejecta::core {

namespace fs = std::filesystem;
using sdk::ParameterSchema;
namespace dim = sdk::dim;
using namespace detail;

namespace {

constexpr double kPi = sdk::constants::pi;

ParameterSchema distribution_schema(const sdk::Dimension& d, bool angle) {
  ParameterSchema p;
  const char* unit = angle ? "angle" : "speed";
  if (angle)
    p.choice("distribution", {"isotropic", "fixed", "uniform", "normal"},
             "isotropic: dP = sin(2 theta) d theta on [0, 90 deg], the angle distribution of isotropic impactors "
             "(Shoemaker 1962; 45 deg is the most likely); fixed: `value`; uniform: [min, max]; normal: `mean`, "
             "`sigma`, truncated to [min, max]")
        .def(std::string{"isotropic"});
  else
    p.choice("distribution", {"fixed", "uniform", "normal", "rayleigh"},
             "fixed: `value`; uniform: [min, max]; normal: `mean`, `sigma`, truncated to [min, max] (min defaults "
             "to 0); rayleigh: `sigma`, or `mean` (= sigma sqrt(pi/2))")
        .required();
  // Angles are from the line of centres: 0 (head-on) to 90 deg (grazing); speeds are >= 0.
  auto bounded = [&](sdk::ParamSpec& spec) -> sdk::ParamSpec& {
    spec.min(0.0);
    if (angle) spec.max(kPi / 2);
    return spec;
  };
  bounded(p.real("value", d, std::string("The ") + unit + " of `distribution: fixed`"));
  bounded(p.real("min", d, std::string("Smallest ") + unit + " (uniform; normal: truncation)"));
  bounded(p.real("max", d, std::string("Largest ") + unit + " (uniform; normal: truncation)"));
  bounded(p.real("mean", d, std::string("Mean ") + unit + " (normal, rayleigh)"));
  p.real("sigma", d, std::string("Standard deviation (normal) or scale (rayleigh) of the ") + unit).positive();
  return p;
}

}  // namespace

const std::vector<CoreSection>& bombardment_sections() {
  static const std::vector<CoreSection> sections = [] {
    std::vector<CoreSection> s;
    {
      ParameterSchema p;
      p.integer("schema_version", "Version of the scenario format; this ejecta reads 1").required().range(1, 1);
      p.string_list("plugin_paths", "Extra folders to search for plugin libraries (relative to the scenario file); searched first")
          .def(std::vector<std::string>{});
      s.push_back({"(bombardment top level)",
                   "A bombardment scenario (`ejecta mc`) is told apart by its `bombardment:` section. Sections: "
                   "schema_version, plugin_paths, bombardment, targets, impactors, speed, angle, outcome, output.",
                   p});
    }
    {
      ParameterSchema p;
      p.integer("runs", "Number of Monte Carlo runs (random bombardment histories) per target").def(std::int64_t{1000}).min(1);
      p.integer("seed", "Seed of the random streams: the same seed gives the same result whatever the thread count")
          .def(std::int64_t{1}).min(0);
      p.integer("threads", "OpenMP threads (also --threads); 0: all cores").def(std::int64_t{0}).min(0).max(core::kMaxThreads);
      p.real_list("thresholds", dim::none,
                  "Multiples k of the outcome model's disruption threshold Q* counted: an impact counts for k when "
                  "q >= k Q* (the seed's Figure S1: 1, 2, 3)")
          .def(std::vector<double>{1.0, 2.0, 3.0})
          .positive();
      p.choice("impactor_count", {"poisson", "fixed"},
               "How many impactors a run draws: poisson (a Poisson number with the target's mean: independent "
               "impacts) or fixed (the mean, rounded)")
          .def(std::string{"poisson"});
      s.push_back({"bombardment", "How many runs, their seed, and what counts as a disruptive impact.", p});
    }
    {
      ParameterSchema p;
      p.real("radius", dim::length, "Radius of the target").required().positive();
      p.real("density", dim::density, "Bulk density of the target").required().positive();
      p.real("impactors", dim::none,
             "Mean number of impactors with radius > r_min hitting this target in one run (give this, "
             "`delivered_mass`, or `impactors.per_area`)")
          .min(0.0);
      p.real("delivered_mass", dim::mass,
             "Mean impactor mass delivered to this target in one run; the mean number follows from the size "
             "distribution's <r^3> and the impactor density")
          .min(0.0);
      s.push_back({"targets.NAME",
                   "One entry per target (a moon), keyed by its name. `speed:` inside replaces the top-level speed "
                   "distribution for this target.",
                   p});
    }
    {
      ParameterSchema p;
      p.real("density", dim::density, "Bulk density of the impactors (comets)").required().positive();
      p.real("per_area", dim::length.pow(-2),
             "Mean number of impactors with radius > r_min per unit cross-section pi R^2 of a target, for targets "
             "that give neither `impactors` nor `delivered_mass` (\"2e-3 km^-2\")")
          .min(0.0);
      s.push_back({"impactors",
                   "The impactor population: `distribution:` is a map naming a size-distribution component by "
                   "`model:` with its parameters beside it ({model: segmented-power-law, preset: isd, r_min: 1 km}).",
                   p});
    }
    s.push_back({"speed", "Impact speed distribution (all targets, unless a target gives its own `speed:`).",
                 distribution_schema(dim::speed, false)});
    s.push_back({"angle", "Impact angle distribution, from the line of centres (0: head-on; B1).",
                 distribution_schema(dim::angle, true)});
    {
      ParameterSchema p;
      s.push_back({"outcome",
                   "The outcome model: `model:` names a scaling component (ls12, power-law), its parameters beside it.",
                   p});
    }
    {
      ParameterSchema p;
      p.string("directory", "Output folder (also --out); default: output/<scenario name>").def(std::string{});
      p.boolean("plots", "Write PNG figures (Figure S1, impact counts, Figure S2); needs python3-matplotlib").def(true);
      p.integer("size_samples",
                "Radii drawn for the sampled cumulative size distribution (the seed's Figure S2: 1e7); 0: none")
          .def(std::int64_t{0})
          .min(0);
      p.real("scale_to", dim::none, "Figure S2: scale the counts to this many bodies above `scale_above` (the seed: 800)").positive();
      p.real("scale_above", dim::length, "Figure S2: the radius of `scale_to` (the seed: 1100 km, Pluto-sized)").positive();
      s.push_back({"output (bombardment)", "Where the tables and figures go.", p});
    }
    return s;
  }();
  return sections;
}

namespace {

const ParameterSchema& schema_of(std::string_view path) {
  for (const auto& s : bombardment_sections())
    if (s.path == path) return s.schema;
  throw std::logic_error("no bombardment section " + std::string(path));
}

// Reads a distribution section and checks that the keys its kind needs are there and that no
// key is given that the kind would ignore (a `sigma` beside `distribution: fixed` is a mistake).
ParameterDistribution read_distribution(Ctx& c, const YAML::Node& node, const std::string& path, bool angle,
                                        YAML::Node& out) {
  ParameterDistribution d;
  const ParameterSchema& schema = schema_of(angle ? "angle" : "speed");
  const sdk::Parameters p = resolve_map(c, node, path, {{path, &schema}}, {}, out)[0];
  const std::string kind = p.string("distribution");
  const std::map<std::string, std::vector<std::string>> needs{
      {"fixed", {"value"}},        {"uniform", {"min", "max"}}, {"normal", {"mean", "sigma"}},
      {"rayleigh", {}},            {"isotropic", {}}};
  const std::map<std::string, std::vector<std::string>> allows{
      {"fixed", {"value"}}, {"uniform", {"min", "max"}}, {"normal", {"mean", "sigma", "min", "max"}},
      {"rayleigh", {"mean", "sigma"}}, {"isotropic", {}}};
  for (const auto& key : needs.at(kind))
    if (!p.has(key) && !(node.IsMap() && node[key].IsDefined()))  // a bad value is reported already
      c.error(node, path, "missing required key '" + key + "' in " + path + " (distribution: " + kind + " needs " +
                              join(needs.at(kind), " and ") + ")");
  for (const char* key : {"value", "min", "max", "mean", "sigma"}) {
    const auto& ok = allows.at(kind);
    if (p.has(key) && std::find(ok.begin(), ok.end(), key) == ok.end())
      c.error(node[key], path + "." + key,
              path + "." + key + ": distribution " + kind + " does not use '" + key + "'" +
                  (ok.empty() ? std::string(" (it takes no parameters)") : " (it takes " + join(ok) + ")"));
  }
  auto get = [&](const char* key, double fallback) { return p.has(key) ? p.real(key) : fallback; };
  d.value = get("value", 0.0);
  d.min = get("min", 0.0);
  d.max = get("max", angle ? kPi / 2 : HUGE_VAL);
  d.mean = get("mean", 0.0);
  d.sigma = get("sigma", 0.0);
  if (kind == "fixed") d.kind = ParameterDistribution::Kind::fixed;
  if (kind == "uniform") d.kind = ParameterDistribution::Kind::uniform;
  if (kind == "normal") d.kind = ParameterDistribution::Kind::normal;
  if (kind == "isotropic") d.kind = ParameterDistribution::Kind::isotropic;
  if (kind == "rayleigh") {
    d.kind = ParameterDistribution::Kind::rayleigh;
    if (p.has("mean") == p.has("sigma"))
      c.error(node, path, path + ": distribution rayleigh takes `sigma` or `mean` (one of them), got " +
                              (p.has("mean") ? std::string("both") : std::string("neither")));
    if (p.has("mean")) d.sigma = d.mean / std::sqrt(kPi / 2);
    d.mean = d.sigma * std::sqrt(kPi / 2);
  }
  if ((kind == "uniform" || kind == "normal") && p.has("min") && p.has("max") && !(d.max > d.min))
    c.error(node["max"], path + ".max",
            path + ".max: must be larger than min (" + format_real(d.min) + "), got " + format_real(d.max));
  if (kind == "normal" && p.has("mean") && p.has("sigma") && d.max < HUGE_VAL &&
      (d.mean + 6 * d.sigma < d.min || d.mean - 6 * d.sigma > d.max))
    c.error(node, path, path + ": the normal distribution lies more than 6 sigma outside [min, max]: almost no draw would be kept");
  return d;
}

// A component chosen by `model:` in a map, its parameters beside it.
ComponentChoice read_component(Ctx& c, PluginLoader& loader, const YAML::Node& node, const std::string& path,
                               const std::string& kind, YAML::Node& out) {
  ComponentChoice choice;
  choice.kind = kind;
  if (!node.IsDefined() || node.IsNull()) {
    c.problems.add({c.file, 1, 1, {}}, "missing required section '" + path + "' (a map with `model:` naming a " + kind +
                                           " component: `ejecta plugins` lists them)");
    return choice;
  }
  if (!node.IsMap()) {
    c.error(node, path, path + ": expected a map with `model:` naming a " + kind + " component and its parameters");
    return choice;
  }
  const YAML::Node model = node["model"];
  if (!model.IsDefined() || !model.IsScalar()) {
    c.error(node, path, "missing required key 'model' in " + path + " (a " + kind + " component: `ejecta plugins` lists them)");
    return choice;
  }
  choice.name = model.Scalar();
  out["model"] = choice.name;
  const RegistryEntry* e = find_component(c, loader, model, path + ".model", kind, choice.name);
  if (!e) return choice;
  choice.params = resolve_map(c, node, path, {{qualified(kind, e->info.name), &e->info.schema}}, {"model"}, out)[0];
  return choice;
}

template <class T>
std::shared_ptr<T> make_component(Ctx& c, PluginLoader& loader, const ComponentChoice& choice, const YAML::Node& at,
                                  const std::string& path) {
  try {
    return loader.registry().create<T>(choice.name, choice.params);
  } catch (const sdk::InputError& err) {
    c.error(at, path, path + ": " + err.what());
  }
  return nullptr;
}

}  // namespace

ScenarioKind scenario_kind_of_text(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) return ScenarioKind::unknown;
    return root["bombardment"].IsDefined() ? ScenarioKind::bombardment : ScenarioKind::simulation;
  } catch (const YAML::Exception&) {
    return ScenarioKind::unknown;
  }
}

ScenarioKind scenario_kind(const fs::path& file) {
  try {
    return scenario_kind_of_text(read_scenario_file(file));
  } catch (const sdk::InputError&) {
    return ScenarioKind::unknown;  // unreadable: the loader says so
  }
}

BombardmentScenario load_bombardment(const fs::path& file, const ScenarioOptions& options, PluginLoader& loader) {
  BombardmentScenario s = load_bombardment_text(read_scenario_file(file), file.string(), options, loader);
  s.source = file;
  return s;
}

BombardmentScenario load_bombardment_text(const std::string& text, const std::string& display_name,
                                          const ScenarioOptions& options, PluginLoader& loader) {
  Ctx c;
  YAML::Node root = open_document(c, text, display_name, loader, options.overrides, "bombardment scenario",
                                  "schema_version, bombardment, targets, ...");

  BombardmentScenario s;
  s.source = display_name;
  YAML::Node out(YAML::NodeType::Map);

  {
    YAML::Node top(YAML::NodeType::Map);
    const std::vector<std::string> sections{"bombardment", "targets", "impactors", "speed", "angle", "outcome", "output"};
    auto p = resolve_map(c, root, "", {{"(bombardment top level)", &schema_of("(bombardment top level)")}}, sections, top)[0];
    s.plugin_paths = p.string_list("plugin_paths");
    out["schema_version"] = top["schema_version"];
    out["plugin_paths"] = use_plugin_paths(c, root, s.plugin_paths, display_name, loader);
  }

  {
    YAML::Node b_out(YAML::NodeType::Map);
    auto p = resolve_map(c, root["bombardment"], "bombardment", {{"bombardment", &schema_of("bombardment")}}, {}, b_out)[0];
    s.runs = p.integer("runs");
    s.seed = static_cast<std::uint64_t>(p.integer("seed"));
    s.threads = static_cast<int>(p.integer("threads"));
    s.thresholds = p.real_list("thresholds");
    if (s.thresholds.empty()) c.error(root["bombardment"]["thresholds"], "bombardment.thresholds", "bombardment.thresholds: give at least one multiple of Q* (such as [1, 2, 3])");
    s.poisson = p.string("impactor_count") == "poisson";
    out["bombardment"] = b_out;
  }

  // The impactor population first: targets that give a delivered mass need its <r^3>.
  std::shared_ptr<sdk::SizeDistribution> sizes;
  double per_area = -1.0;
  {
    const YAML::Node im = root["impactors"];
    YAML::Node im_out(YAML::NodeType::Map);
    if (!im.IsDefined() || im.IsNull())
      c.problems.add({display_name, 1, 1, {}}, "missing required section 'impactors' (density and distribution: {model: segmented-power-law, preset: isd})");
    auto p = resolve_map(c, im, "impactors", {{"impactors", &schema_of("impactors")}}, {"distribution"}, im_out)[0];
    if (p.has("density")) s.impactor_density = p.real("density");
    if (p.has("per_area")) per_area = p.real("per_area");
    if (im.IsMap()) {
      YAML::Node d_out(YAML::NodeType::Map);
      const std::size_t before = c.problems.size();
      const YAML::Node dist = im["distribution"];
      if (!dist.IsDefined() || dist.IsNull())
        c.error(im, "impactors", "missing required key 'distribution' in impactors (a map: {model: segmented-power-law, preset: isd, r_min: 1 km})");
      else
        s.size_distribution = read_component(c, loader, dist, "impactors.distribution", "size-distribution", d_out);
      if (c.problems.size() == before && !s.size_distribution.name.empty())
        sizes = make_component<sdk::SizeDistribution>(c, loader, s.size_distribution, dist, "impactors.distribution");
      if (sizes && !(sizes->r_min() > 0.0))
        c.error(dist, "impactors.distribution",
                "impactors.distribution: r_min must be > 0 for a Monte Carlo (r_min = 0 is the mass distribution's "
                "limit, with infinitely many bodies); the seed uses 1 km");
      im_out["distribution"] = d_out;
    }
    out["impactors"] = im_out;
  }

  ParameterDistribution speed;
  bool have_speed = false;
  {
    YAML::Node sp_out(YAML::NodeType::Map);
    const YAML::Node sp = root["speed"];
    if (sp.IsDefined() && !sp.IsNull()) {
      speed = read_distribution(c, sp, "speed", false, sp_out);
      have_speed = true;
      out["speed"] = sp_out;
    }
    YAML::Node an_out(YAML::NodeType::Map);
    s.angle = read_distribution(c, root["angle"], "angle", true, an_out);
    out["angle"] = an_out;
  }

  {
    const YAML::Node ts = root["targets"];
    YAML::Node ts_out(YAML::NodeType::Map);
    if (!ts.IsDefined() || ts.IsNull() || (ts.IsMap() && ts.size() == 0))
      c.problems.add({display_name, 1, 1, {}}, "missing required section 'targets' (at least one target: radius, density, impactors)");
    else if (!ts.IsMap())
      c.error(ts, "targets", "targets: expected a map of target names to {radius, density, impactors}");
    for (const auto& name : map_keys(ts)) {
      const std::string path = "targets." + name;
      const YAML::Node t = ts[name];
      YAML::Node t_out(YAML::NodeType::Map);
      auto p = resolve_map(c, t, path, {{"targets.NAME", &schema_of("targets.NAME")}}, {"speed"}, t_out)[0];
      BombardmentTarget target;
      target.name = name;
      if (p.has("radius")) target.radius = p.real("radius");
      if (p.has("density")) target.density = p.real("density");
      target.mass = 4.0 / 3.0 * kPi * std::pow(target.radius, 3) * target.density;
      const int given = int(p.has("impactors")) + int(p.has("delivered_mass"));
      if (given == 2)
        c.error(t["delivered_mass"], path + ".delivered_mass", path + ": give `impactors` or `delivered_mass`, not both");
      if (p.has("impactors")) {
        target.mean_impactors = p.real("impactors");
        target.impactors_from = "impactors";
      } else if (p.has("delivered_mass")) {
        target.impactors_from = "delivered_mass";
        if (sizes && s.impactor_density > 0 && sizes->r_min() > 0) {
          const double mean_mass = 4.0 / 3.0 * kPi * s.impactor_density * sizes->mean_cube_radius();
          target.mean_impactors = p.real("delivered_mass") / mean_mass;
        }
      } else if (per_area >= 0.0) {
        target.impactors_from = "impactors.per_area";
        target.mean_impactors = per_area * kPi * target.radius * target.radius;
      } else if (t.IsMap()) {
        c.error(t, path, "missing the number of impactors in " + path +
                             ": give `impactors` (mean number with r > r_min per run) or `delivered_mass`, or "
                             "`impactors.per_area` for all targets");
      }
      const YAML::Node own = t.IsMap() ? t["speed"] : YAML::Node();
      if (own.IsDefined() && !own.IsNull()) {
        YAML::Node sp_out(YAML::NodeType::Map);
        target.speed = read_distribution(c, own, path + ".speed", false, sp_out);
        t_out["speed"] = sp_out;
      } else if (have_speed) {
        target.speed = speed;
      } else if (t.IsMap()) {
        c.error(t, path, "no impact speed for " + path + ": give a top-level `speed:` section or " + path + ".speed");
      }
      ts_out[name] = t_out;
      s.targets.push_back(std::move(target));
    }
    out["targets"] = ts_out;
  }

  {
    YAML::Node o_out(YAML::NodeType::Map);
    s.outcome = read_component(c, loader, root["outcome"], "outcome", "scaling", o_out);
    if (c.problems.empty() && !s.outcome.name.empty())
      make_component<sdk::OutcomeModel>(c, loader, s.outcome, root["outcome"], "outcome");
    out["outcome"] = o_out;
  }

  {
    YAML::Node o_out(YAML::NodeType::Map);
    const YAML::Node o = root["output"];
    auto p = resolve_map(c, o, "output", {{"output", &schema_of("output (bombardment)")}}, {}, o_out)[0];
    std::string dir = p.string("directory");
    if (dir.empty()) dir = (fs::path("output") / fs::path(display_name).stem()).string();
    s.output = dir;
    o_out["directory"] = dir;
    s.plots = p.boolean("plots");
    s.size_samples = p.integer("size_samples");
    if (p.has("scale_to") != p.has("scale_above"))
      c.error(o, "output", "output: `scale_to` and `scale_above` go together (the seed's Figure S2: 800 bodies above 1100 km)");
    if (p.has("scale_to") && p.has("scale_above")) {
      s.scale_to = p.real("scale_to");
      s.scale_above = p.real("scale_above");
    }
    out["output"] = o_out;
  }

  if (!c.problems.empty()) throw ScenarioError(c.problems);
  YAML::Emitter em;
  em << out;
  s.resolved_yaml = std::string(em.c_str()) + "\n";
  return s;
}

BombardmentComponents make_bombardment_components(const BombardmentScenario& s, PluginLoader& loader) {
  BombardmentComponents c;
  if (!loader.ensure("size-distribution", s.size_distribution.name) || !loader.ensure("scaling", s.outcome.name))
    throw sdk::InputError("the bombardment's components are no longer on the plugin path");
  c.sizes = loader.registry().create<sdk::SizeDistribution>(s.size_distribution.name, s.size_distribution.params);
  c.outcome = loader.registry().create<sdk::OutcomeModel>(s.outcome.name, s.outcome.params);
  return c;
}

}  // namespace ejecta::core
