// Units and quantities (sdk/include/ejecta/sdk/units.hpp). Everything inside Ejecta is SI; this
// file turns the strings a scenario may hold ("13 km/s", "0.917 g/cm^3", "2 t_grav") into SI
// values with their dimension, and answers a mistyped unit with the closest known one.
#include "ejecta/sdk/units.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::sdk {

namespace {


// ---------------------------------------------------------------------------------------------
// Dimension names

struct NamedDimension {
  Dimension dimension;
  const char* name;
};

// First match wins: specific potential has the dimension of specific energy and is named so.
constexpr std::array<NamedDimension, 16> kDimensionNames{{
    {dim::none, "dimensionless"},
    {dim::mass, "mass"},
    {dim::length, "length"},
    {dim::time, "time"},
    {dim::temperature, "temperature"},
    {dim::angle, "angle"},
    {dim::speed, "speed"},
    {dim::acceleration, "acceleration"},
    {dim::density, "density"},
    {dim::energy, "energy"},
    {dim::specific_energy, "specific energy"},
    {dim::pressure, "pressure"},
    {dim::momentum, "momentum"},
    {dim::angular_momentum, "angular momentum"},
    {dim::power, "power"},
    {dim::force, "force"},
}};

// ---------------------------------------------------------------------------------------------
// The unit table: one list of {name, SI factor, dimension}, built once from the data below.

struct UnitDef {
  std::string name;
  double factor;
  Dimension dimension;
};

struct Prefix {
  const char* symbol;
  int decade;  // power of ten
};

// SI prefixes accepted on the prefixable units, in the order of suggestions among equally
// close names ("Kg" -> "kg" before "Gg"); "" is the unprefixed unit. Both the micro sign
// (U+00B5) and the Greek mu (U+03BC) are accepted, since keyboards produce either; 'u' is the
// ASCII spelling. No hecto: "hs" would shadow the hour in suggestions ("hrs" -> "hs") and
// nobody writes it; no pico or tera either, which impact scenes do not need.
constexpr std::array<Prefix, 10> kPrefixes{{
    {"k", 3},
    {"M", 6},
    {"G", 9},
    {"", 0},
    {"c", -2},
    {"m", -3},
    {"u", -6},
    {"\xc2\xb5", -6},
    {"\xce\xbc", -6},
    {"n", -9},
}};

struct PrefixableUnit {
  const char* name;
  int decade;  // SI factor of the unprefixed unit as a power of ten (the gram is 1e-3 kg)
  Dimension dimension;
};

// The order here and in kNamed is the order of suggestions among equally close names: "kn"
// suggests "km" before "kN".
constexpr std::array<PrefixableUnit, 7> kPrefixable{{
    {"m", 0, dim::length},
    {"g", -3, dim::mass},
    {"s", 0, dim::time},
    {"Pa", 0, dim::pressure},
    {"J", 0, dim::energy},
    {"N", 0, dim::force},
    {"W", 0, dim::power},
}};

struct NamedUnit {
  const char* name;
  double factor;
  Dimension dimension;
};

constexpr double kDay = 86400.0;
constexpr double kJulianYear = 365.25 * kDay;  // IAU Julian year, exactly 31 557 600 s

// No "t": it would read as the tonne where a scene means a time (t_grav, t_ff are scene units).
// "min" is minutes, never milli-"in"; "m" alone is the metre and "h" the hour.
constexpr std::array<NamedUnit, 18> kNamed{{
    {"K", 1.0, dim::temperature},
    {"rad", 1.0, dim::angle},
    {"deg", std::numbers::pi / 180.0, dim::angle},
    {"min", 60.0, dim::time},
    {"hr", 3600.0, dim::time},
    {"h", 3600.0, dim::time},
    {"day", kDay, dim::time},
    {"yr", kJulianYear, dim::time},
    {"kyr", 1e3 * kJulianYear, dim::time},
    {"Myr", 1e6 * kJulianYear, dim::time},
    {"Gyr", 1e9 * kJulianYear, dim::time},
    {"au", 149597870700.0, dim::length},  // IAU 2012 Resolution B2, exact
    {"bar", 1e5, dim::pressure},
    {"kbar", 1e8, dim::pressure},
    {"Mbar", 1e11, dim::pressure},
    {"erg", 1e-7, dim::energy},
    {"dyn", 1e-5, dim::force},
    {"1", 1.0, dim::none},  // so that "1/s" and Dimension{}.si_unit() parse
}};

// 10^n, correctly rounded (strtod rounds correctly; repeated multiplication would not).
double ten_to(int n) {
  const std::string text = "1e" + std::to_string(n);
  return std::strtod(text.c_str(), nullptr);
}

struct UnitRegistry {
  std::vector<UnitDef> units;
  std::unordered_map<std::string, std::size_t> index;
  std::vector<std::string> suggestible;  // names offered as "did you mean" (not "1")

  void add(std::string name, double factor, Dimension d) {
    if (!index.emplace(name, units.size()).second)
      throw std::logic_error("ejecta: unit '" + name + "' is defined twice in the unit table");
    if (name != "1") suggestible.push_back(name);
    units.push_back({std::move(name), factor, d});
  }

  // Prefixed families first, then the named units: among equally close names a suggestion
  // takes the first ("Kg" -> "kg" rather than "K", "kn" -> "km" rather than "kN").
  UnitRegistry() {
    for (const auto& u : kPrefixable)
      for (const auto& p : kPrefixes)
        add(std::string(p.symbol) + u.name, ten_to(u.decade + p.decade), u.dimension);
    for (const auto& u : kNamed) add(u.name, u.factor, u.dimension);
  }

  const UnitDef* find(std::string_view name) const {
    const auto it = index.find(std::string(name));
    return it == index.end() ? nullptr : &units[it->second];
  }
};

const UnitRegistry& registry() {
  static const UnitRegistry r;
  return r;
}

// ---------------------------------------------------------------------------------------------
// Lexing helpers

bool is_space(char c) { return c == ' ' || c == '\t'; }

// A unit name: letters, digits, '_' and any non-ASCII byte (so that "µm" is one name).
bool is_name_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x80 || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
         (c >= '0' && c <= '9') || c == '_';
}

// Whether a term (a unit name with its exponent) may end at text[pos].
bool ends_term(std::string_view text, std::size_t pos) {
  return pos == text.size() || is_space(text[pos]) || text[pos] == '*' || text[pos] == '/';
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Whether text[pos...] starts with word (ASCII, case-insensitive) not followed by a name char.
bool starts_with_word(std::string_view text, std::size_t pos, std::string_view word) {
  if (text.size() - pos < word.size()) return false;
  for (std::size_t i = 0; i < word.size(); ++i)
    if (lower(text[pos + i]) != word[i]) return false;
  const std::size_t end = pos + word.size();
  return end == text.size() || !is_name_char(text[end]);
}

std::string quoted(std::string_view text) { return "\"" + std::string(text) + "\""; }

[[noreturn]] void fail(std::string_view text, const std::string& what) {
  throw InputError(quoted(text) + ": " + what);
}

const char* const kQuantityHint =
    "expected a number, optionally followed by a unit (\"1000 km\", \"13 km/s\")";

// ---------------------------------------------------------------------------------------------
// Unit expressions

struct Lookup {
  double factor;
  Dimension dimension;
};

// Scene units are looked up first, so that a scene's own definition is the one it gets.
bool lookup(std::string_view name, const UnitTable* scene, Lookup& out) {
  if (scene) {
    if (const auto it = scene->find(name); it != scene->end()) {
      out = {it->second.value, it->second.dimension};
      return true;
    }
  }
  if (const UnitDef* u = registry().find(name)) {
    out = {u->factor, u->dimension};
    return true;
  }
  return false;
}

[[noreturn]] void unknown_unit(std::string_view text, std::string_view name,
                               const UnitTable* scene) {
  std::vector<std::string> candidates = registry().suggestible;
  if (scene)
    for (const auto& [n, q] : *scene) candidates.push_back(n);
  // A unit in the wrong case ("KM", "gpa", "S") is a likely slip. When it is two or more edits
  // away, closest_match would offer something nearer ("KM" -> "K"), and for a one-letter name
  // every one-letter unit is one edit away; in both cases the case-insensitive match wins. A
  // one-edit slip in a longer name is left to closest_match and the table order: "kn" in
  // "13 kn/s" more likely means "km" than "kN".
  std::string best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    if (c.size() != name.size() ||
        !std::equal(c.begin(), c.end(), name.begin(),
                    [](char a, char b) { return lower(a) == lower(b); }))
      continue;
    const std::size_t d = core::edit_distance(c, name);
    if (best.empty() || d < best_distance) best = c, best_distance = d;
  }
  if (!best.empty() && best_distance == 1 && name.size() > 1) best.clear();
  if (best.empty()) best = core::closest_match(name, candidates);
  std::string msg = "unknown unit '" + std::string(name) + "' in " + quoted(text);
  if (!best.empty()) msg += "; did you mean '" + best + "'?";
  throw InputError(msg);
}

// Parses the unit expression text[pos...] (text is the whole string, quoted in messages).
// Grammar: term (sep term)*, sep = spaces | '*' | '/', term = name ['^' integer]. '/' divides
// by the next term only, so "J/kg/K" is J kg^-1 K^-1. A leading '/' is allowed only after a
// number ("1e-5 /K"), where the number is the numerator.
Quantity parse_unit_at(std::string_view text, std::size_t pos, const UnitTable* scene,
                       bool allow_leading_divide) {
  const std::size_t n = text.size();
  double factor = 1.0;
  std::array<int, 5> exps{};  // kg m s K rad, kept wide so overflow can be detected
  bool first = true;

  auto skip_spaces = [&] {
    while (pos < n && is_space(text[pos])) ++pos;
  };

  skip_spaces();
  if (pos == n) fail(text, "expected a unit");

  while (true) {
    skip_spaces();
    if (pos == n) break;

    char sep = ' ';
    if (text[pos] == '*' || text[pos] == '/') {
      sep = text[pos];
      if (first && !(sep == '/' && allow_leading_divide))
        fail(text, std::string("expected a unit before '") + sep + "'");
      ++pos;
      skip_spaces();
      if (pos == n || text[pos] == '*' || text[pos] == '/')
        fail(text, std::string("expected a unit after '") + sep + "'");
    }

    const std::size_t start = pos;
    while (pos < n && is_name_char(text[pos])) ++pos;
    if (pos == start) {
      if (sep != ' ') fail(text, std::string("expected a unit after '") + sep + "'");
      fail(text, std::string("unexpected character '") + text[pos] + "'");
    }
    const std::string_view name = text.substr(start, pos - start);

    long exponent = 1;
    if (pos < n && text[pos] == '^') {
      ++pos;
      bool negative = false;
      if (pos < n && (text[pos] == '-' || text[pos] == '+')) negative = text[pos++] == '-';
      const std::size_t digits = pos;
      exponent = 0;
      while (pos < n && is_digit(text[pos])) {
        exponent = exponent * 10 + (text[pos] - '0');
        if (exponent > 1000) fail(text, "exponent out of range");
        ++pos;
      }
      if (pos == digits || !ends_term(text, pos))
        fail(text, "expected an integer exponent after '^'");
      if (negative) exponent = -exponent;
    } else if (!ends_term(text, pos)) {
      fail(text, std::string("unexpected character '") + text[pos] + "'");
    }
    if (sep == '/') exponent = -exponent;

    Lookup unit{};
    if (!lookup(name, scene, unit)) unknown_unit(text, name, scene);

    const Dimension& d = unit.dimension;
    const std::array<int, 5> unit_exps{d.mass, d.length, d.time, d.temperature, d.angle};
    for (std::size_t i = 0; i < exps.size(); ++i) {
      exps[i] += static_cast<int>(unit_exps[i] * exponent);
      if (exps[i] > std::numeric_limits<std::int8_t>::max() ||
          exps[i] < std::numeric_limits<std::int8_t>::min())
        fail(text, "exponent out of range");
    }
    factor *= std::pow(unit.factor, static_cast<double>(exponent));
    first = false;
  }

  if (!std::isfinite(factor) || factor == 0.0) fail(text, "unit factor out of range");
  Dimension d;
  d.mass = static_cast<std::int8_t>(exps[0]);
  d.length = static_cast<std::int8_t>(exps[1]);
  d.time = static_cast<std::int8_t>(exps[2]);
  d.temperature = static_cast<std::int8_t>(exps[3]);
  d.angle = static_cast<std::int8_t>(exps[4]);
  return {factor, d};
}

// ---------------------------------------------------------------------------------------------
// Numbers

// Scans a number at text[pos...]: [sign] (digits [. digits] | . digits) [(e|E) [sign] digits],
// or [sign] (inf | infinity | .inf), case-insensitive. NaN is refused: no quantity is NaN, and
// accepting it would only postpone the failure into the run. Returns false if there is no
// number; otherwise sets value and advances pos.
bool scan_number(std::string_view text, std::size_t& pos, double& value) {
  const std::size_t n = text.size();
  std::size_t p = pos;
  bool negative = false;
  if (p < n && (text[p] == '+' || text[p] == '-')) negative = text[p++] == '-';

  const std::size_t word = (p < n && text[p] == '.') ? p + 1 : p;
  if (starts_with_word(text, word, "nan"))
    fail(text, "NaN is not a valid value");
  for (std::string_view inf : {"infinity", "inf"}) {
    if (starts_with_word(text, word, inf) && (word == p || inf == "inf")) {
      value = negative ? -std::numeric_limits<double>::infinity()
                       : std::numeric_limits<double>::infinity();
      pos = word + inf.size();
      return true;
    }
  }

  const std::size_t mantissa = p;
  std::size_t int_digits = 0, frac_digits = 0;
  while (p < n && is_digit(text[p])) ++p, ++int_digits;
  if (p < n && text[p] == '.') {
    ++p;
    while (p < n && is_digit(text[p])) ++p, ++frac_digits;
  }
  if (int_digits + frac_digits == 0) return false;
  if (p < n && (text[p] == 'e' || text[p] == 'E')) {
    // An exponent only if digits follow: in "5erg" the 'e' starts the unit.
    std::size_t q = p + 1;
    if (q < n && (text[q] == '+' || text[q] == '-')) ++q;
    if (q < n && is_digit(text[q])) {
      while (q < n && is_digit(text[q])) ++q;
      p = q;
    }
  }

  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data() + mantissa, text.data() + p, v);
  if (ec == std::errc::result_out_of_range) fail(text, "number out of range");
  if (ec != std::errc() || end != text.data() + p) return false;
  value = negative ? -v : v;
  pos = p;
  return true;
}

}  // namespace

// -----------------------------------------------------------------------------------------------

std::string Dimension::si_unit() const {
  // The four derived units a reader knows at a glance ("Pa", not "kg m^-1 s^-2"); the parser
  // reads them back (resolved.yaml). Others, such as m^2 s^-2 (a specific energy or a
  // potential, J/kg either way), stay in base units.
  if (*this == dim::pressure) return "Pa";
  if (*this == dim::energy) return "J";
  if (*this == dim::force) return "N";
  if (*this == dim::power) return "W";
  const std::array<std::pair<const char*, int>, 5> parts{{
      {"kg", mass},
      {"m", length},
      {"s", time},
      {"K", temperature},
      {"rad", angle},
  }};
  std::string out;
  for (const auto& [symbol, exponent] : parts) {
    if (exponent == 0) continue;
    if (!out.empty()) out += ' ';
    out += symbol;
    if (exponent != 1) out += '^' + std::to_string(exponent);
  }
  return out.empty() ? "1" : out;
}

std::string Dimension::name() const {
  for (const auto& nd : kDimensionNames)
    if (nd.dimension == *this) return nd.name;
  return si_unit();
}

Quantity parse_unit(std::string_view unit, const UnitTable* scene_units) {
  return parse_unit_at(unit, 0, scene_units, false);
}

Quantity parse_quantity(std::string_view text, const UnitTable* scene_units) {
  // Positions are into `text` itself, so that messages quote what the user wrote; trailing
  // spaces are skipped by the unit parser.
  std::size_t pos = 0;
  while (pos < text.size() && is_space(text[pos])) ++pos;
  if (pos == text.size()) fail(text, kQuantityHint);

  double number = 0.0;
  if (scan_number(text, pos, number)) {
    std::size_t rest = pos;
    while (rest < text.size() && is_space(text[rest])) ++rest;
    if (rest == text.size()) return {number, dim::none};
    const Quantity unit = parse_unit_at(text, pos, scene_units, true);
    const double value = number * unit.value;
    if (std::isfinite(number) && !std::isfinite(value)) fail(text, "value out of range");
    return {value, unit.dimension};
  }

  // A unit alone ("kg m^-3") stands for one of it; anything else is not a quantity.
  std::size_t name_end = pos;
  while (name_end < text.size() && is_name_char(text[name_end])) ++name_end;
  Lookup unit{};
  if (name_end == pos || !lookup(text.substr(pos, name_end - pos), scene_units, unit))
    fail(text, kQuantityHint);
  return parse_unit_at(text, pos, scene_units, false);
}

}  // namespace ejecta::sdk
