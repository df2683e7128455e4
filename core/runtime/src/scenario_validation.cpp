// The validation machinery shared by the scenario loaders (scenario_validation.hpp).
#include "ejecta/core/scenario_validation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::core::detail {

using sdk::ParameterSchema;
using sdk::ParamSpec;
using sdk::ParamType;
using sdk::ParamValue;

namespace {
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

// True when `text` is written in a scene unit whose value is not known yet (Ctx::provisional_units:
// the bodies' densities come from the initial-conditions stage): its range is checked when the
// scenario is resolved again with the bodies known.
bool provisional(const Ctx& c, const YAML::Node& n) {
  if (!c.provisional_units || !n.IsScalar() || parse_plain_number(n.Scalar())) return false;
  try {
    (void)sdk::parse_quantity(n.Scalar(), nullptr);
    return false;
  } catch (const sdk::InputError&) {
    return true;  // it parsed with the scene units (to_real succeeded), so it uses one of them
  }
}

bool check_range(Ctx& c, const YAML::Node& n, const std::string& path, const ParamSpec& s, double v,
                 const std::string& shown) {
  const bool low = s.min_value && (s.min_exclusive ? !(v > *s.min_value) : !(v >= *s.min_value));
  const bool high = s.max_value && (s.max_exclusive ? !(v < *s.max_value) : !(v <= *s.max_value));
  if (std::isnan(v) || low || high || (s.finite_only && std::isinf(v))) {
    c.error(n, path, path + " = " + shown + " is out of range: expected " + s.range_text());
    return false;
  }
  return true;
}

// What resolve_map knows of one key after checking it alone, for the rules between keys.
struct KeyState {
  explicit KeyState(const YAML::Node& n) : node(n) {}
  YAML::Node node;        // its value in the file (undefined when absent)
  bool present = false;   // given, with a value that is not null
  bool failed = false;    // given, but the value was refused (that is reported already)
  bool set = false;       // present, and for a key with a default a value other than the default
  ParamValue value;       // resolved (the default when not given)
};

// The word a rule compares: a choice's or string's text, "true" / "false".
std::string rule_word(const ParamValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return {};
}

// "'a' and 'b'", "'a', 'b' or 'c'"
std::string quoted_keys(const std::vector<std::string>& keys, const char* last) {
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i)
    out += (i == 0 ? "" : i + 1 == keys.size() ? std::string(" ") + last + " " : ", ") + "'" + keys[i] + "'";
  return out;
}

// "`profile: power-law`", "`shape: box` or `shape: sphere`"
std::string with_values(const sdk::ParamRule& r) {
  std::string out;
  for (std::size_t i = 0; i < r.values.size(); ++i)
    out += (i == 0 ? "" : i + 1 == r.values.size() ? " or " : ", ") + ("`" + r.other + ": " + r.values[i] + "`");
  return out;
}

// A key's place in the file, to tell which of two keys came second; overrides come last.
std::pair<int, int> file_order(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {std::numeric_limits<int>::max(), 0};
  return {m.line, m.column};
}

// The schema's rules (sdk::ParamRule) on one map, once each key has been checked alone. A rule
// that names a key whose value was refused is skipped: that key's error says what is wrong, and
// the rule could only guess at the value meant.
void check_rules(Ctx& c, const YAML::Node& map, const std::string& path, const ParameterSchema& schema,
                 const std::map<std::string, KeyState>& keys) {
  const std::string where = path.empty() ? "the scenario" : path;
  const std::string prefix = path.empty() ? "" : path + ": ";
  for (const auto& r : schema.rules()) {
    bool skip = false;
    for (const auto& k : r.involved()) skip = skip || keys.at(k).failed;
    if (skip) continue;
    switch (r.kind) {
      case sdk::RuleKind::one_of:
      case sdk::RuleKind::at_most_one_of: {
        std::vector<std::string> set;
        for (const auto& k : r.keys)
          if (keys.at(k).set) set.push_back(k);
        std::stable_sort(set.begin(), set.end(), [&](const auto& a, const auto& b) {
          return file_order(keys.at(a).node) < file_order(keys.at(b).node);
        });
        if (set.size() > 1) {
          const std::string& second = set[1];  // the first one given is not the mistake
          c.error(keys.at(second).node, join_path(path, second),
                  join_path(path, second) + ": give only one of " + quoted_keys(r.keys, "and") + " (" +
                      (r.keys.size() == 2 ? std::string("both are set") : quoted_keys(set, "and") + " are set") + ")");
        } else if (set.empty() && r.kind == sdk::RuleKind::one_of) {
          c.error(map, path, prefix + "give exactly one of " + quoted_keys(r.keys, "and") + " (" +
                                 (r.keys.size() == 2 ? "neither" : "none") + " is set)");
        }
        break;
      }
      case sdk::RuleKind::needs: {
        const KeyState& k = keys.at(r.key);
        if (k.set && std::holds_alternative<std::monostate>(keys.at(r.other).value))
          c.error(k.node, join_path(path, r.key),
                  join_path(path, r.key) + ": needs '" + r.other + "' as well; give " + r.other + " or remove " + r.key);
        break;
      }
      case sdk::RuleKind::only_with: {
        const KeyState& k = keys.at(r.key);
        const std::string word = rule_word(keys.at(r.other).value);
        if (k.set && std::find(r.values.begin(), r.values.end(), word) == r.values.end())
          c.error(k.node, join_path(path, r.key),
                  join_path(path, r.key) + ": only " + with_values(r) + " takes '" + r.key + "' (here " + r.other + " is " +
                      (word.empty() ? std::string("unset") : word) + "); set " + r.other + ": " + r.values.front() +
                      " or remove " + r.key);
        break;
      }
      case sdk::RuleKind::required_with: {
        const std::string word = rule_word(keys.at(r.other).value);
        if (!keys.at(r.key).present && std::find(r.values.begin(), r.values.end(), word) != r.values.end())
          c.error(map, path, "missing required key '" + r.key + "' in " + where + " (`" + r.other + ": " + word + "` needs it)");
        break;
      }
    }
  }
}

}  // namespace

SourceLocation Ctx::where(const YAML::Node& n, const std::string& path) const {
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

std::string join_path(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

// Converts one input value; on failure records a problem and returns nullopt.
std::optional<ParamValue> convert(Ctx& c, const YAML::Node& n, const std::string& path, const ParamSpec& s) {
  switch (s.type) {
    case ParamType::real: {
      auto v = to_real(c, n, path, s);
      if (!v || (!provisional(c, n) && !check_range(c, n, path, s, *v, n.Scalar()))) return std::nullopt;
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
        const std::string at = path + "[" + std::to_string(k) + "]";
        auto x = to_real(c, n[k], at, s);
        if (x && (std::isnan(*x) || (s.finite_only && std::isinf(*x)))) {
          c.error(n[k], at, at + " = " + n[k].Scalar() + " is out of range: expected a finite value");
          x.reset();
        }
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
    case ParamType::real_list: {
      if (n.IsNull()) return ParamValue{std::vector<double>{}};
      if (!n.IsSequence()) {
        c.error(n, path, path + ": expected a list of values ([a, b, ...]" +
                             (s.dimension.dimensionless() ? std::string{} : ", each " + describe_dimension(s.dimension)) + ")");
        return std::nullopt;
      }
      std::vector<double> out;
      bool ok = true;
      for (std::size_t k = 0; k < n.size(); ++k) {
        const std::string at = path + "[" + std::to_string(k) + "]";
        auto x = to_real(c, n[k], at, s);
        if (x && (provisional(c, n[k]) || check_range(c, n[k], at, s, *x, n[k].Scalar()))) out.push_back(*x);
        else ok = false;
      }
      if (!ok) return std::nullopt;
      return ParamValue{out};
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
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (double v : x) n.push_back(format_real(v));
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
  }, v);
  return n;
}


std::vector<sdk::Parameters> resolve_map(Ctx& c, const YAML::Node& map, const std::string& path,
                                         const std::vector<SchemaPart>& parts,
                                         const std::vector<std::string>& reserved, YAML::Node& out,
                                         bool walk_keys) {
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
    std::map<std::string, KeyState> states;
    for (const auto& s : parts[i].schema->specs()) {
      const std::string p = join_path(path, s.name);
      YAML::Node v = is_map ? map[s.name] : YAML::Node();
      ParamValue value;
      // Copied, not assigned: assigning a yaml-cpp node writes through it (and a key the map
      // lacks is an invalid node, which refuses that).
      KeyState& state = states.emplace(s.name, KeyState(v)).first->second;
      if (v.IsDefined() && !v.IsNull()) {
        state.present = true;
        // On a problem (recorded), the default lets the other checks go on.
        if (auto conv = convert(c, v, p, s)) {
          value = *conv;
        } else {
          value = s.default_value;
          state.failed = true;
        }
        if (!s.component_kind.empty() && c.loader && std::holds_alternative<std::string>(value) &&
            std::find(s.choices.begin(), s.choices.end(), std::get<std::string>(value)) == s.choices.end() &&
            !find_component(c, *c.loader, v, p, s.component_kind, std::get<std::string>(value), s.choices)) {
          value = s.default_value;
          state.failed = true;
        }
        state.set = state.failed || std::holds_alternative<std::monostate>(s.default_value) || value != s.default_value;
      } else if (s.is_required) {
        c.error(map, path, "missing required key '" + s.name + "' in " + (path.empty() ? "the scenario" : path) +
                               " (" + s.doc + ")");
      } else {
        value = s.default_value;
      }
      state.value = value;
      result[i].set(s.name, value);
      out[s.name] = emit_value(value);
    }
    // A map that is something else (a list, a word) is reported above; its keys are not known.
    if (is_map || !map.IsDefined() || map.IsNull()) check_rules(c, map, path, *parts[i].schema, states);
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

YAML::Node use_plugin_paths(Ctx& c, const YAML::Node& root, const std::vector<std::string>& dirs,
                            const std::string& display_name, PluginLoader& loader) {
  namespace fs = std::filesystem;
  const fs::path base = fs::path(display_name).parent_path();
  const YAML::Node list = root.IsMap() ? root["plugin_paths"] : YAML::Node();
  YAML::Node out(YAML::NodeType::Sequence);
  std::vector<fs::path> usable;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const YAML::Node at = list.IsSequence() && i < list.size() ? list[i] : list;
    const std::string path = "plugin_paths[" + std::to_string(i) + "]";
    if (dirs[i].empty()) {
      c.error(at, path, path + ": an empty folder name: give a folder, relative to the scenario file or absolute");
      continue;
    }
    if (dirs[i].find('\0') != std::string::npos) {
      c.error(at, path, path + ": the folder name holds a NUL character, which no file name can");
      continue;
    }
    const fs::path dir = base / dirs[i];  // an absolute dirs[i] replaces base
    try {
      out.push_back(fs::absolute(dir).lexically_normal().string());
    } catch (const fs::filesystem_error& e) {
      c.error(at, path, path + ": '" + dirs[i] + "' cannot be used as a folder: " + e.code().message());
      continue;
    }
    usable.push_back(dir);
  }
  out.SetStyle(YAML::EmitterStyle::Flow);
  for (auto it = usable.rbegin(); it != usable.rend(); ++it) loader.add_search_path(*it, /*front=*/true);
  return out;
}

std::string read_scenario_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw sdk::InputError("cannot read scenario file '" + file.string() + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {

// A key given twice in one map: YAML leaves it to the reader, and yaml-cpp would keep the first
// value without a word. Every repeat is a located problem, at the repeat, naming the first.
// Each map or sequence is walked once: an alias shares its anchor's node (and its position in
// the text), so aliases that refer to themselves or fan out exponentially cost nothing more.
void find_duplicate_keys(const YAML::Node& node, const std::string& display_name, ProblemList& problems,
                         std::set<int>& walked) {
  if (!node.IsSequence() && !node.IsMap()) return;
  if (!walked.insert(node.Mark().pos).second) return;
  if (node.IsSequence()) {
    for (const auto& item : node) find_duplicate_keys(item, display_name, problems, walked);
    return;
  }
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : node) {
    if (kv.first.IsScalar()) {
      const YAML::Mark at = kv.first.Mark();
      const auto [it, fresh] = seen.emplace(kv.first.Scalar(), at);
      if (!fresh)
        problems.add({display_name, at.line + 1, at.column + 1, {}},
                     "'" + kv.first.Scalar() + "' is given twice in this map (first on line " +
                         std::to_string(it->second.line + 1) + "); keep one");
    }
    find_duplicate_keys(kv.second, display_name, problems, walked);
  }
}

}  // namespace

YAML::Node load_document(Ctx& c, const std::string& text, const std::string& display_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    c.problems.add({display_name, e.mark.line + 1, e.mark.column + 1, {}}, "not valid YAML: " + e.msg);
    throw ScenarioError(c.problems);
  }
  const std::size_t before = c.problems.size();
  std::set<int> walked;
  find_duplicate_keys(root, display_name, c.problems, walked);
  if (c.problems.size() > before) throw ScenarioError(c.problems);
  return root;
}

YAML::Node open_document(Ctx& c, const std::string& text, const std::string& display_name, PluginLoader& loader,
                         const std::vector<std::string>& overrides, const std::string& what,
                         const std::string& sections) {
  c.file = display_name;
  c.loader = &loader;
  c.problems.add_source(display_name, text);
  YAML::Node root = load_document(c, text, display_name);
  if (!root.IsMap()) {
    c.problems.add({display_name, 1, 1, {}}, "a " + what + " is a map of sections (" + sections + ")");
    throw ScenarioError(c.problems);
  }
  for (const auto& o : overrides) apply_override(c, root, o);
  return root;
}

}  // namespace ejecta::core::detail
