// Parameter declarations and resolved values (sdk/include/ejecta/sdk/parameters.hpp).
// A wrong name or type in Parameters is a bug in the component that asks, not bad input: the
// scenario loader has already checked the YAML against the schema. So those throw RuntimeError
// naming the parameter, and a declaration error in a schema throws std::logic_error.
#include "ejecta/sdk/parameters.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"

namespace ejecta::sdk {

namespace {

// What a ParamValue holds, with its article, for messages, in the order of its alternatives.
const char* held_type(const ParamValue& v) {
  switch (v.index()) {
    case 0: return "nothing";
    case 1: return "a real";
    case 2: return "an integer";
    case 3: return "a boolean";
    case 4: return "a string";
    case 5: return "a vec3";
    case 6: return "a list of strings";
    case 7: return "a list of reals";
  }
  return "unknown";
}

std::string quoted(std::string_view name) { return "'" + std::string(name) + "'"; }

}  // namespace

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::real: return "real";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::string: return "string";
    case ParamType::choice: return "choice";
    case ParamType::vec3: return "vec3";
    case ParamType::string_list: return "string_list";
    case ParamType::real_list: return "real_list";
  }
  return "unknown";
}

// -----------------------------------------------------------------------------------------------
// ParamSpec

std::string ParamSpec::range_text() const {
  // Angles are declared in radians (SI) but read in degrees: "0 <= angle < 90 deg".
  const bool angle = dimension == dim::angle;
  // Bounds as declared: the shortest text that reads back as the same double ("1.5", "1e+30").
  auto number = [angle](double v) {
    return angle ? format_number(v * 180.0 / constants::pi, 10) : format_number(v, round_trip);
  };
  auto bound = [&](double v) { return number(v) + (angle ? " deg" : ""); };
  // A lower bound alone reads better with the name first: "softening > 0", not "0 < softening".
  if (min_value && max_value)
    return number(*min_value) + (min_exclusive ? " < " : " <= ") + name + (max_exclusive ? " < " : " <= ") +
           bound(*max_value);
  if (min_value) return name + (min_exclusive ? " > " : " >= ") + bound(*min_value);
  if (max_value) return name + (max_exclusive ? " < " : " <= ") + bound(*max_value);
  return {};
}

std::string ParamSpec::type_text() const {
  switch (type) {
    case ParamType::real:
      return dimension.dimensionless() ? "real" : "real [" + dimension.si_unit() + "]";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::string:
      if (component_kind.empty()) return "string";
      return "name of a " + component_kind + " component" + (choices.empty() ? "" : ", or one of: " + core::join(choices));
    case ParamType::choice: return "one of: " + core::join(choices);
    case ParamType::vec3:
      return dimension.dimensionless() ? "vec3" : "vec3 [" + dimension.si_unit() + "]";
    case ParamType::string_list: return "list of strings";
    case ParamType::real_list:
      return dimension.dimensionless() ? "list of reals" : "list of reals [" + dimension.si_unit() + "]";
  }
  return "unknown";
}

// -----------------------------------------------------------------------------------------------
// ParameterSchema

ParamSpec& ParameterSchema::add(ParamSpec s) {
  if (s.name.empty()) throw std::logic_error("ejecta: a parameter is declared without a name");
  if (find(s.name))
    throw std::logic_error("ejecta: parameter " + quoted(s.name) + " is declared twice");
  if (s.type == ParamType::choice && s.choices.empty())
    throw std::logic_error("ejecta: choice parameter " + quoted(s.name) + " has no choices");
  specs_.push_back(std::move(s));
  return specs_.back();
}

ParamSpec& ParameterSchema::real(std::string name, Dimension d, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::real;
  s.dimension = d;
  s.doc = std::move(doc);
  return add(std::move(s));
}

ParamSpec& ParameterSchema::integer(std::string name, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::integer;
  s.doc = std::move(doc);
  return add(std::move(s));
}

ParamSpec& ParameterSchema::boolean(std::string name, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::boolean;
  s.doc = std::move(doc);
  return add(std::move(s));
}

ParamSpec& ParameterSchema::string(std::string name, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::string;
  s.doc = std::move(doc);
  return add(std::move(s));
}

ParamSpec& ParameterSchema::choice(std::string name, std::vector<std::string> choices,
                                   std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::choice;
  s.choices = std::move(choices);
  s.doc = std::move(doc);
  return add(std::move(s));
}

ParamSpec& ParameterSchema::vec3(std::string name, Dimension d, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::vec3;
  s.dimension = d;
  s.doc = std::move(doc);
  return add(std::move(s));
}

ParamSpec& ParameterSchema::string_list(std::string name, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::string_list;
  s.doc = std::move(doc);
  return add(std::move(s));
}

ParamSpec& ParameterSchema::real_list(std::string name, Dimension d, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::real_list;
  s.dimension = d;
  s.doc = std::move(doc);
  return add(std::move(s));
}

const ParamSpec* ParameterSchema::find(std::string_view name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

// -----------------------------------------------------------------------------------------------
// Parameters

bool Parameters::has(std::string_view name) const {
  for (const auto& [n, v] : values_)
    if (n == name) return !std::holds_alternative<std::monostate>(v);
  return false;
}

const ParamValue& Parameters::value(std::string_view name) const {
  for (const auto& [n, v] : values_)
    if (n == name) return v;
  std::vector<std::string> known;
  known.reserve(values_.size());
  for (const auto& [n, v] : values_) known.push_back(n);
  std::string msg = "unknown parameter " + quoted(name);
  if (const std::string best = core::closest_match(name, known); !best.empty())
    msg += "; did you mean " + quoted(best) + "?";
  msg += known.empty() ? " (no parameters are set)" : " (known: " + core::join(known) + ")";
  throw RuntimeError(msg);
}

namespace {

template <class T>
const T& get_as(const Parameters& p, std::string_view name, const char* wanted) {
  const ParamValue& v = p.value(name);
  if (const T* x = std::get_if<T>(&v)) return *x;
  if (std::holds_alternative<std::monostate>(v))
    throw RuntimeError("parameter " + quoted(name) +
                       " is not set (optional without a default; check has() first)");
  throw RuntimeError("parameter " + quoted(name) + " holds " + held_type(v) + ", not " + wanted);
}

}  // namespace

double Parameters::real(std::string_view name) const {
  // An integer is a valid real ("mass: 5" reaches a real parameter as an int64 when nothing
  // converted it); the reverse is refused, since truncating a real would hide a bug.
  if (const auto* i = std::get_if<std::int64_t>(&value(name))) return static_cast<double>(*i);
  return get_as<double>(*this, name, "a real");
}

std::int64_t Parameters::integer(std::string_view name) const {
  return get_as<std::int64_t>(*this, name, "an integer");
}

bool Parameters::boolean(std::string_view name) const {
  return get_as<bool>(*this, name, "a boolean");
}

const std::string& Parameters::string(std::string_view name) const {
  return get_as<std::string>(*this, name, "a string");
}

Eigen::Vector3d Parameters::vec3(std::string_view name) const {
  return get_as<Eigen::Vector3d>(*this, name, "a vec3");
}

const std::vector<std::string>& Parameters::string_list(std::string_view name) const {
  return get_as<std::vector<std::string>>(*this, name, "a list of strings");
}

const std::vector<double>& Parameters::real_list(std::string_view name) const {
  return get_as<std::vector<double>>(*this, name, "a list of reals");
}

void Parameters::set(std::string name, ParamValue v) {
  for (auto& [n, old] : values_) {
    if (n == name) {
      old = std::move(v);
      return;
    }
  }
  values_.emplace_back(std::move(name), std::move(v));
}

}  // namespace ejecta::sdk
