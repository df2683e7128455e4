#pragma once
// placer.random: uniform random positions in the sphere or box (the seed's method (c), section
// A: "randomized placement with uniform spatial probability"). No lattice, so no lattice
// symmetry for an impact to pick out; but also no minimum spacing: pairs closer than d occur
// (Poisson statistics), which SPH smooths out only after some relaxation.
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/placer.hpp"

namespace ejecta::plugins::placers {

class RandomPlacer final : public sdk::Placer {
 public:
  static constexpr const char* name = "random";
  static sdk::ParameterSchema schema();  // no parameters

  RandomPlacer() = default;
  explicit RandomPlacer(const sdk::Parameters& /*parameters*/) {}

  // Exactly N nodes: count = N, or for nodes_across = n the lattice count round(pi n^3 / 6)
  // (a box: round(V / d^3), d = L_x / n). Placement::spacing = (V / N)^{1/3}.
  //
  // Each coordinate is an odd integer c in (-2^53, 2^53) from the top 53 bits of one draw of
  // std::mt19937_64 seeded with request.seed, scaled by R / 2^53 (or L_k / 2^54): the 2^53
  // cells of a diameter are equally likely, and a sphere's point is accepted when
  // c_x^2 + c_y^2 + c_z^2 < 2^106, in exact 128-bit integers (rejection sampling). No library
  // distribution and no rounding decides anything, so the same seed gives the same nodes with
  // any standard library and on any IEEE-754 machine (std::uniform_real_distribution would
  // not: its algorithm is the library's choice).
  //
  // Centre of mass: the N nodes are shifted by minus their mean c (rms sqrt(3/5) R / sqrt(N)).
  // The few that the shift takes out of the body, by e <= |c|, are mirrored in the surface
  // (radially, r -> 2R - r; in a box, in the face crossed), which moves them by 2e and keeps
  // them in the outermost |c| of the body; that changes the mean only by O(|c|^2 / R), and the
  // shift and fold are repeated until no node is outside (two to four rounds). Redrawing them
  // instead would leave a gap of width |c| under one side of the surface, 2 % fewer nodes in
  // the outer tenth of the radius at 20,000 nodes. Everything else stays uniform: the fold only
  // rearranges nodes within |c| of the surface (~0.09 d at 20,000 nodes, ~0.07 d at 160,000).
  // All nodes are strictly inside, and the centre of mass is at the origin to round-off.
  sdk::Placement place(const sdk::PlacementRequest& request) const override;
};

}  // namespace ejecta::plugins::placers
