#pragma once
// What the analysis passes share: the field bound-mass writes, and the parameters of the
// potential that bound-mass and radial-profile compute (tree_potential.hpp).
#include <cstdint>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "bound_set.hpp"

namespace ejecta::plugins::analysis {

inline const sdk::Field<std::int64_t> bound_field{"bound", sdk::dim::none, "BoundFlags",
                                                  "1 where the particle is bound to the largest remnant (analysis bound-mass)"};

inline void add_potential_parameters(sdk::ParameterSchema& s) {
  s.real("theta", sdk::dim::none,
         "Opening angle of the tree walk that computes the potential (monopole Barnes-Hut); 0: exact direct sum")
      .def(0.5)
      .range(0.0, 1.0);
  s.real("softening", sdk::dim::length,
         "Plummer softening of the potential for particles without a smoothing length (with one, h is used)")
      .def(0.0)
      .min(0.0);
}

inline BoundOptions potential_options(const sdk::Parameters& p) {
  BoundOptions o;
  o.theta = p.real("theta");
  o.softening = p.real("softening");
  o.G = sdk::constants::G;
  return o;
}

}  // namespace ejecta::plugins::analysis
