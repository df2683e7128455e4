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

struct Override {
  std::string path, text;
};

// Everything a validation step needs: where problems go, how to locate a node.
struct Ctx {
  std::string file;
  ProblemList problems;
  std::vector<Override> overrides;
  const sdk::UnitTable* units = nullptr;
  PluginLoader* loader = nullptr;  // for parameters that name components

  SourceLocation where(const YAML::Node& n, const std::string& path) const {
    for (const auto& o : overrides)
      if (path == o.path || path.starts_with(o.path + ".")) return {"--set", 0, 0, o.text};
    const YAML::Mark m = n.Mark();
    if (m.line < 0) {
      // A node with no place in the file was made by the override that wrote below it.
      for (const auto& o : overrides)
        if (o.path.starts_with(path + ".")) return {"--set", 0, 0, o.text};
      return {file, 0, 0, {}};
    }
    return {file, m.line + 1, m.column + 1, {}};
  }
  void error(const YAML::Node& n, const std::string& path, std::string msg) {
    problems.add(where(n, path), std::move(msg));
  }
};

std::string join_path(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

std::optional<double> to_real(Ctx& c, const YAML::Node& n, const std::string& path, const ParamSpec& s) {
  if (!n.IsScalar()) {
    c.error(n, path, path + ": expected a number" +
                         (s.dimension.dimensionless() ? std::string{} : " with units of " + describe_dimension(s.dimension)) +
                         ", got a " + (n.IsMap() ? "map" : n.IsSequence() ? "list" : "null value"));
    return std::nullopt;
  }
  const std::string text = n.Scalar();
  if (auto v = parse_plain_number(text)) return *v;  // a bare number is SI, whatever the dimension
  sdk::Quantity q;
  try {
    q = sdk::parse_quantity(text, c.units);
  } catch (const sdk::InputError& e) {
    c.error(n, path, path + ": " + e.what());
    return std::nullopt;
  }
  if (q.dimension != s.dimension) {
    c.error(n, path, path + ": expected " + (s.dimension.dimensionless() ? std::string("a plain number") : describe_dimension(s.dimension)) +
                         ", got '" + text + "' (" + describe_dimension(q.dimension) + ")");
    return std::nullopt;
  }
  return q.value;
}

bool check_range(Ctx& c, const YAML::Node& n, const std::string& path, const ParamSpec& s, double v,
                 const std::string& shown) {
  const bool low = s.min_value && (s.min_exclusive ? !(v > *s.min_value) : !(v >= *s.min_value));
  const bool high = s.max_value && (s.max_exclusive ? !(v < *s.max_value) : !(v <= *s.max_value));
  if (std::isnan(v) || low || high) {
    c.error(n, path, path + " = " + shown + " is out of range: expected " + s.range_text());
    return false;
  }
  return true;
}

// Converts one input value; on failure records a problem and returns nullopt.
std::optional<ParamValue> convert(Ctx& c, const YAML::Node& n, const std::string& path, const ParamSpec& s) {
  switch (s.type) {
    case ParamType::real: {
      auto v = to_real(c, n, path, s);
      if (!v || !check_range(c, n, path, s, *v, n.Scalar())) return std::nullopt;
      return ParamValue{*v};
    }
    case ParamType::integer: {
      if (n.IsScalar()) {
        const std::string t = n.Scalar();
        std::int64_t i = 0;
        auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), i);
        bool ok = ec == std::errc() && ptr == t.data() + t.size();
        if (!ok) {  // 1e5 is a whole number too
          auto d = parse_plain_number(t);
          if (d && std::isfinite(*d) && std::floor(*d) == *d && std::abs(*d) < 9.2e18) {
            i = static_cast<std::int64_t>(*d);
            ok = true;
          }
        }
        if (ok) {
          if (!check_range(c, n, path, s, static_cast<double>(i), t)) return std::nullopt;
          return ParamValue{i};
        }
      }
      c.error(n, path, path + ": expected a whole number, got " + (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string("a ") + (n.IsMap() ? "map" : "list")));
      return std::nullopt;
    }
    case ParamType::boolean: {
      if (n.IsScalar()) {
        std::string t = n.Scalar();
        if (t == "true" || t == "True" || t == "TRUE") return ParamValue{true};
        if (t == "false" || t == "False" || t == "FALSE") return ParamValue{false};
      }
      c.error(n, path, path + ": expected true or false, got " + (n.IsScalar() ? "'" + n.Scalar() + "'" : "a collection"));
      return std::nullopt;
    }
    case ParamType::string:
      if (n.IsScalar()) return ParamValue{n.Scalar()};
      c.error(n, path, path + ": expected a string, got a " + std::string(n.IsMap() ? "map" : "list"));
      return std::nullopt;
    case ParamType::choice: {
      if (n.IsScalar()) {
        const std::string t = n.Scalar();
        for (const auto& ch : s.choices)
          if (ch == t) return ParamValue{t};
        std::string msg = path + ": expected one of " + join(s.choices) + ", got '" + t + "'";
        if (auto m = closest_match(t, s.choices); !m.empty()) msg += "; did you mean '" + m + "'?";
        c.error(n, path, msg);
        return std::nullopt;
      }
      c.error(n, path, path + ": expected one of " + join(s.choices) + ", got a collection");
      return std::nullopt;
    }
    case ParamType::vec3: {
      if (!n.IsSequence() || n.size() != 3) {
        c.error(n, path, path + ": expected a list of three values ([x, y, z]" +
                             (s.dimension.dimensionless() ? std::string{} : ", each " + describe_dimension(s.dimension)) + ")");
        return std::nullopt;
      }
      Eigen::Vector3d v;
      bool ok = true;
      for (std::size_t k = 0; k < 3; ++k) {
        auto x = to_real(c, n[k], path + "[" + std::to_string(k) + "]", s);
        if (x) v[static_cast<int>(k)] = *x; else ok = false;
      }
      if (!ok) return std::nullopt;
      return ParamValue{v};
    }
    case ParamType::string_list: {
      if (n.IsNull()) return ParamValue{std::vector<std::string>{}};
      if (n.IsSequence()) {
        std::vector<std::string> out;
        bool ok = true;
        for (const auto& e : n) {
          if (e.IsScalar()) out.push_back(e.Scalar());
          else { c.error(e, path, path + ": expected a list of strings"); ok = false; }
        }
        if (ok) return ParamValue{out};
        return std::nullopt;
      }
      c.error(n, path, path + ": expected a list of strings ([a, b])");
      return std::nullopt;
    }
  }
  return std::nullopt;
}

YAML::Node emit_value(const ParamValue& v) {
  YAML::Node n;
  std::visit([&](const auto& x) {
    using T = std::decay_t<decltype(x)>;
    if constexpr (std::is_same_v<T, std::monostate>) n = YAML::Node(YAML::NodeType::Null);
    else if constexpr (std::is_same_v<T, double>) n = format_real(x);
    else if constexpr (std::is_same_v<T, std::int64_t>) n = std::to_string(x);
    else if constexpr (std::is_same_v<T, bool>) n = x ? "true" : "false";
    else if constexpr (std::is_same_v<T, std::string>) n = x;
    else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      for (int k = 0; k < 3; ++k) n.push_back(format_real(x[k]));
      n.SetStyle(YAML::EmitterStyle::Flow);
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (const auto& s : x) n.push_back(s);
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
  }, v);
  return n;
}

struct SchemaPart {
  std::string label;  // "gravity.direct", "bodies.NAME"
  const ParameterSchema* schema;
};

// Validates the keys of one map against one or more schemas. `reserved` keys are the caller's
// (a selector such as `solver`). Appends resolved values to `out` in declaration order.
// `also`: words the key accepts beside the component names (ParamSpec::or_words), offered in
// the did-you-mean and the list of known names.
const RegistryEntry* find_component(Ctx& c, PluginLoader& loader, const YAML::Node& at,
                                    const std::string& path, const std::string& kind,
                                    const std::string& name, const std::vector<std::string>& also = {});

std::vector<sdk::Parameters> resolve_map(Ctx& c, const YAML::Node& map, const std::string& path,
                                         const std::vector<SchemaPart>& parts,
                                         const std::vector<std::string>& reserved, YAML::Node& out,
                                         bool walk_keys = true) {
  std::vector<sdk::Parameters> result(parts.size());
  std::vector<std::string> allowed = reserved;
  for (const auto& p : parts)
    for (const auto& s : p.schema->specs()) allowed.push_back(s.name);
  const bool is_map = map.IsMap();
  if (!is_map && !map.IsNull() && map.IsDefined()) {
    c.error(map, path, path + ": expected a map of keys (key: value), got " +
                           (map.IsSequence() ? std::string("a list") : "'" + map.Scalar() + "'"));
  }
  if (is_map && walk_keys) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string msg = "unknown key '" + key + "' in " + (path.empty() ? "the scenario" : path);
      if (auto m = closest_match(key, allowed); !m.empty()) msg += "; did you mean '" + m + "'?";
      msg += " (allowed: " + join(allowed) + ")";
      c.error(it->first, join_path(path, key), msg);
    }
  }
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (const auto& s : parts[i].schema->specs()) {
      const std::string p = join_path(path, s.name);
      YAML::Node v = is_map ? map[s.name] : YAML::Node();
      ParamValue value;
      if (v.IsDefined() && !v.IsNull()) {
        if (auto conv = convert(c, v, p, s)) value = *conv;
        else value = s.default_value;  // the problem is recorded; the default lets the other checks go on
        if (!s.component_kind.empty() && c.loader && std::holds_alternative<std::string>(value) &&
            std::find(s.choices.begin(), s.choices.end(), std::get<std::string>(value)) == s.choices.end() &&
            !find_component(c, *c.loader, v, p, s.component_kind, std::get<std::string>(value), s.choices))
          value = s.default_value;
      } else if (s.is_required) {
        c.error(map, path, "missing required key '" + s.name + "' in " + (path.empty() ? "the scenario" : path) +
                               " (" + s.doc + ")");
      } else {
        value = s.default_value;
      }
      result[i].set(s.name, value);
      out[s.name] = emit_value(value);
    }
  }
  return result;
}

// A component chosen by name: checks it exists (loading its library) and names the known ones.
const RegistryEntry* find_component(Ctx& c, PluginLoader& loader, const YAML::Node& at,
                                    const std::string& path, const std::string& kind,
                                    const std::string& name, const std::vector<std::string>& also) {
  try {
    if (loader.ensure(kind, name)) return loader.registry().find(kind, name);
  } catch (const sdk::InputError& e) {
    c.error(at, path, path + ": " + e.what());
    return nullptr;
  }
  const std::string msg =
      path + ": " + unknown_name(kind, name, [&] {
        std::vector<std::string> known = also;
        for (auto& n : loader.known_names(kind)) known.push_back(n);
        return known;
      }(), "no " + kind + " components found on the plugin path");
  c.error(at, path, msg);
  return nullptr;
}

std::vector<std::string> map_keys(const YAML::Node& n) {
  std::vector<std::string> keys;
  if (n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it) keys.push_back(it->first.as<std::string>());
  return keys;
}

void apply_override(Ctx& c, YAML::Node& root, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    c.problems.add({"--set", 0, 0, text}, "expected KEY=VALUE with a dotted key, such as run.end_time=2 t_grav");
    return;
  }
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) keys.push_back(k);
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value.empty() ? "~" : value);
  } catch (const YAML::Exception& e) {
    c.problems.add({"--set", 0, 0, text}, "the value is not valid YAML: " + e.msg);
    return;
  }
  // yaml-cpp nodes are references: walk down with fresh handles, creating maps as needed.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next = chain.back()[keys[i]];
    if (next.IsDefined() && !next.IsMap() && !next.IsNull()) {
      c.problems.add({"--set", 0, 0, text}, "'" + keys[i] + "' is not a section that holds keys");
      return;
    }
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[keys[i]];
    }
    chain.push_back(next);
  }
  chain.back()[keys.back()] = parsed;
  c.overrides.push_back({path, text});
}

}  // namespace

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
  return name == unit ? "[" + unit + "]" : "a " + name + " [" + unit + "]";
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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw sdk::InputError("cannot read scenario file '" + file.string() + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  Scenario s = load_scenario_text(ss.str(), file.string(), options, loader);
  s.source = file;
  return s;
}

Scenario load_scenario_text(const std::string& text, const std::string& display_name,
                            const ScenarioOptions& options, PluginLoader& loader) {
  Ctx c;
  c.file = display_name;
  c.loader = &loader;
  c.problems.add_source(display_name, text);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    c.problems.add({display_name, e.mark.line + 1, e.mark.column + 1, {}}, "not valid YAML: " + e.msg);
    throw ScenarioError(c.problems);
  }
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
    const fs::path base = fs::path(display_name).parent_path();
    // resolved.yaml is read from another folder (the output's): write the folders absolute.
    YAML::Node paths_out(YAML::NodeType::Sequence);
    for (const auto& dir : s.plugin_paths)
      paths_out.push_back(fs::absolute(fs::path(dir).is_absolute() ? fs::path(dir) : base / dir).lexically_normal().string());
    paths_out.SetStyle(YAML::EmitterStyle::Flow);
    out["plugin_paths"] = paths_out;
    for (auto it = s.plugin_paths.rbegin(); it != s.plugin_paths.rend(); ++it) {
      fs::path dir(*it);
      loader.add_search_path(dir.is_absolute() ? dir : base / dir, /*front=*/true);
    }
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
        // Given in the file (even with a bad value, already reported), not only converted.
        auto given = [&](const char* key) { return b[key].IsDefined() && !b[key].IsNull(); };
        const bool has_radius = given("radius"), has_size = given("size");
        if (body.shape == sdk::BodyShape::sphere && !has_radius)
          c.error(b, path, "missing required key 'radius' in " + path + " (the radius of a sphere body" +
                               (has_size ? "; `size` is for `shape: box`" : "") + ")");
        if (body.shape == sdk::BodyShape::sphere && has_size)
          c.error(b["size"], path + ".size", path + ".size: only a box has edge lengths; add `shape: box`, or remove `size`" +
                                                 std::string(has_radius ? "" : " and give `radius`"));
        if (body.shape == sdk::BodyShape::box && !has_size)
          c.error(b, path, "missing required key 'size' in " + path + " (the edge lengths of a box: [1 m, 0.1 m, 0.1 m])");
        if (body.shape == sdk::BodyShape::box && has_radius)
          c.error(b["radius"], path + ".radius", path + ".radius: a box body has `size`, not `radius`");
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
        // A profile name already reported as unknown says nothing about which keys belong.
        const bool profile_known = !given("profile") || (b["profile"].IsScalar() && b["profile"].Scalar() == profile);
        if (body.shape == sdk::BodyShape::box && body.profile != ProfileKind::uniform)
          c.error(b["profile"], path + ".profile", path + ".profile: a box body is uniform; `profile: " + profile +
                                                       "` needs a sphere (`shape: sphere` with `radius`)");
        if (profile_known && given("profile_exponent") && body.profile != ProfileKind::power_law)
          c.error(b["profile_exponent"], path + ".profile_exponent",
                  path + ".profile_exponent: only `profile: power-law` has an exponent (this body's profile is " + profile + ")");
        if (profile_known && given("scale_radius") && body.profile != ProfileKind::plummer)
          c.error(b["scale_radius"], path + ".scale_radius",
                  path + ".scale_radius: only `profile: plummer` has a scale radius (this body's profile is " + profile + ")");
        if (body.profile == ProfileKind::plummer && !given("scale_radius"))
          c.error(b, path, "missing required key 'scale_radius' in " + path + " (the Plummer scale radius a of `profile: plummer`)");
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
        if (across && count)
          c.error(b, path, path + ": give exactly one of 'nodes_across' and 'count' (both are set)");
        else if (!across && !count && name != impactor_name)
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

}  // namespace ejecta::core
