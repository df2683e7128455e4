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
  std::vector<std::string> choices;  // for ParamType::choice (and or_words() of names())
  // For ParamType::string: the value names a component of this kind ("kernel"); the scenario
  // loader checks that it exists (with a did-you-mean) and the docs say what it names.
  std::string component_kind;

  // Chainable refinements: schema.real("theta", dim::none, "...").def(0.5).range(0.0, 1.5);
  ParamSpec& def(ParamValue v) { default_value = std::move(v); return *this; }
  ParamSpec& required() { is_required = true; return *this; }
  ParamSpec& min(double v, bool exclusive = false) { min_value = v; min_exclusive = exclusive; return *this; }
  ParamSpec& max(double v, bool exclusive = false) { max_value = v; max_exclusive = exclusive; return *this; }
  ParamSpec& range(double lo, double hi) { min_value = lo; max_value = hi; return *this; }
  ParamSpec& positive() { return min(0.0, true); }
  ParamSpec& names(std::string kind) { component_kind = std::move(kind); return *this; }
  // With names(): words accepted beside the component names ("auto", "plummer"), kept in
  // `choices`.
  ParamSpec& or_words(std::vector<std::string> words) { choices = std::move(words); return *this; }

  bool optional() const { return !is_required && std::holds_alternative<std::monostate>(default_value); }
  std::string range_text() const;  // "0 <= theta <= 1.5", empty if unbounded
  std::string type_text() const;   // "real [m]", "integer", "one of: a, b"
};

// The adders return a reference for chaining at once (`schema.real(...).def(0.5)`); it is valid
// only until the next parameter is added.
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

  const std::vector<ParamSpec>& specs() const& { return specs_; }
  std::vector<ParamSpec> specs() && { return std::move(specs_); }  // safe on a temporary
  const ParamSpec* find(std::string_view name) const;

 private:
  ParamSpec& add(ParamSpec s);
  std::vector<ParamSpec> specs_;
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
