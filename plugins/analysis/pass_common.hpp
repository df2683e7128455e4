#pragma once
// What the analysis passes share: the field bound-mass writes, and the parameters of the
// potential that bound-mass and radial-profile compute (tree_potential.hpp).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/fields.hpp"
#include "bound_set.hpp"

namespace ejecta::plugins::analysis {

inline const sdk::Field<std::int64_t> bound_field{"bound", sdk::dim::none, "BoundFlags",
                                                  "1 where the particle is bound to the largest remnant (analysis bound-mass)"};

// The words of `method`: how the bound set is found (BoundOptions::iterate).
inline const std::vector<std::pair<std::string, bool>> bound_methods{{"seed", false}, {"iterated", true}};

// theta and softening of the potential.
inline const sdk::Declarations<BoundOptions>& potential_declarations() {
  static const sdk::Declarations<BoundOptions> d = [] {
    sdk::Declarations<BoundOptions> d;
    d.real("theta", &BoundOptions::theta, sdk::dim::none,
           "Opening angle of the tree walk that computes the potential (monopole Barnes-Hut); 0: exact direct sum")
        .range(0.0, 1.0);
    d.real("softening", &BoundOptions::softening, sdk::dim::length,
           "Plummer softening of the potential for particles without a smoothing length (with one, h is used)")
        .min(0.0);
    return d;
  }();
  return d;
}

}  // namespace ejecta::plugins::analysis
