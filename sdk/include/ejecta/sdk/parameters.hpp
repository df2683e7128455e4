#pragma once
// Parameters are declared once per component (name, type, dimension, default or required, range,
// doc). The same declaration validates YAML input, fills resolved.yaml, generates
// docs/reference.md and `ejecta describe` (as MOOSE's validParams() does).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ejecta/sdk/export.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::sdk {

enum class ParamType {
  real,         // a number or a quantity with units (dimension checked)
  integer,      // a whole number (64-bit)
  boolean,      // true / false
  string,       // free text (a path, a name)
  choice,       // one of a fixed list of words
  vec3,         // a list of three numbers or quantities: [1000 km, 0, 0]
  string_list,  // a list of strings
  real_list,    // a list of numbers or quantities of one dimension: [7.5 km, 100 km]
};
EJECTA_API const char* to_string(ParamType);

// An unset optional parameter holds std::monostate.
using ParamValue =
    std::variant<std::monostate, double, std::int64_t, bool, std::string, Eigen::Vector3d,
                 std::vector<std::string>, std::vector<double>>;

struct EJECTA_API ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  Dimension dimension;  // for real, vec3 and real_list
  std::string doc;
  ParamValue default_value;  // monostate: no default
  bool is_required = false;  // must be given in the scenario
  std::optional<double> min_value, max_value;  // inclusive unless *_exclusive; each element of a real_list
  bool min_exclusive = false, max_exclusive = false;
  bool finite_only = false;  // +-inf refused too (NaN always is); true for every real, real_list
                             // and vec3 unless declared infinite_allowed()
  std::vector<std::string> choices;  // for ParamType::choice (and or_words() of names())
  // For ParamType::string: the value names a component of this kind ("kernel"); the scenario
  // loader checks that it exists (with a did-you-mean) and the docs say what it names.
  std::string component_kind;

  // Chainable refinements: schema.real("theta", dim::none, "...").def(0.5).range(0.0, 1.5);
  ParamSpec& def(ParamValue v) { default_value = std::move(v); return *this; }
  // Optional without a default: unset means "not given" (the component decides, e.g. a preset's
  // value). For a declaration whose member's default would otherwise become the default.
  ParamSpec& no_default() { default_value = std::monostate{}; return *this; }
  ParamSpec& required() { is_required = true; default_value = std::monostate{}; return *this; }
  ParamSpec& min(double v, bool exclusive = false) { min_value = v; min_exclusive = exclusive; return *this; }
  ParamSpec& max(double v, bool exclusive = false) { max_value = v; max_exclusive = exclusive; return *this; }
  ParamSpec& range(double lo, double hi) { min_value = lo; max_value = hi; return *this; }
  ParamSpec& positive() { return min(0.0, true); }
  ParamSpec& finite() { finite_only = true; return *this; }  // the default for reals; kept for clarity
  ParamSpec& infinite_allowed() { finite_only = false; return *this; }
  ParamSpec& names(std::string kind) { component_kind = std::move(kind); return *this; }
  // With names(): words accepted beside the component names ("auto", "plummer"), kept in
  // `choices`.
  ParamSpec& or_words(std::vector<std::string> words) { choices = std::move(words); return *this; }

  bool optional() const { return !is_required && std::holds_alternative<std::monostate>(default_value); }
  std::string range_text() const;  // "0 <= theta <= 1.5", "gamma > 1, finite"; empty if unbounded
  std::string type_text() const;   // "real [m]", "integer", "one of: a, b"
};

// A rule between keys of one schema, enforced by the scenario loader after each key is checked
// alone (errors located at the offending key, or at the map when a key is missing), printed by
// `ejecta describe` and docs/reference.md. A key counts as *set* when the scenario gives it a
// value, and for a key with a default a value other than the default: resolved.yaml writes every
// default, and must load back.
enum class RuleKind {
  one_of,          // exactly one of `keys` is set
  at_most_one_of,  // none or one of `keys` is set
  needs,           // `key` set: `other` must hold a value too (given, or its default)
  only_with,       // `key` set: `other` must hold one of `values`
  required_with,   // `other` holds one of `values`: `key` must be given
};
EJECTA_API const char* to_string(RuleKind);  // "one_of", "at_most_one_of", ...

struct EJECTA_API ParamRule {
  RuleKind kind = RuleKind::one_of;
  std::vector<std::string> keys;    // one_of, at_most_one_of: the alternatives
  std::string key, other;           // needs, only_with, required_with
  std::vector<std::string> values;  // only_with, required_with: words of `other` (a choice,
                                    // string or boolean: "true" / "false")
  std::string note;                 // why, for describe and the docs; optional

  ParamRule& because(std::string why) { note = std::move(why); return *this; }
  // "exactly one of `nodes_across` and `count`", "`scale_radius` required with `profile: plummer`",
  // with the note in parentheses.
  std::string text() const;
  std::vector<std::string> involved() const;  // every key the rule names
};

// The adders return a reference for chaining at once (`schema.real(...).def(0.5)`); it is valid
// only until the next parameter (or rule) is added.
class EJECTA_API ParameterSchema {
 public:
  ParamSpec& real(std::string name, Dimension d, std::string doc);
  ParamSpec& integer(std::string name, std::string doc);
  ParamSpec& boolean(std::string name, std::string doc);
  ParamSpec& string(std::string name, std::string doc);
  ParamSpec& choice(std::string name, std::vector<std::string> choices, std::string doc);
  ParamSpec& vec3(std::string name, Dimension d, std::string doc);
  ParamSpec& string_list(std::string name, std::string doc);
  ParamSpec& real_list(std::string name, Dimension d, std::string doc);

  // Rules (ParamRule). Every key named must already be declared here, and the values must be
  // words of `other`; a mistake is a std::logic_error.
  ParamRule& one_of(std::vector<std::string> keys);
  ParamRule& at_most_one_of(std::vector<std::string> keys);
  ParamRule& needs(std::string key, std::string other);
  ParamRule& only_with(std::string key, std::string other, std::vector<std::string> values);
  ParamRule& required_with(std::string key, std::string other, std::vector<std::string> values);

  // Every parameter and rule of `other`, after these (a shared set, such as the softening).
  void append(const ParameterSchema& other);

  const std::vector<ParamSpec>& specs() const& { return specs_; }
  std::vector<ParamSpec> specs() && { return std::move(specs_); }  // safe on a temporary
  const std::vector<ParamRule>& rules() const { return rules_; }
  const ParamSpec* find(std::string_view name) const;

 private:
  ParamSpec& add(ParamSpec s);
  ParamRule& add_rule(ParamRule r);
  std::vector<ParamSpec> specs_;
  std::vector<ParamRule> rules_;
};

// Resolved values of one component's parameters: every declared name is present (defaults
// filled in by the scenario loader). Lookup by name happens at setup only, never in hot loops.
class EJECTA_API Parameters {
 public:
  Parameters() = default;
  explicit Parameters(std::vector<std::pair<std::string, ParamValue>> values)
      : values_(std::move(values)) {}

  bool has(std::string_view name) const;  // declared and set (not an unset optional)
  double real(std::string_view name) const;
  std::int64_t integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& string(std::string_view name) const;  // also for choice
  Eigen::Vector3d vec3(std::string_view name) const;
  const std::vector<std::string>& string_list(std::string_view name) const;
  const std::vector<double>& real_list(std::string_view name) const;
  const ParamValue& value(std::string_view name) const;
  const std::vector<std::pair<std::string, ParamValue>>& values() const { return values_; }
  void set(std::string name, ParamValue v);

 private:
  std::vector<std::pair<std::string, ParamValue>> values_;
};

}  // namespace ejecta::sdk
