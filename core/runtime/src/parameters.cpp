// Parameter declarations and resolved values (sdk/include/ejecta/sdk/parameters.hpp).
// A wrong name or type in Parameters is a bug in the component that asks, not bad input: the
// scenario loader has already checked the YAML against the schema. So those throw RuntimeError
// naming the parameter, and a declaration error in a schema throws std::logic_error.
#include "ejecta/sdk/parameters.hpp"

#include <algorithm>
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

// Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "'" + a + "'" where
// this is inlined.
std::string wrapped(std::string_view text, char mark) {
  std::string out(1, mark);
  out.append(text);
  out.push_back(mark);
  return out;
}

std::string quoted(std::string_view name) { return wrapped(name, '\''); }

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
  // Two finite bounds exclude infinity already; an open side says so when it is refused.
  const std::string finite = finite_only ? ", finite" : "";
  if (min_value) return name + (min_exclusive ? " > " : " >= ") + bound(*min_value) + finite;
  if (max_value) return name + (max_exclusive ? " < " : " <= ") + bound(*max_value) + finite;
  return finite_only ? "finite" : std::string{};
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

namespace {
ParamSpec make_spec(std::string name, ParamType type, std::string doc, Dimension d = {}) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = type;
  s.dimension = d;
  s.doc = std::move(doc);
  // A real is finite unless its declaration says otherwise (infinite_allowed()): an infinite
  // end time, speed or coefficient is bad input, refused where it is written, not a failure
  // later in the run.
  s.finite_only = type == ParamType::real || type == ParamType::real_list || type == ParamType::vec3;
  return s;
}
}  // namespace

ParamSpec& ParameterSchema::real(std::string name, Dimension d, std::string doc) {
  return add(make_spec(std::move(name), ParamType::real, std::move(doc), d));
}
ParamSpec& ParameterSchema::integer(std::string name, std::string doc) {
  return add(make_spec(std::move(name), ParamType::integer, std::move(doc)));
}
ParamSpec& ParameterSchema::boolean(std::string name, std::string doc) {
  return add(make_spec(std::move(name), ParamType::boolean, std::move(doc)));
}
ParamSpec& ParameterSchema::string(std::string name, std::string doc) {
  return add(make_spec(std::move(name), ParamType::string, std::move(doc)));
}
ParamSpec& ParameterSchema::choice(std::string name, std::vector<std::string> choices, std::string doc) {
  ParamSpec s = make_spec(std::move(name), ParamType::choice, std::move(doc));
  s.choices = std::move(choices);
  return add(std::move(s));
}
ParamSpec& ParameterSchema::vec3(std::string name, Dimension d, std::string doc) {
  return add(make_spec(std::move(name), ParamType::vec3, std::move(doc), d));
}
ParamSpec& ParameterSchema::string_list(std::string name, std::string doc) {
  return add(make_spec(std::move(name), ParamType::string_list, std::move(doc)));
}
ParamSpec& ParameterSchema::real_list(std::string name, Dimension d, std::string doc) {
  return add(make_spec(std::move(name), ParamType::real_list, std::move(doc), d));
}

// -----------------------------------------------------------------------------------------------
// Rules

namespace {

std::string code(std::string_view s) { return wrapped(s, '`'); }

// "`a`", "`a` and `b`", "`a`, `b` and `c`"
std::string listed(const std::vector<std::string>& items, const char* last) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? std::string(" ") + last + " " : ", ") + items[i];
  return out;
}

std::vector<std::string> each(const std::vector<std::string>& items, auto format) {
  std::vector<std::string> out;
  for (const auto& i : items) out.push_back(format(i));
  return out;
}

ParamRule rule(RuleKind kind, std::vector<std::string> keys, std::string key, std::string other,
               std::vector<std::string> values) {
  ParamRule r;
  r.kind = kind;
  r.keys = std::move(keys);
  r.key = std::move(key);
  r.other = std::move(other);
  r.values = std::move(values);
  return r;
}

}  // namespace

const char* to_string(RuleKind k) {
  switch (k) {
    case RuleKind::one_of: return "one_of";
    case RuleKind::at_most_one_of: return "at_most_one_of";
    case RuleKind::needs: return "needs";
    case RuleKind::only_with: return "only_with";
    case RuleKind::required_with: return "required_with";
  }
  return "unknown";
}

std::string ParamRule::text() const {
  std::string t;
  auto with = [this] { return listed(each(values, [this](const std::string& v) { return code(other + ": " + v); }), "or"); };
  switch (kind) {
    case RuleKind::one_of: t = "exactly one of " + listed(each(keys, code), "and"); break;
    case RuleKind::at_most_one_of: t = "at most one of " + listed(each(keys, code), "and"); break;
    case RuleKind::needs: t = code(key) + " needs " + code(other); break;
    case RuleKind::only_with: t = code(key) + " only with " + with(); break;
    case RuleKind::required_with: t = code(key) + " required with " + with(); break;
  }
  return note.empty() ? t : t + " (" + note + ")";
}

std::vector<std::string> ParamRule::involved() const {
  if (kind == RuleKind::one_of || kind == RuleKind::at_most_one_of) return keys;
  return {key, other};
}

ParamRule& ParameterSchema::add_rule(ParamRule r) {
  for (const auto& k : r.involved())
    if (!find(k)) throw std::logic_error("ejecta: a rule names " + quoted(k) + ", which is not declared (declare the keys first)");
  if ((r.kind == RuleKind::one_of || r.kind == RuleKind::at_most_one_of) && r.keys.size() < 2)
    throw std::logic_error("ejecta: a one-of rule needs two keys or more");
  if (r.kind == RuleKind::only_with || r.kind == RuleKind::required_with) {
    const ParamSpec& other = *find(r.other);
    if (r.values.empty()) throw std::logic_error("ejecta: the rule on " + quoted(r.key) + " names no values of " + quoted(r.other));
    if (other.type != ParamType::choice && other.type != ParamType::string && other.type != ParamType::boolean)
      throw std::logic_error("ejecta: a rule compares " + quoted(r.other) + " with words, so it must be a choice, string or boolean");
    for (const auto& v : r.values) {
      const bool known = other.type == ParamType::choice    ? std::find(other.choices.begin(), other.choices.end(), v) != other.choices.end()
                         : other.type == ParamType::boolean ? v == "true" || v == "false"
                                                            : true;
      if (!known) throw std::logic_error("ejecta: " + quoted(v) + " is not a value of " + quoted(r.other));
    }
  }
  // A default would always be there, so the key could never be missing.
  if (r.kind == RuleKind::required_with && !std::holds_alternative<std::monostate>(find(r.key)->default_value))
    throw std::logic_error("ejecta: " + quoted(r.key) + " has a default, so no rule can require it");
  rules_.push_back(std::move(r));
  return rules_.back();
}

ParamRule& ParameterSchema::one_of(std::vector<std::string> keys) {
  return add_rule(rule(RuleKind::one_of, std::move(keys), {}, {}, {}));
}

ParamRule& ParameterSchema::at_most_one_of(std::vector<std::string> keys) {
  return add_rule(rule(RuleKind::at_most_one_of, std::move(keys), {}, {}, {}));
}

ParamRule& ParameterSchema::needs(std::string key, std::string other) {
  return add_rule(rule(RuleKind::needs, {}, std::move(key), std::move(other), {}));
}

ParamRule& ParameterSchema::only_with(std::string key, std::string other, std::vector<std::string> values) {
  return add_rule(rule(RuleKind::only_with, {}, std::move(key), std::move(other), std::move(values)));
}

ParamRule& ParameterSchema::required_with(std::string key, std::string other, std::vector<std::string> values) {
  return add_rule(rule(RuleKind::required_with, {}, std::move(key), std::move(other), std::move(values)));
}

void ParameterSchema::append(const ParameterSchema& other) {
  for (const auto& s : other.specs_) add(s);
  for (const auto& r : other.rules_) add_rule(r);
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
