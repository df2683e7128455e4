#pragma once
// Declarations bind each parameter to a member of a component's options struct, so that a
// parameter is written once: its key, the member it fills, its dimension and doc here, its
// default as the member's default value in the struct, its range and cross-key rules chained on.
// From that one list come the sdk::ParameterSchema (which the scenario loader, `ejecta describe`
// and docs/reference.md use) and read(), which fills the struct from the resolved values.
//
//   struct Options { double theta = 0.5; int leaf_size = 16; Criterion criterion = Criterion::geometric; };
//   sdk::Declarations<Options> d;
//   d.real("theta", &Options::theta, dim::none, "Opening angle").positive().max(1.5);
//   d.integer("leaf_size", &Options::leaf_size, "Largest leaf").min(1);   // also <= INT_MAX (an int)
//   d.choice("criterion", &Options::criterion, {{"geometric", Criterion::geometric}, {"relative", Criterion::relative}}, "...");
//   const Options o = d.read(parameters);  // no re-checking: the loader has enforced the ranges
//
// Members may be std::optional<T>: unset means "not given" (no default). A plain member declared
// with .no_default() is optional too; read() then leaves it as the base has it, which is how a
// preset's values are overridden only by the keys a scenario gives (read(p, preset_options)).
//
// An integer member narrower than 64 bits (int, std::uint32_t, std::size_t's sign) gets its
// type's limits as its declared range, so that a value it cannot hold is refused by the loader
// with the key's location instead of wrapping in a cast.
//
// The adders return a reference for chaining at once; it is valid until the next declaration.
#include <Eigen/Core>
#include <concepts>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::sdk {

namespace declarations_detail {

template <class T>
struct unwrap {
  using type = T;
  static constexpr bool optional = false;
};
template <class T>
struct unwrap<std::optional<T>> {
  using type = T;
  static constexpr bool optional = true;
};
template <class M>
using value_t = typename unwrap<M>::type;

// The member holds T itself or std::optional<T>.
template <class M, class T>
concept holds = std::same_as<value_t<M>, T>;

template <class M>
concept holds_integer = std::integral<value_t<M>> && !std::same_as<value_t<M>, bool>;

// The value a member's default gives the schema: monostate for an empty optional.
template <class M, class F>
ParamValue default_of(const M& member, F convert) {
  if constexpr (unwrap<M>::optional) {
    if (!member) return std::monostate{};
    return ParamValue{convert(*member)};
  } else {
    return ParamValue{convert(member)};
  }
}

}  // namespace declarations_detail

template <class Options>
class Declarations {
  static_assert(std::is_default_constructible_v<Options> && std::is_copy_constructible_v<Options>,
                "Declarations bind to a plain options struct: default-constructible, copyable");

  template <class M>
  using member = M Options::*;

 public:
  ParamSpec& real(std::string name, member<double> m, Dimension d, std::string doc) {
    return bind_real(std::move(name), m, d, std::move(doc));
  }
  ParamSpec& real(std::string name, member<std::optional<double>> m, Dimension d, std::string doc) {
    return bind_real(std::move(name), m, d, std::move(doc));
  }

  template <class M>
    requires declarations_detail::holds_integer<M>
  ParamSpec& integer(std::string name, member<M> m, std::string doc) {
    using I = declarations_detail::value_t<M>;
    // The type's limits, where they are narrower than the loader's 64-bit integers.
    constexpr auto lo64 = std::numeric_limits<std::int64_t>::min();
    constexpr auto hi64 = std::numeric_limits<std::int64_t>::max();
    std::optional<double> lo, hi;
    if constexpr (std::is_signed_v<I>) {
      if (std::numeric_limits<I>::min() > lo64) lo = static_cast<double>(std::numeric_limits<I>::min());
    } else {
      lo = 0.0;
    }
    if (std::cmp_less(std::numeric_limits<I>::max(), hi64)) hi = static_cast<double>(std::numeric_limits<I>::max());
    ParamSpec& s = add(schema_.integer(name, std::move(doc)), [name, m](const Parameters& p, Options& o) {
      if (p.has(name)) (o.*m) = static_cast<I>(p.integer(name));
    }, {lo, hi});
    s.def(declarations_detail::default_of(defaults_.*m, [&s](I v) {
      if (std::cmp_greater(v, hi64))
        throw std::logic_error("ejecta: the default of parameter '" + s.name + "' does not fit a 64-bit integer");
      return static_cast<std::int64_t>(v);
    }));
    if (lo) s.min(*lo);
    if (hi) s.max(*hi);
    return s;
  }

  template <class M>
    requires declarations_detail::holds<M, bool>
  ParamSpec& boolean(std::string name, member<M> m, std::string doc) {
    ParamSpec& s = add(schema_.boolean(name, std::move(doc)), reader<bool>(name, m, &Parameters::boolean));
    return s.def(declarations_detail::default_of(defaults_.*m, [](bool v) { return v; }));
  }

  template <class M>
    requires declarations_detail::holds<M, std::string>
  ParamSpec& string(std::string name, member<M> m, std::string doc) {
    ParamSpec& s = add(schema_.string(name, std::move(doc)), reader<std::string>(name, m, &Parameters::string));
    return s.def(declarations_detail::default_of(defaults_.*m, [](const std::string& v) { return v; }));
  }

  // A choice bound to a string member: the word itself is the value.
  template <class M>
    requires declarations_detail::holds<M, std::string>
  ParamSpec& choice(std::string name, member<M> m, std::vector<std::string> words, std::string doc) {
    ParamSpec& s = add(schema_.choice(name, std::move(words), std::move(doc)),
                       reader<std::string>(name, m, &Parameters::string));
    return s.def(declarations_detail::default_of(defaults_.*m, [&s](const std::string& v) {
      for (const auto& w : s.choices)
        if (w == v) return v;
      throw std::logic_error("ejecta: the default '" + v + "' of parameter '" + s.name + "' is not one of its words");
    }));
  }

  // A choice bound to any other member type (an enum, a bool): each word with the value it
  // stands for, so that the words are written once.
  template <class M, class T = declarations_detail::value_t<M>>
    requires(!std::same_as<T, std::string>) && std::equality_comparable<T>
  ParamSpec& choice(std::string name, member<M> m, std::vector<std::pair<std::string, T>> words, std::string doc) {
    std::vector<std::string> names;
    for (const auto& [w, v] : words) names.push_back(w);
    ParamSpec& s = add(schema_.choice(name, names, std::move(doc)), [name, m, words](const Parameters& p, Options& o) {
      if (!p.has(name)) return;
      const std::string& word = p.string(name);
      for (const auto& [w, v] : words)
        if (w == word) {
          (o.*m) = v;
          return;
        }
      throw RuntimeError("parameter '" + name + "' holds '" + word + "', which is not one of its words");
    });
    return s.def(declarations_detail::default_of(defaults_.*m, [&s, &words](const T& v) {
      for (const auto& [w, x] : words)
        if (x == v) return w;
      throw std::logic_error("ejecta: the default of parameter '" + s.name + "' has no word");
    }));
  }

  template <class M>
    requires declarations_detail::holds<M, Eigen::Vector3d>
  ParamSpec& vec3(std::string name, member<M> m, Dimension d, std::string doc) {
    ParamSpec& s = add(schema_.vec3(name, d, std::move(doc)), reader<Eigen::Vector3d>(name, m, &Parameters::vec3));
    return s.def(declarations_detail::default_of(defaults_.*m, [](const Eigen::Vector3d& v) { return v; }));
  }

  template <class M>
    requires declarations_detail::holds<M, std::vector<std::string>>
  ParamSpec& string_list(std::string name, member<M> m, std::string doc) {
    ParamSpec& s = add(schema_.string_list(name, std::move(doc)),
                       reader<std::vector<std::string>>(name, m, &Parameters::string_list));
    return s.def(declarations_detail::default_of(defaults_.*m, [](const std::vector<std::string>& v) { return v; }));
  }

  template <class M>
    requires declarations_detail::holds<M, std::vector<double>>
  ParamSpec& real_list(std::string name, member<M> m, Dimension d, std::string doc) {
    ParamSpec& s = add(schema_.real_list(name, d, std::move(doc)),
                       reader<std::vector<double>>(name, m, &Parameters::real_list));
    return s.def(declarations_detail::default_of(defaults_.*m, [](const std::vector<double>& v) { return v; }));
  }

  // Every declaration of `sub` (its parameters and rules), filling the member `m`: shared
  // parameter sets (the softening of the gravity solvers) are declared once for all users.
  // The defaults are Sub's own.
  template <class Sub>
  void include(member<Sub> m, const Declarations<Sub>& sub) {
    sub.check_limits();
    schema_.append(sub.schema_);
    for (const auto& b : sub.bindings_)
      bindings_.push_back({b.name, [m, read = b.read](const Parameters& p, Options& o) { read(p, o.*m); }, b.limits});
  }
  // The declarations of another list for the same struct (a shared part).
  void include(const Declarations& other) {
    other.check_limits();
    schema_.append(other.schema_);
    for (const auto& b : other.bindings_) bindings_.push_back(b);
  }

  // Cross-key rules (ParameterSchema): stored in the schema, enforced by the scenario loader.
  ParamRule& one_of(std::vector<std::string> keys) { return schema_.one_of(std::move(keys)); }
  ParamRule& at_most_one_of(std::vector<std::string> keys) { return schema_.at_most_one_of(std::move(keys)); }
  ParamRule& needs(std::string key, std::string other) { return schema_.needs(std::move(key), std::move(other)); }
  ParamRule& only_with(std::string key, std::string other, std::vector<std::string> values) {
    return schema_.only_with(std::move(key), std::move(other), std::move(values));
  }
  ParamRule& required_with(std::string key, std::string other, std::vector<std::string> values) {
    return schema_.required_with(std::move(key), std::move(other), std::move(values));
  }

  // The schema to register. Throws std::logic_error when a declared range exceeds what an
  // integer member can hold (a declaration bug).
  const ParameterSchema& schema() const {
    check_limits();
    return schema_;
  }

  // The struct filled from resolved values: every member bound to a key that holds a value is
  // set from it, the others keep the base's value (by default the struct's defaults). Nothing is
  // re-checked: the loader has enforced the declared ranges and rules.
  Options read(const Parameters& p) const { return read(p, defaults_); }
  Options read(const Parameters& p, Options base) const {
    for (const auto& b : bindings_) {
      const ParamSpec* s = schema_.find(b.name);
      if (s && s->is_required && !p.has(b.name))
        throw RuntimeError("parameter '" + b.name + "' is required and not set");
      b.read(p, base);
    }
    return base;
  }

  const Options& defaults() const { return defaults_; }

 private:
  template <class>
  friend class Declarations;

  using Read = std::function<void(const Parameters&, Options&)>;
  struct Binding {
    std::string name;
    Read read;
    std::pair<std::optional<double>, std::optional<double>> limits;  // an integer member's type limits
  };

  ParamSpec& add(ParamSpec& s, Read read, std::pair<std::optional<double>, std::optional<double>> limits = {}) {
    bindings_.push_back({s.name, std::move(read), limits});
    return s;
  }

  template <class T, class M, class Get>
  static Read reader(const std::string& name, member<M> m, Get get) {
    return [name, m, get](const Parameters& p, Options& o) {
      if (p.has(name)) (o.*m) = T((p.*get)(name));
    };
  }

  template <class M>
  ParamSpec& bind_real(std::string name, member<M> m, Dimension d, std::string doc) {
    ParamSpec& s = add(schema_.real(name, d, std::move(doc)), reader<double>(name, m, &Parameters::real));
    return s.def(declarations_detail::default_of(defaults_.*m, [](double v) { return v; }));
  }

  void check_limits() const {
    for (const auto& b : bindings_) {
      const auto& [lo, hi] = b.limits;
      const ParamSpec* s = schema_.find(b.name);
      if (!s) continue;
      if ((lo && (!s->min_value || *s->min_value < *lo)) || (hi && (!s->max_value || *s->max_value > *hi)))
        throw std::logic_error("ejecta: the declared range of parameter '" + b.name +
                               "' exceeds what its member's integer type holds");
    }
  }

  ParameterSchema schema_;
  std::vector<Binding> bindings_;
  Options defaults_{};
};

// The schema a component registers: its declarations' (T::declarations()), or T::schema() for a
// component that writes its schema by hand (one without parameters, say).
template <class T>
ParameterSchema schema_of() {
  if constexpr (requires { T::declarations().schema(); }) return T::declarations().schema();
  else return T::schema();
}

}  // namespace ejecta::sdk
