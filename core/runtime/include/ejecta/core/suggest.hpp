#pragma once
// "Did you mean ...?" for unknown keys, names and units.
#include <string>
#include <string_view>
#include <vector>

namespace ejecta::core {

// Damerau-Levenshtein (optimal string alignment) distance.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest candidate, if it is close enough to be a plausible typo (distance <= max(2,
// len/3)); empty otherwise.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

// "unknown gravity 'drect'; did you mean 'direct'? (known: direct)": the one wording for an
// unknown name everywhere (registry, scenario loader, CLI). `what` is the kind of thing.
std::string unknown_name(std::string_view what, std::string_view name, const std::vector<std::string>& known,
                         std::string_view none_known = "");

// "a, b, c" (sorted as given).
std::string join(const std::vector<std::string>& words, std::string_view separator = ", ");

}  // namespace ejecta::core
