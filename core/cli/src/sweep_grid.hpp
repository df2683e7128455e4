#pragma once
// The grid of `ejecta sweep` (sweep_command.cpp): the --vary and --reference texts parsed, checked
// against each other, and the cartesian product of the varied values enumerated. Pure functions
// of their arguments (no scenario, no files), so tests/integration/test_sweep.cpp calls them
// directly. Errors are sdk::InputError starting "command line: " (exit 2, before anything runs).
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::cli::sweep {

inline std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// `text` cut at the commas outside [...] and {...}, each part trimmed: a vector value
// ("[0, 0, 1 km/s]") stays one part.
inline std::vector<std::string> split_top_level(const std::string& text) {
  std::vector<std::string> parts;
  std::string current;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') depth = std::max(0, depth - 1);
    if (c == ',' && depth == 0) {
      parts.push_back(trimmed(current));
      current.clear();
    } else {
      current += c;
    }
  }
  parts.push_back(trimmed(current));
  return parts;
}

struct Vary {
  std::string key;
  std::vector<std::string> values;  // as written, trimmed
};

// "impact.speed=6km/s, 9 km/s,12km/s" -> key and values.
inline Vary parse_vary(const std::string& text) {
  const std::string hint = " (write --vary KEY=V1,V2,..., such as --vary impact.speed=6km/s,9km/s,12km/s)";
  const auto eq = text.find('=');
  if (eq == std::string::npos || trimmed(text.substr(0, eq)).empty())
    throw sdk::InputError("command line: --vary " + text + ": expected KEY=V1,V2,..." + hint);
  Vary v{trimmed(text.substr(0, eq)), split_top_level(text.substr(eq + 1))};
  for (const auto& value : v.values)
    if (value.empty()) throw sdk::InputError("command line: --vary " + text + ": an empty value in the list" + hint);
  return v;
}

// Every --vary, each key once.
inline std::vector<Vary> parse_varies(const std::vector<std::string>& texts) {
  std::vector<Vary> varies;
  for (const auto& t : texts) {
    Vary v = parse_vary(t);
    for (const auto& earlier : varies)
      if (earlier.key == v.key)
        throw sdk::InputError("command line: --vary " + v.key + " is given twice: vary each key once, with all its "
                              "values in one list (--vary " + v.key + "=V1,V2,...); the grid is every combination "
                              "of the keys' values");
    varies.push_back(std::move(v));
  }
  return varies;
}

// One setting of the reference run: a varied key and its one value.
struct ReferenceSetting {
  std::string key, value;
};

// Every --reference ("KEY=V" or "KEY=V,KEY2=V2"): each key a varied one, named once, with one
// value. Keys the reference does not name keep the scenario's own value (with the --set list).
inline std::vector<ReferenceSetting> parse_reference(const std::vector<std::string>& texts,
                                                     const std::vector<Vary>& varies) {
  std::vector<std::string> keys;
  for (const auto& v : varies) keys.push_back(v.key);
  const std::string hint = " (write --reference KEY=V[,KEY2=V2...] with keys that are varied, such as "
                           "--reference bodies.target.nodes_across=32)";
  std::vector<ReferenceSetting> out;
  for (const auto& text : texts) {
    for (const auto& part : split_top_level(text)) {
      const auto eq = part.find('=');
      if (part.empty() || eq == std::string::npos || trimmed(part.substr(0, eq)).empty()) {
        const std::string what =
            part.empty() ? "an empty setting" : "'" + part + "' is not KEY=V (the reference run has one value per key)";
        throw sdk::InputError("command line: --reference " + text + ": " + what + hint);
      }
      ReferenceSetting s{trimmed(part.substr(0, eq)), trimmed(part.substr(eq + 1))};
      if (s.value.empty()) throw sdk::InputError("command line: --reference " + text + ": no value for " + s.key + hint);
      if (std::find(keys.begin(), keys.end(), s.key) == keys.end())
        throw sdk::InputError("command line: --reference " + text + ": " +
                              core::unknown_name("varied key", s.key, keys) +
                              "; the reference run differs from the grid only in keys that are varied (fix the "
                              "others for every run with --set KEY=VALUE)");
      for (const auto& earlier : out)
        if (earlier.key == s.key)
          throw sdk::InputError("command line: --reference names " + s.key + " twice (" + earlier.value + " and " +
                                s.value + "): the reference run has one value per key");
      out.push_back(std::move(s));
    }
  }
  return out;
}

// The number of grid points: the product of the value counts.
inline std::size_t grid_size(const std::vector<Vary>& varies) {
  std::size_t n = varies.empty() ? 0 : 1;
  for (const auto& v : varies) n *= v.values.size();
  return n;
}

// Grid point k's value index for each key; the first key varies slowest, the last fastest
// (nested loops in the order the --vary options are given).
inline std::vector<std::size_t> grid_point(const std::vector<Vary>& varies, std::size_t k) {
  std::vector<std::size_t> idx(varies.size());
  for (std::size_t j = varies.size(); j-- > 0;) {
    idx[j] = k % varies[j].values.size();
    k /= varies[j].values.size();
  }
  return idx;
}

}  // namespace ejecta::cli::sweep
