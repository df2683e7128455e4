#pragma once
// What the component commands (`ejecta eos`, `ejecta scaling`, `ejecta sizes`) share: values
// with units from the command line, a component loaded with --preset/--set validated exactly as
// a scenario's parameters are (core::resolve_parameters: units, ranges, did-you-mean), and the
// number formats of their tables and JSON.
//
// Conventions: a bare number is SI whatever the dimension (as in a scenario), so a bare angle is
// in radians; "30 deg" and "30deg" are degrees. Exit codes: 0 ok, 1 runtime failure, 2 bad input.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::cli {

inline constexpr int kOk = 0, kRuntimeFailure = 1, kBadInput = 2;

inline std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// "a density [kg m^-3]", "an angle [rad]", as the scenario loader words it (but for the article
// before a vowel).
inline std::string describe_dimension(const sdk::Dimension& d) {
  const std::string name = d.name(), unit = d.si_unit();
  if (d.dimensionless()) return "a plain number";
  if (name == unit) return "[" + unit + "]";
  const bool vowel = !name.empty() && std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + name + " [" + unit + "]";
}

// A number or a quantity with units, in SI. A bare number is SI whatever the dimension (as in a
// scenario). NaN and infinities are refused: they are no state of matter. Messages start with
// `option` ("--rho: expected a density [kg m^-3], got '3 km' (a length [m])").
inline double parse_value(const std::string& option, const std::string& raw, const sdk::Dimension& want) {
  const std::string text = trim(raw);
  double v = 0.0;
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || ptr != e) {
    sdk::Quantity q;
    try {
      q = sdk::parse_quantity(text);
    } catch (const sdk::InputError& err) {
      throw sdk::InputError(option + ": " + err.what());
    }
    if (q.dimension != want)
      throw sdk::InputError(option + ": expected " + describe_dimension(want) + ", got '" + text + "' (" +
                            describe_dimension(q.dimension) + ")");
    v = q.value;
  }
  if (!std::isfinite(v)) throw sdk::InputError(option + ": '" + text + "' is not a finite value");
  return v;
}

// A YAML key for the parameter map: plain when it is a simple word, double-quoted otherwise (so
// a typo with ':' or '#' is reported as an unknown key, not as broken YAML).
inline std::string yaml_key(const std::string& key) {
  const bool plain = std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (plain && !key.empty() && key[0] != '-') return key;
  std::string q = "\"";
  for (char c : key) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// The YAML map the parameters are resolved from: `preset: P` first, then each --set as a line
// `key: value` (the value is YAML, as for a scenario's --set). A later --set of a key replaces
// an earlier one (and --set preset=... replaces --preset). `example` is the KEY=VALUE hint of
// the message for a --set without '='.
inline std::string parameter_yaml(const std::string& preset, const std::vector<std::string>& sets,
                                  const std::string& example = "gamma=1.4 or 'rho0=0.917 g/cm^3'") {
  std::vector<std::pair<std::string, std::string>> kv;
  auto put = [&](const std::string& key, const std::string& value) {
    std::erase_if(kv, [&](const auto& p) { return p.first == key; });
    kv.emplace_back(key, value);
  };
  if (!preset.empty()) put("preset", preset);
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    const std::string key = eq == std::string::npos ? std::string{} : trim(s.substr(0, eq));
    if (key.empty()) throw sdk::InputError("command line: --set " + s + ": error: expected KEY=VALUE, such as " + example);
    const std::string value = trim(s.substr(eq + 1));
    if (value.find_first_of("\n\r") != std::string::npos)
      throw sdk::InputError("command line: --set " + key + ": error: the value must be on one line");
    put(key, value);
  }
  std::string text;
  for (const auto& [k, v] : kv) text += yaml_key(k) + ": " + (v.empty() ? "~" : v) + "\n";
  return text;
}

inline nlohmann::json to_json(const sdk::ParamValue& v) {
  using json = nlohmann::json;
  return std::visit(
      [](const auto& x) -> json {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) return nullptr;
        else if constexpr (std::is_same_v<T, Eigen::Vector3d>) return json::array({x[0], x[1], x[2]});
        else return x;
      },
      v);
}

// For people: nine significant digits, trailing zeros dropped, exponent form outside
// 1e-3 <= |v| < 1e5 ("9.5647e+07", "2.5", "1e+05").
inline std::string number(double v) {
  const double a = std::abs(v);
  if (!std::isfinite(v) || a == 0.0 || (a >= 1e-3 && a < 1e5)) return sdk::format_number(v, 9);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.8e", v);
  std::string s = buf;
  const auto e = s.find('e');
  std::string mantissa = s.substr(0, e);
  while (mantissa.back() == '0') mantissa.pop_back();
  if (mantissa.back() == '.') mantissa.pop_back();
  return mantissa + s.substr(e);
}

// A parameter's value for people, with its SI unit when `spec` has a dimension.
inline std::string text_of(const sdk::ParamValue& v, const sdk::ParamSpec* spec) {
  const std::string unit = spec && !spec->dimension.dimensionless() ? " " + spec->dimension.si_unit() : "";
  return std::visit(
      [&](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) return "unset";
        else if constexpr (std::is_same_v<T, double>) return number(x) + unit;
        else if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(x);
        else if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>) return x;
        else if constexpr (std::is_same_v<T, Eigen::Vector3d>)
          return "[" + number(x[0]) + ", " + number(x[1]) + ", " + number(x[2]) + "]" + unit;
        else if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::string out = "[";
          for (std::size_t i = 0; i < x.size(); ++i) out += (i ? ", " : "") + number(x[i]);
          return out + "]" + unit;
        } else return "[" + core::join(x) + "]";
      },
      v);
}

inline std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// A component of interface T (sdk::Eos, sdk::OutcomeModel, ...) made from --preset and --set.
template <class T>
struct LoadedComponent {
  std::shared_ptr<T> component;
  const core::RegistryEntry* entry = nullptr;
  sdk::Parameters params;
  std::string name;   // "tillotson"
  std::string label;  // "eos.tillotson (preset ice)"
};

// Loads component `name` of kind T::kind (the library that provides it, if need be) and makes
// it from `preset` (may be empty) and `sets` ("KEY=VALUE"), validated as a scenario's
// parameters (ScenarioError with every problem: unknown keys with did-you-mean, ranges, units).
// An unknown name is an InputError listing the known ones ("unknown eos 'tillotsen'; did you
// mean 'tillotson'? (known: ...)"); a --preset for a component without presets is refused.
template <class T>
LoadedComponent<T> load_component(core::PluginLoader& loader, const std::string& name, const std::string& preset,
                                  const std::vector<std::string>& sets,
                                  const std::string& set_example = "gamma=1.4 or 'rho0=0.917 g/cm^3'") {
  const std::string kind = T::kind;
  if (!loader.ensure(kind, name))
    throw sdk::InputError(
        core::unknown_name(kind, name, loader.known_names(kind), "no " + kind + " components found on the plugin path"));
  LoadedComponent<T> l;
  l.name = name;
  l.entry = &loader.registry().require(kind, name);
  const std::string label = core::qualified(kind, name);
  if (!preset.empty() && !l.entry->info.schema.find("preset")) {
    std::vector<std::string> names;
    for (const auto& s : l.entry->info.schema.specs()) names.push_back(s.name);
    throw sdk::InputError("--preset: " + label + " has no presets (its parameters: " +
                          (names.empty() ? std::string("none") : core::join(names)) + "; set them with --set)");
  }
  l.params = core::resolve_parameters(l.entry->info.schema, parameter_yaml(preset, sets, set_example), "command line",
                                      label);
  try {
    l.component = loader.registry().create<T>(name, l.params);
  } catch (const sdk::InputError& e) {
    throw sdk::InputError(label + ": " + e.what());
  }
  l.label = label;
  if (l.params.has("preset")) {
    const std::string p = text_of(l.params.value("preset"), nullptr);
    if (!p.empty()) l.label += " (preset " + p + ")";
  }
  return l;
}

// The resolved parameters as a JSON object (SI; an unset optional is null).
inline nlohmann::json parameters_json(const sdk::Parameters& params) {
  nlohmann::json p = nlohmann::json::object();
  for (const auto& [k, v] : params.values()) p[k] = to_json(v);
  return p;
}

// "parameters (defaults filled in):" and one aligned line per parameter; the unset optional
// ones on a last line "unset (<unset_note>): a, b".
inline void print_parameters(const sdk::Parameters& params, const sdk::ParameterSchema& schema,
                             const std::string& unset_note, std::ostream& out = std::cout) {
  std::size_t width = 0;
  for (const auto& [k, v] : params.values()) width = std::max(width, k.size());
  if (params.values().empty()) return;
  out << "parameters (defaults filled in):\n";
  std::vector<std::string> unset;
  for (const auto& [k, v] : params.values()) {
    if (std::holds_alternative<std::monostate>(v)) {
      unset.push_back(k);
      continue;
    }
    out << "  " << k << std::string(width - k.size(), ' ') << " = " << text_of(v, schema.find(k)) << "\n";
  }
  if (!unset.empty()) out << "  unset (" << unset_note << "): " << core::join(unset) << "\n";
}

}  // namespace ejecta::cli
